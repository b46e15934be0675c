# generated from scenes/sky_spheres.yaml: no lights, a sun in the sky (IBL only)
description: 'sky_spheres without lights and with a small bright sun in the sky: the
  IBL term alone (the IBL study''s scene)'
camera:
  position: [0.0, 1.6, 7.0]
  target: [0.0, 0.9, 0.0]
  fov: 40
  near: 0.1
  far: 60
ambient: [0.0, 0.0, 0.0]
background: [0.0, 0.0, 0.0]
environment:
  sky:
    zenith: [0.18, 0.35, 0.85]
    horizon: [0.85, 0.88, 0.95]
    ground: [0.3, 0.26, 0.22]
    resolution: 512
    sun_direction: [-0.4, -0.55, -0.7]
    sun_color: [60.0, 56.0, 50.0]
    sun_size: 2.0
  intensity: 1.0
lights: []
materials:
  floor:
    model: pbr
    albedo: [0.5, 0.5, 0.5]
    roughness: 0.8
    metallic: 0.0
objects:
- name: floor
  shape:
    type: box
    size: [12, 0.1, 8]
  material: floor
  transform:
    translate: [0.0, -0.05, 0.0]
- shape: {type: sphere, radius: 0.42}
  grid:
    counts: [6, 2]
    spacing: [1.0, 1.0]
    axes: xy
  material:
    model: pbr
    albedo: [0.9, 0.6, 0.3]
    roughness: ${0.02 + 0.98 * u}
    metallic: ${1.0 - v}
  transform:
    translate: [0.0, 0.95, 0.0]
