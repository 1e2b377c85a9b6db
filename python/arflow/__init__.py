"""arflow: human action-to-reaction motion synthesis (ARFlow) from Python.

The same C++ library as the ``arflow`` command line, with the same defaults, readers and writers.
It uses the same libtorch as Debian's PyTorch (python3-torch), so tensors are shared, not copied.

Motion layout (ReGenNet's, docs/conventions.md): one frame of one person is 56 rows of 3 numbers.
Rows 0..54 are the SMPL-X joint rotations as axis-angle vectors (radians), and row 55 is the root
translation in metres (y up). A person is ``[T,56,3]``. A pair is ``[T,56,6]``, with the actor in
channels 0:3 and the reactor in 3:6. Everything runs at 30 frames per second.

Arrays go in as numpy arrays or torch tensors. A call returns what it was given: a numpy array for
numpy input and a tensor for tensor input. A bad input raises ``ValueError`` with the command line's
one-line message. A missing file raises ``FileNotFoundError``. Ctrl-C raises ``KeyboardInterrupt``.
Long calls release the GIL, so other Python threads keep running.

    import arflow
    model = arflow.load("models/synth-small")
    pair = model.sample(actor)               # actor [T,56,3] -> pair [T,56,6]
    r = model.reactor()                      # the streaming engine: one frame in, one frame out
    reaction_frame = r.push(actor[0])        # [56,3] -> [56,3]
"""

import json as _json

import numpy as _np
import torch as _torch  # first: it registers the tensor type the native module converts

from . import _arflow
from . import physics

__version__ = _arflow.__version__
__all__ = ["load", "Model", "Reactor", "fk", "physics", "read_h5", "read_bvh", "write_bvh", "export_npz",
           "write_viewer", "evaluate", "default_sampling", "benchmark_pair", "benchmark_classes"]


def default_sampling():
    """The library's sampling defaults (the paper's: 5 steps, RE-GUID, beta 0.001), as a dict."""
    return dict(_arflow.default_sampling())


def _tensor(x, name):
    """(float32 tensor, whether x was numpy). A float32 C-contiguous array is shared, not copied."""
    if isinstance(x, _torch.Tensor):
        return x, False
    if isinstance(x, _np.ndarray):
        if x.dtype.kind != "f":
            raise ValueError(f"{name}: must hold floating-point numbers, not {x.dtype}")
        return _torch.from_numpy(_np.ascontiguousarray(x, dtype=_np.float32)), True
    raise ValueError(f"{name}: must be a numpy array or a torch tensor, not {type(x).__name__}")


def _back(t, as_numpy):
    return t.numpy() if as_numpy else t


def _path(p):
    return "" if p is None else str(p)


def _sampling(steps, guidance, lambda_pene, zeta, zeta_touch, w, lambda_foot, beta, beta_correlation, x0_from,
              smoothing=None, foot_lock=None):
    return _arflow.SamplingRequest(steps=steps, guidance=guidance, lambda_pene=lambda_pene, zeta=zeta,
                                   zeta_touch=zeta_touch, w=w, lambda_foot=lambda_foot, beta=beta,
                                   beta_correlation=beta_correlation, x0_from=x0_from, smoothing=smoothing,
                                   foot_lock=foot_lock)


_SAMPLING_DOC = """
        steps: Euler steps, which is the number of network evaluations (the paper uses 5).
        guidance: "re-guid" (Alg. 2, the paper's), "traditional" (Alg. 1) or "none".
        lambda_pene, zeta, zeta_touch, w, lambda_foot: guidance's strength, its safe distance in
            units of 0.1 m, the safe distance where hands are involved, RE-GUID's reprojection
            weight, and the foot-slide weight (docs/physics.md).
        beta: stochastic sampling (Eq. 16-17), in [0, 1]. beta_correlation: the correlation of
            beta's noise from frame to frame, in [0, 1].
        x0_from: "eq11" (the paper's) or "head" (the model's x0 head).
        smoothing: ours, in [0, 1): each output frame is smoothing x the previous one + (1 -
            smoothing) x the network's (causal; a delay of s/(1-s) frames on steady motion).
        foot_lock: ours, True or False: hold a foot where it stands while it touches the floor, by
            bending that leg (two-bone IK; causal, docs/physics.md).
        guidance, beta, beta_correlation, smoothing and foot_lock left as None take the run's own defaults (its
        sampling.json, as `arflow sample` does), and otherwise the library's (default_sampling()).
"""


