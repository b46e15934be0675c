# Fragment: the composition as a compute pass (the same compose() function), writing the lit image
# with image stores. The barrier the next reader needs is derived by the compiler.
passes:
  composition:
    kind: compute
    fragment: null
    color: null
    compute: composition.comp
    defines: {HDR_IMAGE_FORMAT: "${hdr_format}"}
    images:
      u_out: {image: hdr, access: write}
      u_ambient_specular: {image: ambient_specular, access: write, optional: true}   # dropped unless SSR reads it
    dispatch: {over: hdr, local_size: [8, 8]}
