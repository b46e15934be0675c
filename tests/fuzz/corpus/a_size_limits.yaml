# --size at and beyond its limits.
# fuzz(0): render deferred default -o out.exr --size 1x1
# fuzz(0): render full default -o out.exr --size 16384x1
# fuzz(0): render full default -o out.exr --size 1x16384
# fuzz(2): plan deferred --size 0x16
# fuzz(2): plan deferred --size 16385x1
# fuzz(2): plan deferred --size 99999999999x1
# fuzz(2): render deferred default -o out.exr --size -1x16
version: 1
