# Known bug 11: `rgraph compare` on a text file (this one) and on a 0-byte file.
# fuzz-setup: empty empty.exr
# fuzz(2): compare {input} {input}
# fuzz(2): compare empty.exr empty.exr
# fuzz(2): compare {input} empty.exr --diff d.exr
version: 1
