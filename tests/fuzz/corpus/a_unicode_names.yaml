# Names with right-to-left overrides, combining marks and non-ASCII digits.
# fuzz(1): lint {input}
# fuzz(2): plan {input}
version: 1
extends: deferred
resources:
  "h‮dr": {type: texture, format: rgba16f}
  "١٢": {type: texture, format: rgba16f}
passes:
  "compósition": {kind: fullscreen, fragment: composition.frag, color: [{target: "h‮dr"}]}
