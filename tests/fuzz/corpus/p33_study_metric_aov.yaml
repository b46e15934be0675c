# A study's metric_aov the pipeline lacks (issue 33): an internal KeyError after every render before.
# fuzz(2): tradeoff --study {input} --out out
pipeline: ssao
scene: corner
size: 16x9
sweeps: {ssao.samples: [8, 16]}
references: [config]
metric_aov: nope
