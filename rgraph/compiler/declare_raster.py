"""Phase 1, declare (passes) — what only raster passes have: the camera they render from, the viewport
they draw into, and the uniforms set before each object's draw.

A ``camera: {light: ...}`` names a light of the scene (by name or index, with a cube ``face`` for a point
light), or ``camera: {shadow: i}`` the scene's i-th shadow map; either is resolved here against the
scene's values so the executor only looks up matrices.
Per-draw uniforms are evaluated here, once per object, from ``object.<property>`` (the object's own
properties, then its material and transform, then the pass's ``draw.defaults``): a frame only sets them.
Without a scene (``rgraph lint``) nothing is resolved, but every name is checked.
"""

from __future__ import annotations

from collections import ChainMap
from collections.abc import Mapping, Sequence
from typing import Any

from ..core.errors import Loc, PipelineError, RGraphError
from ..core.gpu_scene import drawn_by
from ..lang.expr import KnownNames, expressions_in, interpolation, is_interpolated, suggest
from ..scene.data import SceneData
from ..scene.values import OBJECT_PREFIX, object_values
from .context import Evaluator
from .plan import Attachment, CameraRef, PlannedResource

__all__ = ["pass_camera", "pass_viewport", "draw_uniforms"]

_CUBE_FACES = 6


def pass_camera(ev: Evaluator, P: tuple[str, str], p: Any) -> CameraRef | None:
    """The light view a raster pass renders from, resolved against the scene (light -1 without one)."""
    cam = p.camera
    if cam is None:
        return None
    if cam.shadow is not None:
        return _shadow_view(ev, P, cam)
    which = ev.value(cam.light, *P, "camera", "light", scene=True)
    face = ev.value(cam.face if cam.face is not None else 0, *P, "camera", "face", scene=True)
    if which is None or face is None:
        return None
    if isinstance(face, bool) or not isinstance(face, int) or not 0 <= face < _CUBE_FACES:
        ev.diags.error(ev.loc(*P, "camera", "face"), f"face must be an integer in 0..5, got {face!r}", "bad-value")
        return None
    scene = ev.env.scene_data
    if scene is None:  # no scene: checked when one is given
        return CameraRef(-1, face, f"light {which!r}")
    index = _light_index(ev, P, which, scene)
    if index is None:
        return None
    li = scene.lights[index]
    cascades = li.shadow.cascades if li.shadow is not None else 1
    if li.kind == "directional" and face >= cascades:
        ev.diags.error(ev.loc(*P, "camera", "face"), f"light {li.name!r} is directional with {cascades} cascade(s): "
                                                     f"face (its cascade) must be below {cascades}, not {face}", "bad-value")
        return None
    return CameraRef(index, face, f"light {li.name!r}" + ("" if li.kind == "directional" else f" face {face}"))


def _shadow_view(ev: Evaluator, P: tuple[str, str], cam: Any) -> CameraRef | None:
    """``shadow: i``: the scene's i-th shadow map (lights with ``shadow:`` in order, a point light's six
    faces in order) — so ``repeat: {count: "${scene.shadow_views}"}`` renders every one."""
    loc = ev.loc(*P, "camera", "shadow")
    if cam.face is not None:
        ev.diags.error(ev.loc(*P, "camera", "face"), "'face' goes with 'light'; a shadow view knows its face",
                       "bad-value")
        return None
    i = ev.value(cam.shadow, *P, "camera", "shadow", scene=True)
    if i is None:
        return None
    if isinstance(i, bool) or not isinstance(i, int):
        ev.diags.error(loc, f"shadow must be an integer, the index of a shadow view, got {i!r}", "bad-value")
        return None
    scene = ev.env.scene_data
    if scene is None:
        return CameraRef(-1, 0, f"shadow view {i}")
    views = scene.shadow_views()
    if not 0 <= i < len(views):
        ev.diags.error(loc, f"shadow view {i}: the scene's lights cast {len(views)} shadow map(s)", "camera-light")
        return None
    light, face = views[i]
    li = scene.lights[light]
    return CameraRef(light, face, f"shadow view {i} (light {li.name!r}" + (f" face {face})" if li.kind == "point" else ")"))


