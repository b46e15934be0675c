# `#include "lib/composition.glsl" // comment` in a shader: a comment after an #include is valid GLSL.
# fuzz-file: include_comment.frag
# fuzz(0): render {input} default -o out.exr --size 16x16
# fuzz(0): plan {input}
# fuzz(0): lint {input}
version: 1
extends: deferred
passes:
  composition:
    fragment: include_comment.frag
