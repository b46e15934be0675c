# A manifest that is a folder or /dev/zero, an --out that is a file or under /proc (issue 33): one located line each.
# fuzz-setup: dir folder.yaml
# fuzz(2): batch folder.yaml --out o --workers 1
# fuzz(2): batch /dev/zero --out o --workers 1
# fuzz(2): batch {input} --out {input} --workers 1
# fuzz(2): batch {input} --out /proc/self/x --workers 1
size: 16x9
pipelines: [deferred]
scenes: [default]
