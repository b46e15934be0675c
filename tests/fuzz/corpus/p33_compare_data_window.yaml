# Two EXRs alike but for the data window's origin (issue 33): an error (size-mismatch), not a pass.
# fuzz-setup: exr a.exr 8x8
# fuzz-setup: exr b.exr 8x8 window=4,4
# fuzz(2): compare a.exr b.exr
# fuzz(2): compare b.exr a.exr --max-mean 1
version: 1
