# shellcheck shell=sh
# Sourced by the dev-200 experiments (smooth_and_grounded.sh, bridge.sh, long_run_dev200.sh,
# bridge_contact.sh): with BUILD, SETS, RUNS,
# OUT and ROOT set, `score` evaluates one row on the development set's first 200 actors,
# recognizer-free, in two samplings (NAME_default.json: the folder's sampling.json, or the flags;
# NAME_b0.json: --guidance none --beta 0), and `tune` fine-tunes the shipped model (--init-from,
# seed 5). EVAL_FLAGS: more flags for every evaluation (e.g. --per-actor 5); SCORE_MODES: the
# samplings to score (default: both; "default" for a model with no guidance, the baseline). The fine-tunes:
# TUNE_STEPS (1000), TUNE_GLOBAL (arflow's own flags, e.g. --threads 1; none) and TUNE_PARALLEL
# (train's, --nproc 2; empty: one process). A file or run already there is kept (resumable).
A="$BUILD/arflow"
mkdir -p "$RUNS" "$OUT"
score() {  # name model [flags]: both samplings of one row (SCORE_MODES: which; "default b0")
  name=$1 model=$2
  shift 2
  for mode in ${SCORE_MODES:-default b0}; do
    [ -f "$OUT/${name}_$mode.json" ] && continue
    extra=""
    [ "$mode" = b0 ] && extra="--guidance none --beta 0"
    # shellcheck disable=SC2086  # EVAL_FLAGS and extra are lists of flags
    $A --threads 1 eval --model "$model" --data "$SETS/dev/synth_test.h5" --train-data "$SETS/demo/synth_train.h5" \
      --reference "$SETS/dev/synth_train.h5" --samples 200 --halves 200 $extra ${EVAL_FLAGS:-} "$@" \
      --json "$OUT/${name}_$mode.json"
  done
}
tune() {  # name [train flags]: TUNE_STEPS steps from the shipped model, seed 5, with its sampling.json
  name=$1
  shift
  # shellcheck disable=SC2086  # TUNE_GLOBAL and TUNE_PARALLEL are lists of flags
  [ -f "$RUNS/$name/model.pt" ] || $A ${TUNE_GLOBAL:-} train --data "$SETS/demo/synth_train.h5" \
    --out "$RUNS/$name" --init-from "$ROOT/models/synth-small" --steps "${TUNE_STEPS:-1000}" --seed 5 \
    ${TUNE_PARALLEL---nproc 2} "$@"
  cp "$ROOT/models/synth-small/sampling.json" "$RUNS/$name/"  # the shipped model's sampling
}
