# Known bug 16: an empty shader file.
# fuzz-setup: empty empty.frag
# fuzz(1): lint {input}
# fuzz: plan {input}
# fuzz(2): render {input} default -o out.exr --size 16x16
version: 1
extends: deferred
passes:
  composition:
    fragment: empty.frag
