"""Phase 13, scene checks: warnings about a pipeline's numbers that do not fit the scene it renders.

Nothing here changes the plan: a length param out of scale with the scene, a near plane too small for the
distances the scene spans. Each needs the scene itself, so a plan compiled for features alone skips them.
"""

from __future__ import annotations

import math

from ..core.errors import Loc
from .context import Diagnostics, Evaluator
from .lint import all_strings
from .plan import PlannedPass

__all__ = ["check_length_scale", "check_depth_precision", "LENGTH_SCALE", "DEPTH_PRECISION"]


# a length param beyond these fractions of the scene's size is out of scale with it
LENGTH_SCALE = (1e-4, 1.0)


def check_length_scale(ev: Evaluator, passes: list[PlannedPass], diags: Diagnostics) -> None:
    """Lengths in scene units (``unit: length``: SSAO's radius, SSR's thickness) set for a unit-sized
    scene do nothing on a scene 1000x larger and swamp one 1000x smaller (a 0.5 radius around a 0.26
    bottle): with one scene, a warning for each that a pass that runs reads and that is out of scale with
    the scene's bounding box."""
    scene, values = ev.env.scene_data, ev.env.values
    lengths = [n for n, spec in ev.lp.model.params.items() if spec.unit == "length"]
    if scene is None or values is None or not lengths:
        return
    read = " ".join(s for p in passes for s in all_strings(ev.lp.tree.get("passes", {}).get(p.key, {})))
    size = 2.0 * float(values["scene.bounds.radius"])  # the bounding box's diagonal, as expressions read it (0: empty)
    for name in lengths:
        v = ev.env.params.get(name)
        if name not in read or isinstance(v, bool) or not isinstance(v, (int, float)) or v <= 0 or size <= 0:
            continue
        if not LENGTH_SCALE[0] * size <= v <= LENGTH_SCALE[1] * size:
            diags.warn(Loc(scene.path), f"{name} = {v:g} (a length, in scene units) is {v / size:.3g}x the size of this "
                       f"scene ({size:.3g} across): scale it with the scene (--set {name}=...; declared at "
                       f"{ev.lp.loc('params', name, key=True)})", "length-scale")


# float32 depth in [0, 1] resolves 2**-24 near 1, so a distance z resolves to about 2**-24 * z**2 / near:
# beyond this fraction of z at the scene's far side, positions, lighting and shadows rebuilt from depth wander
DEPTH_PRECISION = 1e-3


def check_depth_precision(ev: Evaluator, diags: Diagnostics) -> None:
    """A camera whose near plane is tiny for the distances its scene spans: far/near is within the limit
    (1e8), but depth is hyperbolic, so near 1e-6 with geometry at 4 units resolves steps of a unit there
    (Z off by up to 3, a false highlight, a flipped shadow). With one scene, a warning saying which near
    would do."""
    scene, values = ev.env.scene_data, ev.env.values
    if scene is None or values is None or not scene.objects:
        return
    cam = scene.camera
    reach = math.dist(values["scene.bounds.center"], cam.position) + float(values["scene.bounds.radius"])
    z = min(reach, cam.far)
    step = 2.0 ** -24 * z * z / cam.near
    if step > DEPTH_PRECISION * z:
        diags.warn(Loc(scene.path), f"camera near = {cam.near:g} with geometry out to {z:.3g}: depth steps there are "
                   f"{step:.3g} ({step / z:.2%} of the distance), so positions, lighting and shadows read from depth "
                   f"wander; near = {2.0 ** -24 * z / DEPTH_PRECISION:.3g} or more keeps them within "
                   f"{DEPTH_PRECISION:.1%}", "depth-precision")
