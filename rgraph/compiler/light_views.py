"""Phase 8, light views: the light cameras of the passes that run, as the ``Frame`` block lists them.

A raster pass may render from a light (``camera: {light: ...}``): a directional light's fitted view, a
cascade, or a point light's cube face. The views of the passes that survived culling are numbered here,
the scene's shadow views first in their order, so shadow view i is ``u_light_views[i]`` (the slot a
shadow atlas gives it); the ``Frame`` block holds at most :data:`MAX_LIGHT_VIEWS`.
"""

from __future__ import annotations

from dataclasses import replace

from ..core.contract import MAX_LIGHT_VIEWS
from .context import Evaluator
from .plan import PlannedPass

__all__ = ["assign_light_views"]


def assign_light_views(passes: list[PlannedPass], ev: Evaluator) -> tuple[list[PlannedPass], list[tuple[int, int]]]:
    """The light cameras of the passes that run, as the ``Frame`` block lists them: the scene's shadow
    views first, in their order (so shadow view i is ``u_light_views[i]``, the slot a shadow atlas gives
    it), then any other light view by light and face; each pass is told its view's index."""
    shadow_rank = {v: i for i, v in enumerate(ev.env.scene_data.shadow_views())} if ev.env.scene_data else {}
    used = {(p.camera.light, p.camera.face) for p in passes if p.camera is not None and p.camera.light >= 0}
    views = sorted(used, key=lambda v: (0, shadow_rank[v], 0) if v in shadow_rank else (1, *v))
    if len(views) > MAX_LIGHT_VIEWS:
        first = next(p for p in passes if p.camera is not None and (p.camera.light, p.camera.face) == views[MAX_LIGHT_VIEWS])
        scene = ev.env.scene_data
        why = ""
        if scene is not None and shadow_rank:  # the scene's shadowed lights are what asks for them
            lights = sorted({light for light, _ in shadow_rank})
            why = (f": the scene {scene.path} has {len(lights)} shadow-casting light(s) ({len(shadow_rank)} shadow views; "
                   "a point light takes 6): cast shadows from fewer lights (shadow: false), or use fewer cascades")
        light_at = scene.lights[views[MAX_LIGHT_VIEWS][0]].where if scene is not None and why else None
        at_light = f" (this light's are the first past it, for pass {first.name})" if light_at is not None else ""
        ev.diags.error(light_at or first.loc, f"the passes render from {len(views)} light views; the Frame block holds "
                                              f"{MAX_LIGHT_VIEWS}{why}{at_light}", "light-views")  # the light is the mistake
        return passes, []
    index = {v: i for i, v in enumerate(views)}
    out = [replace(p, camera=replace(p.camera, view=index[(p.camera.light, p.camera.face)]))
           if p.camera is not None and p.camera.light >= 0 else p for p in passes]
    return out, views
