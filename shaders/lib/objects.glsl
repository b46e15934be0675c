// Per-object table bound by the executor for scene draws, GENERATED from rgraph/core/contract.py
// (OBJECTS): edit the description there, not this file (docs/shader-contract.md). Packed by
// rgraph/scene/gpu_blocks.py:objects_block; bound at OBJECTS_SSBO_BINDING (a define of every shader).

// One row of the per-object table (std430): an object's transforms and material.
struct ObjectData {
    mat4 model;
    mat3 normal_matrix; // inverse-transpose of the model's 3x3 (world space)
    vec4 albedo_id;     // rgb albedo, w material id
    vec4 params;        // roughness, metallic, reflectivity, texture flags
    vec4 emissive;      // rgb emissive
};

layout(std430, binding = OBJECTS_SSBO_BINDING) readonly buffer Objects {
    ObjectData objects[];
};
