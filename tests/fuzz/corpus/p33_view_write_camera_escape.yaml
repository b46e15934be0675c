# A viewer script's write_camera to /etc/passwd (issue 33): path-escape before the first frame.
# fuzz(2): view deferred corner --offscreen --frames 3 --size 16x9 --script {input}
- {frame: 1, write_camera: /etc/passwd}
