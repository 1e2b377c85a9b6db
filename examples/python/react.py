#!/usr/bin/env python3
"""Three reactions to one actor, from Python (docs/python.md).

Loads the shipped model (models/synth-small), takes an actor from a BVH file or from the synthetic
benchmark, generates three reactions that differ through stochastic sampling (beta), reports each
one's intersection with the actor (IF, IV), and writes a viewer page with all of them.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/react.py [--actor A.bvh] [--out DIR]
"""
import argparse
import os
import time

import numpy as np

import arflow

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--model", default=os.path.join(HERE, "..", "..", "models", "synth-small"), help="run folder")
    p.add_argument("--actor", help="a BVH of one person on the SMPL-X skeleton (default: a benchmark hug)")
    p.add_argument("--action", default="hug", help="the benchmark class when no --actor is given")
    p.add_argument("--beta", type=float, default=0.1, help="stochastic sampling: how much the reactions differ")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default="react_out", help="folder for reactions.npy and viewer.html")
    a = p.parse_args()

    model = arflow.load(os.path.normpath(a.model))
    print(f"model: {model}")
    if a.actor:
        actor, truth = arflow.read_bvh(a.actor), None
        source = a.actor
    else:
        truth, name, style = arflow.benchmark_pair(a.action, seed=a.seed)
        actor, source = truth[..., :3].copy(), f"benchmark {name} (style {style}, seed {a.seed})"
    print(f"actor: {source}, {actor.shape[0]} frames")

    started = time.monotonic()
    pairs = model.sample(actor, count=3, beta=a.beta, seed=a.seed)  # [3,T,56,6]
    print(f"3 reactions in {time.monotonic() - started:.2f} s (beta {a.beta})")
    joints = arflow.fk(pairs)[:, :, 1]  # the reactors' joints [3,T,55,3]
    spread = np.mean([np.linalg.norm(joints[i] - joints[j], axis=-1).mean() for i in range(3) for j in range(i)])
    print(f"mean joint distance between the reactions: {100 * spread:.1f} cm")
    for k, pair in enumerate(pairs):
        m = arflow.physics.intersection(pair)
        print(f"reaction {k + 1}: IF {m['if_percent']:.1f} %, IV {m['iv_cm3']:.0f} cm^3")
    if truth is not None:
        m = arflow.physics.intersection(truth)
        print(f"the benchmark's own reactor: IF {m['if_percent']:.1f} %, IV {m['iv_cm3']:.0f} cm^3")

    os.makedirs(a.out, exist_ok=True)
    np.save(os.path.join(a.out, "reactions.npy"), pairs)
    motions = {f"reaction {k + 1}": pair for k, pair in enumerate(pairs)}
    if truth is not None:
        motions["benchmark reactor"] = truth
    arflow.write_viewer(os.path.join(a.out, "viewer.html"), motions, title=f"arflow: reactions to {source}")
    print(f"wrote {a.out}/reactions.npy and {a.out}/viewer.html")


if __name__ == "__main__":
    main()
