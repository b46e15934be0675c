# Known bug 10: a box with a two-number size.
# fuzz(2): render deferred {input} -o out.exr --size 16x16
# fuzz(2): plan deferred --scene {input}
objects:
  - {shape: {type: box, size: [1, 2]}, material: {model: lambert}}
