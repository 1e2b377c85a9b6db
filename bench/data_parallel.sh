#!/usr/bin/env bash
# Data-parallel training (docs/training.md): training steps per second with 1 and 2 processes at
# the same global batch, and per step the gradient allreduce and the wait for the slower rank, for
# the small config and the paper's (17.9M parameters). Prints a table; make bench runs it.
# Usage: bench/data_parallel.sh [BUILD_DIR] [STEPS]
set -euo pipefail
build=${1:-build}
steps=${2:-20}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/arflow" synth --out "$work/d" --train 200 --test 10 --frames 60 > /dev/null 2>&1

# row CONFIG BATCH STEPS THREADS NPROC: trains and prints the last log record's numbers.
row() {
  local config=$1 batch=$2 n=$3 threads=$4 nproc=$5
  local out="$work/run$RANDOM"
  OMP_NUM_THREADS=$threads "$build/arflow" --threads "$threads" train --data "$work/d/synth_train.h5" --out "$out" \
    --config "$config" --batch "$batch" --steps "$n" --save-every 100000 --nproc "$nproc" > "$out.log" 2>&1 ||
    { cat "$out.log"; exit 1; }
  python3 - "$out/log.jsonl" "$(( nproc > 0 ? nproc : 1 )) x $threads" "$config" "$batch" "$n" <<'PY'
import json, sys
last = [json.loads(l) for l in open(sys.argv[1])][-1]
ms = lambda k: "%.1f" % (1000 * last[k]) if k in last else "-"
print("| %s | %s | %s | %s | %.3f | %s | %s |" % (sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5],
      last["steps_per_s"], ms("allreduce_s"), ms("sync_wait_s")))
PY
}
echo "| processes x threads | config | global batch | steps | steps/s | allreduce ms/step | wait for the slower rank ms/step |"
echo "|---|---|---|---|---|---|---|"
row small 32 "$steps" 1 0
row small 32 "$steps" 2 0
row small 32 "$steps" 1 2
row paper 8 $((steps / 4 + 1)) 2 0
row paper 8 $((steps / 4 + 1)) 1 2
