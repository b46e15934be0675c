"""Before the phases: the values of a pipeline's tunable params (``tune: true``) this device runs fastest,
from its profile (``rgraph tune``; :mod:`rgraph.core.device_profile`), unless ``--set`` gives one.

The choice becomes an override ahead of the user's, so everything after it (``when:``, defines, culling)
sees an ordinary param value; each choice keeps its reason for ``plan``.
"""

from __future__ import annotations

from collections.abc import Sequence

from ..core.device_profile import DeviceProfile, TunedChoice
from ..lang.loader import LoadedPipeline
from ..lang.params import parse_set

__all__ = ["tuned_choices", "choice_overrides", "pipeline_key"]


def pipeline_key(lp: LoadedPipeline) -> str:
    """The name a profile files a pipeline's measurements under (its plan's name)."""
    return lp.model.name or lp.path.stem


def _set_names(overrides: Sequence[str]) -> set[str]:
    out = set()
    for text in overrides:
        try:
            out.add(parse_set(text)[0])
        except ValueError:
            continue  # reported where the overrides are resolved
    return out


def tuned_choices(lp: LoadedPipeline, overrides: Sequence[str], profile: DeviceProfile | None) -> list[TunedChoice]:
    """Each tunable param's value and why: set by the user, the profile's fastest, or the declared default."""
    given = _set_names(overrides)
    out = []
    for name, p in lp.model.params.items():
        if not p.tune:
            continue
        if name in given:
            out.append(TunedChoice(name, None, "given by --set"))
            continue
        m = profile.measurement(pipeline_key(lp), name) if profile is not None else None
        allowed = [str(v).lower() for v in (p.choices or ["true", "false"])]
        if m is not None and m.fastest() in allowed:
            out.append(TunedChoice(name, m.fastest(), m.describe(), from_profile=True))
        elif profile is None:
            out.append(TunedChoice(name, p.default, f"the default: no profile for this device (`rgraph tune "
                                                    f"{pipeline_key(lp)}` measures one)"))
        else:
            out.append(TunedChoice(name, p.default, "the default: this device's profile has no measurement of it"))
    return out


def choice_overrides(choices: Sequence[TunedChoice]) -> list[str]:
    """The profile's choices as ``--set`` text, to go before the user's own."""
    return [f"{c.param}={c.value}" for c in choices if c.from_profile]
