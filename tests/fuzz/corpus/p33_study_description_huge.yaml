# A study with a 3 MB description (issue 33): read and written (results.json) in bounded time; the setup below
# appends three million x's to the last line of this file.
# fuzz(0): tradeoff --study {input} --out o
# fuzz-setup: append p33_study_description_huge.yaml 3000000 x
pipeline: ssao
scene: corner
size: 16x9
sweeps: {ssao.samples: [8]}
references: [config]
frames: 1
warmup: 0
warmup_seconds: 0
description: 