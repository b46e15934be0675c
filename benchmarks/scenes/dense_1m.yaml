# A generated 1.3M-triangle scene for the visibility-buffer scaling study (issue 22): 16 icospheres of
# 81,920 triangles each (subdivisions 6) on a floor, most triangles a pixel or less at 1920x1080.
description: 16 dense icospheres (1,310,722 triangles in all) on a floor, two lights.
camera: {position: [0.0, 4.0, 9.0], target: [0.0, 0.6, 0.0], fov: 45, near: 0.1, far: 60}
ambient: [0.05, 0.05, 0.05]
lights:
  - {type: point, position: [-3.0, 5.0, 4.0], intensity: 40, radius: 30}
  - {type: directional, direction: [-0.3, -1.0, -0.2], intensity: 0.6}
objects:
  - {name: floor, shape: {type: plane, size: [14, 14]}, material: {model: lambert, albedo: [0.7, 0.7, 0.7]}}
  - name: spheres
    shape: {type: sphere, radius: 0.7, subdivisions: 6}
    grid: {counts: [4, 4, 1], spacing: [1.8, 1.8, 1.8], axes: xzy}
    transform: {translate: [-2.7, 0.7, -2.7]}
    material: {model: pbr, albedo: [0.8, 0.6, 0.4], roughness: "${0.2 + 0.6 * u}", metallic: "${v}"}
