#!/usr/bin/env bash
# The long run of issue #26: ARFlow `small` and the diffusion baseline trained side by side (one
# LibTorch thread each), every EVERY steps a packed checkpoint (arflow pack: EMA weights only) kept
# as OUT/<method>/step_<N> (and step_1000, `make demo`'s budget) and evaluated on the test set (arflow eval, recognizer-free: 200 test
# actors; ARFlow with the RE-GUID defaults, the baseline as it samples), one TSV row each in
# OUT/long_run.tsv; the picture of Fréchet, MPJPE and IF against steps is drawn from it
# (scripts/experiments/plot_long_run.py). --resume is exact, so the script can be stopped and started again
# with a larger STEPS: done segments are skipped. With RECOGNIZER (an `arflow recognizer train`
# folder, e.g. models/synth-recognizer) each checkpoint is also scored as the paper scores it
# (--recognizer, 200 pairs x REPEATS repeats): the FID and Acc columns, with those of the real pairs
# and the two trivial baselines; without it those columns stay empty.
#   scripts/experiments/long_run.sh BUILD DATA_DIR OUT [STEPS=20000] [EVERY=2000] [RECOGNIZER] [REPEATS=2]
# METHODS (environment, default "arflow regennet") picks which of the two to train, e.g. METHODS=arflow;
# ARFLOW_FLAGS: more train flags for ARFlow's run when it starts (e.g. "--bridge-noise 1
# --bridge-correlation 0.97"; a resumed run keeps its config); SCORE=0 trains and packs the
# checkpoints without scoring them (scored later, e.g. on the named sets by eval_sets.sh).
# DATA_DIR holds synth_train.h5 and synth_test.h5 (make demo's: arflow synth --train 2000 --test 200 --seed 0).
set -euo pipefail
build=$1 data=$2 out=$3 steps=${4:-20000} every=${5:-2000} recognizer=${6:-} repeats=${7:-2}
arflow="$build/arflow --threads 1"
mkdir -p "$out"
tsv="$out/long_run.tsv"
[ -f "$tsv" ] || printf 'method\tstep\tmpjpe_m\tfrechet\tif_percent\tiv_cm3\tcontact_share\tmirrored_frechet\tmean_frechet\treal_if\tfid\taccuracy\treal_fid\tmirrored_fid\tmean_fid\n' > "$tsv"

row() {  # row METHOD STEP EVAL.json [RECOGNIZER_EVAL.json]: the model row and the reference rows
  python3 - "$@" >> "$tsv" <<'PY'
import json, sys
method, step, path = sys.argv[1:4]
r = json.load(open(path))["rows"]
m = r[1]
cells = [method, step, m["mpjpe_m"], m["frechet"], m["if_percent"], m["iv_cm3"], m.get("contact_share"),
         r[2]["frechet"], r[3]["frechet"], r[0]["if_percent"]]
if len(sys.argv) > 4:  # rows: Real, the model, mirrored known person, mean partner
    g = json.load(open(sys.argv[4]))["rows"]
    cells += [g[1]["fid"]["mean"], g[1]["accuracy"]["mean"], g[0]["fid"]["mean"], g[2]["fid"]["mean"], g[3]["fid"]["mean"]]
else:
    cells += [""] * 5
print("\t".join(str(x) for x in cells))
PY
}

train_and_evaluate() {  # METHOD: its segments, in order
  local method=$1 run="$out/$1/run" first=1
  [ -f "$run/model.pt" ] && first=0
  for s in 1000 $(seq "$every" "$every" "$steps"); do
    local kept="$out/$method/step_$s"
    if [ ! -f "$kept/model.pt" ]; then
      if [ $first = 1 ]; then
        local fresh=()
        # shellcheck disable=SC2206  # ARFLOW_FLAGS is a list of flags
        [ "$method" = arflow ] && fresh=(${ARFLOW_FLAGS:-})
        $arflow train --data "$data/synth_train.h5" --out "$run" --config small --method "$method" --steps "$s" --seed 1 "${fresh[@]}" >> "$out/$method.log" 2>&1
        first=0
      else
        $arflow train --data "$data/synth_train.h5" --out "$run" --config small --method "$method" --steps "$s" --seed 1 --resume >> "$out/$method.log" 2>&1
      fi
      $arflow pack --model "$run" --out "$kept" >> "$out/$method.log" 2>&1
    fi
    if [ "${SCORE:-1}" != 0 ] && ! grep -q "^$method	$s	" "$tsv"; then
      $arflow eval --model "$kept" --data "$data/synth_test.h5" --train-data "$data/synth_train.h5" --samples 200 \
        --json "$kept/eval.json" >> "$out/$method.log" 2>&1
      scored=()
      if [ -n "$recognizer" ]; then
        $arflow eval --model "$kept" --data "$data/synth_test.h5" --train-data "$data/synth_train.h5" --samples 200 \
          --repeats "$repeats" --recognizer "$recognizer" --json "$kept/eval_recognizer.json" >> "$out/$method.log" 2>&1
        scored=("$kept/eval_recognizer.json")
      fi
      row "$method" "$s" "$kept/eval.json" "${scored[@]}"
    fi
  done
}

pids=()
for method in ${METHODS:-arflow regennet}; do
  train_and_evaluate "$method" &
  pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid"; done
[ "${SCORE:-1}" = 0 ] && { echo "long_run: checkpoints in $out/<method>/step_<N>, not scored (SCORE=0)"; exit 0; }
/usr/bin/python3 "$(dirname "$0")/plot_long_run.py" "$tsv" "$out/long_run.png"
echo "long_run: $tsv and $out/long_run.png"
