# An environment EXR holding a NaN texel: one located line (bad-environment), not a NaN-lit image.
# fuzz-setup: exr env.exr 16x8 fill=nan
# fuzz(2): render ibl {input} -o out.exr --size 16x16
camera: {position: [0, 1, 3], target: [0, 0, 0]}
environment: {file: env.exr}
objects: [{shape: {type: sphere}, material: {model: pbr}}]