class Reactor:
    """A streaming session (docs/streaming.md). Push one frame of the known person and get the
    partner's frame back at once, without the future. The output equals offline sampling up to
    the first slide of the context."""

    def __init__(self, native):
        self._native = native

    def push(self, frame):
        """frame: [56,3], the known person's frame in world coordinates -> [56,3], the partner's."""
        t, as_numpy = _tensor(frame, "frame")
        return _back(self._native.push(t), as_numpy)

    @staticmethod
    def push_batch(sessions, frames):
        """One frame for each session at once: frames [S,56,3] -> [S,56,3]. The sessions are
        Reactors of one model with the same steps, direction and guidance."""
        t, as_numpy = _tensor(frames, "frames")
        return _back(_arflow.Reactor.push_batch([s._native for s in sessions], t), as_numpy)

    def reset(self):
        """Forgets every frame: the next push starts a new clip, in a new clip frame."""
        self._native.reset()

    @property
    def frames(self):
        """Frames pushed since the start or the last reset."""
        return self._native.frames

    @property
    def context(self):
        """The most frames the session keeps."""
        return self._native.context


class Model:
    """A trained run folder (arflow train, or a shipped one such as models/synth-small)."""

    def __init__(self, native):
        self._native = native
        self.config = _json.loads(native.config_json)  #: the run's config.json, as a dict

    @property
    def step(self):
        """Training steps the weights have had."""
        return self._native.step

    @property
    def dir(self):
        return self._native.dir

    def __repr__(self):
        return f"arflow.Model({self.dir!r}: {self._native.description}, step {self.step})"

    def sample(self, actor, steps=5, guidance=None, lambda_pene=2.0, zeta=0.5, zeta_touch=0.0, w=0.7,
               lambda_foot=0.0, beta=None, beta_correlation=None, x0_from="eq11", count=1, reverse=False, seed=0,
               label=-1, smoothing=None, foot_lock=None):
        """Generates the reaction to an actor, or with reverse=True the action that led to a
        reaction, exactly as `arflow sample` does with the same options and seed.

        actor: a person [T,56,3], persons [B,T,56,3], or a pair [T,56,6] (its actor is used; with
            reverse, its reactor).
        Returns pairs in the file layout, with the known person and the generated one in their
        channels: [T,56,6], or [K,T,56,6] for count K > 1, [B,T,56,6] for a batch, and
        [B,K,T,56,6] for both.
        count: partners per actor. seed: the random numbers of beta (torch's generator is seeded for
            this call and then put back). label: the action for a label-conditioned model.
        """
        t, as_numpy = _tensor(actor, "actor")
        request = _sampling(steps, guidance, lambda_pene, zeta, zeta_touch, w, lambda_foot, beta, beta_correlation,
                            x0_from, smoothing, foot_lock)
        return _back(self._native.sample(t, request, count, reverse, seed, label), as_numpy)

    def reactor(self, steps=5, guidance=None, lambda_pene=2.0, zeta=0.5, zeta_touch=0.0, w=0.7, beta=None,
                beta_correlation=None, x0_from="eq11", reverse=False, context=0, fade=10, seed=0, label=-1,
                smoothing=None, foot_lock=None):
        """A streaming session on this model (ARFlow runs only), as `arflow stream`.

        context: the most frames kept (0: the run's training clip length). fade: the frames of
        crossfade before each slide of the context. seed: the session's own generator for beta.
        Traditional guidance and the foot-slide term need the future and are refused.
        """
        request = _sampling(steps, guidance, lambda_pene, zeta, zeta_touch, w, 0.0, beta, beta_correlation, x0_from,
                            smoothing, foot_lock)
        return Reactor(_arflow.Reactor(self._native, request, reverse, context, fade, seed, label))


Model.sample.__doc__ += _SAMPLING_DOC
Model.reactor.__doc__ += _SAMPLING_DOC


def load(run_dir, device="cpu", smplx=None, weights="fp32"):
    """Loads a run folder (config.json and model.pt). device is "cpu" or "cuda". smplx is a
    SMPLX_NEUTRAL.npz whose rest joints guidance uses (default: the built-in adult skeleton).
    weights is "fp32" (as trained) or "int8": each linear layer of G rounded per output row, as
    `--weights int8`; reactors then read the int8 bytes, sample computes the same rounded model."""
    return Model(_arflow.Model(str(run_dir), device, _path(smplx), weights))


def fk(motion, smplx=None):
    """Forward kinematics, as `arflow fk`: a person [...,T,56,3] -> joints [...,T,55,3] in metres;
    a pair [...,T,56,6] -> [...,T,2,55,3] (actor, reactor)."""
    t, as_numpy = _tensor(motion, "motion")
    return _back(_arflow.fk(t, _path(smplx)), as_numpy)


class Dataset(dict):
    """key -> motion [T,56,6] float32 (numpy), in the file's order, with .classes (the class
    names) and .labels (key -> 0-based class)."""

    classes = ()
    labels = {}


