# Known bug 13: `'a'*10**9` (a gigabyte of string) in a define.
# fuzz(1): lint {input}
# fuzz(2): plan {input}
version: 1
extends: deferred
passes:
  composition:
    defines: {X: "${'a'*10**9}"}
