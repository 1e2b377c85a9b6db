#!/usr/bin/env bash
# make bench: runs every benchmark program and prints its table. Record results by hand in
# docs/benchmarks.md (date, machine, config). JSON copies go to BUILD/bench/results/.
set -euo pipefail
build=${1:-build}
mkdir -p "$build/bench/results"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/{print $2}') GiB"
echo "date: $(date -u +%Y-%m-%dT%H:%MZ)   OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset}"
for program in "$build"/bench/bench_*; do
  [ -x "$program" ] || continue
  name=$(basename "$program")
  echo
  echo "== $name"
  "$program" --benchmark_out="$build/bench/results/$name.json" --benchmark_out_format=json
done
