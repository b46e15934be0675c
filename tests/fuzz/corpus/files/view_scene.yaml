# A room corner: floor, two walls and a block in the corner. Strong, well-defined occlusion
# (the SSAO and DSSAO tests measure it), lit from the open side.
description: floor and two walls meeting in a corner, a block in it, one light from the open side.
camera: {position: [2.6, 2.2, 2.6], target: [0.0, 0.4, 0.0], fov: 50, near: 0.05, far: 30}
ambient: [0.25, 0.25, 0.25]
background: [0.0, 0.0, 0.0]
lights:
  - {type: point, position: [1.6, 2.0, 1.6], color: [1.0, 1.0, 1.0], intensity: 6, radius: 12}
materials:
  white: {model: lambert, albedo: [0.8, 0.8, 0.8]}
  red: {model: lambert, albedo: [0.8, 0.1, 0.1]}
objects:
  - {name: floor, shape: {type: box, size: [4, 0.1, 4]}, material: white, transform: {translate: [1.0, -0.05, 1.0]}}
  - {name: back_wall, shape: {type: box, size: [4, 2.5, 0.1]}, material: white, transform: {translate: [1.0, 1.25, -1.05]}}
  - {name: side_wall, shape: {type: box, size: [0.1, 2.5, 4]}, material: red, transform: {translate: [-1.05, 1.25, 1.0]}}
  - {name: block, shape: {type: box, size: [0.5, 0.5, 0.5]}, material: white, transform: {translate: [-0.7, 0.25, -0.7]}}
