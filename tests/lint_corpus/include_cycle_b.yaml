# helper of include_cycle.yaml (not a case of its own)
include: [include_cycle.yaml]
