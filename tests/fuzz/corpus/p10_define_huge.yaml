# Known bug 10: a define whose value has 5001 digits.
# fuzz(1): lint {input}
# fuzz(2): plan {input}
version: 1
extends: deferred
passes:
  composition:
    defines: {X: "${10**5000}"}
