#!/usr/bin/env bash
# The comparisons of docs/model.md: x1- vs v-prediction, with and without the x0 head, forward and
# leak-free reverse, 3 seeds each at one budget. Two trainings run at a time, 1 LibTorch thread
# each (2 cores).
#   scripts/experiments/compare_variants.sh BUILD_DIR OUT_DIR [STEPS]
set -euo pipefail
build=${1:-build}
out=${2:-/tmp/arflow_compare}
steps=${3:-400}
arflow="$build/arflow --threads 1"
mkdir -p "$out"
[ -f "$out/data/synth_train.h5" ] || $arflow synth --out "$out/data" --train 2000 --test 300 --seed 0
data="$out/data/synth_train.h5" test="$out/data/synth_test.h5"
one() {  # name, extra train flags...
  local name=$1; shift
  [ -f "$out/$name/model.pt" ] || $arflow train --data "$data" --out "$out/$name" --config small --steps "$steps" "$@" \
    > "$out/$name.train.log" 2>&1
  $arflow eval --model "$out/$name" --data "$test" --train-data "$data" --samples 200 --json "$out/$name.fwd.json" \
    > /dev/null 2>&1
  case "$name" in *nohead*) ;; *) $arflow eval --model "$out/$name" --data "$test" --train-data "$data" --samples 200 \
    --reverse --json "$out/$name.rev.json" > /dev/null 2>&1 ;; esac
}
jobs_list=()
for seed in 1 2 3; do
  jobs_list+=("x1_s$seed --seed $seed" "v_s$seed --prediction v --seed $seed" "x1nohead_s$seed --no-x0-head --seed $seed")
done
for ((i = 0; i < ${#jobs_list[@]}; i += 2)); do
  one ${jobs_list[i]} &
  [ $((i + 1)) -lt ${#jobs_list[@]} ] && one ${jobs_list[i + 1]} &
  wait
done
python3 - "$out" "$steps" <<'PY'
import json, sys, glob, os, statistics as st
out, steps = sys.argv[1], sys.argv[2]
def rows(path):
    j = json.load(open(path)); return {r["name"].split(" (")[0] if r["name"].startswith("arflow") else r["name"]: r for r in j["rows"]}
print(f"small config, {steps} steps, batch 32, 2000 train / 200 test sequences, seeds 1-3; mean (min..max)")
for direction in ("fwd", "rev"):
    print(f"\n{direction}: | variant | partner MPJPE (m) | Frechet |")
    for variant in ("x1", "v", "x1nohead"):
        files = sorted(glob.glob(f"{out}/{variant}_s*.{direction}.json"))
        if not files: continue
        m, f = [], []
        for path in files:
            r = [x for x in json.load(open(path))["rows"] if x["name"].startswith("arflow")][0]
            m.append(r["mpjpe_m"]); f.append(r["frechet"])
        fmt = lambda v: f"{st.mean(v):.3f} ({min(v):.3f}..{max(v):.3f})" if len(v) > 1 else f"{v[0]:.3f}"
        print(f"| {variant} ({len(files)} seeds) | {fmt(m)} | {fmt(f)} |")
    base = sorted(glob.glob(f"{out}/x1_s1.{direction}.json"))
    for r in json.load(open(base[0]))["rows"]:
        if not r["name"].startswith("arflow"): print(f"| {r['name']} | {r['mpjpe_m']:.3f} | {r['frechet']:.3f} |")
PY
