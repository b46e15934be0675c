"""Phases 6 and 12, defines and sources: each live pass's defines and preprocessed shader sources, checked against
its bindings.

Shaders adapt to what the plan bound: ``HAS_<BINDING>`` for every bound sampler, image and block, ``<SAMPLER>_COMPONENTS``
from each sampled texture's format (and ``<SAMPLER>_IS_DEPTH`` for a depth texture),
``<SAMPLER>_MIP``/``<SAMPLER>_MIPS`` for a texture with a mip chain (the level its view reads, for
``texelFetch``/``textureSize``, and the chain's length), ``OUT<i>_COMPONENTS`` for each colour attachment,
and the shader contract's global defines. The
sources are preprocessed once here (``#include``, ``#line``) and handed to the executor; their
declared samplers and images are compared with the pass's bindings (types, unbound and unused names).
"""

from __future__ import annotations

import difflib
from collections import Counter
from dataclasses import replace
from typing import Any

from ..core.contract import MATERIAL_SAMPLER_PREFIX, global_defines
from ..core.errors import ShaderError
from ..core.formats import FORMATS
from ..lang.loader import LoadedPipeline
from ..lang.shaders import (
    active_declarations,
    active_identifier_counts,
    active_image_calls,
    active_output_types,
    preprocess,
)
from .context import Diagnostics
from .plan import PlannedPass, PlannedResource
from .stage_interface import check_stage_interface

__all__ = ["with_defines", "with_sources"]


def with_defines(p: PlannedPass, index: int, resources: dict[str, PlannedResource]) -> PlannedPass:
    """The pass at its place in the order, with the defines that let its shaders adapt to their bindings."""
    d: dict[str, Any] = dict(p.defines)
    for b in p.samplers + p.images + p.buffers:
        d.setdefault(f"HAS_{b.name.upper()}", 1)
    for b in p.samplers:
        fmt = FORMATS[resources[b.resource].texture_format]
        d.setdefault(f"{b.name.upper()}_COMPONENTS", fmt.components)
        if fmt.is_depth:
            d.setdefault(f"{b.name.upper()}_IS_DEPTH", 1)
        if resources[b.resource].mips > 1 or b.mip is not None:  # the level a view reads (0: whole chain), how many
            d.setdefault(f"{b.name.upper()}_MIP", b.mip or 0)
            d.setdefault(f"{b.name.upper()}_MIPS", resources[b.resource].mips)
    for a in p.color:
        d.setdefault(f"OUT{a.location}_COMPONENTS", FORMATS[resources[a.resource].texture_format].components)
    for k, v in global_defines().items():
        d.setdefault(k, v)
    return replace(p, index=index, defines=d)


def with_sources(lp: LoadedPipeline, p: PlannedPass, resources: dict[str, PlannedResource], diags: Diagnostics) -> PlannedPass:
    """The pass with its preprocessed sources; declared samplers and images checked against its bindings."""
    sources: dict[str, Any] = {}
    decls: dict[str, str] = {}
    uses: Counter[str] = Counter()
    calls: dict[str, set[str]] = {}
    for stage, path in p.shaders.items():
        try:
            src = preprocess(path, lp.shader_roots(p.shader_locs[stage].file), p.defines, p.shader_locs[stage])
        except ShaderError as exc:
            diags.absorb(exc)
            return replace(p, sources=sources)
        sources[stage] = src
        decls.update(active_declarations(src.text))
        uses.update(active_identifier_counts(src.text))
        for name, kinds in active_image_calls(src.text).items():
            calls.setdefault(name, set()).update(kinds)
    _check_bindings(p, decls, resources, diags)
    _check_stores(p, decls, uses, diags)
    _check_image_access(p, calls, diags)
    if "fragment" in sources:
        _check_outputs(p, active_output_types(sources["fragment"].text), resources, diags)
    check_stage_interface(p, sources, diags)
    return replace(p, sources=sources)


def _check_outputs(p: PlannedPass, outputs: dict[int, str] | None, resources: dict[str, PlannedResource],
                   diags: Diagnostics) -> None:
    """A ``load: dont_care`` colour attachment must receive a fragment output: one that gets none holds
    undefined memory (whatever an aliased texture left there), which its readers would take for this
    pass's result. (A cleared or loaded attachment without an output keeps its clear or its contents.)
    An output's base type must be the attachment's (``uvec4`` into ``r8ui``, ``vec4`` into ``rgba16f``):
    GL leaves the values written through a mismatched one undefined."""
    if outputs is None:
        return
    for a in p.color:
        if a.location not in outputs:
            if a.load == "dont_care":
                diags.error(a.loc, f"attachment {a.resource!r} of pass {p.name!r} is at location {a.location}, but its "
                            f"fragment shader ({p.shaders['fragment'].name}) declares no output there: declare "
                            f"layout(location = {a.location}) out ... (its load is dont_care: undefined otherwise), or drop "
                            "the attachment", "unwritten-attachment")
            continue
        info = FORMATS[resources[a.resource].texture_format]
        glsl = outputs[a.location]
        have = glsl[0] if glsl[0] in "iu" else ""
        if have != info.glsl_sampler_prefix:
            want = {"u": "uint/uvec", "i": "int/ivec"}.get(info.glsl_sampler_prefix, "float/vec")
            diags.error(a.loc, f"attachment {a.resource!r} is {info.name} ({info.kind}) but the fragment output at "
                        f"location {a.location} of pass {p.name!r} is {glsl}: write a {want} output "
                        "(GL leaves a mismatched one undefined)", "output-type")


