# Known bug 10: a chain of 1,200 `extends` files (chain0000.yaml -> ... -> chain1199.yaml -> deferred).
# fuzz-setup: chain 1200
# fuzz: lint {input}
# fuzz: plan {input}
version: 1
extends: chain0000.yaml
