# Known bug 5: a scene with `objects: []`, rendered with every pipeline that has screen-space passes.
# fuzz(0): render pbr {input} -o out.exr --size 16x16
# fuzz(0): render full {input} -o out.exr --size 16x16
# fuzz(0): render ssao {input} -o out.exr --size 16x16
# fuzz(0): render ssr {input} -o out.exr --size 16x16
# fuzz(0): render dssao {input} -o out.exr --size 16x16
# fuzz(0): render ssao_compute {input} -o out.exr --size 16x16
# fuzz(0): render ssr_compute {input} -o out.exr --size 16x16
# fuzz(0): render dssao_compute {input} -o out.exr --size 16x16
# fuzz(0): render full {input} -o out.exr --size 16x16 --aov all --png out.png
# fuzz(0): plan full --scene {input}
camera: {position: [0, 2, 5], target: [0, 0, 0]}
lights:
  - {type: directional, direction: [0, -1, -0.5], intensity: 1}
objects: []
