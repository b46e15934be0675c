#!/usr/bin/env bash
# What users install: build the wheel, install it with no extras in a fresh venv outside the checkout,
# and from an empty folder plan and render every built-in pipeline x scene, lint, print a schema, run the
# Python API, copy the docs' examples out and run them, check that a command needing a missing extra says so
# in one line, and run every command the docs show. No traceback anywhere.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

python -m build --wheel --outdir "$work/dist" "$repo" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
python3 -m venv "$work/venv"
"$work/venv/bin/python" -m pip install -q --upgrade pip
"$work/venv/bin/python" -m pip install -q "$work"/dist/rgraph_gl-*.whl
mkdir "$work/run" && cd "$work/run"
rg="$work/venv/bin/rgraph"
py="$work/venv/bin/python"
errors="$work/stderr.txt"
: >"$errors"

pipelines=$("$py" -c "from rgraph.lang.builtins import BUILTIN_PIPELINES as d; print(' '.join(sorted(p.stem for p in d.glob('*.yaml'))))")
scenes=$("$py" -c "from rgraph.lang.builtins import BUILTIN_SCENES as d; print(' '.join(sorted(p.stem for p in d.glob('*.yaml'))))")
n=0
for p in $pipelines; do
  "$rg" plan "$p" >/dev/null 2>>"$errors"
  "$rg" lint "$("$py" -c "from rgraph.lang.builtins import BUILTIN_PIPELINES as d; print(d / '$p.yaml')")" >/dev/null 2>>"$errors"
  for s in $scenes; do
    "$rg" render "$p" "$s" -o "$p-$s.exr" --size 32x18 -q 2>>"$errors"
    n=$((n + 1))
  done
done
# an installed built-in is named as one, never by its site-packages path (plans, errors, EXR metadata)
head=$("$rg" plan deferred --scene default | head -n 1)
case "$head" in *"builtin:pipelines/deferred.yaml"*) ;; *) echo "plan header names no builtin: path: $head"; exit 1;; esac
case "$head" in *site-packages*) echo "plan header shows a site-packages path: $head"; exit 1;; esac
"$rg" schema scene >/dev/null 2>>"$errors"
"$rg" compare "full-default.exr" "full-default.exr" >/dev/null 2>>"$errors"

"$py" - <<'PY' 2>>"$errors"
import sys
import rgraph
assert "moderngl" not in sys.modules
with rgraph.Renderer(size=(64, 36)) as r:
    f = r.render("ssao", "corner", set={"ssao.samples": 16}, aovs=["ao"])
    assert f["color"].shape == (36, 64, 4) and 0.5 < float(f["ao"].mean()) <= 1.0
    f.save_exr("api.exr")
print("api ok", rgraph.__version__)
PY

# the examples the docs walk through, copied out of the wheel and run from the copy
"$rg" examples >/dev/null 2>>"$errors"
for ex in fog bloom shadow_map tutorial_ssao; do
  "$rg" examples "$ex" >/dev/null 2>>"$errors"
  "$rg" lint "$ex/$ex.yaml" >/dev/null 2>>"$errors"
done
"$rg" render fog/fog.yaml default -o fog.exr --size 32x18 -q 2>>"$errors"
"$rg" render shadow_map/shadow_map.yaml sunlit -o shadow.exr --size 32x18 -q 2>>"$errors"
# the built-in benchmark suites and studies load by name (a wheel has no benchmarks/ folder); one runs
"$py" -c "from rgraph.studies.suite import load_suite; from rgraph.studies.tradeoff import load_study; \
[load_suite(n) for n in ('gpu', 'ci', 'experiments')]; [load_study(n) for n in ('shadow_map', 'ibl', 'ssr_steps')]" 2>>"$errors"
"$rg" bench --suite ci --json suite.json >/dev/null 2>"$work/suite.err" || { cat "$work/suite.err"; exit 1; }  # (progress on stderr)

set +e
out=$("$rg" tradeoff --study ssao_scale --out tradeoff 2>&1); code=$?
set -e
if [ "$code" != 2 ] || [ "$(printf '%s\n' "$out" | wc -l)" != 1 ] || ! grep -q "rgraph-gl\[tradeoff\]" <<<"$out"; then
  echo "tradeoff without its extra: expected one line naming rgraph-gl[tradeoff] and exit 2, got $code: $out"; exit 1
fi
# batch: in-process without the extra; on Ray workers, one line naming rgraph-gl[batch]
printf 'size: 32x18\npipelines: [deferred]\nscenes: [default]\ncameras: [{orbit: {views: 2, radius: 5, height: 2}}]\naovs: [N]\n' >batch.yaml
"$rg" batch batch.yaml --out batch --workers 1 -q 2>>"$errors"
[ "$(ls batch/deferred/default/*.exr | wc -l)" = 2 ] || { echo "batch --workers 1 from the wheel: expected 2 EXRs"; exit 1; }
set +e
out=$("$rg" batch batch.yaml --out batch2 2>&1); code=$?
set -e
if [ "$code" != 2 ] || [ "$(printf '%s\n' "$out" | wc -l)" != 1 ] || ! grep -q "rgraph-gl\[batch\]" <<<"$out"; then
  echo "batch without its extra: expected one line naming rgraph-gl[batch] and exit 2, got $code: $out"; exit 1
fi
# every command the README and docs/ show, verbatim, with this wheel (tests/docs_commands.py; docs/testing.md)
PATH="$work/venv/bin:$PATH" "$py" "$repo/tests/docs_commands.py" --run --root "$repo" --quiet

if grep -q "Traceback\|internal error" "$errors"; then
  echo "tracebacks or internal errors from the installed wheel:"; cat "$errors"; exit 1
fi
if [ -s "$errors" ]; then echo "unexpected stderr from the installed wheel:"; cat "$errors"; exit 1; fi
echo "wheel check: $n renders of $(echo $pipelines | wc -w) pipelines x $(echo $scenes | wc -w) scenes, plans, lint, schema, API, examples, missing extra, docs commands: ok"
