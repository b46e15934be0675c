# A mirror-like floor with coloured objects on it (the SSR scene).
description: polished metal floor reflecting a red box, a green sphere and a blue cylinder.
camera: {position: [0.0, 1.6, 5.0], target: [0.0, 0.5, 0.0], fov: 45, near: 0.1, far: 40}
ambient: [0.05, 0.05, 0.06]
background: [0.0, 0.0, 0.0]
lights:
  - {type: point, position: [-2.0, 3.0, 2.5], color: [1.0, 0.95, 0.9], intensity: 14, radius: 14}
  - {type: point, position: [2.5, 2.5, 1.0], color: [0.9, 0.95, 1.0], intensity: 10, radius: 14}
  - {type: directional, direction: [-0.2, -1.0, -0.4], intensity: 0.5}
materials:
  mirror: {model: pbr, albedo: [0.95, 0.95, 0.95], roughness: 0.02, metallic: 1.0, reflectivity: 1.0}
  red: {model: lambert, albedo: [0.85, 0.1, 0.08]}
  green: {model: lambert, albedo: [0.1, 0.75, 0.15]}
  blue: {model: lambert, albedo: [0.1, 0.2, 0.85]}
objects:
  - {name: floor, shape: {type: plane, size: [10, 10]}, material: mirror}
  - {name: red_box, shape: {type: box, size: [0.8, 0.8, 0.8]}, material: red, transform: {translate: [-1.2, 0.4, -0.3], rotate: [0, 20, 0]}}
  - {name: green_sphere, shape: {type: sphere, radius: 0.45, subdivisions: 4}, material: green, transform: {translate: [0.2, 0.45, 0.4]}}
  - {name: blue_cylinder, shape: {type: cylinder, radius: 0.35, height: 1.2}, material: blue, transform: {translate: [1.3, 0.6, -0.5], rotate: [90, 0, 0]}}
