"""The shader contract: every number Python and GLSL must agree on, defined once.

The compiler emits these as ``#define``s into every shader (:func:`global_defines`), the executor
binds by them, the scene packs its per-object table by them and the shader-interface checks read
them. ``shaders/lib/frame.glsl`` and ``shaders/lib/objects.glsl`` declare the matching blocks;
``docs/architecture.md`` lists what a shader may rely on.

Imports nothing from rgraph: it is the floor every layer stands on.
"""

from __future__ import annotations

from typing import Any

__all__ = [
    "MATERIAL_IDS", "MAX_LIGHTS", "TEXTURE_SLOTS", "TEXTURE_FLAGS", "MATERIAL_TEXTURE_UNIT", "OBJECTS_SSBO_BINDING",
    "FIRST_PASS_SSBO_BINDING", "FIRST_UBO_BINDING", "FRAME_HEADER_VEC4S", "FRAME_LIGHT_VEC4S", "FRAME_BYTES",
    "MAX_LIGHT_VIEWS", "FRAME_VIEW_VEC4S",
    "OBJECT_BYTES", "VERTEX_LAYOUT", "VERTEX_ATTRIBUTES", "INSTANCE_ATTRIBUTE", "TEXTURE_FLAGS_UNIFORM",
    "MATERIAL_SAMPLER_PREFIX", "FULLSCREEN_VERTEX", "OBJECTS_BLOCK", "FRAME_BLOCK", "global_defines",
    "SCENE_BLOCKS", "VERTEX_FLOATS", "ATOMIC_INT64_DEFINE",
]

# Material models as the G-buffer's material-id target stores them (0 is the background).
MATERIAL_IDS: dict[str, int] = {"lambert": 1, "pbr": 2}

# Lights the ``Frame`` block holds (``u_lights[MAX_LIGHTS]`` in lib/frame.glsl).
MAX_LIGHTS = 64

# A material's texture slots, in the order of their texture units and of ``TEX_*`` bits.
TEXTURE_SLOTS = ("base_color", "metallic_roughness", "normal", "occlusion", "emissive")
TEXTURE_FLAGS: dict[str, int] = {slot: 1 << i for i, slot in enumerate(TEXTURE_SLOTS)}
TEXTURE_FLAGS_UNIFORM = "u_texture_flags"  # the draw's TEX_* bits, set per material texture set
MATERIAL_SAMPLER_PREFIX = "u_tex_"  # u_tex_<slot>: bound by the executor for scene draws

# Texture units and buffer binding points. Pass samplers and images take units from 0; material
# textures take MATERIAL_TEXTURE_UNIT + slot index. The per-object table is SSBO binding 0.
MATERIAL_TEXTURE_UNIT = 16
OBJECTS_SSBO_BINDING = 0
# The scene's geometry as storage blocks (lib/scene_geometry.glsl), bound by the system to any pass whose
# shaders use them without binding them (a compute rasteriser, a visibility-buffer resolve): the
# interleaved vertex buffer (VERTEX_FLOATS floats a vertex), the index buffer (uint, mesh-local), one
# row per object (draw) and one per triangle (its object). Pass storage blocks come after them.
SCENE_BLOCKS: dict[str, int] = {"SceneVertices": 1, "SceneIndices": 2, "SceneDraws": 3, "SceneTriangles": 4}
FIRST_PASS_SSBO_BINDING = 5
FIRST_UBO_BINDING = 0

# Light views (a raster pass with ``camera: {light: ...}``) the ``Frame`` block describes to later
# passes: a directional light's orthographic view, or one cube face of a point light.
MAX_LIGHT_VIEWS = 24

# std140 ``Frame``: five mat4 (view, proj, inv_proj, inv_view, view_proj), then viewport, clip,
# ambient, background and counts (one vec4 each), then MAX_LIGHT_VIEWS light views (mat4 + vec4),
# then MAX_LIGHTS lights of five vec4.
FRAME_HEADER_VEC4S = 5 * 4 + 5
FRAME_VIEW_VEC4S = 6
FRAME_LIGHT_VEC4S = 5
FRAME_BYTES = (FRAME_HEADER_VEC4S + MAX_LIGHT_VIEWS * FRAME_VIEW_VEC4S + MAX_LIGHTS * FRAME_LIGHT_VEC4S) * 16
# std430 per-object row: mat4 model, mat3 normal (3 x vec4), albedo+id, roughness/metallic/reflectivity/flags, emissive
OBJECT_BYTES = 16 * 4 + 12 * 4 + 3 * 16

# Vertex attributes the scene provides to raster passes (one interleaved buffer) and per draw.
VERTEX_LAYOUT = "3f 3f 2f"
POSITION_LAYOUT = "3f"  # the positions-only stream depth-only passes read
VERTEX_FLOATS = 8  # position, normal, uv: the stride of SceneVertices in floats
VERTEX_ATTRIBUTES = ("in_position", "in_normal", "in_uv")
INSTANCE_ATTRIBUTE = "in_object"  # the object's row in the per-object table (uint, per instance)
OBJECTS_BLOCK = "Objects"  # the per-object table's storage block (lib/objects.glsl), bound for raster passes
FRAME_BLOCK = "Frame"  # the camera/viewport/lights block (lib/frame.glsl): the system binds it to any pass that
# uses it without binding it itself (a std140 block is active wherever it is declared, used or not)

# A system define the GL layer adds to every program: 1 where the driver has 64-bit integer atomics on
# storage buffers (GL_NV_shader_atomic_int64 with GL_ARB_gpu_shader_int64), else 0. Probed per context.
ATOMIC_INT64_DEFINE = "RGRAPH_ATOMIC_INT64"

FULLSCREEN_VERTEX = "lib/fullscreen.vert"  # a fullscreen pass's vertex shader unless it names one


def global_defines() -> dict[str, Any]:
    """Defines every shader gets, so GLSL and Python share one source of truth."""
    out: dict[str, Any] = {"RGRAPH": 1, "MAX_LIGHTS": MAX_LIGHTS, "MAX_LIGHT_VIEWS": MAX_LIGHT_VIEWS}
    out.update({f"MATERIAL_{k.upper()}": v for k, v in MATERIAL_IDS.items()})
    out.update({f"TEX_{k.upper()}": v for k, v in TEXTURE_FLAGS.items()})
    out.update({f"{_snake(k).upper()}_BINDING": v for k, v in SCENE_BLOCKS.items()})
    out["VERTEX_FLOATS"] = VERTEX_FLOATS
    return out


def _snake(name: str) -> str:
    """SceneVertices -> scene_vertices (the defines' spelling of a block name)."""
    return "".join(f"_{c.lower()}" if c.isupper() and i else c.lower() for i, c in enumerate(name))
