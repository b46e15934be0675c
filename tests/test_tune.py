"""Device profiles (rgraph/core/device_profile.py, `rgraph tune`): the plan picks a tunable param's value
by the profile of this device, says why, and yields to --set; no profile, another device's or a damaged
file leaves the declared default. Fake profiles only: no timing is asserted."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import run_cli

from rgraph import Renderer
from rgraph.core.device_profile import Measurement, load_profile, store_measurement
from rgraph.gl.context import gl_context
from rgraph.gl.once_cache import device_name


@pytest.fixture()
def cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("RGRAPH_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path / "cache"


def _fake(device: str, resolve: dict[str, float], path: str = "visibility") -> None:
    store_measurement(device, "visibility", "visibility.resolve", Measurement(resolve, "2026-12-01T00:00:00", (1920, 1080), "default"))
    store_measurement(device, "visibility", "gbuffer.path",
                      Measurement({"visibility": 1.0, "raster": 2.0} if path == "visibility" else {"visibility": 2.0, "raster": 1.0},
                                  "2026-12-01T00:00:00", (1920, 1080), "default"))


def _passes(**kw: object) -> tuple[set[str], list[str]]:
    """The passes that run, and the resolve's choice first (then the other tunable params')."""
    with Renderer(size=(64, 36)) as r:
        plan = r.prepare("visibility", "default", **kw).plan  # type: ignore[arg-type]
    choices = sorted(plan.choices, key=lambda c: c.param != "visibility.resolve")
    return {p.name for p in plan.passes}, [f"{c.param}={plan.params[c.param]}: {c.reason}" for c in choices]


def test_the_profile_of_this_device_picks_the_faster_value_and_plan_says_why(cache: Path) -> None:
    _fake(device_name(gl_context()), {"compute": 0.75, "fragment": 0.03})
    names, why = _passes()
    assert "vis_resolve" in names and "vis_resolve_compute" not in names
    assert why[0] == ("visibility.resolve=fragment: faster on this device (fragment 0.030 ms vs compute 0.750 ms; "
                      "measured 2026-12-01 at 1920x1080 on default)")
    res = run_cli("plan", "visibility", "--scene", "default", "--size", "64x36")
    assert "device choice: visibility.resolve = fragment: faster on this device (fragment 0.030 ms" in res.stdout


def test_set_overrides_the_profile(cache: Path) -> None:
    _fake(device_name(gl_context()), {"compute": 0.75, "fragment": 0.03})
    names, why = _passes(set={"visibility.resolve": "compute"})
    assert "vis_resolve_compute" in names and why[0] == "visibility.resolve=compute: given by --set"


def test_the_raster_path_when_the_profile_says_it_is_faster(cache: Path) -> None:
    _fake(device_name(gl_context()), {"compute": 0.03, "fragment": 0.75}, path="raster")
    names, why = _passes()
    assert "gbuffer_lambert" in names and not any(n.startswith("vis_") for n in names), names


@pytest.mark.parametrize("damage", ["another device", "not json", "wrong format", "one value only"])
def test_no_usable_profile_leaves_the_declared_default(cache: Path, damage: str) -> None:
    if damage == "another device":
        _fake("some other GPU | 4.6", {"compute": 0.75, "fragment": 0.03})
    else:
        cache.mkdir(parents=True)
        text = {"not json": "{nope", "wrong format": json.dumps({"format": "x", "devices": {}}),
                "one value only": json.dumps({"format": "rgraph-device-profiles-1", "devices": {device_name(gl_context()): {
                    "visibility": {"visibility.resolve": {"timings": {"fragment": 0.1}, "date": "d", "size": [1, 1],
                                                          "scene": "s"}}}}})}[damage]
        (cache / "device_profiles.json").write_text(text)
    names, why = _passes()
    assert "vis_resolve_compute" in names  # the declared default
    assert why[0].startswith("visibility.resolve=compute: the default")


def test_no_profile_file_opens_no_profile_and_says_how_to_measure(cache: Path) -> None:
    names, why = _passes()
    assert "vis_resolve_compute" in names
    assert why[0] == "visibility.resolve=compute: the default: no profile for this device (`rgraph tune visibility` measures one)"


def test_rgraph_tune_files_every_value_of_every_tunable_param(cache: Path) -> None:
    res = run_cli("tune", "visibility", "default", "--size", "32x18", "--frames", "2", "--warmup", "1")
    assert res.exit_code == 0, res.stderr
    prof = load_profile(device_name(gl_context()))
    assert prof is not None
    assert set(prof.entries["visibility"]) == {"visibility.resolve", "gbuffer.path", "ssao.deinterleave"}
    assert set(prof.entries["visibility"]["visibility.resolve"].timings) == {"compute", "fragment"}
    assert set(prof.entries["visibility"]["gbuffer.path"].timings) == {"visibility", "raster"}
    again = run_cli("plan", "visibility", "--scene", "default", "--size", "32x18")
    assert again.stdout.count("device choice: ") == 3 and "faster on this device" in again.stdout


def test_a_pipeline_without_tunable_params_has_nothing_to_tune(cache: Path) -> None:
    res = run_cli("tune", "deferred", "--size", "32x18", "--frames", "1")
    assert res.exit_code == 2 and res.stderr.strip().endswith("[nothing-to-tune]"), res.stderr


def test_only_enum_and_bool_params_can_be_tuned(tmp_path: Path) -> None:
    (tmp_path / "p.yaml").write_text("extends: deferred\nparams:\n  x: {type: int, default: 1, tune: true}\n")
    res = run_cli("lint", str(tmp_path / "p.yaml"), "--no-gl")
    assert res.exit_code != 0 and "only an enum or bool param can be tuned" in res.stderr, res.stderr
