# expect: 15:21 image-access, 15:57 image-access
version: 1
resources:
  a: {type: texture, format: rgba16f}
  b: {type: texture, format: rgba16f}
passes:
  fill_a: {kind: fullscreen, fragment: fill.frag, color: [{target: a}]}
  fill_b: {kind: fullscreen, fragment: fill.frag, color: [{target: b}]}
  # u_img is read (imageLoad) though bound write-only: undefined; u_other is stored to though bound
  # read-only, so the plan would not know this pass writes b (its order, barriers and lifetime would be
  # wrong)
  scale:
    kind: compute
    compute: scale_image.comp
    images: {u_img: {image: a, access: write}, u_other: {image: b, access: read}}
    dispatch: {over: a}
outputs: {color: a, aovs: {b: {texture: b, select: rgb}}}
