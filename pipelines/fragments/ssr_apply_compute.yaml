# Fragment: SSR's apply pass as compute, adding the reflections in place with image load/store (and
# taking out the ambient specular they replace, as the fragment pass does).
passes:
  ssr_apply:
    kind: compute
    fragment: null
    color: null
    blend: null
    compute: ssr_apply.comp
    defines: {HDR_IMAGE_FORMAT: "${hdr_format}"}
    images: {u_lit: {image: hdr, access: read_write}}
    dispatch: {over: hdr, local_size: [8, 8]}
