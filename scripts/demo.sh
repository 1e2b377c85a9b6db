#!/usr/bin/env bash
# make demo: what exists so far, end to end on a fresh machine (deps and build done by make).
# Later parts (synthetic benchmark, training, sampling, viewer) join as they land.
set -euo pipefail
build=${1:-build}
out=demo/out
mkdir -p "$out"
arflow="$build/arflow"
echo "arflow demo: $("$arflow" --version)"
# A hand-made pair: the actor waves its right arm, the reactor (1.5 m ahead, facing the actor) nods.
/usr/bin/python3 - "$out/wave.npy" <<'PY'
import sys, numpy as np
T = 60
t = np.arange(T) / 30.0
pair = np.zeros((T, 56, 6), np.float32)
pair[:, 17, 2] = 1.2                              # actor: right shoulder raises the arm
pair[:, 19, 1] = 0.8 * np.sin(2 * np.pi * 1.5 * t)  # and the elbow waves
pair[:, 0, 4] = np.pi                             # reactor turned to face the actor
pair[:, 55, 5] = 1.5                              # reactor 1.5 m ahead
pair[:, 12, 3] = 0.3 * np.clip(t - 0.3, 0, None) * np.sin(2 * np.pi * t)  # reactor nods back
np.save(sys.argv[1], pair)
PY
"$arflow" info --motion "$out/wave.npy"
"$arflow" fk --motion "$out/wave.npy" --out "$out/wave_joints.npy"
"$arflow" export --motion "$out/wave.npy" --format npz --out "$out/wave_smplx.npz"
echo
echo "not yet available: synth, train, sample with RE-GUID, viewer (see the open issues)."
echo "outputs: $out/wave.npy (pair), $out/wave_joints.npy (joints [T,2,55,3]), $out/wave_smplx.npz (SMPL-X params)"
