#!/usr/bin/env bash
# make bench: runs every benchmark program and prints its table, and the regression guard of the
# ratios to the PyTorch peer (below). Record results in docs/benchmarks.md (date, machine, config).
# JSON copies go to BUILD/bench/results/.
set -euo pipefail
build=${1:-build}
mkdir -p "$build/bench/results"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/{print $2}') GiB"
echo "date: $(date -u +%Y-%m-%dT%H:%MZ)   OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset}"
# arflow bench: streaming (KV cache vs recompute), 16 sessions, offline sampling, generation by steps
# for ARFlow and the diffusion baseline (Tab. 3), a training step,
# with the PyTorch peer in the same run where python3-torch is installed (DESIGN.md §7); 1 and 2
# LibTorch threads.
peer="$(dirname "$0")/../../shared/peers/arflow_ref.py"
[ -f "$peer" ] || peer=""
# The regression guard (scripts/bench_guard.py): each ratio to the peer against its record in
# bench/records/peer_ratios.json; make bench fails at the end when one got worse by more than 10 %.
# Record a run with scripts/bench_guard.py RESULT.json --update beside its docs/benchmarks.md entry.
guard_failed=0
for threads in 1 2; do
  echo
  echo "== arflow --threads $threads bench --config paper"
  "$build/arflow" --threads "$threads" bench --config paper ${peer:+--peer "$peer"} --json "$build/bench/results/arflow_bench_t$threads.json"
  "$(dirname "$0")/bench_guard.py" "$build/bench/results/arflow_bench_t$threads.json" || guard_failed=1
done
for program in "$build"/bench/bench_*; do
  [ -x "$program" ] || continue
  name=$(basename "$program")
  echo
  echo "== $name"
  "$program" --benchmark_out="$build/bench/results/$name.json" --benchmark_out_format=json
done
# Data-parallel training: 1 vs 2 processes, allreduce per step (docs/training.md).
echo
echo "== bench/data_parallel.sh"
"$(dirname "$0")/../bench/data_parallel.sh" "$build"
# The reaction service under load: N clients at 30 fps on loopback, small and paper configs (docs/serving.md).
echo
echo "== bench/serve_load.sh"
"$(dirname "$0")/../bench/serve_load.sh" "$build"
if [ "$guard_failed" = 1 ]; then
  echo "make bench: a ratio to the peer got worse than its record by more than 10 % (the bench guard above)" >&2
  exit 1
fi
