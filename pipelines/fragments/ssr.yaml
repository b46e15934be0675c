# Fragment: screen-space reflections (the practice's free part). The SSR pass reads the lit image and
# the G-buffer and writes the reflections; ssr_apply adds them into the lit image with additive
# blending, taking out, in the proportion of each hit's weight, the ambient specular the composition
# added there (the constant ambient's or the environment's mirror image, which the hit object hides):
# a reflection replaces the ambient's, it does not add to it. Both are culled, and nothing is
# allocated for them, when no material is reflective.
params:
  ssr.steps: {type: int, default: 48, min: 4, max: 512, description: linear march steps}
  ssr.refine: {type: int, default: 6, min: 0, max: 16, description: binary-search refinement steps}
  # lengths in scene units: bounded only to stay finite, since a scene may be millimetres or kilometres across
  ssr.max_distance: {type: float, default: 6.0, min: 1.0e-6, max: 1.0e7, description: longest ray (scene units)}
  ssr.thickness: {type: float, unit: length, default: 0.15, min: 1.0e-7, max: 1.0e6, description: how far behind a surface still counts as a hit (scene units)}
  ssr.edge_fade: {type: float, default: 0.08, min: 0.001, max: 0.5, description: screen-edge fade width (uv)}
  ssr.toward_camera_fade: {type: float, default: 0.6, min: 0.01, max: 1.0, description: "fade rays whose view-space z reaches this towards the camera"}
  ssr.roughness_cutoff: {type: float, default: 0.4, min: 0.0, max: 1.0, description: no reflection above this roughness}
  ssr.trace: {type: enum, choices: [linear, hiz], default: linear,
              description: "linear: ssr.steps equal steps; hiz: cell by cell of a nearest-depth pyramid (Hi-Z), up to ssr.hiz_steps"}
  ssr.hiz_steps: {type: int, default: 96, min: 8, max: 1024, description: "Hi-Z traversal iterations (climbs, descents and steps)"}
  ssr.hiz_levels: {type: int, default: 8, min: 1, max: 15, description: "levels of the Hi-Z pyramid (fewer where the output has fewer)"}
resources:
  reflection: {type: texture, format: rgba16f, description: "reflected radiance x Fresnel x fades, a = the share of the ambient specular it replaces"}
  hiz: {type: texture, format: r32f, mips: "${min(ssr.hiz_levels, floor(log2(max(output.width, output.height))) + 1)}",
        description: "the nearest linear depth over 2^k x 2^k cells, level k (ssr.trace = hiz only)"}
passes:
  hiz_base:
    kind: compute
    description: level 0 of the Hi-Z pyramid (each pixel's linear depth)
    when: scene.reflective > 0 and ssr.trace == 'hiz'
    compute: hiz_base.comp
    buffers: {Frame: frame}
    samplers: {u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"}
    images: {u_out: {image: hiz, access: write}}
    dispatch: {over: hiz}
  hiz_down:
    kind: compute
    description: level i + 1 of the Hi-Z pyramid (the nearest depth of the texels it covers)
    when: scene.reflective > 0 and ssr.trace == 'hiz'
    repeat: {count: "${min(ssr.hiz_levels, floor(log2(max(output.width, output.height))) + 1) - 1}"}
    compute: hiz_down.comp
    samplers: {u_src: {texture: hiz, mip: "${repeat.index}"}}
    images: {u_dst: {image: hiz, access: write, mip: "${repeat.index + 1}"}}
    dispatch: {over: hiz, mip: "${repeat.index + 1}"}
  ssr:
    kind: fullscreen
    description: View-space ray march through the depth buffer with bisection refinement.
    when: scene.reflective > 0
    fragment: ssr.frag
    defines:
      SSR_STEPS: "${ssr.steps}"
      SSR_REFINE: "${ssr.refine}"
      SSR_MAX_DISTANCE: "${float(ssr.max_distance)}"
      SSR_THICKNESS: "${float(ssr.thickness)}"
      SSR_EDGE_FADE: "${float(ssr.edge_fade)}"
      SSR_TOWARD_CAMERA_FADE: "${float(ssr.toward_camera_fade)}"
      SSR_ROUGHNESS_CUTOFF: "${float(ssr.roughness_cutoff)}"
      SSR_ROUGHNESS_FADE_START: "${float(ssr.roughness_cutoff) * 0.5}"
      HDR_MAX: "${64992.0 if hdr_format == 'rgba16f' else 1.0e30}"   # the reflection fits on top of the lit value
      SSR_TRACE_HIZ: "${ssr.trace == 'hiz'}"
      SSR_HIZ_STEPS: "${ssr.hiz_steps}"
      SSR_HIZ_LEVELS: "${min(ssr.hiz_levels, floor(log2(max(output.width, output.height))) + 1)}"
    buffers: {Frame: frame}
    samplers:
      u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"
      u_normal: {texture: gbuf_normal, local: true}   # own pixel only: the reflection may take its memory
      u_albedo: {texture: gbuf_albedo, local: true}
      u_reflect: {texture: gbuf_reflect, local: true}
      u_lit: hdr
      # what a hit may take out of the pixel (the apply pass does): bounded here, where the lit image is known
      u_ambient_specular: {texture: ambient_specular, local: true, optional: true}
      u_hiz: {texture: hiz, when: "ssr.trace == 'hiz'"}
    color: [{target: reflection, load: dont_care}]
  ssr_apply:
    kind: fullscreen
    description: Add the reflections into the lit image.
    when: scene.reflective > 0
    fragment: ssr_apply.frag
    defines: {HDR_MAX: "${64992.0 if hdr_format == 'rgba16f' else 1.0e30}"}
    samplers:
      u_reflection: {texture: reflection, filter: nearest, local: true}
      u_ambient_specular: {texture: ambient_specular, filter: nearest, local: true, optional: true}
    blend: additive
    color: [{target: hdr, load: load}]
outputs:
  aovs:
    reflection: {texture: reflection, select: rgb, default: 0, description: "the reflected radiance SSR puts in the image (x Fresnel x weight), in place of that weight's share of the ambient specular"}
