# Known bug 12: `--size 16384x16384` with `full` (GBs of attachments): refused or done, never a crash or a hang.
# fuzz: render full default -o out.exr --size 16384x16384
# fuzz(0): plan full --scene default --size 16384x16384
version: 1
