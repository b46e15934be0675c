# A --set value with a line break (issue 33): refused (a value is one line), not read as a YAML document.
# fuzz(2): plan ssao --size 16x9 --set "ssao.samples=8{nl}9"
# fuzz(2): plan deferred --size 16x9 --set "hdr_format=rgba16f{nl}"
# fuzz(2): render ssao default -o out.exr --size 16x9 --set "ssao.samples=8{cr}9"
# fuzz(2): bench deferred default --size 16x9 --frames 1 --warmup 0 --set "hdr_format={nl}rgba32f"
version: 1
