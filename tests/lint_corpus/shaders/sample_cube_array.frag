#version 430 core
// Every face of every cube of a cube-map array looked up along its axis: column c*6+f of the output is
// cube c's face f (row 0 at the bottom).
uniform samplerCubeArray u_cubes;
in vec2 v_uv;
out vec4 o_color;
void main() {
    const vec3 axes[6] = vec3[6](vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0), vec3(0, 0, 1), vec3(0, 0, -1));
    int column = min(int(v_uv.x * float(CUBES * 6)), CUBES * 6 - 1);
    o_color = texture(u_cubes, vec4(axes[column % 6], float(column / 6)));
}
