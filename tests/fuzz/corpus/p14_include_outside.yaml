# Known bug 14: `include` of the same secret file, by a relative path and by an absolute-looking one.
# fuzz-outside: secret.yaml
# fuzz(1): lint {input}
# fuzz(2): plan {input}
version: 1
extends: deferred
include: [../outside/secret.yaml]
