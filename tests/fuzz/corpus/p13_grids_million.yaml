# Known bug 13: ten grid objects of 100,000 copies each (the per-grid limit, a million objects in all).
# fuzz: render deferred {input} -o out.exr --size 16x16
# fuzz: plan deferred --scene {input}
materials: {grey: {model: lambert}}
objects:
  - {shape: {type: sphere, radius: 0.01, subdivisions: 0}, material: grey, grid: {counts: [1000, 100], spacing: [0.02, 0.02], axes: xz}, transform: {translate: [0, 0.0, 0]}}
  - {shape: {type: sphere, radius: 0.01, subdivisions: 0}, material: grey, grid: {counts: [1000, 100], spacing: [0.02, 0.02], axes: xz}, transform: {translate: [0, 0.1, 0]}}
  - {shape: {type: sphere, radius: 0.01, subdivisions: 0}, material: grey, grid: {counts: [1000, 100], spacing: [0.02, 0.02], axes: xz}, transform: {translate: [0, 0.2, 0]}}
  - {shape: {type: sphere, radius: 0.01, subdivisions: 0}, material: grey, grid: {counts: [1000, 100], spacing: [0.02, 0.02], axes: xz}, transform: {translate: [0, 0.30000000000000004, 0]}}
  - {shape: {type: sphere, radius: 0.01, subdivisions: 0}, material: grey, grid: {counts: [1000, 100], spacing: [0.02, 0.02], axes: xz}, transform: {translate: [0, 0.4, 0]}}
  - {shape: {type: sphere, radius: 0.01, subdivisions: 0}, material: grey, grid: {counts: [1000, 100], spacing: [0.02, 0.02], axes: xz}, transform: {translate: [0, 0.5, 0]}}
  - {shape: {type: sphere, radius: 0.01, subdivisions: 0}, material: grey, grid: {counts: [1000, 100], spacing: [0.02, 0.02], axes: xz}, transform: {translate: [0, 0.6000000000000001, 0]}}
  - {shape: {type: sphere, radius: 0.01, subdivisions: 0}, material: grey, grid: {counts: [1000, 100], spacing: [0.02, 0.02], axes: xz}, transform: {translate: [0, 0.7000000000000001, 0]}}
  - {shape: {type: sphere, radius: 0.01, subdivisions: 0}, material: grey, grid: {counts: [1000, 100], spacing: [0.02, 0.02], axes: xz}, transform: {translate: [0, 0.8, 0]}}
  - {shape: {type: sphere, radius: 0.01, subdivisions: 0}, material: grey, grid: {counts: [1000, 100], spacing: [0.02, 0.02], axes: xz}, transform: {translate: [0, 0.9, 0]}}
