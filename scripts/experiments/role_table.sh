#!/bin/sh
# The paper's Tab. B.6 (role switching, App. B.5) on our benchmark (docs/roles.md): writes
# role-switching sequences, trains the role classifier on them, then evaluates, on the test
# sequences with person A given: ARFlow with role switching (the classifier's state picks forward
# or reverse), ARFlow forward only, and the conditional diffusion baseline forward only.
# One LibTorch thread, one process at a time, so the other core stays free.
#   scripts/experiments/role_table.sh BUILD ARFLOW_RUN BASELINE_RUN RECOGNIZER OUT [TRAIN] [TEST] [CLASSIFIER_STEPS]
# ARFLOW_RUN needs reverse generation (an x1 run with the x0 head, trained with `--origin either`,
# which turns the frame-owner token on; the small preset uses origin actor). RECOGNIZER is the plain benchmark's (scripts/experiments/eval_tables.sh): the segments are 60 frames,
# its clip length. Defaults: 200 training and 30 test sequences, 600 classifier steps.
set -eu
BUILD=$1 RUN=$2 BASE=$3 REC=$4 OUT=$5 TRAIN=${6:-200} TEST=${7:-30} STEPS=${8:-600}
A="$BUILD/arflow --threads 1"
mkdir -p "$OUT"
[ -f "$OUT/data/roles_test.h5" ] || $A synth --role-switching --out "$OUT/data" --train "$TRAIN" --test "$TEST" --seed 7
[ -f "$OUT/rc/roles.json" ] || $A recognizer train --roles --data "$OUT/data/roles_train.h5" --test "$OUT/data/roles_test.h5" \
    --out "$OUT/rc" --config small --steps "$STEPS" --seed 0 > "$OUT/rc.log" 2>&1
EVAL="$A eval --data $OUT/data/roles_test.h5 --train-data $OUT/data/roles_train.h5 --recognizer $REC --guidance none --beta 0"
[ -f "$OUT/arflow_auto.json" ] || $EVAL --model "$RUN" --roles auto --role-classifier "$OUT/rc" --json "$OUT/arflow_auto.json" > "$OUT/arflow_auto.txt"
[ -f "$OUT/arflow_forward.json" ] || $EVAL --model "$RUN" --roles forward --json "$OUT/arflow_forward.json" > "$OUT/arflow_forward.txt"
[ -f "$OUT/baseline.json" ] || $EVAL --model "$BASE" --roles forward --json "$OUT/baseline.json" > "$OUT/baseline.txt"
tail -1 "$OUT/rc.log"
cat "$OUT/arflow_auto.txt" "$OUT/arflow_forward.txt" "$OUT/baseline.txt"
