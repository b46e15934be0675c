# Valid but busy paths: every AOV with a contact sheet, SSR on the mirror scene, DSSAO on the Cornell box.
# fuzz(0): render full mirror -o out.exr --size 16x16 --aov all --png sheet.png
# fuzz(0): render dssao cornell -o out.exr --size 16x16 --aov all
# fuzz(0): render ssr_compute mirror -o sub/dir/out.exr --size 17x9 --aov reflection
# fuzz(0): plan full --scene mirror --format json
# fuzz(0): plan full --scene mirror --format dot --aov all
version: 1
