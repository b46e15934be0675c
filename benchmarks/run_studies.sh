#!/usr/bin/env bash
# Run every built-in tradeoff study (benchmarks/studies/) at its size into DIR (default docs/results/tradeoff).
#   bash benchmarks/run_studies.sh [DIR] [extra rgraph tradeoff options...]
set -euo pipefail
out=${1:-docs/results/tradeoff}
shift || true
for f in benchmarks/studies/*.yaml; do
  name=$(basename "$f" .yaml)
  echo "== $name" >&2
  python3 -m rgraph tradeoff --study "$f" --out "$out/$name" "$@"
done
