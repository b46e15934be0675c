# Known bug 11: `rgraph compare` on an EXR truncated to half its size (good.exr is a real 16x16 EXR).
# fuzz-setup: exr good.exr 16x16
# fuzz-setup: exr half.exr 16x16
# fuzz-setup: truncate half.exr 0.5
# fuzz(0): compare good.exr good.exr
# fuzz(2): compare good.exr half.exr
# fuzz(2): compare half.exr good.exr
# fuzz(2): compare good.exr half.exr --diff d.exr
version: 1
