# A built-in Cornell box (after the Cornell University original): white floor, ceiling and back wall,
# red left wall, green right wall, two white blocks, a light under the ceiling. The DSSAO tests
# measure the red bounce on the white floor next to the red wall.
description: Cornell box with Lambert walls and two blocks; open at the front.
camera: {position: [0.0, 1.0, 3.9], target: [0.0, 1.0, 0.0], fov: 40, near: 0.05, far: 20}
ambient: [0.08, 0.0736, 0.064]   # the lights' warm white, so only the bounce can shift a hue
background: [0.0, 0.0, 0.0]
lights:
  - {type: point, position: [0.0, 1.85, 0.2], color: [1.0, 0.92, 0.8], intensity: 3.5, radius: 6}
  - {type: point, position: [0.0, 1.2, 1.8], color: [1.0, 0.92, 0.8], intensity: 1.0, radius: 6}
materials:
  white: {model: lambert, albedo: [0.75, 0.75, 0.75]}
  red: {model: lambert, albedo: [0.8, 0.06, 0.05]}
  green: {model: lambert, albedo: [0.1, 0.6, 0.1]}
objects:
  - {name: floor, shape: {type: box, size: [2.0, 0.05, 2.0]}, material: white, transform: {translate: [0, -0.025, 0]}}
  - {name: ceiling, shape: {type: box, size: [2.0, 0.05, 2.0]}, material: white, transform: {translate: [0, 2.025, 0]}}
  - {name: back, shape: {type: box, size: [2.0, 2.0, 0.05]}, material: white, transform: {translate: [0, 1.0, -1.025]}}
  - {name: left, shape: {type: box, size: [0.05, 2.0, 2.0]}, material: red, transform: {translate: [-1.025, 1.0, 0]}}
  - {name: right, shape: {type: box, size: [0.05, 2.0, 2.0]}, material: green, transform: {translate: [1.025, 1.0, 0]}}
  - {name: tall_block, shape: {type: box, size: [0.6, 1.2, 0.6]}, material: white, transform: {translate: [-0.33, 0.6, -0.3], rotate: [0, 18, 0]}}
  - {name: short_block, shape: {type: box, size: [0.6, 0.6, 0.6]}, material: white, transform: {translate: [0.35, 0.3, 0.35], rotate: [0, -17, 0]}}
