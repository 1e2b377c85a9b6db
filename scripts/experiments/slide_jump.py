#!/usr/bin/env python3
"""How far the streamed partner's root moves at the streaming engine's context slides, with and
without the crossfade (`arflow stream --fade`; docs/streaming.md, "No jump at a slide").

  scripts/experiments/slide_jump.py ARFLOW MODEL PAIR.npy... [--fades 0,10,20]

Each pair .npy [T,56,6] (e.g. `arflow data --data roles_test.h5 --key K --out K.npy`) gives its
channels 0:3 to `arflow --threads 1 stream --format f32 --guidance none --beta 0`. The slides of the
default context C (the run's clip length) come at frames C, 1.5C, 2C, ... Printed per fade: the
partner's root step (metres, frame h-1 to h) at the slide frames and at all other frames, and the
largest step in the 20 frames up to and including each slide. numpy only.
"""
import argparse
import json
import os
import subprocess

import numpy as np


def root_steps(arflow, model, person, fade):
    """person [T,56,3] float32 -> the streamed partner's root step into each frame h = 1..T-1, [T-1]."""
    cmd = [arflow, "--threads", "1", "stream", "--model", model, "--guidance", "none", "--beta", "0",
           "--format", "f32", "--fade", str(fade)]
    out = subprocess.run(cmd, input=np.ascontiguousarray(person).tobytes(), capture_output=True, check=True).stdout
    partner = np.frombuffer(out, dtype=np.float32).reshape(-1, 56, 3)
    assert len(partner) == len(person), "the stream skipped frames"
    root = partner[:, 55, :]
    return np.linalg.norm(root[1:] - root[:-1], axis=1)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("arflow")
    p.add_argument("model")
    p.add_argument("pairs", nargs="+")
    p.add_argument("--fades", default="0,10,20")
    a = p.parse_args()
    with open(os.path.join(a.model, "config.json")) as f:
        context = json.load(f)["train"]["clip_frames"]
    print(f"model {a.model}, context {context} frames, {len(a.pairs)} sequences")
    print(f"{'fade':>5} {'at slides: mean':>16} {'max':>8} {'other frames: mean':>19} {'median':>8} {'largest in 20 up to a slide':>28}")
    for fade in [int(x) for x in a.fades.split(",")]:
        at, other, largest = [], [], []
        for path in a.pairs:
            person = np.load(path).astype(np.float32)[:, :, 0:3]
            steps = root_steps(a.arflow, a.model, person, fade)  # steps[h-1]: into frame h
            slides = set(range(context, len(person), max(context // 2, 1)))
            for h in range(1, len(person)):
                (at if h in slides else other).append(steps[h - 1])
            largest += [steps[max(s - 20, 0):s].max() for s in sorted(slides)]
        print(f"{fade:>5} {np.mean(at):>14.4f} m {np.max(at):>6.4f} m {np.mean(other):>17.4f} m {np.median(other):>6.4f} m "
              f"{np.mean(largest):>26.4f} m")


if __name__ == "__main__":
    main()
