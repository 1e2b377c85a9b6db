#!/bin/sh
# The evaluation's named sets (docs/evaluation.md, "The named sets") and one model's rows on one of
# them, with the one reference, the halves over persons and the alone recognizer:
#   scripts/experiments/eval_sets.sh BUILD SETS NAME MODEL OUT.json [eval flags...]
# SETS: a folder for the sets (made when missing: dev = seed 101, held = seed 2027, 2000 reference
# pairs and 1000 test persons each; demo = seed 0, make demo's). NAME: dev, held or demo. The
# training set (the baselines' rows) is always demo's synth_train.h5, the reference NAME's
# synth_train.h5. A held-out reading is appended to docs/data/heldout_reads.tsv, so that each
# choice is scored there once, visibly. SAMPLES / REPEATS / HALVES (environment) default to 1000 / 2
# / 200. About 6 minutes a row with two threads (1000 persons).
set -eu
BUILD=$1 SETS=$2 NAME=$3 MODEL=$4 OUT=$5
shift 5
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
A="$BUILD/arflow --threads ${THREADS:-2}"
make_set() {  # name seed train test
  [ -f "$SETS/$1/synth_test.h5" ] || $A synth --out "$SETS/$1" --train "$3" --test "$4" --seed "$2"
}
make_set demo 0 2000 200
make_set dev 101 2000 1000
make_set held 2027 2000 1000
case "$NAME" in
  demo | dev | held) ;;
  *) echo "eval_sets.sh: NAME must be demo, dev or held" >&2; exit 2 ;;
esac
ALONE=$ROOT/models/synth-recognizer-alone
for flag in "$@"; do [ "$flag" = "--reverse" ] && ALONE=${ALONE_ACTOR:-$ROOT/models/synth-recognizer-alone-actor}; done
$A eval --model "$MODEL" --data "$SETS/$NAME/synth_test.h5" --train-data "$SETS/demo/synth_train.h5" \
  --reference "$SETS/$NAME/synth_train.h5" --recognizer "$ROOT/models/synth-recognizer" --alone-recognizer "$ALONE" \
  --samples "${SAMPLES:-1000}" --repeats "${REPEATS:-2}" --halves "${HALVES:-200}" --json "$OUT" "$@"
if [ "$NAME" = held ]; then
  printf '%s\t%s\t%s\t%s\n' "$(date -u +%Y-%m-%d)" held "$MODEL" "$(basename "$OUT") $*" >> "$ROOT/docs/data/heldout_reads.tsv"
fi
