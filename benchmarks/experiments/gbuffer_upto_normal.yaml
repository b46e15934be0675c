# Experiment: the PBR G-buffer passes (after the pre-pass) writing their targets up to gbuf_normal
# (the later ones are dropped as unread), to see what each render target costs.
version: 1
extends: ../../pipelines/pbr_prepass.yaml
name: gbuffer_upto_normal
outputs:
  color: gbuf_normal
