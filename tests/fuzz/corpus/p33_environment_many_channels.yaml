# An environment EXR of 40 channels (issue 33): only R, G, B are read; it renders.
# fuzz-setup: exr env.exr 32x16 channels=40
# fuzz(0): render ibl {input} -o out.exr --size 16x16
# fuzz(0): plan ibl --scene {input} --size 16x16
camera: {position: [0, 1, 3], target: [0, 0, 0]}
environment: {file: env.exr}
objects: [{shape: {type: sphere}, material: {model: pbr, roughness: 0.3}}]
