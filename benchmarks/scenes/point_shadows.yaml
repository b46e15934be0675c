# The default scene with two point lights casting cube shadows (benchmarks/gpu_compute_frame.sh).
description: "the default scene with two of its point lights casting cube-map shadows (twelve faces, one cube array)"
camera: {position: [0.0, 2.4, 6.5], target: [0.0, 0.6, 0.0], up: [0, 1, 0], fov: 45, near: 0.1, far: 50}
ambient: [0.04, 0.04, 0.05]
background: [0.02, 0.02, 0.03]
lights:
  - {type: point, position: [-2.5, 3.0, 2.0], color: [1.0, 0.85, 0.7], intensity: 13, radius: 14, shadow: true}
  - {type: point, position: [2.5, 2.5, 2.5], color: [0.6, 0.75, 1.0], intensity: 10, radius: 14, shadow: true}
  - {type: point, position: [0.0, 2.0, -2.5], color: [1.0, 1.0, 1.0], intensity: 10, radius: 10}
  - {type: point, position: [0.0, 0.8, 2.2], color: [1.0, 0.5, 0.3], intensity: 3, radius: 4}
  - {type: directional, direction: [-0.4, -1.0, -0.3], color: [1.0, 1.0, 1.0], intensity: 0.4}
materials:
  floor: {model: lambert, albedo: [0.75, 0.75, 0.72]}
  red: {model: lambert, albedo: [0.8, 0.15, 0.12]}
  green: {model: lambert, albedo: [0.2, 0.7, 0.25]}
  blue: {model: lambert, albedo: [0.15, 0.3, 0.85]}
  yellow: {model: lambert, albedo: [0.9, 0.75, 0.2]}
objects:
  - {name: floor, shape: {type: plane, size: [12, 12]}, material: floor}
  - name: box
    shape: {type: box, size: [1.0, 1.0, 1.0]}
    material: red
    transform: {translate: [-1.6, 0.5, 0.2], rotate: [0, 25, 0]}
  - name: sphere
    shape: {type: sphere, radius: 0.6, subdivisions: 4}
    material: green
    transform: {translate: [0.0, 0.6, -0.4]}
  - name: cylinder
    shape: {type: cylinder, radius: 0.4, height: 1.4}
    material: blue
    transform: {translate: [1.6, 0.7, 0.3], rotate: [90, 0, 0]}
  - name: torus
    shape: {type: torus, radius: 0.45, tube: 0.15}
    material: yellow
    transform: {translate: [0.3, 0.15, 1.5], rotate: [90, 0, 0]}
