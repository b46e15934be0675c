# extends + override: the base's blur2 is removed and a param default changed.
version: 1
extends: chain.yaml
params:
  blur.enabled: {type: bool, default: false}
passes:
  dead: null
  show:
    samplers: {u_src: c}
outputs:
  aovs:
    scratch: null