def read_h5(path, skip_bad=False):
    """A ReGenNet-format dataset (.h5: NTU120-AS, Chi3D-AS or arflow synth), as the command line
    reads it: a Dataset, a dict of key -> pair [T,56,6]. skip_bad skips bad sequences with a
    warning; otherwise the first one raises ValueError naming the file and key."""
    keys, motions, labels, classes = _arflow.read_h5(str(path), skip_bad)
    d = Dataset((k, m.numpy()) for k, m in zip(keys, motions))
    d.classes = tuple(classes)
    d.labels = dict(zip(keys, labels))
    return d


def read_bvh(path, smplx=None, return_fps=False):
    """A BVH of one person -> person [T,56,3] (numpy), and its frame rate with return_fps=True.
    A file on the SMPL-X skeleton (arflow export --format bvh, or edited in Blender) is read as it
    is, at its own frame rate; any other skeleton (CMU, Mixamo, Biovision, SMPL names) is
    retargeted to SMPL-X at 30 fps, as `arflow retarget` does (docs/io.md)."""
    person, fps = _arflow.read_bvh(str(path), _path(smplx))
    return (person.numpy(), fps) if return_fps else person.numpy()


def write_bvh(path, person, fps=30.0, smplx=None):
    """Writes a person [T,56,3] as a BVH on the SMPL-X skeleton (Blender, Unity, MotionBuilder)."""
    t, _ = _tensor(person, "person")
    _arflow.write_bvh(str(path), t, float(fps), _path(smplx))


def export_npz(path, motion, person="both"):
    """Writes SMPL-X parameter arrays (.npz), as `arflow export --format npz`: a person [T,56,3]
    as global_orient, body_pose, jaw_pose, leye_pose, reye_pose, left_hand_pose, right_hand_pose
    and transl; a pair [T,56,6] with both persons prefixed actor_ / reactor_, or one of them
    (person="actor" or "reactor") unprefixed."""
    t, _ = _tensor(motion, "motion")
    _arflow.export_npz(str(path), t, person)


def write_viewer(path, motions, title="arflow", fps=30.0, smplx=None):
    """Writes the HTML viewer of `arflow render` (one self-contained page, no network): motions is
    a dict name -> pair [T,56,6], each selectable on the page."""
    names = list(motions)
    pairs = [_tensor(motions[n], n)[0] for n in names]
    _arflow.write_viewer(str(path), names, pairs, title, float(fps), _path(smplx))


def benchmark_classes():
    """The synthetic benchmark's class names, in label order (docs/synthetic_benchmark.md)."""
    return list(_arflow.benchmark_classes())


def benchmark_pair(action, seed=0, frames=60):
    """One pair of the synthetic benchmark, as `arflow synth` draws them: a pure function of the
    class (a name from benchmark_classes() or its index), the seed and the frame count.
    Returns (pair [T,56,6] numpy, class name, response style)."""
    classes = benchmark_classes()
    if isinstance(action, str) and action not in classes:
        raise ValueError(f"action: unknown class '{action}' (known: {', '.join(classes)})")
    index = classes.index(action) if isinstance(action, str) else int(action)
    pair, name, style = _arflow.benchmark_pair(index, seed, frames)
    return pair.numpy(), name, style


def evaluate(model, test_h5, recognizer=None, train_h5=None, samples=0, repeats=20, seed=0, reverse=False,
             skip_bad=False, reference_h5=None, alone_recognizer=None, halves=200, steps=5, guidance=None, lambda_pene=2.0, zeta=0.5, zeta_touch=0.0, w=0.7,
             lambda_foot=0.0, beta=None, beta_correlation=None, x0_from="eq11", smoothing=None, foot_lock=None):
    """Evaluates a model as `arflow eval --json` does, and returns the same object as a dict.

    With recognizer (an `arflow recognizer train` folder) it runs the paper's protocol: FID, Acc,
    Div and MModality with IF, IV and skate, over `repeats` seeds of `samples` pairs (default
    1000). train_h5 adds the two trivial baselines and is the reference every row's FID is taken
    against unless reference_h5 (a real set sharing no person with the test set) is given;
    alone_recognizer (`recognizer train --sees reactor`, or actor with reverse) adds the accuracy
    of the generated person alone. Without a recognizer it measures joint errors and a Frechet
    distance on joint descriptors against the two trivial baselines, on the first `samples` test
    sequences (default 200). That needs train_h5. Each metric also gets the 95 % bounds over
    `halves` random halves of the test persons ("persons95"; docs/evaluation.md).
    """
    request = _sampling(steps, guidance, lambda_pene, zeta, zeta_touch, w, lambda_foot, beta, beta_correlation,
                        x0_from, smoothing, foot_lock)
    def path(p):
        return None if p is None else str(p)

    text = _arflow.evaluate(model._native, str(test_h5), path(recognizer), path(train_h5), path(reference_h5),
                            path(alone_recognizer), request, reverse, samples, repeats, halves, seed, skip_bad)
    return _json.loads(text)


evaluate.__doc__ += _SAMPLING_DOC
