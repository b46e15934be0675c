#ifndef RGRAPH_CUBE_GLSL
#define RGRAPH_CUBE_GLSL
// The direction through texel coordinate st (0..1, row 0 first) of cube face `face` (0..5 = +x, -x, +y,
// -y, +z, -z): OpenGL's cube map layout (the spec's table of sc, tc and ma), so a samplerCube looked up
// along it reads that texel back.
vec3 cube_dir(int face, vec2 st) {
    vec2 c = st * 2.0 - 1.0;
    vec3 d = face == 0 ? vec3(1.0, -c.y, -c.x) : face == 1 ? vec3(-1.0, -c.y, c.x)
           : face == 2 ? vec3(c.x, 1.0, c.y) : face == 3 ? vec3(c.x, -1.0, -c.y)
           : face == 4 ? vec3(c.x, -c.y, 1.0) : vec3(-c.x, -c.y, -1.0);
    return normalize(d);
}
#endif
