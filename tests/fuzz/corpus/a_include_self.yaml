# A file that includes itself, and extends itself.
# fuzz(1): lint {input}
# fuzz(2): plan {input}
version: 1
extends: a_include_self.yaml
include: [a_include_self.yaml]
