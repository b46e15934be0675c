# In-place aliasing: "shade" reads src only at its own pixel (local) and is its last reader, so its
# output may take src's memory; "keep" reads other the same way but loads its target, so it may not.
version: 1
resources:
  src: {type: texture, format: rgba16f}
  out: {type: texture, format: rgba16f}
  other: {type: texture, format: rgba8}
  kept: {type: texture, format: rgba8}
passes:
  fill: {kind: fullscreen, fragment: fill.frag, color: [{target: src}, {target: other}]}
  shade:
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: {texture: src, local: true}}
    color: [{target: out, load: dont_care}]
  keep:
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: {texture: other, local: true}}
    color: [{target: kept, load: clear}]
outputs:
  color: out
  aovs:
    kept: {texture: kept, select: rgb}
