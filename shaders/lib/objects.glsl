// Per-object table bound by the executor for scene draws (std430, binding 0).
// Layout must match rgraph/_generators.py:objects_block.
struct ObjectData {
    mat4 model;
    mat3 normal_matrix;   // inverse-transpose of the model's 3x3 (world space)
    vec4 albedo_id;       // rgb albedo, w material id
    vec4 params;          // roughness, metallic, reflectivity, texture flags
    vec4 emissive;        // rgb emissive
};

layout(std430, binding = 0) readonly buffer Objects {
    ObjectData objects[];
};
