# expect: 4:1 yaml-syntax
version: 1
resources:
	out: {type: texture, format: rgba8}
outputs: {color: out}
