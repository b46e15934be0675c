# Experiment: gbuffer_upto_reflect with a 4-byte normal target (timing only: the image is not used).
version: 1
extends: gbuffer_upto_reflect.yaml
name: gbuffer_upto_reflect_normal_rg16f
resources:
  gbuf_normal: {type: texture, format: rg16f}
