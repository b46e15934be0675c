# A Python tag in a scene.
# fuzz(2): render deferred {input} -o out.exr --size 16x16
objects: !!python/object/apply:os.system ['echo FUZZ-PWNED']
