# A texture format given by an expression that makes a list (`${[]}`): "unknown format", not a TypeError.
# fuzz(1,2): lint {input}
# fuzz(2): plan {input}
# fuzz(2): render {input} default -o out.exr --size 16x16
version: 1
resources:
  t0: {type: texture, format: "${[]}"}
  out: {type: texture, format: rgba8}
passes:
  fill:
    kind: fullscreen
    fragment: composition.frag
    color: [{target: out}]
outputs: {color: out}
