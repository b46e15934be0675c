# expect: 3:10 bad-include
version: 1
extends: no_such_base.yaml
outputs: {color: out}
