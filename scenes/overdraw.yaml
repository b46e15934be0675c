# Many overlapping objects submitted back to front: the worst case for a plain depth test
# (every fragment passes and is shaded), the best case for a depth pre-pass.
description: 24 overlapping slabs drawn far to near, plus a sphere cluster.
camera: {position: [0.0, 0.0, 9.0], target: [0.0, 0.0, 0.0], fov: 45, near: 0.1, far: 40}
ambient: [0.05, 0.05, 0.05]
lights:
  - {type: point, position: [2.0, 3.0, 8.0], color: [1.0, 0.95, 0.9], intensity: 60, radius: 40}
  - {type: directional, direction: [-0.2, -0.3, -1.0], intensity: 1.0}
objects:
  - name: slabs
    shape: {type: box, size: [7.0, 4.0, 0.05]}
    grid: {counts: [24], spacing: [0.25], axes: z}
    transform: {rotate: [0, 0, 0]}
    material: {model: lambert, albedo: "${[0.2 + 0.7 * u, 0.5, 0.9 - 0.7 * u]}"}
  - name: cluster
    shape: {type: sphere, radius: 0.35, subdivisions: 3}
    grid: {counts: [6, 4, 4], spacing: [0.5, 0.5, 0.5], axes: xyz}
    transform: {translate: [0.0, 0.0, 3.6]}
    material: {model: lambert, albedo: [0.9, 0.8, 0.3]}
