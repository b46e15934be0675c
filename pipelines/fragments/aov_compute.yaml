# Fragment: the AOV helpers as compute passes (the same functions as their fragment shaders,
# shaders/lib/aov_*.glsl), storing each AOV with image stores: no raster back-end for what only an AOV
# reads. Include it after the fragments that declare the passes (shadows.yaml, ibl.yaml).
passes:
  aov_position:
    kind: compute
    fragment: null
    color: null
    compute: aov_position.comp
    images: {u_out: {image: position_aov, access: write}}
    dispatch: {over: position_aov, local_size: [8, 8]}
  aov_ao:
    kind: compute
    fragment: null
    color: null
    compute: aov_upsample.comp
    images: {u_out: {image: ao_full, access: write}}
    dispatch: {over: ao_full, local_size: [8, 8]}
  aov_ao_raw:
    kind: compute
    fragment: null
    color: null
    compute: aov_upsample.comp
    images: {u_out: {image: ao_raw_full, access: write}}
    dispatch: {over: ao_raw_full, local_size: [8, 8]}
  aov_shadow:
    kind: compute
    fragment: null
    color: null
    compute: aov_shadow.comp
    images: {u_out: {image: shadow_aov, access: write}}
    dispatch: {over: shadow_aov, local_size: [8, 8]}
  aov_irradiance:
    kind: compute
    fragment: null
    color: null
    compute: aov_irradiance.comp
    images: {u_out: {image: irradiance_aov, access: write}}
    dispatch: {over: irradiance_aov, local_size: [8, 8]}
