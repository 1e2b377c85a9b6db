#!/usr/bin/env bash
# make demo: synthesise the benchmark, train the `small` ARFlow model (about 8 minutes on 2 cores),
# sample reactions for a few test actors, evaluate against two trivial baselines, draw pictures.
# Ends by writing demo/out/viewer.html (every generated reaction next to the real one) and a GIF.
# Sampling uses RE-GUID (the default: lambda_pene 2, zeta 0.5, w 0.7, beta 0.001); the evaluation
# runs with and without it and prints the intersection frequency / volume of both next to the real
# data's.
set -euo pipefail
build=${1:-build}
out=demo/out
mkdir -p "$out"
arflow="$build/arflow --threads 1"   # 1 intra-op thread trains 2x faster than 2 here (docs/benchmarks.md)
echo "arflow demo: $($arflow --version)"
start=$(date +%s)
$arflow synth --out "$out/data" --train 2000 --test 200 --seed 0
if [ -f "$out/run/model.pt" ]; then
  $arflow train --data "$out/data/synth_train.h5" --out "$out/run" --config small --steps 1000 --resume
else
  $arflow train --data "$out/data/synth_train.h5" --out "$out/run" --config small --steps 1000
fi
viewer_inputs=()
for pick in "N000000A001 push" "N000003A004 hug" "N000005A006 kick" "N000001A002 punch"; do
  set -- $pick
  viewer_inputs+=(--motion "$out/$2_generated.npy" --motion "$out/$2_truth.npy")
  $arflow data --data "$out/data/synth_test.h5" --key "$1" --out "$out/$2_truth.npy"
  $arflow sample --model "$out/run" --actor "$out/$2_truth.npy" --out "$out/$2_generated.npy" --steps 5
  $arflow render --motion "$out/$2_truth.npy" --out "$out/$2_truth.png"
  $arflow render --motion "$out/$2_generated.npy" --out "$out/$2_generated.png"
done
$arflow eval --model "$out/run" --data "$out/data/synth_test.h5" --train-data "$out/data/synth_train.h5" \
  --samples 200 --json "$out/eval.json" | tee "$out/eval.txt"
$arflow eval --model "$out/run" --data "$out/data/synth_test.h5" --train-data "$out/data/synth_train.h5" \
  --samples 200 --guidance none --beta 0 --json "$out/eval_unguided.json" | tee "$out/eval_unguided.txt"
# Reverse: the same model generates the actor of the real hug's reactor (the actor is never read).
$arflow sample --model "$out/run" --actor "$out/hug_truth.npy" --reverse --out "$out/hug_reverse.npy" --steps 5
$arflow eval --model "$out/run" --data "$out/data/synth_test.h5" --train-data "$out/data/synth_train.h5" \
  --samples 200 --reverse --json "$out/eval_reverse.json"
viewer_inputs+=(--motion "$out/hug_reverse.npy")
$arflow export --motion "$out/hug_generated.npy" --format npz --out "$out/hug_generated_smplx.npz"
$arflow export --motion "$out/hug_generated.npy" --format bvh --out "$out/hug_generated.bvh"
$arflow render --motion "$out/hug_generated.npy" --out "$out/hug_generated.gif"
$arflow render "${viewer_inputs[@]}" --out "$out/viewer.html" --title "arflow demo: generated reactions and the real ones"
echo
echo "demo took $(( $(date +%s) - start )) s after the build."
# The IF % and IV cm3 columns of the real row and of the model row, guided and not.
physical() { awk -v row="$2" '$1 == row { n = NF; print "IF " $(n-2) " %, IV " $(n-1) " cm3" ; exit }' "$1"; }
echo "body intersection (200 test actors): real $(physical "$out/eval.txt" real)"
echo "  unguided: $(physical "$out/eval_unguided.txt" arflow)   RE-GUID: $(physical "$out/eval.txt" arflow)"
echo "outputs in $out/: data/ (benchmark), run/ (model.pt, log.jsonl, loss.html), *_truth/_generated .npy + .png"
echo "  (actor blue, reactor green), eval.json (RE-GUID), eval_unguided.json, eval_reverse.json, hug_reverse.npy (a generated actor),"
echo "  hug_generated_smplx.npz (SMPL-X parameters),"
echo "  hug_generated_{actor,reactor}.bvh (Blender: File > Import > BVH), hug_generated.gif"
echo
echo "open the viewer: $(cd "$out" && pwd)/viewer.html"
