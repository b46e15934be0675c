# Objects on a ground plane under a low sun: long, well-defined shadows (the shadow-map examples and
# tests measure them against ray-traced visibility). The sun casts shadows; the fill light does not.
description: a box, a sphere, a torus and a pillar on a ground plane under a low sun that casts shadows.
camera: {position: [4.5, 3.2, 5.5], target: [0.0, 0.5, 0.0], fov: 45, near: 0.1, far: 40}
ambient: [0.04, 0.045, 0.05]
background: [0.02, 0.02, 0.03]
lights:
  - {name: sun, type: directional, direction: [0.75, -0.5, -0.4], color: [1.0, 0.95, 0.85], intensity: 3.0,
     shadow: {resolution: 1024, pcf: 3}}
  - {name: fill, type: point, position: [3.0, 2.5, 3.0], color: [0.6, 0.7, 1.0], intensity: 2.0, radius: 12}
materials:
  ground: {model: lambert, albedo: [0.7, 0.7, 0.7]}
  clay: {model: lambert, albedo: [0.8, 0.45, 0.3]}
  jade: {model: pbr, albedo: [0.2, 0.6, 0.4], roughness: 0.4, metallic: 0.0}
  steel: {model: pbr, albedo: [0.8, 0.8, 0.85], roughness: 0.3, metallic: 1.0}
objects:
  - {name: ground, shape: {type: box, size: [8, 0.1, 8]}, material: ground, transform: {translate: [0.0, -0.05, 0.0]},
     tags: [ground], properties: {tint: [1.0, 1.0, 1.0]}}
  - {name: box, shape: {type: box, size: [0.8, 0.8, 0.8]}, material: clay, transform: {translate: [-1.0, 0.4, 0.3], rotate: [0, 25, 0]},
     properties: {tint: [1.0, 0.9, 0.8]}}
  - {name: sphere, shape: {type: sphere, radius: 0.5}, material: jade, transform: {translate: [0.9, 0.5, -0.4]},
     properties: {tint: [0.8, 1.0, 0.9]}}
  - {name: torus, shape: {type: torus, radius: 0.45, tube: 0.15}, material: steel,
     transform: {translate: [0.6, 0.15, 1.3], rotate: [90, 0, 0]}, properties: {tint: [0.9, 0.9, 1.0]}}
  - {name: pillar, shape: {type: cylinder, radius: 0.18, height: 1.8}, material: clay,
     transform: {translate: [-0.3, 0.9, -1.4], rotate: [90, 0, 0]}, properties: {tint: [1.0, 0.8, 0.8]}}
