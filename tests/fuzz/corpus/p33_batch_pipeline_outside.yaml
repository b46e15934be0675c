# A batch manifest naming a pipeline outside its folder, a file of secrets (issue 33): no line of that file printed.
# fuzz-outside: secret.yaml outside_keys.yaml
# fuzz(2): batch {input} --out o --workers 1
size: 16x9
pipelines: [../outside/secret.yaml]
scenes: [default]
