"""Valid pipelines: order, culling (with reasons), barriers, lifetimes and aliasing are what they must be."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from conftest import ROOT, run_cli

from rgraph import PipelineError, compile_plan, load_pipeline
from rgraph.compiler.memory import max_matching as _max_matching
from rgraph.scene.data import Features
from rgraph.scene.load import load_scene


def features(**kw) -> Features:
    base = dict(materials=frozenset({"lambert"}), lights=1, point_lights=1, directional_lights=0, objects=2,
                occluders=2, reflective=0, textured=0, emissive=0)
    base.update(kw)
    return Features(**base)  # type: ignore[arg-type]


def test_chain_order_barriers_aliasing() -> None:
    plan = compile_plan(load_pipeline("tests/pipelines/chain.yaml"), size=(640, 360))
    assert [p.name for p in plan.passes] == ["generate", "copy", "blur", "blur2", "show"]
    assert {c.name: c.reason for c in plan.culled} == {"dead": "contributes to no requested output"}
    assert {p.name: p.barriers for p in plan.passes} == {
        "generate": [], "copy": ["shader_image_access"], "blur": ["texture_fetch"], "blur2": [], "show": [],
    }
    assert plan.pass_named("generate").groups == (40, 45, 1)  # 640/16, 360/8
    r = plan.resources
    assert [(r[n].first, r[n].last) for n in "abcd"] == [(0, 1), (1, 2), (2, 3), (3, 4)]
    assert r["out"].output and r["out"].last == len(plan.passes)
    # a and c share a texture, b and d share another
    assert r["a"].slot == r["c"].slot != r["b"].slot == r["d"].slot
    naive, aliased = plan.attachment_memory
    per = 640 * 360 * 8
    assert naive == 4 * per + 640 * 360 * 4 and aliased == 2 * per + 640 * 360 * 4
    assert "scratch" in plan.unallocated
    # what an executor without culling would have allocated: every declared attachment
    declared = sum(plan_r.nbytes for plan_r in r.values() if plan_r.kind == "texture" and plan_r.generator is None)
    assert plan.attachment_peak == (2 * per, 1)  # a and b, both live during "copy": the floor for aliasing
    assert declared == naive and plan.declared_attachment_bytes == naive + 640 * 360 * 4  # + scratch (rgba8)


def test_requesting_an_aov_keeps_its_pass() -> None:
    plan = compile_plan(load_pipeline("tests/pipelines/chain.yaml"), size=(64, 64), aovs=["scratch"])
    assert "dead" in [p.name for p in plan.passes] and not plan.culled


def test_set_override_culls_by_param() -> None:
    with pytest.raises(PipelineError) as e:
        compile_plan(load_pipeline("tests/pipelines/chain.yaml"), overrides=["blur.enabled=false"])
    d = e.value.diagnostics[0]
    assert d.rule == "missing-producer" and (d.loc.line, d.loc.col) == (16, 23)
    assert "blur2: when `blur.enabled` is false (blur.enabled = False)" in d.message


def test_extends_merges_and_deletes() -> None:
    lp = load_pipeline("tests/pipelines/child.yaml")
    assert "dead" not in lp.model.passes and "scratch" not in lp.model.outputs.aovs
    assert lp.model.params["blur.enabled"].default is False
    plan = compile_plan(lp, size=(32, 32))
    assert [p.name for p in plan.passes] == ["generate", "copy", "blur", "show"]
    assert [c.name for c in plan.culled] == ["blur2"]
    # locations still point into the file each value came from
    assert lp.loc("passes", "copy", "compute").file.endswith("chain.yaml")
    assert lp.loc("passes", "show", "samplers", "u_src").file.endswith("child.yaml")


def test_scene_culling_unbinds_optional_inputs_and_promotes_loads() -> None:
    lp = load_pipeline("tests/pipelines/optional.yaml")
    matte = compile_plan(lp, features=features(reflective=0), size=(32, 32))
    assert [p.name for p in matte.passes] == ["base", "combine", "tint"]
    assert {c.name: c.reason for c in matte.culled} == {
        "effect": "when `scene.reflective > 0` is false (scene.reflective = 0)",
        "overlay": "when `scene.reflective > 0` is false (scene.reflective = 0)",
    }
    combine = matte.pass_named("combine")
    assert combine.unbound == ["u_b"] and "HAS_U_B" not in combine.defines and combine.defines["HAS_U_A"] == 1
    assert "effect" in matte.unallocated and "effect" not in matte.resources
    shiny = compile_plan(lp, features=features(reflective=1), size=(32, 32))
    assert [p.name for p in shiny.passes] == ["base", "effect", "combine", "overlay", "tint"]
    assert shiny.pass_named("combine").defines["HAS_U_B"] == 1
    # overlay loads 'out' that combine wrote: no promotion; in the matte plan tint loads after combine too
    assert not any(a.promoted for p in shiny.passes for a in p.color)


def test_load_promoted_to_clear_when_earlier_writer_is_culled(tmp_path) -> None:
    """``second`` loads ``out``, whose only earlier writer ``first`` is culled (its ``when`` is false for this
    scene): the load is promoted to a clear, marked as promoted. Both passes draw a sampler-free fill, so the
    plan compiles: the test used composition.frag, whose unbound samplers failed the compile every time, and
    an except clause returned before the promotion was ever looked at."""
    (tmp_path / "fill.frag").write_text((ROOT / "tests" / "pipelines" / "shaders" / "fill.frag").read_text())
    src = (tmp_path / "p.yaml")
    src.write_text(
        "version: 1\n"
        "resources: {out: {type: texture, format: rgba8}}\n"
        "passes:\n"
        "  first: {kind: fullscreen, when: scene.objects > 100, fragment: fill.frag, color: [{target: out}]}\n"
        "  second: {kind: fullscreen, fragment: fill.frag, color: [{target: out, load: load}]}\n"
        "outputs: {color: out}\n"
    )
    lp = load_pipeline(src)
    plan = compile_plan(lp, features=features(objects=3), size=(8, 8))
    assert [c.name for c in plan.culled] == ["first"] and [p.name for p in plan.passes] == ["second"]
    second = plan.pass_named("second")
    assert second.color[0].load == "clear" and second.color[0].promoted
    # with the writer kept (enough objects) the load stays a load
    kept = compile_plan(lp, features=features(objects=101), size=(8, 8)).pass_named("second")
    assert kept.color[0].load == "load" and not kept.color[0].promoted


def test_plan_cli_formats() -> None:
    res = run_cli("plan", "tests/pipelines/chain.yaml", "--size", "640x360", "--format", "json")
    assert res.exit_code == 0, res.stderr
    data = json.loads(res.stdout)
    assert [p["name"] for p in data["passes"]] == ["generate", "copy", "blur", "blur2", "show"]
    assert data["memory"]["attachments_naive_bytes"] > data["memory"]["attachments_aliased_bytes"]
    dot = run_cli("plan", "tests/pipelines/chain.yaml", "--format", "dot").stdout
    assert dot.startswith("digraph rgraph {") and '"pass:dead" [shape=box, style=dashed' in dot
    text = run_cli("plan", "tests/pipelines/chain.yaml").stdout
    assert "dead: contributes to no requested output" in text and "aliasing (one texture serves several resources):" in text


def test_dot_renders_with_graphviz(tmp_path) -> None:
    import shutil
    import subprocess

    if shutil.which("dot") is None:
        pytest.skip("graphviz not installed")
    dot = run_cli("plan", "tests/pipelines/chain.yaml", "--format", "dot").stdout
    out = subprocess.run(["dot", "-Tsvg"], input=dot, capture_output=True, text=True, check=True)
    assert "<svg" in out.stdout


@pytest.mark.parametrize("args, message", [
    (["--size", "100000x100000"], "--size:1:1: error: size 100000x100000 is outside 1..16384 per side [bad-size]"),
    (["--size", "0x10"], "--size:1:1: error: size 0x10 is outside 1..16384 per side [bad-size]"),
    (["--size", "big"], "--size:1:1: error: expected WIDTHxHEIGHT (e.g. 1280x720), got 'big' [bad-size]"),
    (["--aov", "nope"], "--aov:1:1: error: pipeline tests/pipelines/chain.yaml has no AOV 'nope'; it has: scratch [unknown-aov]"),
    (["--set", "blur.enabld=1"], "--set:1:1: error: the pipeline tests/pipelines/chain.yaml has no param 'blur.enabld' (did you mean 'blur.enabled'?) [bad-set]"),
    (["--set", "noequals"], "--set:1:1: error: --set 'noequals': expected name=value [bad-set]"),
    (["--set", "blur.enabled=maybe"], "--set:1:1: error: blur.enabled must be a boolean, got 'maybe' (declared at tests/pipelines/chain.yaml:4:3) [bad-set]"),
])
def test_plan_usage_errors(args, message) -> None:
    res = run_cli("plan", "tests/pipelines/chain.yaml", *args)
    assert res.exit_code == 2
    assert res.stderr.strip() == message


def test_schema_is_json_schema() -> None:
    for kind in ("pipeline", "scene"):
        data = json.loads(run_cli("schema", kind).stdout)
        assert data["$schema"].startswith("https://json-schema.org/")
        assert "properties" in data
    pipe = json.loads(run_cli("schema", "pipeline").stdout)
    assert {"params", "resources", "passes", "outputs"} <= set(pipe["properties"])


def test_conditional_sampler_unbinds_and_drops_the_target() -> None:
    from rgraph.renderer import prepare

    matte = prepare("deferred", "default", (64, 36)).plan
    comp = matte.pass_named("composition")
    assert "u_emissive" in comp.unbound and "HAS_U_EMISSIVE" not in comp.defines
    assert "gbuf_emissive" in matte.unallocated and "gbuf_emissive" not in {a.resource for a in matte.pass_named("gbuffer_lambert").color}
    glowing = prepare("deferred", "default", (64, 36), aovs=["emissive"]).plan  # read back: kept
    assert "gbuf_emissive" in {a.resource for a in glowing.pass_named("gbuffer_lambert").color}


def test_in_place_aliasing_only_for_local_reads_of_a_last_reader() -> None:
    plan = compile_plan(load_pipeline("tests/pipelines/in_place.yaml"), size=(64, 32), aovs=["kept"])
    r = plan.resources
    assert r["src"].last == r["out"].first == 1
    assert r["out"].slot == r["src"].slot  # shade reads src at its own pixel, last, and writes out unloaded
    assert r["other"].last == r["kept"].first == 2
    assert r["kept"].slot != r["other"].slot  # keep clears its target first: other would be gone before the read
    naive, aliased = plan.attachment_memory
    assert naive - aliased == 64 * 32 * 8  # out's rgba16f texture, no more
    half, eighth = 64 * 32 * 8, 64 * 32 * 4
    # during shade: src, out and other, counted together (the peak ignores in-place reuse)
    assert plan.attachment_peak == (2 * half + eighth, 1)
    # the floor is keep's: out, other and kept (other cannot host kept: keep clears it first)
    assert plan.attachment_floor == (half + 2 * eighth, 2) and aliased == half + 2 * eighth
    text = run_cli("plan", "tests/pipelines/in_place.yaml", "--size", "64x32", "--aov", "kept").stdout
    assert "floor: 32.00 KiB (during keep, after in-place reuse): no allocator, even one aliasing bytes across " \
           "formats, saves more than 33.3% on this graph" in text


def test_in_place_aliasing_needs_a_local_read(tmp_path) -> None:
    text = (ROOT / "tests" / "pipelines" / "in_place.yaml").read_text()
    f = ROOT / "tests" / "pipelines" / ".not_local.yaml"
    f.write_text(text.replace("u_src: {texture: src, local: true}", "u_src: {texture: src}"))
    try:
        plan = compile_plan(load_pipeline(str(f.relative_to(ROOT))), size=(64, 32))
    finally:
        f.unlink()
    assert plan.resources["out"].slot != plan.resources["src"].slot


@pytest.mark.parametrize("pipeline", sorted(p.stem for p in (ROOT / "pipelines").glob("*.yaml")))
@pytest.mark.parametrize("scene", ["default", "mirror", "cornell"])
def test_aliasing_never_beats_the_floor(pipeline: str, scene: str) -> None:
    """A slot plan below the allocator-independent floor would share memory two live resources need."""
    plan = compile_plan(load_pipeline(pipeline), features=load_scene(scene).features(), size=(320, 180))
    naive, aliased = plan.attachment_memory
    floor, peak = plan.attachment_floor[0], plan.attachment_peak[0]
    assert floor <= aliased <= naive and floor <= peak <= naive


def test_the_floor_pairs_outputs_with_hosts_as_well_as_can_be() -> None:
    # first-come pairing would give x to a and leave b without a host
    assert _max_matching({"a": ["x", "y"], "b": ["x"]}) == {"a": "y", "b": "x"}
    assert _max_matching({"a": ["x"], "b": ["x"]}) in ({"a": "x"}, {"b": "x"})
    assert _max_matching({"a": []}) == {}


@pytest.mark.parametrize("pipeline, param", [("ssao", "ssao.enabled"), ("ssao_compute", "ssao.enabled"),
                                             ("full", "ssao.enabled"), ("dssao", "dssao.enabled")])
def test_a_when_false_by_its_param_is_culled_without_a_scene(pipeline: str, param: str) -> None:
    """``ssao.enabled and scene.occluders > 0`` with ssao.enabled=false is false without reading the scene;
    showing the reason read ``scene.occluders`` too, which has no value without a scene: an internal error
    in ``plan`` and ``lint``."""
    plan = compile_plan(load_pipeline(pipeline), overrides=[f"{param}=false"])
    reasons = {c.name: c.reason for c in plan.culled}
    name = param.split(".")[0]
    assert f"is false ({param} = False" in reasons[name] and "scene." not in reasons[name].split("is false")[1], reasons
    res = run_cli("plan", pipeline, "--set", f"{param}=false")
    assert res.exit_code == 0 and "internal error" not in res.stderr, res.stderr


def _schemas() -> tuple[Any, dict[str, Any], dict[str, Any]]:
    jsonschema = pytest.importorskip("jsonschema")
    return (jsonschema, json.loads(run_cli("schema", "pipeline").stdout), json.loads(run_cli("schema", "scene").stdout))


def test_every_builtin_and_example_file_is_valid_against_the_schema_editors_get() -> None:
    """The schema is for editors, which see each file alone: an extending file's partial passes, a
    fragment without outputs, the shorthands (``draw: scene``, a sampler as a name, ``buffers: {Frame:
    frame}``, ``shadow: true``) and a ``null`` that deletes must not be marked (33 of 35 pipeline files
    and sky_spheres were, before)."""
    from rgraph.lang.yaml_tree import load_yaml

    jsonschema, pipeline, scene = _schemas()
    root = Path(__file__).resolve().parents[1]
    files = [*root.glob("pipelines/**/*.yaml"), *root.glob("examples/**/*.yaml"), *root.glob("scenes/*.yaml"),
             *root.glob("benchmarks/scenes/*.yaml")]
    checked = 0
    for f in files:
        data = load_yaml(f)
        if not isinstance(data, dict) or "jobs" in data or "cameras" in data:  # a batch manifest
            continue
        schema = scene if {"objects", "lights", "camera"} & set(data) else pipeline
        errors = [e.message for e in jsonschema.Draft202012Validator(schema).iter_errors(data)]
        assert not errors, (str(f), errors[:1])
        checked += 1
    assert checked >= 40


@pytest.mark.parametrize("mistake", [
    {"passes": {"p": {"kind": "raster", "vertex": "a.vert", "colour": [{"target": "hdr"}]}}},  # unknown key
    {"passes": {"p": {"kind": "raster", "vertex": "a.vert", "cull": "sideways"}}},  # not a choice
    {"passes": {"p": {"kind": "raster", "vertex": "a.vert", "compute": "a.comp"}}},  # another kind's key
    {"resources": {"t": {"type": "texture", "format": "rgba16f", "dimension": "cube_arrays"}}},
    {"passes": {"p": {"kind": "compute", "compute": "a.comp", "samplers": {"u": 3}}}},  # a sampler is a name or a mapping
])
def test_the_schema_still_marks_unknown_keys_and_wrong_values(mistake: dict[str, Any]) -> None:
    jsonschema, pipeline, _ = _schemas()
    assert list(jsonschema.Draft202012Validator(pipeline).iter_errors({"version": 1, **mistake}))


def test_the_scene_schema_takes_shadow_true_and_refuses_a_number() -> None:
    jsonschema, _, scene = _schemas()
    light = {"type": "directional", "direction": [0, -1, 0]}
    ok = {"lights": [{**light, "shadow": True}], "objects": []}
    bad = {"lights": [{**light, "shadow": 3}], "objects": []}
    v = jsonschema.Draft202012Validator(scene)
    assert not list(v.iter_errors(ok)) and list(v.iter_errors(bad))


_OPS_PIPELINE = """version: 1
extends: deferred
params:
  keep: {type: bool, default: false}
