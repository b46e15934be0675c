#!/usr/bin/env bash
# One device call (after `. .gl/on-device.sh`), most valuable first, within BUDGET seconds (default 420):
# benches at 1920x1080 (headline pipelines, shadows, IBL, the visibility path), the visibility-vs-raster
# scaling table at 1080p, the shadow/IBL tradeoff studies, then the visibility tests (64-bit atomics where
# the driver has them) and as much of the suite as time allows. At most 7 files under $OUT (default out/gpu):
# check.txt (everything printed), vis_study.md, vis_scaling.png, {shadow_map,ibl}_table.md, {..}_plot.png.
# With .ab carried (source trees before the raster steps, see gpu_view_raster.sh), the raster floor and the
# steps' A/B follow the benches.
# benchmarks/gpu_round2.sh is the longer issue-22 run (peers, work-group sweeps, 4K) for a machine held longer.
set -u
OUT=${OUT:-out/gpu}
BUDGET=${BUDGET:-420}
FRAMES=${FRAMES:-50}
mkdir -p "$OUT"
start=$(date +%s)
left() { echo $(( BUDGET - ($(date +%s) - start) )); }
log="$OUT/check.txt"
{
  python3 -c "import moderngl; c=moderngl.create_standalone_context(backend='egl'); print(c.info['GL_RENDERER'], c.info['GL_VERSION'])"
  nvidia-smi --query-gpu=name,driver_version --format=csv,noheader
  python3 -c "from rgraph.gl.context import gl_context; from rgraph.gl.scene_blocks import atomic_int64; print('RGRAPH_ATOMIC_INT64 =', int(atomic_int64(gl_context())))"
  for args in "full default" "full mirror" "shadows sunlit" "ibl sky_spheres" "full sky_spheres" "visibility default" \
              "full many_objects" "visibility many_objects" "full benchmarks/scenes/dense_1m.yaml" "visibility benchmarks/scenes/dense_1m.yaml"; do
    echo "== bench $args 1920x1080"
    timeout 30 python3 -m rgraph bench $args --size 1920x1080 --frames $FRAMES --warmup 10 2>&1 | tail -22
  done
} > "$log" 2>&1
# the hardware raster path's steps, A/B from three source trees in one run (benchmarks/gpu_view_raster.sh
# documents .ab/); skipped when .ab is not carried
if [ -d .ab/base ]; then
  {
    echo "== raster floor ($(left)s left)"
    timeout 30 python3 benchmarks/raster_floor.py --size 1920x1080 --frames 100
    root=$PWD
    for scene in default many_objects benchmarks/scenes/dense_1m.yaml; do
      case "$scene" in */*) arg="$root/$scene" ;; *) arg="$scene" ;; esac
      for tree in .ab/base .ab/positions .; do
        echo "== A/B tree $tree scene $scene"
        (cd "$tree" && PYTHONPATH="$PWD:/tmp/site" timeout 40 python3 -m rgraph bench full "$arg" \
          --size 1920x1080 --frames 100 --warmup 10 2>&1 | grep -E "depth_prepass|gbuffer_|frame")
      done
    done
  } >> "$log" 2>&1
fi
echo "== vis_study 1920x1080 ($(left)s left)" >> "$log"
timeout 60 python3 benchmarks/vis_study.py --scenes default,many_objects,benchmarks/scenes/dense_1m.yaml --sizes 1920x1080 \
  --frames 30 --warmup 5 --markdown "$OUT/vis_study.md" --plot "$OUT/vis_scaling.png" --json /tmp/vis_study.json >> "$log" 2>&1
for s in shadow_map ibl; do
  t=$(left); [ "$t" -gt 70 ] || break
  echo "== tradeoff $s (${t}s left)" >> "$log"
  timeout 90 python3 -m rgraph tradeoff --study benchmarks/studies/$s.yaml --out /tmp/study_$s --frames 20 2>&1 | tail -3 >> "$log"
  cp /tmp/study_$s/table.md "$OUT/${s}_table.md" 2>/dev/null; cp /tmp/study_$s/plot.png "$OUT/${s}_plot.png" 2>/dev/null
done
t=$(left)
if [ "$t" -gt 30 ]; then
  echo "== tests (${t}s left)" >> "$log"
  timeout $(( t - 5 )) python3 -m pytest -q -p no:cacheprovider tests/test_visibility.py tests/test_raster_streams.py \
    tests/test_shadows.py tests/test_ibl.py tests/test_render.py 2>&1 | tail -25 >> "$log"
fi
ls -la "$OUT" >> "$log" 2>&1
