#!/bin/sh
# The paper's tables on our benchmark (docs/results.md, "Tab. 1"): trains the recognizer and the
# diffusion baseline if their folders are missing, then evaluates Real, the baseline, ARFlow
# without guidance and ARFlow with RE-GUID (forward), and ARFlow reverse, with the ST-GCN
# recognizer. Writes OUT/*.json and OUT/tables.md.
#   scripts/experiments/eval_tables.sh BUILD ARFLOW_RUN DATA_DIR OUT [SAMPLES] [REPEATS] [STEPS]
# ARFLOW_RUN: a trained ARFlow run; the baseline is trained with the same config name and STEPS
# (default: the ARFlow run's) into OUT/baseline; the recognizer (small) into OUT/recognizer.
# RECOGNIZER=DIR and BASELINE=DIR (environment) use those folders instead (e.g. models/synth-recognizer
# and scripts/experiments/long_run.sh's regennet/step_N), and nothing is trained. REVERSE_MODEL=DIR: the run of
# the reverse row (one trained with --origin either; default ARFLOW_RUN).
set -eu
BUILD=$1 RUN=$2 DATA=$3 OUT=$4 SAMPLES=${5:-200} REPEATS=${6:-5}
REC=${RECOGNIZER:-$OUT/recognizer} BASE=${BASELINE:-$OUT/baseline} REVERSE_RUN=${REVERSE_MODEL:-$2}
A="$BUILD/arflow --threads 1"
CONFIG=$(/usr/bin/python3 -c "import json,sys;print(json.load(open(sys.argv[1]))['name'])" "$RUN/config.json")
RUN_STEPS=$(/usr/bin/python3 -c "import json,sys;print(json.load(open(sys.argv[1]))['train']['steps'])" "$RUN/config.json")
STEPS=${7:-$RUN_STEPS}
mkdir -p "$OUT"
[ -f "$REC/model.pt" ] || $A recognizer train --data "$DATA/synth_train.h5" --test "$DATA/synth_test.h5" \
    --out "$REC" --config small --seed 0 2>&1 | tee "$OUT/recognizer.log"
[ -f "$BASE/model.pt" ] || $A train --method regennet --data "$DATA/synth_train.h5" --out "$BASE" \
    --config "$CONFIG" --steps "$STEPS" --seed 1 2>&1 | tee "$OUT/baseline.log"
EVAL="$A eval --data $DATA/synth_test.h5 --train-data $DATA/synth_train.h5 --recognizer $REC --samples $SAMPLES --repeats $REPEATS"
$EVAL --model "$BASE" --guidance none --beta 0 --json "$OUT/baseline.json"
$EVAL --model "$RUN" --guidance none --beta 0 --json "$OUT/arflow_none.json"
$EVAL --model "$RUN" --json "$OUT/arflow_reguid.json"
$EVAL --model "$RUN" --guidance traditional --beta 0 --json "$OUT/arflow_traditional.json"
$EVAL --model "$REVERSE_RUN" --reverse --guidance none --beta 0 --json "$OUT/arflow_reverse.json"
# Tab. 3 / Tab. 5 (steps): latency per generated frame and FID at 2, 5, 10, 100 steps, no guidance,
# 64 pairs, one repeat (the Real row's training-set FID is skipped).
QUICK="$A eval --data $DATA/synth_test.h5 --recognizer $REC --samples 64 --repeats 1 --guidance none --beta 0"
for K in 2 5 10 100; do
  $QUICK --model "$BASE" --steps $K --json "$OUT/steps_baseline_$K.json"
  $QUICK --model "$RUN" --steps $K --json "$OUT/steps_arflow_$K.json"
done
/usr/bin/python3 - "$OUT" <<'PY'
import json, sys, os
out = sys.argv[1]
def cell(m, d=3):
    return "-" if m is None else f"{m['mean']:.{d}f} ± {m['ci95']:.{d}f}"
rows = []
for name in ["baseline", "arflow_none", "arflow_reguid", "arflow_traditional", "arflow_reverse"]:
    r = json.load(open(os.path.join(out, name + ".json")))
    if not rows:
        rows.append(("Real (test)", r["rows"][0], r))
    rows.append((f"{r['model']} — {r['guidance']}{' (reverse)' if r['direction'] == 'reverse' else ''}", r["rows"][1], r))
first = json.load(open(os.path.join(out, "baseline.json")))
rows += [(row["name"], row, None) for row in first["rows"][2:]]  # the trivial baselines (with --train-data)
lines = ["| method | FID | Acc | Div | MModality | IF % | IV cm³ | Skate cm | ms/frame |", "|---|---|---|---|---|---|---|---|---|"]
for label, row, r in rows:
    ms = "" if r is None or label.startswith("Real") else f"{r['ms_per_frame']:.3f}"
    lines.append(f"| {label} | {cell(row['fid'])} | {cell(row['accuracy'])} | {cell(row['diversity'])} | {cell(row['multimodality'])} | "
                 f"{cell(row['if_percent'], 2)} | {cell(row['iv_cm3'], 1)} | {cell(row['skate_cm'], 3)} | {ms} |")
lines.append("")
lines.append(f"{first['samples']} pairs x {first['repeats']} repeats from {first['test_sequences']} test sequences, "
             f"{first['frames']} frames, {first['steps']} steps; recognizer {first['recognizer']} (step {first['recognizer_step']}); "
             "± = 95% interval of the mean over the repeats.")
lines += ["", "| steps | baseline ms/frame | baseline FID | ARFlow ms/frame | ARFlow FID |", "|---|---|---|---|---|"]
for K in [2, 5, 10, 100]:
    b = json.load(open(os.path.join(out, f"steps_baseline_{K}.json")))
    a = json.load(open(os.path.join(out, f"steps_arflow_{K}.json")))
    lines.append(f"| {K} | {b['ms_per_frame']:.3f} | {b['rows'][1]['fid']['mean']:.3f} | {a['ms_per_frame']:.3f} | {a['rows'][1]['fid']['mean']:.3f} |")
lines.append("")
lines.append("Steps table: 64 pairs, one repeat, no guidance; ms/frame = generation wall time per generated frame, batch 64, 1 thread.")
open(os.path.join(out, "tables.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
