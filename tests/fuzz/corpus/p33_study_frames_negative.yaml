# A study's frames: -1 (issue 33): refused at its line, before anything renders.
# fuzz(2): tradeoff --study {input} --out o
pipeline: ssao
scene: corner
size: 16x9
sweeps: {ssao.samples: [8, 16]}
references: [config]
frames: -1
