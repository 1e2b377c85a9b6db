#!/bin/sh
# Issue #49 items 1 and 7 on the development set: the checkpoints of a long run (long_run.sh, e.g.
# the fourth: ARFlow on the bridge path from scratch beside the diffusion baseline, same data, seed
# and recipe) scored on the dev set's first 200 actors, recognizer-free, with 5 partners per actor
# (the spread per actor). ARFlow at the shipped model's sampling (models/synth-small/sampling.json,
# copied into each checkpoint) with the smoothing chosen for a bridge model (0.8: docs/results.md,
# "Variety that training knows about"), and at β 0 unguided; the baseline as it samples, and with
# the same smoothing and foot lock. A checkpoint not
# there yet is skipped, a JSON already there is kept: run it again as the run goes on.
#   scripts/experiments/long_run_dev200.sh BUILD SETS LONG_RUN OUT [STEPS="2000 4000 10000 20000"]
# SETS: eval_sets.sh's folder; LONG_RUN: long_run.sh's OUT; OUT: the JSON files
# (docs/data/eval/dev200/, named lr4_<method>_step<N>_<sampling>.json). About 3 minutes per JSON.
set -eu
BUILD=$1 SETS=$2 LONG_RUN=$3 OUT=$4 STEPS=${5:-2000 4000 10000 20000}
RUNS=$LONG_RUN
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
. "$ROOT/scripts/experiments/dev200_lib.sh"
EVAL_FLAGS="--per-actor 5"
for step in $STEPS; do
  arflow="$LONG_RUN/arflow/step_$step" baseline="$LONG_RUN/regennet/step_$step"
  if [ -f "$arflow/model.pt" ]; then
    cp "$ROOT/models/synth-small/sampling.json" "$arflow/"
    SCORE_MODES="default b0" score "lr4_arflow_step$step" "$arflow" --smoothing 0.8
  fi
  if [ -f "$baseline/model.pt" ]; then
    SCORE_MODES=default score "lr4_regennet_step$step" "$baseline"
    # The baseline with ARFlow's post-processing (the smoothing and the foot lock apply to any model):
    # the jitter and skate that sampling alone cannot give it.
    SCORE_MODES=default score "lr4_regennet_step${step}_s08" "$baseline" --smoothing 0.8 --foot-lock on
  fi
done
