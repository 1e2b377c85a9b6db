#!/bin/sh
# Tab. 1 by the paper's protocol (docs/results.md, "Tab. 1 by the paper's protocol"): 1000
# generated pairs x 20 repeats with the recognizer, for an ARFlow run (its own sampling defaults,
# RE-GUID, and unguided with beta 0) and a diffusion-baseline run. About 37 minutes a row on one
# core; the three rows run side by side, niced, so give the machine's cores to them.
#   scripts/experiments/protocol_rows.sh BUILD ARFLOW_RUN BASELINE_RUN RECOGNIZER DATA_DIR OUT [SAMPLES] [REPEATS]
set -eu
BUILD=$1 RUN=$2 BASE=$3 REC=$4 DATA=$5 OUT=$6 SAMPLES=${7:-1000} REPEATS=${8:-20}
mkdir -p "$OUT"
EVAL="nice -n 19 $BUILD/arflow --threads 1 eval --data $DATA/synth_test.h5 --train-data $DATA/synth_train.h5 --recognizer $REC --samples $SAMPLES --repeats $REPEATS"
$EVAL --model "$RUN" --json "$OUT/arflow_default.json" > "$OUT/arflow_default.log" 2>&1 &
$EVAL --model "$RUN" --guidance none --beta 0 --json "$OUT/arflow_none.json" > "$OUT/arflow_none.log" 2>&1 &
$EVAL --model "$BASE" --guidance none --beta 0 --json "$OUT/baseline.json" > "$OUT/baseline.log" 2>&1 &
wait
/usr/bin/python3 - "$OUT" <<'PY'
import json, os, sys
out = sys.argv[1]
def cell(m, d=3):
    return f"{m['mean']:.{d}f} ± {m['ci95']:.{d}f}"
runs = [json.load(open(os.path.join(out, n + ".json"))) for n in ["arflow_default", "arflow_none", "baseline"]]
rows = [("Real (test)", runs[0]["rows"][0])]
rows += [(f"{r['model']}, {r['guidance']}", r["rows"][1]) for r in runs]
rows += [(row["name"], row) for row in runs[0]["rows"][2:]]
print("| method | FID | Acc | Div | MModality | IF % | IV cm³ | Skate cm |")
print("|---|---|---|---|---|---|---|---|")
for label, row in rows:
    print(f"| {label} | {cell(row['fid'])} | {cell(row['accuracy'])} | {cell(row['diversity'])} | "
          f"{cell(row['multimodality'])} | {cell(row['if_percent'], 2)} | {cell(row['iv_cm3'], 1)} | {cell(row['skate_cm'], 3)} |")
r = runs[0]
print(f"\n{r['samples']} pairs x {r['repeats']} repeats from {r['test_sequences']} test sequences; recognizer "
      f"{r['recognizer']} (step {r['recognizer_step']}); ± = 95% interval of the mean over the repeats.")
PY
