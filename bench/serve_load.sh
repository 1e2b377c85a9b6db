#!/usr/bin/env bash
# make bench's serve section (docs/serving.md): bench/serve_load.py at the small config (the shipped
# models/synth-small) and the paper config (a 1-step run of App. G's network: a trained one costs the
# same per frame, except that RE-GUID's gradient runs only on frames in contact), each with the
# model's default sampling (RE-GUID + beta) and unguided. One LibTorch / OpenBLAS thread: the clients
# run on the same cores (docs/serving.md).
#   bench/serve_load.sh BUILD [SECONDS_PER_LEVEL] [SOAK_FRAMES]
set -euo pipefail
build=${1:-build}
seconds=${2:-10}
soak=${3:-10000}
root="$(cd "$(dirname "$0")/.." && pwd)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$build/bench/results"
"$build/arflow" synth --out "$work/data" --train 64 --test 64 --frames 150 > /dev/null 2>&1
"$build/arflow" train --data "$work/data/synth_train.h5" --config paper --steps 1 --out "$work/paper" > /dev/null 2>&1
for config in small paper; do
  model="$root/models/synth-small"
  [ "$config" = paper ] && model="$work/paper"
  for sampling in default unguided; do
    query=""
    [ "$sampling" = unguided ] && query="&guidance=none&beta=0"
    echo
    /usr/bin/python3 "$root/bench/serve_load.py" --binary "$build/arflow" --model "$model" \
      --actors "$work/data/synth_test.h5" --label "$config, $sampling sampling" --query "$query" \
      --seconds "$seconds" --soak-frames "$soak" --threads 1 --json "$build/bench/results/serve_load_${config}_$sampling.json"
  done
done
