#!/usr/bin/env bash
# Throughput of `rgraph batch` on this machine (docs/distributed.md): the example manifest with 1 and 2 workers,
# REPEAT times each into fresh folders, beside single `rgraph render` invocations of one of its jobs.
#   bash benchmarks/batch_throughput.sh [REPEAT]
set -euo pipefail
n=${1:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "machine: $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
for i in $(seq "$n"); do
  s=$(date +%s.%N)
  python3 -m rgraph render ssao default -o "$tmp/one.exr" --size 320x240 --aov P --aov Z --aov N --aov albedo --aov material --aov ao -q
  echo "rgraph render (one job, one process): wall $(echo "$(date +%s.%N) - $s" | bc) s"
done
for w in 1 2; do
  for i in $(seq "$n"); do
    s=$(date +%s.%N)
    python3 -m rgraph batch examples/batch.yaml --out "$tmp/w$w-$i" --workers "$w"
    echo "  command wall $(echo "$(date +%s.%N) - $s" | bc) s"
  done
done
