# An environment EXR whose header claims 16384x8192 (134 Mpx; only its first tile is in the file) (issue 33):
# one located line, nothing read.
# fuzz-setup: exr env.exr 16384x8192 tiled=1024 channels=3 type=half
# fuzz(2): render ibl {input} -o out.exr --size 16x16
camera: {position: [0, 1, 3], target: [0, 0, 0]}
environment: {file: env.exr}
objects: [{shape: {type: sphere}, material: {model: pbr}}]
