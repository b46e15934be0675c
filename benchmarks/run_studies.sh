#!/usr/bin/env bash
# Run every built-in tradeoff study (benchmarks/studies/) at its size into DIR (default docs/results/tradeoff).
#   bash benchmarks/run_studies.sh [DIR] [extra rgraph tradeoff options...]
# On a Ray cluster (the batch workers; docs/distributed.md), every study's configurations fan out over it:
#   ray start --head ...; bash benchmarks/run_studies.sh docs/results/tradeoff --ray auto
set -euo pipefail
out=${1:-docs/results/tradeoff}
shift || true
for f in benchmarks/studies/*.yaml; do
  name=$(basename "$f" .yaml)
  echo "== $name" >&2
  python3 -m rgraph tradeoff --study "$f" --out "$out/$name" "$@"
done
