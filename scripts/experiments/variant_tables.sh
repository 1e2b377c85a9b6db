#!/bin/sh
# The paper's Tab. B.2 (offline vs online) and Tab. 5's prediction rows (x1 vs v) on our benchmark,
# with the ST-GCN recognizer (docs/results.md). At one training budget it trains, for each seed:
# ARFlow x1 online, ARFlow x1 offline, ARFlow v online, and the diffusion baseline online and
# offline; then evaluates each without guidance (and the ARFlow x1 models with RE-GUID).
# One LibTorch thread, one process at a time, so the other core stays free.
#   scripts/experiments/variant_tables.sh BUILD DATA_DIR RECOGNIZER OUT [STEPS] [SAMPLES] [SEEDS]
# DATA_DIR holds synth_train.h5 and synth_test.h5 (make demo's demo/out/data); RECOGNIZER is an
# `arflow recognizer train` folder (scripts/experiments/eval_tables.sh trains one), trained if missing.
# Defaults: 1000 steps (the make demo budget), 200 pairs, seeds "1 2". Writes OUT/variants.md.
set -eu
BUILD=$1 DATA=$2 REC=$3 OUT=$4 STEPS=${5:-1000} SAMPLES=${6:-200} SEEDS=${7:-1 2}
A="$BUILD/arflow --threads 1"
mkdir -p "$OUT"
[ -f "$REC/model.pt" ] || $A recognizer train --data "$DATA/synth_train.h5" --test "$DATA/synth_test.h5" \
    --out "$REC" --config small --seed 0
EVAL="$A eval --data $DATA/synth_test.h5 --train-data $DATA/synth_train.h5 --recognizer $REC --samples $SAMPLES --repeats 1"
one() {  # NAME SEED TRAIN_FLAGS...: train (unless done), then evaluate without guidance
  name=$1 seed=$2; shift 2
  [ -f "$OUT/$name/model.pt" ] || $A train --data "$DATA/synth_train.h5" --out "$OUT/$name" --config small \
      --steps "$STEPS" --seed "$seed" "$@" > "$OUT/$name.train.log" 2>&1
  [ -f "$OUT/$name.none.json" ] || $EVAL --model "$OUT/$name" --guidance none --beta 0 --json "$OUT/$name.none.json" > /dev/null
}
for S in $SEEDS; do
  one "x1_online_s$S" "$S"
  one "x1_offline_s$S" "$S" --setting offline
  one "v_online_s$S" "$S" --prediction v
  for M in x1_online x1_offline; do
    [ -f "$OUT/${M}_s$S.reguid.json" ] || $EVAL --model "$OUT/${M}_s$S" --beta 0 --json "$OUT/${M}_s$S.reguid.json" > /dev/null
  done
done
S=$(echo "$SEEDS" | cut -d' ' -f1)
one "baseline_online_s$S" "$S" --method regennet
# BASELINE_OFFLINE=0 (environment) leaves out the offline baseline (its row stays empty).
[ "${BASELINE_OFFLINE:-1}" = 0 ] || one "baseline_offline_s$S" "$S" --method regennet --setting offline
/usr/bin/python3 - "$OUT" "$STEPS" "$SEEDS" <<'PY'
import json, sys, os, statistics
out, steps, seeds = sys.argv[1], sys.argv[2], sys.argv[3].split()
def load(name):
    path = os.path.join(out, name + ".json")
    return json.load(open(path)) if os.path.exists(path) else None
def row(label, names):
    runs = [r for r in (load(n) for n in names) if r]
    if not runs: return None
    cells = []
    for key, d in (("fid", 1), ("accuracy", 3), ("diversity", 2), ("multimodality", 2), ("if_percent", 2), ("iv_cm3", 1), ("skate_cm", 3)):
        v = [r["rows"][1][key]["mean"] for r in runs]
        cells.append(f"{statistics.mean(v):.{d}f}" + (f" ({min(v):.{d}f}..{max(v):.{d}f})" if len(v) > 1 else ""))
    ms = statistics.mean(r["ms_per_frame"] for r in runs)
    return f"| {label} | {len(runs)} | " + " | ".join(cells) + f" | {ms:.3f} |"
head = ["| model | seeds | FID | Acc | Div | MModality | IF % | IV cm³ | Skate cm | ms/frame |",
        "|---|---|---|---|---|---|---|---|---|---|"]
first = load(f"x1_online_s{seeds[0]}.none")
real = first["rows"][0]
lines = [f"small preset, {steps} training steps at batch 32 per model; {first['samples']} test pairs, {first['steps']} Euler steps, "
         f"recognizer {first['recognizer']}; several seeds: mean (min..max) over the training seeds.", ""]
lines += ["Tab. B.2 (offline vs online)", ""] + head
lines.append(f"| Real (test) | | {real['fid']['mean']:.1f} | {real['accuracy']['mean']:.3f} | {real['diversity']['mean']:.2f} | {real['multimodality']['mean']:.2f} | "
             f"{real['if_percent']['mean']:.2f} | {real['iv_cm3']['mean']:.1f} | {real['skate_cm']['mean']:.3f} | |")
for label, base in (("baseline online", "baseline_online"), ("baseline offline", "baseline_offline")):
    r = row(label, [f"{base}_s{seeds[0]}.none"]); lines += [r] if r else []
for setting in ("online", "offline"):
    for guid, tag in (("none", "none"), ("RE-GUID", "reguid")):
        r = row(f"ARFlow x1 {setting}, {guid}", [f"x1_{setting}_s{s}.{tag}" for s in seeds]); lines += [r] if r else []
lines += ["", "Tab. 5, prediction (online, no guidance)", ""] + head
for pred in ("x1", "v"):
    r = row(f"ARFlow {pred}-prediction", [f"{pred}_online_s{s}.none" for s in seeds]); lines += [r] if r else []
open(os.path.join(out, "variants.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
