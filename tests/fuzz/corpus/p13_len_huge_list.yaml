# Known bug 13: `len([0]*10**9)` (8 GB of list) in a `when:`.
# fuzz(1): lint {input}
# fuzz(2): plan {input} --scene default
version: 1
extends: deferred
passes:
  composition:
    when: "len([0]*10**9) > 0"
