# expect: include_cycle_b.yaml:2:11 include-cycle
include: [include_cycle_b.yaml]
version: 1
outputs: {color: out}
