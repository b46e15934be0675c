# NUL bytes (escaped) inside file names: extends, and a scene's mesh via the command line.
# fuzz(1,2): lint {input}
# fuzz(2): plan {input}
version: 1
extends: "deferred\0.yaml"
include: ["a\0b.yaml"]
