#!/usr/bin/env python3
"""Why the evaluation's intervals over persons use halves, not a bootstrap (docs/evaluation.md,
"Intervals over the test persons"): on Gaussian features of 64 dimensions, the true standard
deviation of FID over independent test sets of n persons (against one reference of 2000), beside
what a bootstrap over one test set and what random halves of it say. Deterministic (seed 0).

    scripts/experiments/halves_simulation.py [--draws 200]
"""
import argparse

import numpy as np


def fid(a, b):
    """Fréchet distance of Gaussians fitted to a and b (as basic_metrics.cpp: tr sqrt via eigh)."""
    ma, mb = a.mean(0), b.mean(0)
    ca, cb = np.cov(a, rowvar=False), np.cov(b, rowvar=False)
    w, v = np.linalg.eigh(ca)
    root = (v * np.sqrt(np.clip(w, 0, None))) @ v.T
    e = np.clip(np.linalg.eigvalsh(root @ cb @ root), 0, None)
    return ((ma - mb) ** 2).sum() + np.trace(ca) + np.trace(cb) - 2 * np.sqrt(e).sum()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--draws", type=int, default=200, help="test sets, resamples and halves each")
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    d = 64
    mix = rng.normal(size=(d, d)) / np.sqrt(d) * 0.5 + np.eye(d)
    reference = rng.normal(size=(2000, d)) @ mix
    print("persons  true sd   bootstrap sd   halves sd   (FID against one reference of 2000)")
    for n in (200, 1000):
        def draw():
            return rng.normal(size=(n, d)) @ mix + 0.1
        true = [fid(reference, draw()) for _ in range(args.draws)]
        x = draw()
        boot = [fid(reference, x[rng.integers(0, n, n)]) for _ in range(args.draws)]
        half = [fid(reference, x[rng.permutation(n)[: n // 2]]) for _ in range(args.draws)]
        print(f"{n:7d}  {np.std(true):7.3f}   {np.std(boot):12.3f}   {np.std(half):9.3f}")


if __name__ == "__main__":
    main()
