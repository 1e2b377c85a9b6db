#!/bin/sh
# Issue #49 item 7's contact target, one suspect at a time: the fourth long run's ARFlow (the bridge,
# step 4000) loses contact at the folder's sampling (0.89) that it keeps at β 0 unguided (0.96).
# RE-GUID alone (β 0) and β alone (no guidance), beside those two rows, on the dev set's first 200
# actors with 5 partners each (docs/results.md, "The fourth long run"); then λ_pene 1 with β.
#   scripts/experiments/bridge_contact.sh BUILD SETS LONG_RUN OUT [STEP=4000]
set -eu
BUILD=$1 SETS=$2 LONG_RUN=$3 OUT=$4 STEP=${5:-4000}
RUNS=$LONG_RUN
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
. "$ROOT/scripts/experiments/dev200_lib.sh"
EVAL_FLAGS="--per-actor 5"
arflow="$LONG_RUN/arflow/step_$STEP"
cp "$ROOT/models/synth-small/sampling.json" "$arflow/"
SCORE_MODES=default score "bridge${STEP}_reguid_beta0" "$arflow" --smoothing 0.8 --beta 0
SCORE_MODES=default score "bridge${STEP}_none_beta002" "$arflow" --smoothing 0.8 --guidance none
# Then RE-GUID's push made weaker, β kept: the suspect the rows above leave.
SCORE_MODES=default score "bridge${STEP}_lambda1" "$arflow" --smoothing 0.8 --lambda-pene 1
