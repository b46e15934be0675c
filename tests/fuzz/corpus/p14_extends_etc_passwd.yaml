# Known bug 14: `extends: /etc/passwd`; its lines must not be printed.
# fuzz(1): lint {input}
# fuzz(2): plan {input}
version: 1
extends: /etc/passwd
