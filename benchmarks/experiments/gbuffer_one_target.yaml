# Experiment: the Lambert G-buffer pass writing only its first target (the others are dropped as
# unread), to see what the multiple render targets cost on a GPU.
version: 1
extends: ../../pipelines/deferred.yaml
name: gbuffer_one_target
outputs:
  color: gbuf_position
