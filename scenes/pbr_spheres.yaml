# 7 x 7 PBR spheres: roughness 0 -> 1 from left to right, metallic 0 -> 1 from top to bottom.
description: Unreal PBR parameter sweep (roughness across, metallic down) under four lights.
camera: {position: [0.0, 0.0, 13.5], target: [0.0, 0.0, 0.0], fov: 45, near: 0.5, far: 40}
ambient: [0.03, 0.03, 0.03]
background: [0.01, 0.01, 0.012]
lights:
  - {type: point, position: [-4.0, 4.0, 6.0], color: [1.0, 0.95, 0.9], intensity: 35, radius: 30}
  - {type: point, position: [4.5, -3.0, 5.0], color: [0.8, 0.85, 1.0], intensity: 20, radius: 30}
  - {type: point, position: [0.0, 0.5, 9.0], color: [1.0, 1.0, 1.0], intensity: 12, radius: 30}
  - {type: directional, direction: [0.3, -0.5, -1.0], color: [1.0, 1.0, 1.0], intensity: 1.0}
objects:
  - name: spheres
    shape: {type: sphere, radius: 0.6, subdivisions: 3}
    grid: {counts: [7, 7], spacing: [1.45, 1.45], axes: xy}
    material: {model: pbr, albedo: [0.95, 0.64, 0.54], roughness: "${u}", metallic: "${1 - v}"}
