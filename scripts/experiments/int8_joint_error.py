#!/usr/bin/env python3
"""How far int8 weights move the generated reaction from fp32's, per joint (issue #30, item 3).

Streams every actor of a test set through two reactors of one run, fp32 and int8, with the run's
default sampling and the same seed, and prints the distance of each generated joint (FK) between
the two: mean, 99th percentile and max over all frames and joints, in cm.

    PYTHONPATH=build/python /usr/bin/python3 scripts/experiments/int8_joint_error.py RUN TEST.h5 [N] [none] [EPS]

With "none": unguided and beta 0 (deterministic), so that only the weights differ. With EPS the
second reactor is fp32 too, streaming the actor with Gaussian noise of EPS (radians and metres)
added to every value: how far the stream carries a change of that size (float32's rounding of an
angle of 1 rad is 6e-8), the yardstick for int8's figure.
"""
import sys

import numpy as np

import arflow


def main():
    run, test = sys.argv[1], sys.argv[2]
    limit = int(sys.argv[3]) if len(sys.argv) > 3 else 0
    sampling = {"guidance": "none", "beta": 0.0} if len(sys.argv) > 4 and sys.argv[4] == "none" else {}
    eps = float(sys.argv[5]) if len(sys.argv) > 5 else 0.0
    fp32 = arflow.load(run)
    other = fp32 if eps > 0 else arflow.load(run, weights="int8")
    noise = np.random.default_rng(0)
    pairs = arflow.read_h5(test)
    names = sorted(pairs)[: limit or None]
    distances = []
    for i, name in enumerate(names):
        actor = np.asarray(pairs[name])[..., 0:3]
        a, b = fp32.reactor(seed=i, **sampling), other.reactor(seed=i, **sampling)
        ra = np.stack([a.push(f) for f in actor])
        moved = actor + eps * noise.standard_normal(actor.shape) if eps > 0 else actor
        rb = np.stack([b.push(f.astype(actor.dtype)) for f in moved])
        distances.append(np.linalg.norm(arflow.fk(ra) - arflow.fk(rb), axis=-1).ravel())
    d = np.concatenate(distances) * 100
    how = "unguided, beta 0" if sampling else "the run's default sampling"
    versus = f"fp32 with the actor moved by {eps:g}" if eps > 0 else "int8"
    print(f"{run} ({how}): {len(names)} actors of {test}, {d.size} joints: fp32 vs {versus} reaction, cm per joint: "
          f"mean {d.mean():.3f}, p99 {np.percentile(d, 99):.3f}, max {d.max():.3f}; over 1 cm: "
          f"{100 * (d > 1).mean():.2f} % of joints, in {sum(int((x * 100 > 1).any()) for x in distances)} actors")


if __name__ == "__main__":
    main()
