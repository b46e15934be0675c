# A study whose frames: 1e9 (issue 33): refused at its line before anything renders.
# fuzz(2): tradeoff --study {input} --out out
pipeline: ssao
scene: corner
size: 16x9
sweeps: {ssao.samples: [8, 16]}
references: [config]
frames: 1000000000
