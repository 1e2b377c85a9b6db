#!/bin/sh
# Issue #49 item 2 (variety that training knows about), the dev set's first 200 actors,
# recognizer-free, with 5 partners per actor for the spread per actor (docs/results.md, "Variety
# that training knows about"): 3000-step fine-tunes of the shipped model (--init-from) on the bridge
# path (docs/model.md, "The bridge path") against a control fine-tuned the same way on the straight
# path, side by side with one thread each, then each row in the folder's sampling and at β 0.
#   scripts/experiments/bridge.sh BUILD SETS RUNS OUT
# SETS: eval_sets.sh's folder (demo = the training set, dev = seed 101); RUNS: a folder for the
# fine-tunes; OUT: the JSON files (docs/data/eval/dev200/). About 15 minutes for the two fine-tunes
# and 4 minutes per evaluation on 2 cores.
set -eu
BUILD=$1 SETS=$2 RUNS=$3 OUT=$4
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
. "$ROOT/scripts/experiments/dev200_lib.sh"
TUNE_STEPS=3000 TUNE_GLOBAL="--threads 1" TUNE_PARALLEL=""
tune ft_bridge_ctrl --bridge-noise 0 --bridge-correlation 0.97 --save-every 250 &
tune ft_bridge1 --bridge-noise 1 --bridge-correlation 0.97 --save-every 250 &
wait
# After γ 1's rows: a third of the noise, and that noise smoother from frame to frame.
tune ft_bridge03 --bridge-noise 0.3 --bridge-correlation 0.97 --save-every 250 &
tune ft_bridge03r995 --bridge-noise 0.3 --bridge-correlation 0.995 --save-every 250 &
wait
EVAL_FLAGS="--per-actor 5"
score shipped_pa5 "$ROOT/models/synth-small"
for name in ft_bridge_ctrl ft_bridge1 ft_bridge03 ft_bridge03r995; do score "$name" "$RUNS/$name"; done
# The bridge shakes more than the straight path (jitter 1.57x real at the folder's smoothing 0.7):
# the smoothing chosen again for γ 0.3 on the same rows (Div's own pairs since 2026-12-25, so the
# 0.7 row is scored again beside the others).
for s in 0.7 0.8 0.85; do score "ft_bridge03_s$s" "$RUNS/ft_bridge03" --smoothing "$s"; done
