# A viewer script whose sleeps add up to 354 s (issue 33): one located bad-script line, no sleeping.
# fuzz(2): view deferred corner --offscreen --frames 8 --size 16x9 --script {input}
- {frame: 1, sleep: 59}
- {frame: 2, sleep: 59}
- {frame: 3, sleep: 59}
- {frame: 4, sleep: 59}
- {frame: 5, sleep: 59}
- {frame: 6, sleep: 59}
