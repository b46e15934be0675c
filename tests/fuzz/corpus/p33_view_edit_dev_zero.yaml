# A viewer script editing a symlink to /dev/zero beside it (issue 33): refused (the link leads outside the folder),
# never an endless read.
# fuzz-file: scene.yaml view_scene.yaml
# fuzz-setup: symlink zero.yaml /dev/zero
# fuzz(2): view deferred scene.yaml --offscreen --frames 3 --size 16x9 --script {input}
- {frame: 1, edit: {file: zero.yaml, replace: [a, b]}}
