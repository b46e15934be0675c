# Known bug 13: a define "${9**9**9}".
# fuzz(1): lint {input}
# fuzz(2): plan {input}
version: 1
extends: deferred
passes:
  composition:
    defines: {X: "${9**9**9}"}
