# Bloom on top of the built-in PBR pipeline, as data: a bright pass at half resolution, a separable
# Gaussian blur repeated as a group (blur_h then blur_v, `bloom.passes` times: repeat: {group: blur}),
# and a composite that adds the blurred light back. The blur's weights are a plain uniform array.
#   rgraph render bloom/bloom.yaml pbr_spheres -o bloom.exr --png bloom.png   (after rgraph examples bloom)
version: 1
extends: pbr
name: bloom
description: pbr + bloom (bright pass, repeated separable Gaussian blur at half resolution, additive composite).

params:
  bloom.threshold: {type: float, default: 1.0, min: 0.0, max: 100.0, description: "radiance above which light blooms"}
  bloom.strength: {type: float, default: 0.6, min: 0.0, max: 10.0, description: "how much of the blurred light is added"}
  bloom.passes: {type: int, default: 4, min: 1, max: 16, description: "blur_h + blur_v pairs: the blur widens with sqrt(passes)"}

resources:
  bright: {type: texture, format: rgba16f, scale: 0.5, description: "radiance above the threshold, half resolution"}
  bloom_a: {type: texture, format: rgba16f, scale: 0.5}
  bloom_b: {type: texture, format: rgba16f, scale: 0.5}
  bloomed: {type: texture, format: rgba16f}

passes:
  bloom_bright:
    kind: fullscreen
    description: what exceeds the threshold, box-filtered 2x2 down to half resolution
    fragment: bloom_bright.frag
    samplers: {u_hdr: hdr}
    uniforms: {u_threshold: "${bloom.threshold}"}
    color: [{target: bright}]

  blur_h:
    kind: fullscreen
    description: horizontal 9-tap Gaussian (copy 0 reads the bright pass, later copies the previous blur_v)
    repeat: {count: "${bloom.passes}", group: blur}
    fragment: bloom_blur.frag
    samplers: {u_src: "${'bright' if repeat.first else 'bloom_a'}"}
    uniforms:
      u_direction: [1, 0]
      u_weights: [0.2270270, 0.1945946, 0.1216216, 0.0540541, 0.0162162]  # sigma ~ 1.75 texels, sums to 1
    color: [{target: bloom_b}]

  blur_v:
    kind: fullscreen
    description: vertical 9-tap Gaussian
    repeat: {count: "${bloom.passes}", group: blur}
    fragment: bloom_blur.frag
    samplers: {u_src: bloom_b}
    uniforms:
      u_direction: [0, 1]
      u_weights: [0.2270270, 0.1945946, 0.1216216, 0.0540541, 0.0162162]
    color: [{target: bloom_a}]

  bloom_composite:
    kind: fullscreen
    description: the lit image plus strength x the blurred light (bilinear from half resolution)
    fragment: bloom_composite.frag
    samplers:
      u_hdr: hdr
      u_bloom: {texture: bloom_a, filter: linear}
    uniforms: {u_strength: "${bloom.strength}"}
    color: [{target: bloomed}]

outputs:
  color: bloomed
  aovs:
    bloom: {texture: bloom_a, select: rgb, description: "the blurred light (half resolution, resampled)"}
