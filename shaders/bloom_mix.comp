#version 430 core
// The bloomed image: the lit image mixed with the pyramid's top level divided by its level count (the mean
// of every level's blur, so as much light as the lit image holds): strength 0 is the lit image, 1 all bloom,
// and the light in the frame stays what it was at any strength.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
uniform sampler2D u_hdr;
uniform sampler2D u_bloom;  // the way up's top level (half resolution): U_BLOOM_MIP
layout(rgba16f) uniform writeonly image2D u_out;
uniform float u_strength;
uniform float u_levels;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(u_out);
    if (any(greaterThanEqual(p, size))) return;
    vec4 lit = texelFetch(u_hdr, p, 0);
    vec3 bloom = textureLod(u_bloom, (vec2(p) + 0.5) / vec2(size), float(U_BLOOM_MIP)).rgb / u_levels;
    imageStore(u_out, p, vec4(mix(lit.rgb, bloom, u_strength), lit.a));
}
