#!/usr/bin/env python3
"""How far int8 weights move the generated reaction from fp32's, per joint (issue #30, item 3).

Streams every actor of a test set through two reactors of one run, fp32 and int8, with the run's
default sampling and the same seed, and prints the distance of each generated joint (FK) between
the two: mean, 99th percentile and max over all frames and joints, in cm.

    PYTHONPATH=build/python /usr/bin/python3 scripts/experiments/int8_joint_error.py RUN TEST.h5 [N] [none]

With "none": unguided and beta 0 (deterministic), so that only the weights differ.
"""
import sys

import numpy as np

import arflow


def main():
    run, test = sys.argv[1], sys.argv[2]
    limit = int(sys.argv[3]) if len(sys.argv) > 3 else 0
    sampling = {"guidance": "none", "beta": 0.0} if len(sys.argv) > 4 and sys.argv[4] == "none" else {}
    fp32, int8 = arflow.load(run), arflow.load(run, weights="int8")
    pairs = arflow.read_h5(test)
    names = sorted(pairs)[: limit or None]
    distances = []
    for i, name in enumerate(names):
        actor = np.asarray(pairs[name])[..., 0:3]
        a, b = fp32.reactor(seed=i, **sampling), int8.reactor(seed=i, **sampling)
        ra = np.stack([a.push(f) for f in actor])
        rb = np.stack([b.push(f) for f in actor])
        distances.append(np.linalg.norm(arflow.fk(ra) - arflow.fk(rb), axis=-1).ravel())
    d = np.concatenate(distances) * 100
    how = "unguided, beta 0" if sampling else "the run's default sampling"
    print(f"{run} ({how}): {len(names)} actors of {test}, {d.size} joints: fp32 vs int8 reaction, cm per joint: "
          f"mean {d.mean():.3f}, p99 {np.percentile(d, 99):.3f}, max {d.max():.3f}; over 1 cm: "
          f"{100 * (d > 1).mean():.2f} % of joints, in {sum(int((x * 100 > 1).any()) for x in distances)} actors")


if __name__ == "__main__":
    main()
