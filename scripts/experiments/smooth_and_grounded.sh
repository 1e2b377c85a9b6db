#!/bin/sh
# Issue #49 item 3 (smooth and grounded), the dev set's first 200 actors, recognizer-free
# (docs/results.md, "Smooth and grounded"): the shipped model with --smoothing S (without the foot
# lock its sampling.json has asked for since; then with it), and 1000-step
# fine-tunes of it (--init-from) with the acceleration and planted-foot terms against a control.
#   scripts/experiments/smooth_and_grounded.sh BUILD SETS RUNS OUT
# SETS: eval_sets.sh's folder (demo = the training set, dev = seed 101); RUNS: a folder for the
# fine-tunes (resumable: a finished run is kept); OUT: the JSON files, one per row and sampling
# (NAME_default.json: the folder's sampling; NAME_b0.json: --guidance none --beta 0).
# About 4 minutes per fine-tune with two processes and 2 minutes per evaluation on 2 cores.
set -eu
BUILD=$1 SETS=$2 RUNS=$3 OUT=$4
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
. "$ROOT/scripts/experiments/dev200_lib.sh"
tune_and_score() {  # name [train flags]
  tune "$@"
  score "$1" "$RUNS/$1" --smoothing 0 --foot-lock off
}
for s in 0 0.5 0.6 0.65 0.7; do score "shipped_s$s" "$ROOT/models/synth-small" --smoothing "$s" --foot-lock off; done
# The foot lock at S 0.7 (docs/physics.md). shipped_s0.7_lock_reach012_default.json was made so from a
# build with kFootLockReach = 0.12 (foot_lock.h), the one other hold limit tried.
score shipped_s0.7_lock "$ROOT/models/synth-small" --smoothing 0.7 --foot-lock on
tune_and_score ft_ctrl
tune_and_score ft_acc5 --lambda-acc 5
tune_and_score ft_plant5 --lambda-plant 5
tune_and_score ft_acc5_plant5 --lambda-acc 5 --lambda-plant 5
tune_and_score ft_acc5_t6 --lambda-acc 5 --motion-terms-from 0.6
tune_and_score ft_plant5_t6 --lambda-plant 5 --motion-terms-from 0.6
tune_and_score ft_both5_t6 --lambda-acc 5 --lambda-plant 5 --motion-terms-from 0.6
