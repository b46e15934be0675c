# Known bug 6: numbers as YAML 1.2 reads them (`2e0`, `5e-1`) in a scene.
# fuzz(0): render deferred {input} -o out.exr --size 16x16
# fuzz(0): plan deferred --scene {input}
camera: {position: [0, 3, 2e0], target: [0, 0, 0]}
lights: [{type: point, position: [1e0, 2, 2], intensity: 5e0, radius: 1e1}]
materials: {grey: {model: lambert, albedo: [5e-1, 0.5, 0.5]}}
objects:
  - {shape: {type: sphere, radius: 5e-1}, material: grey}
