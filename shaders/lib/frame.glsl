// Per-frame globals (the system "Frame" block), GENERATED from rgraph/core/contract.py (FRAME): edit
// the description there, not this file (the preprocessor serves the generated text; docs/shader-contract.md).
// Everything screen-space in rgraph works in VIEW space: positions, normals, light positions and directions
// are all view-space (camera at the origin, looking down -Z). In a raster pass with `camera: {light: ...}`
// the block describes that light's camera instead (u_view, u_proj, ... are the light's; lights are in the
// light's view space).

// A light view: what a raster pass with `camera: {light: ...}` rendered from.
struct LightView {
    mat4 view_proj; // camera VIEW space -> the light's clip space (the pass's u_proj * u_view * u_inv_view)
    vec4 params;    // x, y: world size of the view's extent (orthographic) or 2 tan(fov/2) (perspective);
                    // z near, w far (positive distances along the light's view axis)
    vec4 cascade;   // x: a directional light's cascade ends at this camera view depth (0: not a cascade)
};

// A light of the scene, in the view space of the pass's camera.
struct Light {
    vec4 position_type;    // xyz view-space position (point), w: 0 = point, 1 = directional
    vec4 color_intensity;  // rgb colour, w intensity
    vec4 direction_radius; // xyz view-space direction the light travels (directional), w radius (point)
    ivec4 views;           // x first light view (u_light_views index) or -1, y view count, z casts shadows (1/0),
                           // w its cube in the shadow cube array (a point light with a shadow) or -1
    vec4 shadow;           // the scene's shadow settings: resolution, bias (texels), normal bias (texels), pcf width
};

layout(std140) uniform Frame {
    mat4 u_view;
    mat4 u_proj;
    mat4 u_inv_proj;
    mat4 u_inv_view;
    mat4 u_view_proj;
    vec4 u_viewport;                          // width, height, 1/width, 1/height
    vec4 u_clip;                              // near, far, vertical fov (radians; 0 for an orthographic camera), aspect
    vec4 u_ambient;                           // rgb
    vec4 u_background;                        // rgb
    ivec4 u_counts;                           // light count, frame index, light view count
    mat4 u_prev_view_proj;                    // last frame's view_proj without its jitter (this frame's on the first)
    vec4 u_jitter;                            // this frame's sub-pixel offset of u_proj: xy in pixels, zw in NDC (0 unjittered)
    LightView u_light_views[MAX_LIGHT_VIEWS];
    Light u_lights[MAX_LIGHTS];
};