def _check_image_access(p: PlannedPass, calls: dict[str, set[str]], diags: Diagnostics) -> None:
    """An image's ``access:`` is what the plan knows of the pass: one bound ``read`` that the shader stores
    to is a write the scheduler never sees (order, barriers, lifetimes and culling all wrong), and one
    bound ``write`` that the shader loads from reads what GL leaves undefined."""
    access: dict[str, set[str]] = {}
    for b in p.images:
        access.setdefault(b.name, set()).add("load" if b.access == "image_read" else "store")
    for b in p.images:
        missing = calls.get(b.name, set()) - access[b.name]
        if not missing:  # (read_write is two bindings of one name: nothing missing)
            continue
        shader = next(iter(p.shaders.values())).name
        does = "stores to it (imageStore)" if missing == {"store"} else "reads it (imageLoad)"
        diags.error(b.loc, f"image {b.name!r} ({b.resource!r}) is bound access: {_access_word(access[b.name])} but "
                    f"{shader} {does}: bind it access: {_access_word(calls[b.name])}", "image-access")


def _access_word(kinds: set[str]) -> str:
    return "read_write" if kinds == {"load", "store"} else "read" if kinds == {"load"} else "write"


def _check_stores(p: PlannedPass, decls: dict[str, str], uses: Counter[str], diags: Diagnostics) -> None:
    """A write-only image its shaders declare but never name again is never stored to: its readers would
    see undefined memory (or what an aliased texture left), as with an undeclared one. (Used only through a
    function the shader never calls is beyond this check; the reader's output shows it.)"""
    read_images = {b.name for b in p.images if b.access == "image_read"}
    for b in p.images:
        if b.access == "image_write" and b.name not in read_images and b.name in decls and uses[b.name] <= 1:
            diags.error(b.loc, f"image {b.name!r} ({b.resource!r}, write-only) is declared in the shaders of pass "
                        f"{p.name!r} but never used: nothing stores to {b.resource!r}, and its readers would see "
                        "undefined memory; store to it, or drop the binding", "unwritten-attachment")


def _check_bindings(p: PlannedPass, decls: dict[str, str], resources: dict[str, PlannedResource], diags: Diagnostics) -> None:
    """Each bound sampler/image against its declaration (types), and declarations no binding feeds. A
    misspelt binding (``u_srcc`` bound, ``u_src`` declared and unbound) is one error at the binding with the
    name it meant, not a warning for one name and an error for the other."""
    bound = {b.name for b in p.samplers + p.images} | set(p.unbound)
    unbound = [n for n in decls if n not in bound and not (p.spec.draws_scene and n.startswith(MATERIAL_SAMPLER_PREFIX))]
    meant: dict[str, str] = {}  # binding name -> the unbound declaration it misspells
    for b in p.samplers + p.images:
        if b.name not in decls:
            close = difflib.get_close_matches(b.name, [n for n in unbound if n not in meant.values()], n=1, cutoff=0.6)
            if close:
                meant[b.name] = close[0]
    for b in p.samplers + p.images:
        if b.name in meant:
            kind = "image" if b in p.images else "sampler"
            diags.error(b.loc, f"{kind} {b.name!r} is not declared in the shaders of pass {p.name!r} (did you mean "
                        f"{meant[b.name]!r}? it is declared {decls[meant[b.name]]} and bound to nothing)", "unbound-sampler")
    _check_sampler_types(p, decls, resources, meant, diags)
    _check_image_declarations(p, decls, meant, diags)
    for name in unbound:
        if name in meant.values():
            continue
        t = decls[name]
        kind = "image" if "image" in t else "sampler"
        diags.error(p.loc, f"{kind} {name!r} ({t}) in the shaders of pass {p.name!r} is not bound to any resource",
                    "unbound-sampler")


def _check_sampler_types(p: PlannedPass, decls: dict[str, str], resources: dict[str, PlannedResource],
                         meant: dict[str, str], diags: Diagnostics) -> None:
    for b in p.samplers:
        t = decls.get(b.name)
        if t is None:
            if b.name not in meant:
                diags.warn(b.loc, f"sampler {b.name!r} is not declared in the shaders of pass {p.name!r}", "unused-binding")
            continue
        info = FORMATS[resources[b.resource].texture_format]
        prefix = t[0] if t[0] in "iu" else ""
        if prefix != info.glsl_sampler_prefix:
            want = f"{info.glsl_sampler_prefix}sampler2D"
            diags.error(b.loc, f"{b.resource!r} is {info.name} ({info.kind}) but {b.name!r} is declared {t}; use {want}",
                        "sampler-type")


def _check_image_declarations(p: PlannedPass, decls: dict[str, str], meant: dict[str, str], diags: Diagnostics) -> None:
    read_images = {b.name for b in p.images if b.access == "image_read"}
    for b in p.images:
        if b.name in decls or b.name in meant:
            continue
        if b.access == "image_write" and b.name not in read_images:
            diags.error(b.loc, f"image {b.name!r} ({b.resource!r}, write-only) is not declared in the shaders of pass "
                        f"{p.name!r}: nothing would write {b.resource!r}, and its readers would see undefined memory",
                        "unwritten-attachment")
        elif b.access == "image_read":
            diags.warn(b.loc, f"image {b.name!r} is not declared in the shaders of pass {p.name!r}", "unused-binding")
