#ifndef RGRAPH_SHADOW_PARAMS_GLSL
#define RGRAPH_SHADOW_PARAMS_GLSL
// The shadow atlas's layout (set by pipelines/fragments/shadows.yaml). Declared wherever that fragment
// may set them, even where the shadow maps are culled: unused, they are inactive and cost nothing.
uniform int u_shadow_columns;   // slots per row
uniform int u_shadow_slot;      // texels a side of one slot
uniform vec4 u_shadow_override; // pcf, bias, normal bias for every light (<= 0 / < 0: each light's own)
#endif
