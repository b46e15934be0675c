# Known bug 6: a float param whose default is written `1e-3`, and `--set ...=1e-3` on the command line.
# fuzz(0): lint {input}
# fuzz(0): plan {input}
# fuzz(0): plan {input} --set fuzz.eps=2e-3
# fuzz(0): plan ssao --set ssao.bias=1e-3
# fuzz(0): render ssao default -o out.exr --size 16x16 --set ssao.bias=1e-3
version: 1
extends: deferred
name: p06_yaml12_numbers_param
params:
  fuzz.eps: {type: float, default: 1e-3, min: 0, max: 1}
passes:
  composition:
    defines: {FUZZ_EPS: "${fuzz.eps}"}
