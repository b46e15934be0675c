// The scene's geometry as storage blocks, bound by the system to any compute or fullscreen pass that
// uses them (rgraph/core/contract.py SCENE_BLOCKS, rgraph/gl/scene_blocks.py): the raster passes'
// interleaved vertex buffer and index buffer, one row per object and one per triangle.
#include "lib/objects.glsl"

layout(std430, binding = SCENE_VERTICES_BINDING) readonly buffer SceneVertices {
    float scene_vertices[];     // VERTEX_FLOATS a vertex: position xyz, normal xyz, uv
};
layout(std430, binding = SCENE_INDICES_BINDING) readonly buffer SceneIndices {
    uint scene_indices[];       // relative to the mesh's first vertex
};
layout(std430, binding = SCENE_DRAWS_BINDING) readonly buffer SceneDraws {
    uvec4 scene_counts;         // x triangles, y draws (objects)
    uvec4 scene_draws[];        // per object: first index, triangle count, base vertex, first triangle
};
layout(std430, binding = SCENE_TRIANGLES_BINDING) readonly buffer SceneTriangles {
    uint scene_triangle_object[];   // per global triangle: its object (draw)
};

// Triangle `t` (global): its object and its three vertices (indices into scene_vertices / VERTEX_FLOATS).
uvec3 scene_triangle(uint t, out uint object) {
    object = scene_triangle_object[t];
    uvec4 d = scene_draws[object];
    uint first = d.x + 3u * (t - d.w);
    return uvec3(scene_indices[first], scene_indices[first + 1u], scene_indices[first + 2u]) + d.z;
}

vec3 scene_vertex_position(uint v) {
    uint i = v * uint(VERTEX_FLOATS);
    return vec3(scene_vertices[i], scene_vertices[i + 1u], scene_vertices[i + 2u]);
}

vec3 scene_vertex_normal(uint v) {
    uint i = v * uint(VERTEX_FLOATS) + 3u;
    return vec3(scene_vertices[i], scene_vertices[i + 1u], scene_vertices[i + 2u]);
}

vec2 scene_vertex_uv(uint v) {
    uint i = v * uint(VERTEX_FLOATS) + 6u;
    return vec2(scene_vertices[i], scene_vertices[i + 1u]);
}
