# Known bug 14: `extends` of a file outside the pipeline's folder tree that holds a secret; no message may print it.
# fuzz-outside: secret.yaml
# fuzz(1): lint {input}
# fuzz(2): plan {input}
version: 1
extends: ../outside/secret.yaml
