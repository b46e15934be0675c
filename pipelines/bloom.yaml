# PBR with a physically based bloom (a mip pyramid: pipelines/fragments/bloom.yaml).
#   rgraph render bloom pbr_spheres -o bloom.exr --png bloom.png --set bloom.strength=0.1
version: 1
extends: pbr
include: [fragments/bloom.yaml]
name: bloom
description: pbr + bloom (13-tap downsample chain, tent upsample sum, energy-conserving mix), all compute.

outputs:
  color: bloomed
