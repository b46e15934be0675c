# Bloom as a mip pyramid, for any pipeline whose lit image is `hdr` (include it, then output `bloomed`).
# Jimenez, "Next Generation Post Processing in Call of Duty: Advanced Warfare" (SIGGRAPH 2014): the lit
# image is downsampled level by level (13 taps, bloom_down.comp) into a half-resolution chain of
# bloom.levels levels, then summed back up (each level plus the tent-filtered sum of the smaller ones,
# bloom_up.comp), and the top of the sum, divided by the level count, mixed into the lit image by
# bloom.strength (bloom_mix.comp). Every filter keeps the light it is given, so the frame's light is the
# same at any strength (tests/test_bloom.py: within 1 %). No threshold: everything blooms a little, as a
# lens does. All compute: on a datacenter GPU a fullscreen fragment pass costs many times the same bytes
# from compute (docs/performance.md).
version: 1

params:
  bloom.levels: {type: int, default: 6, min: 2, max: 10,
                 description: "levels of the pyramid (half resolution down; fewer where the output has fewer)"}
  bloom.strength: {type: float, default: 0.04, min: 0.0, max: 1.0, description: "how much of the light is spread"}
  bloom.radius: {type: float, default: 1.0, min: 0.25, max: 4.0, description: "the upsample tent's radius, in texels of each level"}

resources:
  bloom_down: {type: texture, format: rgba16f, scale: 0.5, mips: "${min(bloom.levels, floor(log2(max(1, max(output.width, output.height) // 2))) + 1)}", description: "the downsample chain"}
  bloom_up: {type: texture, format: rgba16f, scale: 0.5, mips: "${min(bloom.levels, floor(log2(max(1, max(output.width, output.height) // 2))) + 1) - 1}",
             description: "level m: the sum of levels m.. of the chain, each blurred"}
  bloomed: {type: texture, format: rgba16f, description: "the lit image with its bloom"}

passes:
  bloom_down:
    kind: compute
    description: level i of the chain from level i - 1 (from the lit image for level 0)
    compute: bloom_down.comp
    repeat: {count: "${min(bloom.levels, floor(log2(max(1, max(output.width, output.height) // 2))) + 1)}"}
    defines: {HDR_MAX: 64992.0}
    samplers:
      u_src: {texture: "${'hdr' if repeat.first else 'bloom_down'}", mip: "${0 if repeat.first else repeat.index - 1}",
              filter: linear, wrap: mirror}
    images: {u_dst: {image: bloom_down, access: write, mip: "${repeat.index}"}}
    dispatch: {over: bloom_down, mip: "${repeat.index}"}

  bloom_up:
    kind: compute
    description: "level m = levels - 2 - i of the sum: chain level m plus the tent-filtered level m + 1"
    compute: bloom_up.comp
    repeat: {count: "${min(bloom.levels, floor(log2(max(1, max(output.width, output.height) // 2))) + 1) - 1}"}
    defines: {HDR_MAX: 64992.0}
    samplers:
      u_low: {texture: "${'bloom_down' if repeat.first else 'bloom_up'}", mip: "${min(bloom.levels, floor(log2(max(1, max(output.width, output.height) // 2))) + 1) - 1 - repeat.index}",
              filter: linear, wrap: mirror}
      u_level: {texture: bloom_down, mip: "${min(bloom.levels, floor(log2(max(1, max(output.width, output.height) // 2))) + 1) - 2 - repeat.index}"}
    images: {u_dst: {image: bloom_up, access: write, mip: "${min(bloom.levels, floor(log2(max(1, max(output.width, output.height) // 2))) + 1) - 2 - repeat.index}"}}
    dispatch: {over: bloom_up, mip: "${min(bloom.levels, floor(log2(max(1, max(output.width, output.height) // 2))) + 1) - 2 - repeat.index}"}
    uniforms: {u_radius: "${bloom.radius}"}

  bloom_mix:
    kind: compute
    description: the lit image mixed with the pyramid's mean blur
    compute: bloom_mix.comp
    samplers:
      u_hdr: {texture: hdr, local: true}
      u_bloom: {texture: bloom_up, mip: 0, filter: linear}
    images: {u_out: {image: bloomed, access: write}}
    dispatch: {over: bloomed}
    uniforms: {u_strength: "${bloom.strength}", u_levels: "${float(min(bloom.levels, floor(log2(max(1, max(output.width, output.height) // 2))) + 1))}"}
