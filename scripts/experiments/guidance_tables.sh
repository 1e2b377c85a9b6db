#!/usr/bin/env bash
# The guidance tables of docs/results.md (paper Tab. 5, D.1, C.1, D.2 on our benchmark): runs
# `arflow eval` for each setting and writes OUT/<setting>.json and OUT/tables.md.
#   scripts/experiments/guidance_tables.sh BUILD_DIR MODEL_RUN DATA_DIR OUT_DIR [SAMPLES]
# DATA_DIR holds synth_test.h5 and synth_train.h5 (arflow synth). Every run uses --seed 0.
# RECOGNIZER=DIR (environment; e.g. models/synth-recognizer): each setting is also scored by the
# recognizer (SAMPLES pairs, one repeat), which adds the FID and Acc columns.
set -euo pipefail
build=$1 model=$2 data=$3 out=$4 samples=${5:-100}
recognizer=${RECOGNIZER:-}
mkdir -p "$out"
run() {  # name, then sampling flags
  local name=$1; shift
  echo "== $name: $*" >&2
  [ -s "$out/$name.json" ] || "$build/arflow" eval --model "$model" --data "$data/synth_test.h5" --train-data "$data/synth_train.h5" \
    --samples "$samples" --seed 0 --json "$out/$name.json" "$@" > "$out/$name.txt" 2>&1
  [ -z "$recognizer" ] || [ -s "$out/$name.recognizer.json" ] || "$build/arflow" eval --model "$model" \
    --data "$data/synth_test.h5" --recognizer "$recognizer" --samples "$samples" --repeats 1 --seed 0 \
    --json "$out/$name.recognizer.json" "$@" > "$out/$name.recognizer.txt" 2>&1
}
run none --guidance none --beta 0
run reguid_l2_w0.7 --guidance re-guid --lambda-pene 2 --w 0.7 --beta 0
run traditional_l2 --guidance traditional --lambda-pene 2 --beta 0
for l in 0 1 5 10; do run "reguid_l${l}_w0.7" --guidance re-guid --lambda-pene $l --w 0.7 --beta 0; done
for w in 0 0.1 0.3 0.5 0.9 1; do run "reguid_l2_w$w" --guidance re-guid --lambda-pene 2 --w $w --beta 0; done
for b in 0.001 0.01 0.02 0.05; do run "reguid_beta$b" --guidance re-guid --beta $b; done
run reguid_foot0.5 --guidance re-guid --lambda-pene 2 --w 0.7 --beta 0 --lambda-foot 0.5
run reguid_head --guidance re-guid --lambda-pene 2 --w 0.7 --beta 0 --x0-from head
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
def load(name):
    with open(os.path.join(out, name + ".json")) as f:
        j = json.load(f)
    j["_name"] = name
    return j
def row(j, i=1):
    r = j["rows"][i]
    return r
scored = os.path.exists(os.path.join(out, "none.recognizer.json"))
def line(label, j, i=1, time=True):
    r = row(j, i)
    cells = [label, "%.2f" % r["if_percent"], "%.1f" % r["iv_cm3"], "%.2f" % r["frechet"], "%.3f" % r["mpjpe_m"],
             "%.3f" % r["diversity"], "%.3f" % r["skate_cm"]]
    if scored:  # the recognizer's FID and Acc of the same setting (its json: name.recognizer.json)
        g = load(j["_name"] + ".recognizer")["rows"][i]
        cells += ["-" if g["fid"] is None else "%.2f" % g["fid"]["mean"], "%.3f" % g["accuracy"]["mean"]]
    cells.append("%.3f" % j["ms_per_step_per_sequence"] if time and i == 1 else "")
    return "| " + " | ".join(cells) + " |"
head = ("| setting | IF % | IV cm³ | Fréchet | MPJPE m | Div. | Skate cm | " + ("FID | Acc | " if scored else "") +
        "ms/step/seq |\n|---|---|---|---|---|---|---|---|" + ("---|---|" if scored else ""))
none = load("none")
lines = ["# Guidance tables", "", "model: %s (step %d), %d test sequences x %d frames, %d Euler steps, seed 0" %
         (none["model"], none["model_step"], none["sequences"], none["frames"], none["steps"]), ""]
lines += ["## RE-GUID vs traditional vs none (Tab. 5)", "", head, line("real (test)", none, 0, False),
          line("none", none), line("re-guid (lambda 2, w 0.7)", load("reguid_l2_w0.7")),
          line("traditional (lambda 2)", load("traditional_l2")), ""]
lines += ["## lambda_pene sweep, w = 0.7 (Tab. D.1)", "", head]
lines += [line("lambda %s" % l, load("reguid_l%s_w0.7" % l)) for l in ["0", "1", "2", "5", "10"]] + [""]
lines += ["## w sweep, lambda_pene = 2 (Tab. D.1)", "", head]
lines += [line("w %s" % w, load("reguid_l2_w%s" % w)) for w in ["0", "0.1", "0.3", "0.5", "0.7", "0.9", "1"]] + [""]
lines += ["## beta sweep, re-guid lambda 2 w 0.7 (Tab. C.1)", "", head, line("beta 0", load("reguid_l2_w0.7"))]
lines += [line("beta %s" % b, load("reguid_beta%s" % b)) for b in ["0.001", "0.01", "0.02", "0.05"]] + [""]
lines += ["## foot-slide term (Tab. D.2)", "", head, line("lambda_foot 0", load("reguid_l2_w0.7")),
          line("lambda_foot 0.5", load("reguid_foot0.5")), ""]
lines += ["## x0_hat for RE-GUID: Eq. 11 vs the x0 head", "", head, line("eq11", load("reguid_l2_w0.7")),
          line("head", load("reguid_head")), ""]
with open(os.path.join(out, "tables.md"), "w") as f:
    f.write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
