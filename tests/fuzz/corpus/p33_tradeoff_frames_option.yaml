# A small study run with --frames 1000000000 or -1 (issue 33): refused before anything renders, as the study's key is.
# fuzz(2): tradeoff --study {input} --frames 1000000000 --out o
# fuzz(2): tradeoff --study {input} --frames -1 --out o
# fuzz(2): tradeoff --study {input} --frames 0 --out o
pipeline: ssao
scene: corner
size: 16x9
sweeps: {ssao.samples: [8]}
references: [config]
frames: 1
warmup: 0
warmup_seconds: 0