def _light_index(ev: Evaluator, P: tuple[str, str], which: Any, scene: SceneData) -> int | None:
    loc = ev.loc(*P, "camera", "light")
    names = [li.name for li in scene.lights]
    if isinstance(which, str):
        if which not in names:
            ev.diags.error(loc, f"the scene has no light named {which!r}{suggest(which, names)} "
                                f"(its lights: {', '.join(names) or 'none'})", "camera-light")
            return None
        return names.index(which)
    if isinstance(which, bool) or not isinstance(which, int) or not 0 <= which < len(names):
        ev.diags.error(loc, f"light {which!r}: the scene has {len(names)} light(s); give a name or an index",
                       "camera-light")
        return None
    return which


def pass_viewport(ev: Evaluator, P: tuple[str, str], p: Any, attached: list[Attachment],
                  resources: dict[str, PlannedResource]) -> tuple[int, int, int, int] | None:
    """``[x, y, w, h]`` inside the pass's targets (row 0 at the bottom, as OpenGL counts), or None."""
    if p.viewport is None:
        return None
    vals = [ev.value(v, *P, "viewport", i, scene=True) for i, v in enumerate(p.viewport)]
    if None in vals:
        return None
    loc = ev.loc(*P, "viewport")
    if not all(isinstance(v, int) and not isinstance(v, bool) for v in vals):
        ev.diags.error(loc, f"viewport must be 4 integers [x, y, width, height], got {vals}", "bad-viewport")
        return None
    x, y, w, h = vals
    if not attached or any(a.resource not in resources for a in attached):
        return None  # a target that failed to resolve is reported already: not once more per pass that draws into it
    tw, th = resources[attached[0].resource].texture_size
    if x < 0 or y < 0 or w < 1 or h < 1 or x + w > tw or y + h > th:
        ev.diags.error(loc, f"viewport [{x}, {y}, {w}, {h}] is not inside the {tw}x{th} target", "bad-viewport")
        return None
    return x, y, w, h


def draw_uniforms(ev: Evaluator, P: tuple[str, str], p: Any) -> dict[str, tuple[Any, ...]]:
    """Per-draw uniform -> its value for each scene object (empty tuples without a scene)."""
    draw = p.draw
    known = KnownNames(ev.env.known | frozenset(f"{OBJECT_PREFIX}{k}" for k in draw.defaults), (OBJECT_PREFIX,))
    defaults = {f"{OBJECT_PREFIX}{k}": ev.value(v, *P, "draw", "defaults", k, scene=True) for k, v in draw.defaults.items()}
    envs: list[Mapping[str, Any]] = []  # per object, made once for all the pass's uniforms
    out: dict[str, tuple[Any, ...]] = {}
    for name, raw in draw.uniforms.items():
        loc = ev.loc(*P, "draw", "uniforms", name)
        try:
            if is_interpolated(raw):
                for e in expressions_in(raw, loc):
                    e.check_names(known)
            out[name] = _per_object(ev, loc, raw, defaults, envs, draw.materials, draw.tags)
        except RGraphError as exc:
            ev.diags.absorb(exc)
    return out


def _per_object(ev: Evaluator, loc: Loc, raw: Any, defaults: dict[str, Any], envs: list[Mapping[str, Any]],
                materials: Sequence[str] | None, tags: Sequence[str] | None) -> tuple[Any, ...]:
    """The uniform's value for each scene object the draw selects (None for the others: never drawn, never
    read, and a property only they lack is no error)."""
    scene = ev.env.scene_data
    if scene is None:
        return ()
    if not is_interpolated(raw):
        return tuple(raw for _ in scene.objects)
    if not envs:
        base = {**ev.env.assumed, **defaults}  # copied once; each object's values in front of it
        envs += [ChainMap(object_values(scene, oi), base) for oi in range(len(scene.objects))]
    fn = interpolation(raw, loc)
    drawn = set(drawn_by(scene, materials, tags))
    values: list[Any] = []
    for oi, (o, env) in enumerate(zip(scene.objects, envs)):
        if oi not in drawn:
            values.append(None)
            continue
        for e in expressions_in(raw, loc):
            missing = [n for n, _ in e.names if n.startswith(OBJECT_PREFIX) and n not in env]
            if missing:
                raise PipelineError.at(loc, f"object {o.name!r} has no property {missing[0][len(OBJECT_PREFIX):]!r}: "
                                            "give it 'properties:' in the scene, or this pass 'draw: {defaults: ...}'",
                                       "object-property")
        values.append(fn(env))
    return tuple(values)
