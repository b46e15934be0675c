# Known bug 10: a sampler bound to "${1}", an expression that gives a number, not a texture name.
# fuzz(1): lint {input}
# fuzz(2): plan {input}
# fuzz(2): render {input} default -o out.exr --size 16x16
version: 1
extends: deferred
passes:
  composition:
    samplers: {u_normal: "${1}"}
