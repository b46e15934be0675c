// Per-frame globals (generator: frame). Layout must match rgraph/_generators.py:frame_block.
// Everything screen-space in rgraph works in VIEW space: positions, normals, light positions
// and directions are all view-space (camera at the origin, looking down -Z).
struct Light {
    vec4 position_type;     // xyz view-space position (point), w: 0 = point, 1 = directional
    vec4 color_intensity;   // rgb colour, w intensity
    vec4 direction_radius;  // xyz view-space direction the light travels (directional), w radius (point)
};

layout(std140) uniform Frame {
    mat4 u_view;
    mat4 u_proj;
    mat4 u_inv_proj;
    mat4 u_inv_view;
    mat4 u_view_proj;
    vec4 u_viewport;    // width, height, 1/width, 1/height
    vec4 u_clip;        // near, far, vertical fov (radians), aspect
    vec4 u_ambient;     // rgb
    vec4 u_background;  // rgb
    ivec4 u_counts;     // light count, frame index
    Light u_lights[MAX_LIGHTS];
};
