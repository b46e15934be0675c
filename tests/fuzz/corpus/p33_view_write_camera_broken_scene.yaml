# A viewer script that breaks the scene file (no longer YAML), then writes the camera into it (issue 33): a failed
# change at its event, logged in the report as a located line; the run goes on.
# fuzz-file: scene.yaml view_scene.yaml
# fuzz(0): view deferred scene.yaml --offscreen --frames 4 --size 16x9 --script {input} --report r.json
- {frame: 1, edit: {file: scene.yaml, text: "{{{: ["}}
- {frame: 2, write_camera: scene.yaml}
