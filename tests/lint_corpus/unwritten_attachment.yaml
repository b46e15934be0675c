# expect: 11:37 unwritten-attachment
version: 1
resources:
  out: {type: texture, format: rgba8}
  extra: {type: texture, format: rgba8}
  final: {type: texture, format: rgba8}
passes:
  fill:
    kind: fullscreen
    fragment: fill.frag
    color: [{target: out}, {target: extra, load: dont_care}]
  show:
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: extra}
    color: [{target: final}]
outputs: {color: final, aovs: {out: {texture: out, select: rgb}}}
