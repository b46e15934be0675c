# Known bug 13: `dispatch: {groups: [65535, 65535, 1]}` (4.3 billion work groups).
# fuzz: plan {input} --scene default
# fuzz: render {input} default -o out.exr --size 16x16
version: 1
extends: ssao_compute
passes:
  ssao_blur:
    dispatch: {over: null, groups: [65535, 65535, 1]}
