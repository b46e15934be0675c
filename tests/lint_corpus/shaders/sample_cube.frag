#version 430 core
// The six faces of a cube map looked up along their axes, one per column of the output.
uniform samplerCube u_cube;
in vec2 v_uv;
out vec4 o_color;
void main() {
    const vec3 axes[6] = vec3[6](vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0), vec3(0, 0, 1), vec3(0, 0, -1));
    o_color = texture(u_cube, axes[min(int(v_uv.x * 6.0), 5)]);
}
