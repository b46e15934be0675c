# Known bug 16: a folder given as a pipeline and as a scene.
# fuzz-setup: dir adir
# fuzz-setup: dir adir.yaml
# fuzz(2): lint adir
# fuzz(2): lint adir.yaml
# fuzz(2): plan adir
# fuzz(2): plan deferred --scene adir.yaml
# fuzz(2): render adir default -o out.exr --size 16x16
# fuzz(2): render deferred adir.yaml -o out.exr --size 16x16
version: 1
