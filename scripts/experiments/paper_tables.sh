#!/bin/sh
# Every table of docs/results.md (issue #27 item 5), regenerated in order on make demo's data with
# the shipped recognizer. Each step skips what its folder already holds, so the script can be
# stopped and started again. One LibTorch thread per process; at most two processes at a time.
#   scripts/experiments/paper_tables.sh BUILD DATA_DIR OUT [RECOGNIZER=models/synth-recognizer] [ROLE_STEPS=400]
# DATA_DIR: arflow synth --out DATA_DIR --train 2000 --test 200 --seed 0 (make demo's data).
# Writes OUT/long (Tab. 1 against steps: OUT/long/long_run.tsv and .png), OUT/shipped (step 4000
# with beta 0.05: models/synth-small), OUT/tab1 (Tab. 1 and Tab. 3 at step 4000), OUT/guidance (Tab. 5, D.1, C.1, D.2),
# OUT/beta (C.1's per-actor diversity), OUT/variants (Tab. B.2 and Tab. 5's prediction rows, at
# 1000 steps), OUT/either (a reverse-capable model) and OUT/roles (Tab. B.6).
set -eu
BUILD=$1 DATA=$2 OUT=$3 REC=${4:-models/synth-recognizer} ROLE_STEPS=${5:-400}
B=$(cd "$(dirname "$0")" && pwd)
A="$BUILD/arflow --threads 1"
mkdir -p "$OUT"
# Tab. 1 against training steps: ARFlow and the diffusion baseline side by side to step 4000, a
# checkpoint every 1000, each scored with and without the recognizer (200 pairs x 2 repeats).
"$B/long_run.sh" "$BUILD" "$DATA" "$OUT/long" 4000 1000 "$REC" 2
# The shipped model (models/synth-small): step 4000 with its sampling.json (beta 0.05).
ARFLOW=$OUT/shipped BASE=$OUT/long/regennet/step_4000
mkdir -p "$ARFLOW"
cp "$OUT/long/arflow/step_4000/config.json" "$OUT/long/arflow/step_4000/model.pt" "$ARFLOW/"
echo '{"beta": 0.05}' > "$ARFLOW/sampling.json"
# Tab. 5 (guidance), D.1 (lambda_pene, w), C.1 (beta), D.2 (foot term) on the shipped model,
# 100 test actors, with the recognizer's FID beside the joint measures; and C.1's per-actor
# diversity (5 reactions to each of 100 actors) against beta, in the second process.
RECOGNIZER=$REC "$B/guidance_tables.sh" "$BUILD" "$ARFLOW" "$DATA" "$OUT/guidance" 100 &
mkdir -p "$OUT/beta"
for beta in 0 0.001 0.01 0.02 0.05 0.1; do
  [ -s "$OUT/beta/s4_beta$beta.json" ] || $A eval --model "$ARFLOW" --data "$DATA/synth_test.h5" --train-data "$DATA/synth_train.h5" \
      --samples 100 --per-actor 5 --beta "$beta" --seed 0 --json "$OUT/beta/s4_beta$beta.json" > "$OUT/beta/s4_beta$beta.txt" 2>&1
done
wait
# Tab. B.2 (offline vs online) and Tab. 5's x1 vs v at make demo's budget (1000 steps, seed 1);
# the online x1 model and the online baseline are the long run's step 1000 (the same recipe).
mkdir -p "$OUT/variants"
[ -e "$OUT/variants/x1_online_s1" ] || ln -s "$OUT/long/arflow/step_1000" "$OUT/variants/x1_online_s1"
[ -e "$OUT/variants/baseline_online_s1" ] || ln -s "$OUT/long/regennet/step_1000" "$OUT/variants/baseline_online_s1"
BASELINE_OFFLINE=${BASELINE_OFFLINE:-1} "$B/variant_tables.sh" "$BUILD" "$DATA" "$REC" "$OUT/variants" 1000 200 1 &
# A reverse-capable model (origin either: a clip starts at the actor's or the reactor's first
# root, and the frame-owner token says whose), the same recipe otherwise, for the reverse rows and
# Tab. B.6. Not --x0-joint-terms on, which breaks an either model's forward sampler (docs/results.md).
[ -f "$OUT/either/model.pt" ] || $A train --data "$DATA/synth_train.h5" --out "$OUT/either" --config small --origin either \
    --steps 1000 --seed 1 > "$OUT/either.log" 2>&1
wait
# Tab. 1 at step 4000 (200 pairs, one repeat; the long run has the two-repeat rows) with the
# reverse row on the either model, and Tab. 3 (2, 5, 10, 100 steps).
RECOGNIZER=$REC BASELINE=$BASE REVERSE_MODEL=$OUT/either "$B/eval_tables.sh" "$BUILD" "$ARFLOW" "$DATA" "$OUT/tab1" 200 1
# Tab. B.6: role switching with the either model, against the baseline at the same budget.
"$B/role_table.sh" "$BUILD" "$OUT/either" "$OUT/long/regennet/step_1000" "$REC" "$OUT/roles" 200 24 "$ROLE_STEPS"
echo "paper_tables: $OUT/long/long_run.tsv $OUT/tab1/tables.md $OUT/guidance/tables.md $OUT/variants/variants.md $OUT/roles"
