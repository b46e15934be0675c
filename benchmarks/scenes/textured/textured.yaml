# A textured benchmark scene (every glTF texture slot: base colour, metallic-roughness, normal, occlusion,
# emission; 64x64 images beside this file) for the visibility path against the raster G-buffer:
#   rgraph bench visibility benchmarks/scenes/textured/textured.yaml --size 1920x1080
#   rgraph bench visibility benchmarks/scenes/textured/textured.yaml --size 1920x1080 --set gbuffer.path=raster
description: textured floor, sphere and box (all five texture slots) and one untextured pillar under a sun and a point light
camera: {position: [0.0, 2.2, 4.5], target: [0.0, 0.4, 0.0], fov: 50}
lights:
  - {type: directional, direction: [-0.4, -1.0, -0.3], intensity: 2.5}
  - {type: point, position: [1.5, 2.0, 1.5], color: [1, 0.9, 0.8], intensity: 6}
materials:
  all: {model: pbr, albedo: [1, 1, 1], roughness: 1.0, metallic: 1.0, emissive: [0.5, 0.5, 0.5],
        textures: {base_color: base.png, normal: normal.png, metallic_roughness: mr.png, occlusion: occ.png, emissive: em.png}}
  floor: {model: pbr, albedo: [1, 1, 1], roughness: 0.8, textures: {base_color: base.png}}
  plain: {model: pbr, albedo: [0.7, 0.7, 0.7], roughness: 0.4}
objects:
  - {shape: {type: plane, size: [6, 6]}, material: floor}
  - {shape: {type: sphere, radius: 0.6, subdivisions: 4}, material: all, transform: {translate: [-0.8, 0.6, 0]}}
  - {shape: {type: box, size: [0.8, 0.8, 0.8]}, material: all, transform: {translate: [0.9, 0.4, 0.2], rotate: [0, 30, 0]}}
  - {shape: {type: box, size: [0.4, 1.2, 0.4]}, material: plain, transform: {translate: [0, 0.6, -1.2]}}
