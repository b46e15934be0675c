# Fragment: the SSR march as a compute pass (include after fragments/ssr.yaml).
passes:
  ssr:
    kind: compute
    fragment: null
    color: null
    compute: ssr.comp
    images: {u_out: {image: reflection, access: write}}
    dispatch: {over: reflection, local_size: [8, 8]}
