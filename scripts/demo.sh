#!/usr/bin/env bash
# make demo: synthesise the benchmark; draw reactions with the shipped model (models/synth-small,
# trained for models/README.md's steps) within a minute of the build; then train a short run of
# our own (2,000 steps of `small` in two processes, about 6 minutes on 2 cores) to show training,
# and evaluate both against two trivial baselines. Ends by writing demo/out/viewer.html (every
# generated reaction next to the real one) and a GIF. Sampling uses RE-GUID (the default:
# lambda_pene 2, zeta 0.5, w 0.7, beta 0.001, or what the model folder's sampling.json says:
# models/synth-small samples with beta 0.02, its noise correlated 0.97 from frame to frame); the
# evaluation prints the intersection frequency / volume next to the real data's.
set -euo pipefail
build=${1:-build}
out=demo/out
shipped=models/synth-small
mkdir -p "$out"
arflow="$build/arflow --threads 1"   # 1 intra-op thread trains 2x faster than 2 here (docs/benchmarks.md)
echo "arflow demo: $($arflow --version)"
start=$(date +%s)
$arflow synth --out "$out/data" --train 2000 --test 200 --seed 0

# 1. The shipped model draws four test actors' reactions (and one actor from a reaction).
viewer_inputs=()
for pick in "N000000A001 push" "N000003A004 hug" "N000005A006 kick" "N000001A002 punch"; do
  set -- $pick
  viewer_inputs+=(--motion "$out/$2_generated.npy" --motion "$out/$2_truth.npy")
  $arflow data --data "$out/data/synth_test.h5" --key "$1" --out "$out/$2_truth.npy"
  $arflow sample --model "$shipped" --actor "$out/$2_truth.npy" --out "$out/$2_generated.npy" --steps 5
  $arflow render --motion "$out/$2_truth.npy" --out "$out/$2_truth.png"
  $arflow render --motion "$out/$2_generated.npy" --out "$out/$2_generated.png"
done
$arflow export --motion "$out/hug_generated.npy" --format npz --out "$out/hug_generated_smplx.npz"
$arflow export --motion "$out/hug_generated.npy" --format bvh --out "$out/hug_generated.bvh"
$arflow render --motion "$out/hug_generated.npy" --out "$out/hug_generated.gif"
$arflow render "${viewer_inputs[@]}" --out "$out/viewer.html" --title "arflow demo: reactions by models/synth-small and the real ones"
echo
echo "demo: reactions by the shipped model after $(( $(date +%s) - start )) s: $(cd "$out" && pwd)/viewer.html"
echo
$arflow eval --model "$shipped" --data "$out/data/synth_test.h5" --train-data "$out/data/synth_train.h5" \
  --samples 200 --json "$out/eval_shipped.json" | tee "$out/eval_shipped.txt"

# 2. A short run of our own: 2,000 steps of `small`, with --origin either so that it also runs
#    backwards (reaction -> action, never reading the actor); either turns the frame-owner token on.
#    2,000 steps, not 1,000: at 1,000 the online model has not learnt the reverse direction yet and
#    its actors lose to the mean partner (docs/results.md, "The reverse direction at the demo's
#    budget"). Two processes of one thread each (--nproc 2) train about twice as fast as one here.
#    Not --x0-joint-terms on: with it the forward sampler of an either model drifts off
#    (docs/results.md, "The frame owner").
resume=()
[ -f "$out/run/model.pt" ] && resume=(--resume)
$arflow train --data "$out/data/synth_train.h5" --out "$out/run" --config small --origin either --steps 2000 \
  --nproc 2 "${resume[@]}"
$arflow sample --model "$out/run" --actor "$out/hug_truth.npy" --out "$out/hug_own_run.npy" --steps 5
$arflow eval --model "$out/run" --data "$out/data/synth_test.h5" --train-data "$out/data/synth_train.h5" \
  --samples 200 --json "$out/eval.json" | tee "$out/eval.txt"
$arflow eval --model "$out/run" --data "$out/data/synth_test.h5" --train-data "$out/data/synth_train.h5" \
  --samples 200 --guidance none --beta 0 --json "$out/eval_unguided.json" | tee "$out/eval_unguided.txt"
$arflow sample --model "$out/run" --actor "$out/hug_truth.npy" --reverse --out "$out/hug_reverse.npy" --steps 5
$arflow eval --model "$out/run" --data "$out/data/synth_test.h5" --train-data "$out/data/synth_train.h5" \
  --samples 200 --reverse --json "$out/eval_reverse.json"
viewer_inputs+=(--motion "$out/hug_own_run.npy" --motion "$out/hug_reverse.npy")
$arflow render "${viewer_inputs[@]}" --out "$out/viewer.html" \
  --title "arflow demo: reactions by models/synth-small, the real ones, then the demo's own run (a hug, and an actor generated from its reaction)"
echo
echo "demo took $(( $(date +%s) - start )) s after the build."
# The IF % and IV cm3 columns of the real row and of the model row (Skate and Jitter follow them, then Contact).
physical() { awk -v row="$2" '$1 == row { n = NF; print "IF " $(n-4) " %, IV " $(n-3) " cm3, contact " $n ; exit }' "$1"; }
echo "body intersection (200 test actors): real $(physical "$out/eval_shipped.txt" real)"
echo "  models/synth-small with RE-GUID: $(physical "$out/eval_shipped.txt" arflow)"
echo "  the demo's own 2,000-step run, unguided: $(physical "$out/eval_unguided.txt" arflow)   RE-GUID: $(physical "$out/eval.txt" arflow)"
echo "outputs in $out/: data/ (benchmark), *_truth/_generated .npy + .png (models/synth-small; actor blue, reactor green),"
echo "  hug_generated.gif, hug_generated_smplx.npz (SMPL-X parameters), hug_generated_{actor,reactor}.bvh (Blender: File > Import > BVH),"
echo "  eval_shipped.json (models/synth-small, RE-GUID); run/ (the demo's own model: model.pt, log.jsonl, loss.html),"
echo "  hug_own_run.npy (its reaction), eval.json (RE-GUID), eval_unguided.json, eval_reverse.json, hug_reverse.npy (a generated actor)"
echo
echo "open the viewer: $(cd "$out" && pwd)/viewer.html"
