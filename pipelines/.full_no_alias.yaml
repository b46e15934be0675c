version: 1
extends: full.yaml
resources:
  gbuf_normal: {persistent: true}
