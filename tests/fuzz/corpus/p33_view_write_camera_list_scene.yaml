# A viewer script that turns the scene file into a list, then writes the camera into it (issue 33): a failed change.
# fuzz-file: scene.yaml view_scene.yaml
# fuzz(0): view deferred scene.yaml --offscreen --frames 4 --size 16x9 --script {input} --report r.json
- {frame: 1, edit: {file: scene.yaml, text: "- 1\n- 2\n"}}
- {frame: 2, write_camera: scene.yaml}
