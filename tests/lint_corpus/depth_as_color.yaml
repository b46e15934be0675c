# expect: 9:22 depth-as-color
version: 1
resources:
  depth: {type: texture, format: depth32f}
passes:
  fill:
    kind: fullscreen
    fragment: fill.frag
    color: [{target: depth}]
outputs: {color: depth}
