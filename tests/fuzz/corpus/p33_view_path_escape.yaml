# A viewer script writing outside its folder (issue 33): one located path-escape line before the first frame.
# fuzz(2): view deferred corner --offscreen --frames 3 --size 16x9 --script {input}
- {frame: 1, orbit: [10, 0]}
- {frame: 2, screenshot: ../x.png}
