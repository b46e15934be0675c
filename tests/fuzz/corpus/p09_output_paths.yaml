# Known bug 9: -o naming a folder, /sys, /proc, a path under a file; --png where it cannot be written (the
# EXR must then not stay behind). ro/ is read-only (mode 555), which stops only non-root users.
# fuzz-setup: dir adir.exr
# fuzz-setup: dir pdir.png
# fuzz-setup: dir ro
# fuzz-setup: chmod 555 ro
# fuzz(2): render deferred default -o adir.exr --size 16x16
# fuzz(2): render deferred default -o /sys/x.exr --size 16x16
# fuzz(2): render deferred default -o /proc/x.exr --size 16x16
# fuzz(2): render deferred default -o {input}/x.exr --size 16x16
# fuzz(2): render deferred default -o out.exr --size 16x16 --png /sys/x.png
# fuzz(2): render deferred default -o out.exr --size 16x16 --png /proc/x.png
# fuzz(2): render deferred default -o out.exr --size 16x16 --png {input}/x.png
# fuzz(2): render deferred default -o out.exr --size 16x16 --png pdir.png
# fuzz: render deferred default -o ro/out.exr --size 16x16
# fuzz: render deferred default -o out.exr --size 16x16 --png ro/out.png
version: 1
