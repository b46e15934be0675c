# bench --frames 1000000000 and --warmup 1000000000 (issue 33): bounded, one line each.
# fuzz(2): bench deferred default --size 16x9 --frames 1000000000
# fuzz(2): bench deferred default --size 16x9 --warmup 1000000000
version: 1
