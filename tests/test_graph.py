"""Graph tests with no pipeline file: small graphs built in Python, compiled, and their order, culling,
barriers, lifetimes and aliasing asserted (as Filament's framegraph tests do)."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import pytest

from rgraph import PipelineError, compile_plan, load_pipeline
from rgraph.compiler.plan import Plan
from rgraph.scene.data import Features

SHADERS = Path(__file__).parent / "pipelines"  # blit.frag (samples u_src), fill.frag, write_image.comp, copy_image.comp


class Graph:
    """A pipeline under construction: resources and passes in declaration order."""

    def __init__(self) -> None:
        self.resources: dict[str, Any] = {}
        self.passes: dict[str, Any] = {}
        self.params: dict[str, Any] = {}

    def texture(self, *names: str, format: str = "rgba16f", **kw: Any) -> Graph:
        for n in names:
            self.resources[n] = {"type": "texture", "format": format, **kw}
        return self

    def fill(self, name: str, target: str, **kw: Any) -> Graph:
        self.passes[name] = {"kind": "fullscreen", "fragment": "fill.frag", "color": [{"target": target}], **kw}
        return self

    def blit(self, name: str, src: str, target: str, **kw: Any) -> Graph:
        self.passes[name] = {"kind": "fullscreen", "fragment": "blit.frag", "samplers": {"u_src": src},
                             "color": [{"target": target, "load": kw.pop("load", "dont_care")}], **kw}
        return self

    def store(self, name: str, target: str) -> Graph:
        self.passes[name] = {"kind": "compute", "compute": "write_image.comp",
                             "images": {"u_out": {"image": target, "access": "write"}}, "dispatch": {"over": target}}
        return self

    def copy(self, name: str, src: str, target: str) -> Graph:
        self.passes[name] = {"kind": "compute", "compute": "copy_image.comp", "dispatch": {"over": target},
                             "images": {"u_in": {"image": src, "access": "read"}, "u_out": {"image": target, "access": "write"}}}
        return self

    def compile(self, output: str, *, aovs: dict[str, str] | None = None, features: Features | None = None,
                request: list[str] | None = None, size: tuple[int, int] = (64, 32)) -> Plan:
        data = {"version": 1, "params": self.params, "resources": self.resources, "passes": self.passes,
                "outputs": {"color": output, "aovs": {k: {"texture": v} for k, v in (aovs or {}).items()}}}
        return compile_plan(load_pipeline(data, base_dir=SHADERS / "shaders"), size=size, features=features,
                            aovs=request or [])


def order(plan: Plan) -> list[str]:
    return [p.name for p in plan.passes]


def test_order_follows_reads_not_declarations() -> None:
    plan = Graph().texture("a", "b", "out").blit("show", "b", "out").blit("mid", "a", "b").fill("first", "a").compile("out")
    assert order(plan) == ["first", "mid", "show"]
    assert [p.index for p in plan.passes] == [0, 1, 2]


def test_independent_passes_keep_declaration_order() -> None:
    g = Graph().texture("a", "b", "out", format="rgba8").fill("pa", "a").fill("pb", "b")
    g.passes["join"] = {"kind": "fullscreen", "fragment": "two_samplers.frag", "samplers": {"u_a": "a", "u_b": "b"},
                        "color": [{"target": "out"}]}
    assert order(g.compile("out")) == ["pa", "pb", "join"]
    g.passes = {"pb": g.passes["pb"], "pa": g.passes["pa"], "join": g.passes["join"]}
    assert order(g.compile("out")) == ["pb", "pa", "join"]


def test_a_cycle_is_reported_with_its_edges() -> None:
    g = Graph().texture("a", "b", "out").blit("p", "b", "a").blit("q", "a", "b").blit("show", "a", "out")
    with pytest.raises(PipelineError) as e:
        g.compile("out")
    d = e.value.diagnostics[0]
    assert d.rule == "cycle"
    assert d.message.startswith("cycle: p -> q -> p") and "q reads 'a' written by p" in d.message


def test_passes_feeding_no_output_are_culled_and_their_targets_not_allocated() -> None:
    plan = Graph().texture("a", "junk", "out").fill("make", "a").fill("waste", "junk").blit("show", "a", "out").compile("out")
    assert order(plan) == ["make", "show"]
    assert {c.name: c.reason for c in plan.culled} == {"waste": "contributes to no requested output"}
    assert "junk" not in plan.resources and plan.unallocated["junk"] == "used only by culled passes (waste)"
    # asking for the AOV keeps the pass
    kept = Graph().texture("a", "junk", "out").fill("make", "a").fill("waste", "junk").blit("show", "a", "out")
    assert "waste" in order(kept.compile("out", aovs={"junk": "junk"}, request=["junk"]))


def test_when_culls_by_scene_features_with_the_values_that_decided() -> None:
    g = Graph().texture("a", "out").fill("make", "a").blit("show", "a", "out")
    g.passes["extra"] = {"kind": "fullscreen", "fragment": "fill.frag", "when": "scene.reflective > 0",
                         "color": [{"target": "out", "load": "load"}], "blend": "additive"}
    matte = Features(frozenset({"lambert"}), 1, 1, 0, 2, 2, 0, 0, 0)
    plan = g.compile("out", features=matte)
    assert order(plan) == ["make", "show"]
    assert plan.culled[0].reason == "when `scene.reflective > 0` is false (scene.reflective = 0)"
    shiny = dataclasses.replace(matte, reflective=1)
    assert order(g.compile("out", features=shiny)) == ["make", "show", "extra"]
    # no scene: the condition cannot be read, so the pass stays, with a note
    assert "depends on the scene" in g.compile("out").pass_named("extra").notes[0]


def test_barriers_only_after_incoherent_writes() -> None:
    plan = (Graph().texture("a", "b", "c", "out").store("gen", "a").copy("copy", "a", "b").blit("blur", "b", "c")
            .blit("show", "c", "out").compile("out"))
    assert {p.name: p.barriers for p in plan.passes} == {
        "gen": [], "copy": ["shader_image_access"], "blur": ["texture_fetch"], "show": []}
    assert plan.final_barriers == []
    # an image-stored output needs texture_update before it is read back
    direct = Graph().texture("out").store("gen", "out").compile("out")
    assert direct.final_barriers == ["texture_update"]


def test_lifetimes_and_disjoint_aliasing() -> None:
    g = Graph().texture("a", "b", "c", "d").texture("out", format="rgba8")
    g.fill("p0", "a").blit("p1", "a", "b").blit("p2", "b", "c").blit("p3", "c", "d").blit("show", "d", "out")
    plan = g.compile("out")
    r = plan.resources
    assert [(r[n].first, r[n].last) for n in "abcd"] == [(0, 1), (1, 2), (2, 3), (3, 4)]
    assert (r["out"].first, r["out"].last) == (4, 5)  # read back after the last pass
    assert r["a"].slot == r["c"].slot and r["b"].slot == r["d"].slot and r["a"].slot != r["b"].slot
    assert r["out"].slot not in (r["a"].slot, r["b"].slot)  # another format never shares
    naive, aliased = plan.attachment_memory
    assert naive - aliased == 2 * 64 * 32 * 8
    assert plan.attachment_peak == (2 * 64 * 32 * 8, 1)


def test_in_place_reuse_needs_a_local_read() -> None:
    def chain(local: bool) -> Plan:
        g = Graph().texture("a", "b").texture("out", format="rgba8")
        g.fill("p0", "a").blit("p1", "a", "b").blit("show", "b", "out")
        g.passes["p1"]["samplers"] = {"u_src": {"texture": "a", "local": local}}
        return g.compile("out")

    assert chain(True).resources["a"].slot == chain(True).resources["b"].slot
    assert chain(False).resources["a"].slot != chain(False).resources["b"].slot
    assert chain(True).attachment_floor[0] < chain(False).attachment_floor[0]


def test_a_reader_between_two_writers_sees_the_first_and_delays_the_second() -> None:
    g = Graph().texture("lit", "copy", "out")
    g.fill("light", "lit").blit("reflect", "lit", "copy")
    g.passes["add"] = {"kind": "fullscreen", "fragment": "blit.frag", "samplers": {"u_src": "copy"}, "blend": "additive",
                       "color": [{"target": "lit", "load": "load"}]}
    g.blit("show", "lit", "out")
    plan = g.compile("out")
    assert order(plan) == ["light", "reflect", "add", "show"]
    # the versions the schedule decided, recorded once in the plan: who each read sees
    seen = {name: {str(v) for v in pv.reads} for name, pv in plan.versions.items()}
    assert "lit@light" in seen["reflect"] and {"copy@reflect", "lit@light"} <= seen["add"]
    assert "lit@add" in seen["show"] and "lit@light" not in seen["show"]
    assert [str(v) for v in plan.versions["add"].writes] == ["lit@add"]


def test_output_culling_walks_back_over_versions_and_keeps_what_a_write_may_leave() -> None:
    """``show`` reads the second version of ``lit``; the first writer's version is kept too (a write keeps
    what it does not overwrite), while a pass whose version nothing needs is culled."""
    g = Graph().texture("lit", "side", "out")
    g.fill("first", "lit").fill("second", "lit").fill("unused", "side").blit("show", "lit", "out")
    plan = g.compile("out")
    assert order(plan) == ["first", "second", "show"]
    assert [c.name for c in plan.culled] == ["unused"]
    assert [str(v) for v in plan.versions["show"].reads if v.of.resource == "lit"] == ["lit@second"]
    from rgraph.compiler.explain import plan_dict, plan_dot

    assert plan_dict(plan)["passes"][2]["reads_from"]["lit"] == "second"
    assert '"res:lit" -> "pass:show" [label="from second"]' in plan_dot(plan)


def test_a_read_resolved_early_sees_what_a_later_ambiguous_reader_depends_on() -> None:
    """An in-place bloom: ``bright`` reads the lit image, two blurs (both writing ``blur``) follow it, and
    ``add`` reads ``blur`` and adds into the lit image. ``bright`` must read the lit image before ``add``
    (``add`` depends on it through either blur), though ``add``'s own read of ``blur`` is resolved after
    ``bright``'s; resolved greedily, ``bright`` took ``add``'s version and ``add`` was a read-before-write."""
    g = Graph().texture("lit", "bright_out", "blur", "out")
    g.fill("light", "lit").blit("bright", "lit", "bright_out")
    g.blit("blur_h", "bright_out", "blur").blit("blur_v", "bright_out", "blur")
    g.passes["add"] = {"kind": "fullscreen", "fragment": "blit.frag", "samplers": {"u_src": "blur"}, "blend": "additive",
                       "color": [{"target": "lit", "load": "load"}]}
    g.blit("show", "lit", "out")
    assert order(g.compile("out")) == ["light", "bright", "blur_h", "blur_v", "add", "show"]


def test_an_unrequested_aov_naming_no_resource_fails_render_as_it_fails_lint() -> None:
    """``render`` (no --aov) compiled a pipeline whose AOV names a missing texture, which lint rejects."""
    g = Graph().texture("a", "out").fill("make", "a").blit("show", "a", "out")
    with pytest.raises(PipelineError) as err:
        g.compile("out", aovs={"bloom": "bloomA"})
    (d,) = err.value.diagnostics
    assert d.rule == "unknown-resource" and "'bloomA'" in d.message
    assert [a.name for a in g.compile("out", aovs={"mid": "a"}).aovs] == []  # a valid one is only read when asked
    assert [a.name for a in g.compile("out", aovs={"mid": "a", "two": "out"}, request=["two", "mid"]).aovs] == ["two", "mid"]


@pytest.mark.parametrize("when, ok", [("bloom.threshold", False), ("bloom.name", False), ("bloom.threshold > 0", True),
                                      ("bloom.count", True)])
def test_a_when_must_be_a_condition_not_any_truthy_value(when: str, ok: bool) -> None:
    """``when: bloom.threshold`` (a float) was taken as true: a float or a string is reported, a comparison
    or a count (none: false) is a condition."""
    g = Graph().texture("a", "extra", "out").fill("make", "a").fill("glow", "extra", when=when)
    g.blit("show", "a", "out")
    g.params = {"bloom.threshold": {"type": "float", "default": 0.8}, "bloom.name": {"type": "str", "default": "x"},
                "bloom.count": {"type": "int", "default": 0}}
    if ok:
        g.compile("out")
        return
    with pytest.raises(PipelineError) as err:
        g.compile("out")
    (d,) = err.value.diagnostics
    assert d.rule == "when-type" and "not true or false" in d.message, d.text()


def test_compiling_changes_nothing_it_was_given() -> None:
    g = Graph().texture("a", "junk", "out").fill("make", "a").fill("waste", "junk").blit("show", "a", "out")
    lp = load_pipeline({"version": 1, "resources": g.resources, "passes": g.passes, "outputs": {"color": "out"}},
                       base_dir=SHADERS / "shaders")
    before = lp.model.model_dump()
    first = compile_plan(lp, size=(64, 32))
    second = compile_plan(lp, size=(32, 16))
    assert lp.model.model_dump() == before
    assert first.resources["a"].size == (64, 32) and second.resources["a"].size == (32, 16)
    assert first.pass_named("show").defines == second.pass_named("show").defines
    with pytest.raises(dataclasses.FrozenInstanceError):
        first.passes[0].name = "other"  # type: ignore[misc]


def test_a_carried_buffer_waits_for_last_frames_writes() -> None:
    """A carried buffer is still dirty when the next frame starts: its first user waits for the storage
    barrier the last writer of the frame before needs (and a buffer written only afresh each frame is
    not carried: a barrier there would only cost)."""
    def plan(carried: bool) -> Plan:
        g = Graph().texture("out").store("gen", "out")
        g.resources["state"] = {"type": "buffer", "size": 64, "carried": carried}
        g.passes["gen"]["buffers"] = {"State": {"buffer": "state", "access": "read_write" if carried else "write"}}
        return g.compile("out")

    assert plan(True).pass_named("gen").barriers == ["shader_storage"]
    assert plan(True).resources["state"].carried and not plan(True).resources["state"].persistent
    assert plan(False).pass_named("gen").barriers == []


def test_a_pass_that_only_readies_a_carried_buffer_is_kept() -> None:
    """Nothing later in the frame reads what `reset` writes: the next frame's `gen` does (writers, and so
    `gen`'s read_write, run in declaration order; a pass that only read it would see this frame's write)."""
    g = Graph().texture("out", "scratch").store("gen", "out").store("reset", "scratch")
    g.resources["state"] = {"type": "buffer", "size": 64, "carried": True}
    g.passes["gen"]["buffers"] = {"State": {"buffer": "state", "access": "read_write"}}
    g.passes["reset"]["buffers"] = {"State": {"buffer": "state", "access": "write"}}
    plan = g.compile("out")
    assert order(plan) == ["gen", "reset"]
    assert plan.pass_named("gen").barriers == ["shader_storage"]  # last frame's reset wrote it


def test_a_once_pass_may_not_read_a_carried_buffer_the_frame_writes() -> None:
    g = Graph().texture("out").texture("baked").store("gen", "out")
    g.resources["state"] = {"type": "buffer", "size": 64, "carried": True}
    g.passes["gen"]["buffers"] = {"State": {"buffer": "state", "access": "read_write"}}
    g.passes["bake"] = {"kind": "compute", "compute": "write_image.comp", "once": True, "dispatch": {"over": "baked"},
                        "buffers": {"State": {"buffer": "state", "access": "read"}},
                        "images": {"u_out": {"image": "baked", "access": "write"}}}
    g.passes["gen"]["samplers"] = {"u_baked": "baked"}
    with pytest.raises(PipelineError, match="once-reads-frame"):
        g.compile("out")
