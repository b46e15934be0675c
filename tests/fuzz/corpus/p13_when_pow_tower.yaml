# Known bug 13: `when: "9**9**9 > 0"` (a number with 370 million digits).
# fuzz(1): lint {input}
# fuzz(2): plan {input} --scene default
version: 1
extends: deferred
passes:
  composition:
    when: "9**9**9 > 0"
