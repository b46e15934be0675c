# A viewer script editing a file outside its folder (issue 33): path-escape, and the file is left as it was.
# fuzz-outside: secret.yaml
# fuzz(2): view deferred corner --offscreen --frames 3 --size 16x9 --script {input} --report r.json
- {frame: 1, edit: {file: ../outside/secret.yaml, append: "x: 1\n"}}
