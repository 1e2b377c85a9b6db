#!/usr/bin/env bash
# make demo: what exists so far, end to end on a fresh machine (deps and build done by make).
# Training, sampling with RE-GUID and the viewer join as their issues land.
set -euo pipefail
build=${1:-build}
out=demo/out
mkdir -p "$out"
arflow="$build/arflow"
echo "arflow demo: $("$arflow" --version)"
start=$(date +%s)
"$arflow" synth --out "$out/data" --train 400 --test 100 --seed 0
"$arflow" data --data "$out/data/synth_test.h5"
for pick in "N000000A001 push" "N000003A004 hug" "N000005A006 kick"; do
  set -- $pick
  "$arflow" data --data "$out/data/synth_test.h5" --key "$1" --out "$out/$2.npy"
  "$arflow" render --motion "$out/$2.npy" --out "$out/$2.png"
done
"$arflow" info --motion "$out/hug.npy"
"$arflow" fk --motion "$out/hug.npy" --out "$out/hug_joints.npy"
"$arflow" export --motion "$out/hug.npy" --format npz --out "$out/hug_smplx.npz"
echo
echo "demo took $(( $(date +%s) - start )) s after the build."
echo "not yet available: train, sample with RE-GUID, the HTML viewer (see the open issues)."
echo "outputs in $out/: data/synth_{train,test}.h5, push/hug/kick .npy pairs and .png contact sheets,"
echo "  hug_joints.npy (joint positions [T,2,55,3]), hug_smplx.npz (SMPL-X parameters)"