passes:
  gbuffer_lambert:
    depth: {target: depth, load: "${'load' if keep else 'clear'}", clear: 1.0,
            compare: "${'less_equal' if keep else 'less'}", write: true}
"""


def test_attachment_ops_may_be_expressions(tmp_path: Path) -> None:
    """A variant's load/store/compare follow its params as its sizes do; the evaluated op is checked like a
    literal one (here: loading a depth nothing wrote is the located error it always is)."""
    f = tmp_path / "ops.yaml"
    f.write_text(_OPS_PIPELINE)
    plan = compile_plan(load_pipeline(f))
    d = plan.passes[0].depth
    assert d is not None and (d.load, d.compare) == ("clear", "less")
    res = run_cli("lint", str(f), "--set", "keep=true")
    assert res.exit_code == 1
    assert f"{f}:7:21: error: pass 'gbuffer_lambert' loads depth 'depth' but no earlier pass writes it " \
           "[depth-load-unwritten]" in res.stdout + res.stderr
    f.write_text(_OPS_PIPELINE.replace("'clear'}", "'nope'}"))
    res = run_cli("lint", str(f), "--set", "keep=false")
    assert res.exit_code == 1
    assert f"{f}:7:35: error: \"${{'load' if keep else 'nope'}}\" gives 'nope': expected one of 'clear', 'load', " \
           "'dont_care' [bad-enum]" in res.stdout + res.stderr
    f.write_text(_OPS_PIPELINE.replace("\"${'load' if keep else 'clear'}\"", "7"))
    res = run_cli("lint", str(f))
    assert "error: expected one of 'clear', 'load' or 'dont_care' (or '${expr}'), got int 7 [bad-enum]" in res.stdout + res.stderr
