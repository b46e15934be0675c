# /dev/zero as a mesh and as a texture: an endless file must be refused, not read.
# fuzz(2): render deferred {input} -o out.exr --size 16x16
materials:
  t: {model: pbr, textures: {base_color: /dev/zero}}
objects:
  - {mesh: /dev/zero}
  - {shape: {type: sphere}, material: t}
