"""Physical metrics of pairs (docs/physics.md), as `arflow eval` computes them.

A pair is [T,56,6] or [N,T,56,6] (numpy or torch), with the actor in channels 0:3 and the reactor
in 3:6. The bodies are capsules on the skeleton's bones. Skate and jitter are the reactor's, the
person `arflow eval` generates.
"""

from . import _arflow


def _tensor(x):
    from . import _tensor as to_tensor  # the package's conversion (numpy or torch)

    return to_tensor(x, "pair")[0]


def metrics(pair, smplx=None):
    """All of them: {"iv_cm3", "if_percent", "skate_cm", "jitter_mm", "frames"}. IV is the
    intersection volume per frame (Eq. 25, cm^3). IF is the share of frames whose bodies
    intersect (Eq. 26, %). Skate is the mean horizontal move of a foot in contact (cm). Jitter is
    the mean length of a joint's acceleration (mm/frame^2)."""
    return dict(_arflow.physics_metrics(_tensor(pair), "" if smplx is None else str(smplx)))


def intersection(pair, smplx=None):
    """{"if_percent", "iv_cm3"}: how often and how deeply the two bodies intersect."""
    m = metrics(pair, smplx)
    return {"if_percent": m["if_percent"], "iv_cm3": m["iv_cm3"]}


def skate(pair, smplx=None):
    """The reactor's foot skate, in cm."""
    return metrics(pair, smplx)["skate_cm"]
