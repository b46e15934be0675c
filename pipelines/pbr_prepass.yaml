# PBR deferred with the depth pre-pass in front of both G-buffer passes.
version: 1
extends: pbr.yaml
include: [fragments/prepass.yaml, fragments/prepass_pbr.yaml]
name: pbr_prepass
description: pbr + depth pre-pass.
