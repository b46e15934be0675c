# The DamagedHelmet glTF (../shared/assets; not a built-in scene: it needs the shared assets).
description: DamagedHelmet, its five PBR textures, a key light and a fill.
camera: {position: [0.3, 0.2, 3.0], target: [0.0, 0.0, 0.0], fov: 40, near: 0.05, far: 20}
ambient: [0.05, 0.05, 0.06]
lights:
  - {type: directional, direction: [-0.3, -0.4, -1.0], intensity: 3.0}
  - {type: point, position: [2.0, 2.0, 3.0], intensity: 20, radius: 20}
objects:
  - {mesh: ../../../shared/assets/DamagedHelmet/glTF/DamagedHelmet.gltf}
