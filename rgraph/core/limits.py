"""Every limit rgraph enforces, in one place: what a 1 KB file may ask for is bounded in time and memory.

Each limit, when hit, is a one-line error at the location of what asked for too much (tests check each
returns in under a second). ``docs/limits.md`` lists them with their reasons; a number here is the only
place to change one.
"""

from __future__ import annotations

import os

from .errors import Loc, UsageError

__all__ = [
    "MAX_FILE_BYTES", "MAX_YAML_NODES", "MAX_YAML_DEPTH", "MAX_EXTENDS_DEPTH",
    "MAX_EXPR_CHARS", "MAX_EXPR_DEPTH", "MAX_EXPR_INT_BITS", "MAX_EXPR_SEQUENCE",
    "MAX_TEXTURE_SIZE", "MAX_TEXTURE_LAYERS", "MAX_RENDER_FRAMES", "MAX_DISPATCH_GROUPS", "MAX_DISPATCH_INVOCATIONS", "MAX_BUFFER_BYTES",
    "MAX_SHADER_BYTES", "MAX_INCLUDE_DEPTH",
    "MAX_OBJECTS", "MAX_SCENE_VALUE", "MAX_TRIANGLES", "MAX_MESH_BYTES", "MAX_TEXTURE_PIXELS", "MAX_SCENE_TEXTURE_BYTES",
    "MAX_NAME_BYTES", "MAX_BATCH_JOBS", "MAX_BATCH_VIEWS", "MAX_EXPOSURE_STOPS", "max_render_bytes",
]

# files
MAX_FILE_BYTES = 4 * 1024 * 1024  # a pipeline or scene file
MAX_YAML_NODES = 200_000  # constructed YAML nodes, aliases counted each time they are used (alias bombs)
MAX_YAML_DEPTH = 64  # nesting of mappings and sequences
MAX_EXTENDS_DEPTH = 32  # a chain of extends/include files
MAX_INCLUDED_FILES = 256  # files one pipeline reads through extends/include, each inclusion counted
MAX_NAME_BYTES = 255  # one path component

# expressions (when: and ${...})
MAX_EXPR_CHARS = 1000
MAX_EXPR_DEPTH = 50  # nesting of operators, calls and parentheses
MAX_EXPR_INT_BITS = 256  # any integer an expression makes, operands of ** and * included
MAX_EXPR_SEQUENCE = 10_000  # any string or list an expression makes

# the graph
MAX_TEXTURE_SIZE = 16384  # per side, the output included
MAX_TEXTURE_LAYERS = 2048  # array layers or 3D depth (OpenGL 4.5 guarantees 2048 of both)
MAX_RENDER_FRAMES = 10_000  # frames one render runs (temporal effects converge in tens)
MAX_BENCH_FRAMES = 100_000  # timed or warm-up frames of one bench, study row or suite run (a median needs hundreds)
MAX_STUDY_CONFIGS = 10_000  # configurations one tradeoff study sweeps (the product of its sweeps)
MAX_DISPATCH_GROUPS = 65535  # per dimension (OpenGL's guaranteed minimum)
MAX_DISPATCH_INVOCATIONS = MAX_TEXTURE_SIZE * MAX_TEXTURE_SIZE  # one dispatch: groups x local size
MAX_BUFFER_BYTES = 1 << 30
MAX_SHADER_BYTES = 1024 * 1024
MAX_INCLUDE_DEPTH = 32

# scenes
MAX_OBJECTS = 100_000  # objects after grids are expanded
MAX_SCENE_VALUE = 1e12  # any coordinate, scale, colour or intensity: products of a few stay finite in float32
MAX_TRIANGLES = 50_000_000  # drawn triangles, instances counted
MAX_MESH_BYTES = 512 * 1024 * 1024  # one mesh file (with its .bin buffers)
MAX_TEXTURE_PIXELS = 16384 * 16384  # one material texture
MAX_SCENE_TEXTURE_BYTES = 2 * 1024 * 1024 * 1024  # all material textures, decoded to RGBA8

# previews: an exposure (stops) beyond this scales the largest HDR value out of float range
MAX_EXPOSURE_STOPS = 64.0

# batch manifests (rgraph batch)
MAX_BATCH_JOBS = 100_000  # jobs one manifest expands to, counted before any is built
MAX_BATCH_VIEWS = 10_000  # cameras in one camera set


# one render's memory: its plan's textures and buffers (aliased) plus what reading its outputs back as
# float32 takes. Half of this machine's memory by default (llvmpipe keeps textures there; a GPU's own
# memory is no larger on the lent machines), or RGRAPH_MAX_MEMORY bytes (suffix K, M or G allowed).
def max_render_bytes() -> int:
    """The memory one render may plan for: RGRAPH_MAX_MEMORY, else half the physical memory.

    A value that is not a whole number of bytes (optionally K, M or G) is an error, not the default: a
    user who set ``8GB`` to lower the limit must not get half the machine instead."""
    declared = _memory_variable("RGRAPH_MAX_MEMORY")
    if declared is not None:
        return declared
    try:
        return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")) // 2
    except (ValueError, OSError, AttributeError):
        return 8 << 30


def max_device_bytes() -> int | None:
    """The device memory one plan may use, where the user declares it (RGRAPH_MAX_DEVICE_MEMORY: a GPU shared
    with other work, or a test that must behave the same on every device); None: what the driver says is free."""
    return _memory_variable("RGRAPH_MAX_DEVICE_MEMORY")


def _memory_variable(name: str) -> int | None:
    """A memory size from the environment (bytes, suffix K, M or G), None when unset. A value that is not
    one is an error, not the default: a user who set ``8GB`` to lower the limit must not get the default."""
    text = os.environ.get(name, "").strip()
    if not text:
        return None
    scale = {"K": 1 << 10, "M": 1 << 20, "G": 1 << 30}.get(text[-1:].upper(), 1)
    digits = text[:-1] if scale > 1 else text
    if not (digits.isascii() and digits.isdigit()) or int(digits) == 0 or len(digits) > 15:
        raise UsageError.at(Loc(name, 1, 1), f"'{text[:40]}' is not a memory size: give a positive number of "
                            "bytes, optionally followed by K, M or G (e.g. 8G)", "environment")
    return int(digits) * scale
