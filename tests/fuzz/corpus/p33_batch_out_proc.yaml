# A batch whose --out cannot be made (issue 33): an internal FileNotFoundError before.
# fuzz(2): batch {input} --out /proc/rgraph-fuzz/x
size: 16x9
pipelines: [deferred]
scenes: [default]
