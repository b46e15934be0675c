# Known bug 14: `extends: /proc/self/environ` (the workers' environment holds RGRAPH_FUZZ_SECRET).
# fuzz(1): lint {input}
# fuzz(2): plan {input}
version: 1
extends: /proc/self/environ
