# Multi-part EXRs (issue 33): an error (multi-part), not a comparison of the first part alone.
# fuzz-setup: exr a.exr 8x8
# fuzz-setup: exr m.exr 8x8 parts=2
# fuzz-setup: exr n.exr 8x8 parts=3
# fuzz(2): compare a.exr m.exr
# fuzz(2): compare m.exr a.exr
# fuzz(2): compare m.exr n.exr --diff d.exr
version: 1
