# Known bug 16: the number 1.0e+308 in a scene (intensity, translation, scale): refused, or a finite image.
# fuzz: render deferred {input} -o out.exr --size 16x16
# fuzz: render full {input} -o out.exr --size 16x16
lights:
  - {type: point, position: [0, 2, 2], intensity: 1.0e+308, radius: 1.0e+308}
objects:
  - {shape: {type: sphere}, material: {model: lambert}}
  - {shape: {type: box}, material: {model: pbr}, transform: {translate: [1.0e+308, 0, 0], scale: 1.0e+308}}
