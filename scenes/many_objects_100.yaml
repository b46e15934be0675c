# 100 objects in a grid, half Lambert boxes, half PBR spheres: proves the executor's CPU cost per frame
# does not grow with the object count (one indirect multi-draw per material texture set).
description: 100 objects (two [10, 5] grids), Lambert boxes and PBR spheres, three lights.
camera: {position: [0.0, 6.0, 11.0], target: [0.0, 0.5, 0.0], fov: 50, near: 0.1, far: 60}
ambient: [0.05, 0.05, 0.05]
lights:
  - {type: point, position: [-3.0, 6.0, 4.0], intensity: 60, radius: 30}
  - {type: point, position: [4.0, 5.0, -2.0], color: [0.8, 0.9, 1.0], intensity: 40, radius: 30}
  - {type: directional, direction: [-0.3, -1.0, -0.2], intensity: 0.8}
objects:
  - name: boxes
    shape: {type: box, size: [0.35, 0.35, 0.35]}
    grid: {counts: [10, 5], spacing: [0.8, 0.8], axes: xz}
    transform: {translate: [-0.2, 0.2, 0.0]}
    material: {model: lambert, albedo: "${[0.3 + 0.6 * u, 0.4, 0.9 - 0.6 * u]}"}
  - name: spheres
    shape: {type: sphere, radius: 0.2, subdivisions: 2}
    grid: {counts: [10, 5], spacing: [0.8, 0.8], axes: xz}
    transform: {translate: [0.2, 0.2, 0.2]}
    material: {model: pbr, albedo: [0.9, 0.7, 0.4], roughness: "${0.1 + 0.8 * u}", metallic: "${v}"}
