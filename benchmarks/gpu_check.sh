#!/usr/bin/env bash
# One device call (after `. .gl/on-device.sh`), most valuable first, within BUDGET seconds (default 500):
# the headline benches at 1920x1080, the visibility-buffer round (benchmarks/gpu_round2.sh, when present),
# the shadow/IBL tradeoff studies, then as much of the suite as time allows. Writes into $OUT
# (default out/gpu): check.txt (everything printed) and the studies' table.md/results.json.
set -u
OUT=${OUT:-out/gpu}
BUDGET=${BUDGET:-500}
mkdir -p "$OUT"
start=$(date +%s)
left() { echo $(( BUDGET - ($(date +%s) - start) )); }
log="$OUT/check.txt"
{
  python3 -c "import moderngl; c=moderngl.create_standalone_context(backend='egl'); print(c.info['GL_RENDERER'], c.info['GL_VERSION'])"
  nvidia-smi --query-gpu=name,driver_version --format=csv,noheader
  for args in "full default" "full mirror" "shadows sunlit" "ibl sky_spheres" "full sky_spheres"; do
    echo "== bench $args 1920x1080"
    timeout 40 python3 -m rgraph bench $args --size 1920x1080 --frames 100 --warmup 10 2>&1 | tail -18
  done
} > "$log" 2>&1
if [ -f benchmarks/gpu_round2.sh ]; then
  echo "== gpu_round2" >> "$log"
  timeout 180 bash benchmarks/gpu_round2.sh >> "$log" 2>&1
fi
for s in shadow_map ibl; do
  t=$(left); [ "$t" -gt 60 ] || break
  echo "== tradeoff $s" >> "$log"
  timeout $(( t < 120 ? t - 20 : 100 )) python3 -m rgraph tradeoff --study benchmarks/studies/$s.yaml --out "$OUT/$s" --frames 20 2>&1 | tail -4 >> "$log"
  rm -f "$OUT/$s/strip.png" "$OUT/$s/table.csv"
done
t=$(left)
if [ "$t" -gt 40 ]; then
  echo "== suite (${t}s left)" >> "$log"
  timeout $(( t - 10 )) python3 -m pytest -q -x -p no:cacheprovider --ignore tests/test_fuzz.py --ignore tests/test_viewer.py \
    --ignore tests/test_batch.py 2>&1 | tail -25 >> "$log"
fi
ls -la "$OUT" "$OUT"/*/ >> "$log" 2>&1
