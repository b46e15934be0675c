# Known bug 16: a FIFO given as pipeline, scene and image (reading it would block for ever).
# fuzz-setup: fifo pipe.yaml
# fuzz-setup: fifo pipe.exr
# fuzz(2): lint pipe.yaml
# fuzz(2): plan pipe.yaml
# fuzz(2): plan deferred --scene pipe.yaml
# fuzz(2): render pipe.yaml default -o out.exr --size 16x16
# fuzz(2): render deferred pipe.yaml -o out.exr --size 16x16
# fuzz(2): compare pipe.exr pipe.exr
version: 1
