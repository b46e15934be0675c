#!/usr/bin/env bash
# One device call (after `. .gl/on-device.sh`): the suite on the GPU, the headline benches and the
# shadow/IBL tradeoff studies at 1920x1080. Writes into $OUT (default out/gpu): check.txt (everything
# printed) and the studies' table.md/results.json.
set -u
OUT=${OUT:-out/gpu}
mkdir -p "$OUT"
{
  python3 -c "import moderngl; c=moderngl.create_standalone_context(backend='egl'); print(c.info['GL_RENDERER'], c.info['GL_VERSION'])"
  nvidia-smi --query-gpu=name,driver_version --format=csv,noheader
  echo "== suite"
  timeout 300 python3 -m pytest -q -p no:cacheprovider --ignore tests/test_fuzz.py --ignore tests/test_viewer.py \
    --ignore tests/test_batch.py 2>&1 | tail -30
  for args in "full default" "full mirror" "shadows sunlit" "ibl sky_spheres" "full sky_spheres"; do
    echo "== bench $args 1920x1080"
    python3 -m rgraph bench $args --size 1920x1080 --frames 100 --warmup 10 2>&1 | tail -16
  done
} > "$OUT/check.txt" 2>&1
for s in shadow_map ibl; do
  echo "== tradeoff $s" >> "$OUT/check.txt"
  timeout 150 python3 -m rgraph tradeoff --study benchmarks/studies/$s.yaml --out "$OUT/$s" --frames 30 2>&1 | tail -5 >> "$OUT/check.txt"
  rm -f "$OUT/$s/strip.png" "$OUT/$s/table.csv"
done
ls -la "$OUT" "$OUT"/*/ >> "$OUT/check.txt" 2>&1
