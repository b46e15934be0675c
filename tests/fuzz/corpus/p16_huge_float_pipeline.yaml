# Known bug 16: the number 1.0e+308 as a texture scale and a buffer size.
# fuzz(1): lint {input}
# fuzz(2): plan {input}
version: 1
extends: deferred
resources:
  hdr: {type: texture, format: rgba16f, scale: 1.0e+308}
  big: {type: buffer, size: 1.0e+308}
