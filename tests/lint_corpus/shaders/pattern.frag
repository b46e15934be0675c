#version 430 core
// The pattern of pattern.comp, drawn: what the mip tests average down.
out vec4 o_color;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec2 f = vec2(p);
    o_color = vec4(fract(f.x * 0.37 + f.y * 0.11), fract(f.y * 0.23), float((p.x ^ p.y) & 3) / 3.0, 1.0);
}
