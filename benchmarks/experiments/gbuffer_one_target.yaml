# Experiment: the Lambert G-buffer pass writing only its position target (every other target is
# dropped as unread), to see what the multiple render targets cost on a GPU. Written for the layout
# with the position first (docs/results/bench/h200_gbuffer_experiments.md); today the position target exists
# only with gbuffer.position_format != depth, so the runs set one.
version: 1
extends: ../../pipelines/deferred.yaml
name: gbuffer_one_target
outputs:
  color: gbuf_position
