#!/usr/bin/env bash
# The second device call (issues 20 and 22), within BUDGET seconds (default 500), most valuable first:
#   1. the viewer off screen at 1920x1080 (`rgraph view --offscreen`, docs/viewer/measure.jsonl): frame
#      time, input to display, the viewer's own overhead  -> view_full.json, view_ssao.json
#   2. the raster floor (benchmarks/raster_floor.py) and the hardware raster path's steps, A/B in one run:
#      `rgraph bench full` from three source trees (.ab/base: before; .ab/positions: + positions-only
#      stream for depth passes; the working tree: + 16-bit indices), interleaved, on default,
#      many_objects and dense_1m                                                         -> raster.txt
#   3. issue 22's 4K scaling table (vis_study, no plot) and peers.py with the equal-quality rows
#                                                                          -> vis_study4k.md, peers_gpu.md
# Carry: .gl, .whlv (base + viewer wheels), .ab, .peers (moderngl-window's example shaders). Start with:
#   ln -sfn .whlv .whl && . .gl/on-device.sh && bash benchmarks/gpu_view_raster.sh
set -u
OUT=${OUT:-out/gpu2}
BUDGET=${BUDGET:-500}
mkdir -p "$OUT"
start=$(date +%s)
left() { echo $(( BUDGET - ($(date +%s) - start) )); }
log="$OUT/raster.txt"
root=$PWD

for run in "full default" "ssao corner"; do
  set -- $run
  timeout 90 python3 -m rgraph view "$1" "$2" --size 1920x1080 --offscreen --frames 121 \
    --script docs/viewer/measure.jsonl --report "$OUT/view_$1.json" > "$OUT/view_$1.txt" 2>&1
done

{
  nvidia-smi --query-gpu=name,driver_version --format=csv,noheader
  timeout 30 python3 benchmarks/raster_floor.py --size 1920x1080 --frames 100
  timeout 30 python3 benchmarks/raster_floor.py --size 3840x2160 --frames 50
  for round in 1 2; do
    for scene in default many_objects benchmarks/scenes/dense_1m.yaml; do
      case "$scene" in */*) arg="$root/$scene" ;; *) arg="$scene" ;; esac
      for tree in .ab/base .ab/positions .; do
        echo "== round $round tree $tree scene $scene"
        (cd "$tree" && PYTHONPATH="$PWD:/tmp/site" timeout 40 python3 -m rgraph bench full "$arg" \
          --size ${AB_SIZE:-1920x1080} --frames ${AB_FRAMES:-100} --warmup 10 2>&1 | grep -E "depth_prepass|gbuffer_|frame" )
      done
    done
  done
} > "$log" 2>&1
sed -i "s#$root/##g" "$log"

t=$(left)
if [ "$t" -gt 60 ]; then
  echo "== vis_study 960x540,1920x1080,3840x2160 (${t}s left)" >> "$log"
  timeout $(( t > 200 ? 150 : t - 40 )) python3 benchmarks/vis_study.py \
    --scenes default,many_objects,benchmarks/scenes/dense_1m.yaml --sizes 960x540,1920x1080,3840x2160 \
    --frames 50 --warmup 5 --markdown "$OUT/vis_study4k.md" --json /tmp/vis4k.json >> "$log" 2>&1
fi
t=$(left)
if [ "$t" -gt 40 ]; then
  echo "== peers 1920x1080 (${t}s left)" >> "$log"
  timeout $(( t - 10 )) python3 benchmarks/peers.py --mglw-programs .peers/mglw-ssao --timeout 40 --size 1920x1080 \
    --frames 50 --warmup 10 --markdown "$OUT/peers_gpu.md" --json /tmp/peers.json >> "$log" 2>&1
fi
ls -la "$OUT" >> "$log"
