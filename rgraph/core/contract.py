"""The shader contract: every number Python and GLSL must agree on, defined once.

The compiler emits these as ``#define``s into every shader (:func:`global_defines`), the executor
binds by them, the scene packs its per-object table by them and the shader-interface checks read
them. The system blocks (``Frame``, ``Objects``) are described once here as typed fields
(:mod:`rgraph.core.blocks` lays them out); ``shaders/lib/frame.glsl`` and ``shaders/lib/objects.glsl``
are generated from them (docs/shader-contract.md). ``docs/architecture.md`` lists what a shader may rely on.

Imports nothing from rgraph outside core: it is the floor every layer stands on.
"""

from __future__ import annotations

from typing import Any

from .blocks import IVEC4, MAT3, MAT4, VEC4, Block, Field, Struct, glsl_include, layout

__all__ = [
    "MATERIAL_IDS", "MAX_LIGHTS", "MATERIAL_ANISOTROPY", "TEXTURE_SLOTS", "TEXTURE_FLAGS", "MATERIAL_TEXTURE_UNIT", "OBJECTS_SSBO_BINDING",
    "FIRST_PASS_SSBO_BINDING", "FIRST_UBO_BINDING", "FRAME_HEADER_VEC4S", "FRAME_LIGHT_VEC4S", "FRAME_BYTES",
    "MAX_LIGHT_VIEWS", "FRAME_VIEW_VEC4S",
    "OBJECT_BYTES", "VERTEX_LAYOUT", "VERTEX_ATTRIBUTES", "INSTANCE_ATTRIBUTE", "TEXTURE_FLAGS_UNIFORM",
    "MATERIAL_SAMPLER_PREFIX", "FULLSCREEN_VERTEX", "OBJECTS_BLOCK", "FRAME_BLOCK", "global_defines",
    "SCENE_BLOCKS", "VERTEX_FLOATS", "ATOMIC_INT64_DEFINE", "FRAME", "OBJECTS", "LIGHT", "LIGHT_VIEW", "OBJECT_DATA",
    "FRAME_LAYOUT", "OBJECTS_LAYOUT", "OBJECT_LAYOUT", "generated_includes", "BINDING_DEFINES",
    "system_blocks",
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
MATERIAL_ANISOTROPY = 8.0  # the most anisotropy material textures are sampled with (raster draws, filter: anisotropic)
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

# The system's two blocks, described once (see rgraph.core.blocks and docs/shader-contract.md): the GLSL of
# lib/frame.glsl and lib/objects.glsl is generated from these, the packers of scene/gpu_blocks.py write by
# their field names and the GL layer compares the linked program's Frame block with FRAME_LAYOUT.
LIGHT = Struct("Light", (
    Field("position_type", VEC4, doc="xyz view-space position (point), w: 0 = point, 1 = directional"),
    Field("color_intensity", VEC4, doc="rgb colour, w intensity"),
    Field("direction_radius", VEC4, doc="xyz view-space direction the light travels (directional), w radius (point)"),
    Field("views", IVEC4, doc="x first light view (u_light_views index) or -1, y view count, z casts shadows (1/0),\n"
          "w its cube in the shadow cube array (a point light with a shadow) or -1"),
    Field("shadow", VEC4, doc="the scene's shadow settings: resolution, bias (texels), normal bias (texels), pcf width"),
), doc="A light of the scene, in the view space of the pass's camera.")
LIGHT_VIEW = Struct("LightView", (
    Field("view_proj", MAT4, doc="camera VIEW space -> the light's clip space (the pass's u_proj * u_view * u_inv_view)"),
    Field("params", VEC4, doc="x, y: world size of the view's extent (orthographic) or 2 tan(fov/2) (perspective);\n"
          "z near, w far (positive distances along the light's view axis)"),
    Field("cascade", VEC4, doc="x: a directional light's cascade ends at this camera view depth (0: not a cascade)"),
), doc="A light view: what a raster pass with `camera: {light: ...}` rendered from.")
FRAME = Block("Frame", "uniform", "std140", (
    Field("u_view", MAT4), Field("u_proj", MAT4), Field("u_inv_proj", MAT4), Field("u_inv_view", MAT4),
    Field("u_view_proj", MAT4),
    Field("u_viewport", VEC4, doc="width, height, 1/width, 1/height"),
    Field("u_clip", VEC4, doc="near, far, vertical fov (radians; 0 for an orthographic camera), aspect"),
    Field("u_ambient", VEC4, doc="rgb"),
    Field("u_background", VEC4, doc="rgb"),
    Field("u_counts", IVEC4, doc="light count, frame index, light view count"),
    Field("u_prev_view_proj", MAT4, doc="last frame's view_proj without its jitter (this frame's on the first)"),
    Field("u_jitter", VEC4, doc="this frame's sub-pixel offset of u_proj: xy in pixels, zw in NDC (0 unjittered)"),
    Field("u_light_views", LIGHT_VIEW, MAX_LIGHT_VIEWS, "MAX_LIGHT_VIEWS"),
    Field("u_lights", LIGHT, MAX_LIGHTS, "MAX_LIGHTS"),
))
OBJECT_DATA = Struct("ObjectData", (
    Field("model", MAT4),
    Field("normal_matrix", MAT3, doc="inverse-transpose of the model's 3x3 (world space)"),
    Field("albedo_id", VEC4, doc="rgb albedo, w material id"),
    Field("params", VEC4, doc="roughness, metallic, reflectivity, texture flags"),
    Field("emissive", VEC4, doc="rgb emissive"),
), doc="One row of the per-object table (std430): an object's transforms and material.")
OBJECTS = Block("Objects", "buffer", "std430", (Field("objects", OBJECT_DATA, 0),),
                qualifiers="binding = OBJECTS_SSBO_BINDING", access="readonly")

FRAME_LAYOUT = layout(FRAME)
OBJECTS_LAYOUT = layout(OBJECTS)
OBJECT_LAYOUT = layout(OBJECT_DATA, OBJECTS.std)  # one row of the table
FRAME_BYTES = FRAME_LAYOUT.size
# Derived counts of vec4s, for readers that think in them: the header before the light views, one light
# view, one light.
FRAME_HEADER_VEC4S = FRAME_LAYOUT.offset("u_light_views") // 16
FRAME_VIEW_VEC4S = FRAME_LAYOUT.members["u_light_views"].stride // 16
FRAME_LIGHT_VEC4S = FRAME_LAYOUT.members["u_lights"].stride // 16
OBJECT_BYTES = OBJECTS_LAYOUT.members["objects"].stride

_FRAME_HEADER = """Per-frame globals (the system "Frame" block), GENERATED from rgraph/core/contract.py (FRAME): edit
the description there, not this file (the preprocessor serves the generated text; docs/shader-contract.md).
Everything screen-space in rgraph works in VIEW space: positions, normals, light positions and directions
are all view-space (camera at the origin, looking down -Z). In a raster pass with `camera: {light: ...}`
the block describes that light's camera instead (u_view, u_proj, ... are the light's; lights are in the
light's view space)."""
_OBJECTS_HEADER = """Per-object table bound by the executor for scene draws, GENERATED from rgraph/core/contract.py
(OBJECTS): edit the description there, not this file (docs/shader-contract.md). Packed by
rgraph/scene/gpu_blocks.py:objects_block; bound at OBJECTS_SSBO_BINDING (a define of every shader)."""


def system_blocks() -> dict[str, Block]:
    """The system blocks by the built-in include that declares each (read at call time, so that what
    uses it follows the descriptions as they are now)."""
    return {"lib/frame.glsl": FRAME, "lib/objects.glsl": OBJECTS}


def generated_includes() -> dict[str, str]:
    """The built-in includes whose text is generated from the block descriptions, by include name."""
    headers = {"lib/frame.glsl": _FRAME_HEADER, "lib/objects.glsl": _OBJECTS_HEADER}
    return {name: glsl_include(headers[name], block) for name, block in system_blocks().items()}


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

# Binding points and texture units every shader gets as defines of the same names (lib/objects.glsl
# declares ``binding = OBJECTS_SSBO_BINDING``), so a number changed here moves the GLSL with it.
BINDING_DEFINES: dict[str, int] = {
    "OBJECTS_SSBO_BINDING": OBJECTS_SSBO_BINDING, "FIRST_PASS_SSBO_BINDING": FIRST_PASS_SSBO_BINDING,
    "FIRST_UBO_BINDING": FIRST_UBO_BINDING, "MATERIAL_TEXTURE_UNIT": MATERIAL_TEXTURE_UNIT,
}

FULLSCREEN_VERTEX = "lib/fullscreen.vert"  # a fullscreen pass's vertex shader unless it names one


def global_defines() -> dict[str, Any]:
    """Defines every shader gets, so GLSL and Python share one source of truth."""
    out: dict[str, Any] = {"RGRAPH": 1, "MAX_LIGHTS": MAX_LIGHTS, "MAX_LIGHT_VIEWS": MAX_LIGHT_VIEWS}
    out.update({f"MATERIAL_{k.upper()}": v for k, v in MATERIAL_IDS.items()})
    out.update({f"TEX_{k.upper()}": v for k, v in TEXTURE_FLAGS.items()})
    out.update({f"{_snake(k).upper()}_BINDING": v for k, v in SCENE_BLOCKS.items()})
    out["VERTEX_FLOATS"] = VERTEX_FLOATS
    out.update(BINDING_DEFINES)
    return out


def _snake(name: str) -> str:
    """SceneVertices -> scene_vertices (the defines' spelling of a block name)."""
    return "".join(f"_{c.lower()}" if c.isupper() and i else c.lower() for i, c in enumerate(name))
