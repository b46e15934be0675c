# Fragment: the SSR march as a compute pass (include after fragments/ssr.yaml).
resources:
  ssr_steps: {type: texture, format: r32f, description: "march steps at each pixel (the ssr_steps AOV only)"}
passes:
  ssr:
    kind: compute
    fragment: null
    color: null
    compute: ssr.comp
    images:
      u_out: {image: reflection, access: write}
      u_steps: {image: ssr_steps, access: write, optional: true}
    dispatch: {over: reflection, local_size: [8, 8]}
outputs:
  aovs:
    ssr_steps: {texture: ssr_steps, select: r, default: 0, description: "ray-march steps taken at each pixel (linear or Hi-Z)"}
