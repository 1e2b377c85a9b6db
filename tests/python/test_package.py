"""The Python package against the command line it wraps (issue #29; docs/python.md).

Run by ctest (Python.Package) with PYTHONPATH=build/python and ARFLOW_BINARY set; by hand:
    PYTHONPATH=build/python ARFLOW_BINARY=build/arflow /usr/bin/python3 -m pytest tests/python
"""

import json
import os
import signal
import subprocess
import sys
import threading
import time

import h5py
import numpy as np
import pytest
import torch

import arflow

BINARY = os.environ.get("ARFLOW_BINARY", "build/arflow")
SOURCE = os.environ.get("ARFLOW_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SHIPPED = os.path.join(SOURCE, "models", "synth-small")


def cli(*args, stdin=None):
    """Runs the binary on one thread; returns stdout (bytes), failing the test on a non-zero exit."""
    r = subprocess.run([BINARY, "--threads", "1", *map(str, args)], input=stdin, capture_output=True)
    assert r.returncode == 0, r.stderr.decode()
    return r.stdout


@pytest.fixture(scope="module")
def model():
    return arflow.load(SHIPPED)


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    """A small benchmark drawn by the binary: synth_train.h5 and synth_test.h5."""
    d = tmp_path_factory.mktemp("synth")
    cli("synth", "--out", d, "--train", 20, "--test", 6, "--frames", 40, "--seed", 3)
    return d


@pytest.fixture(scope="module")
def actor(data):
    """The first test pair's actor [40,56,3], float32."""
    return next(iter(arflow.read_h5(data / "synth_test.h5").values()))[..., :3].copy()


# ---------------------------------------------------------------- the model


def test_load_reads_the_runs_config_and_step(model):
    assert model.config["method"] == "arflow"
    assert model.config["model"]["d_model"] == 192
    assert model.step == 22000  # models/README.md
    assert "synth-small" in repr(model)


@pytest.mark.parametrize("options", [{}, {"guidance": "none", "beta": 0.1, "steps": 3}])
def test_sample_equals_the_command_line_for_numpy_and_torch(model, actor, tmp_path, options):
    flags = [x for k, v in options.items() for x in (f"--{k}", v)]
    np.save(tmp_path / "actor.npy", actor)
    cli("sample", "--model", SHIPPED, "--actor", tmp_path / "actor.npy", "--out", tmp_path / "out.npy", "--count", 3,
        "--seed", 11, *flags)
    expected = np.load(tmp_path / "out.npy")  # [3,T,56,6]
    got = model.sample(actor, count=3, seed=11, **options)
    assert isinstance(got, np.ndarray) and got.shape == expected.shape == (3, 40, 56, 6)
    assert np.abs(got - expected).max() <= 1e-5
    as_tensor = model.sample(torch.from_numpy(actor), count=3, seed=11, **options)
    assert isinstance(as_tensor, torch.Tensor)
    assert (as_tensor.numpy() - expected).__abs__().max() <= 1e-5
    # the actor is carried through; the seed decides the random numbers
    assert np.array_equal(got[..., :3], np.broadcast_to(actor, got[..., :3].shape))
    with open(os.path.join(SHIPPED, "sampling.json")) as f:
        shipped_beta = json.load(f)["beta"]  # what sample() takes where no beta is given
    if options.get("beta", shipped_beta) > 0:
        assert np.abs(model.sample(actor, count=3, seed=12, **options) - got).max() > 1e-3


def test_sample_takes_a_pair_a_batch_and_reverse(model, actor, tmp_path):
    pair = np.concatenate([actor, actor[::-1].copy()], -1)
    np.save(tmp_path / "pair.npy", pair)
    cli("sample", "--model", SHIPPED, "--actor", tmp_path / "pair.npy", "--out", tmp_path / "rev.npy", "--reverse",
        "--seed", 2)
    reverse = model.sample(pair, reverse=True, seed=2)  # the pair's reactor is the known person
    assert np.abs(reverse - np.load(tmp_path / "rev.npy")).max() <= 1e-5
    assert np.array_equal(reverse[..., 3:], pair[..., 3:])
    batch = model.sample(np.stack([actor, actor]), seed=5, beta=0)
    assert batch.shape == (2, 40, 56, 6)
    assert np.abs(batch[0] - model.sample(actor, seed=5, beta=0)).max() <= 1e-5


def test_the_keyword_defaults_are_the_librarys():
    import inspect

    library = arflow.default_sampling()
    for f in (arflow.Model.sample, arflow.Model.reactor, arflow.evaluate):
        for name, p in inspect.signature(f).parameters.items():
            if name in library and p.default is not None:
                assert p.default == library[name], (f.__name__, name)
    assert library["guidance"] == "re-guid" and library["beta"] == 0.001 and library["steps"] == 5


def test_sample_leaves_the_callers_random_stream_alone(model, actor):
    torch.manual_seed(123)
    expected = torch.rand(3)
    torch.manual_seed(123)
    model.sample(actor, seed=9)
    assert torch.equal(torch.rand(3), expected)


def test_reactor_push_frame_by_frame_equals_the_command_lines_stream(model, actor):
    lines = "".join(json.dumps(frame.tolist()) + "\n" for frame in actor)
    out = cli("stream", "--model", SHIPPED, "--format", "jsonl", "--seed", 4, stdin=lines.encode())
    expected = np.array([json.loads(line) for line in out.decode().splitlines()], dtype=np.float32)
    r = model.reactor(seed=4)
    got = np.stack([r.push(frame) for frame in actor])
    assert got.shape == expected.shape == (40, 56, 3)
    assert np.abs(got - expected).max() <= 1e-4  # the binary prints 7 significant digits
    assert r.frames == 40
    r.reset()
    assert r.frames == 0
    # two sessions at once equal each alone
    a, b = model.reactor(seed=4), model.reactor(seed=4)
    both = np.stack([arflow.Reactor.push_batch([a, b], np.stack([f, f])) for f in actor[:8]])
    assert np.abs(both[:, 0] - got[:8]).max() <= 1e-4 and np.abs(both[:, 1] - got[:8]).max() <= 1e-4


def test_smoothing_is_the_folders_default_a_keyword_wins_and_the_reactor_smooths_as_sample(model, actor):
    by_folder = model.sample(actor, seed=2)  # sampling.json: smoothing 0.7
    assert np.abs(model.sample(actor, seed=2, smoothing=0.7) - by_folder).max() == 0
    plain = model.sample(actor, seed=2, smoothing=0)
    assert np.abs(plain - by_folder).max() > 1e-3
    r = model.reactor(seed=2, beta=0, guidance="none", smoothing=0.5)
    got = np.stack([r.push(frame) for frame in actor])
    expected = model.sample(actor, seed=2, beta=0, guidance="none", smoothing=0.5)[..., 3:]
    assert np.abs(got - expected).max() <= 1e-4
    with pytest.raises(ValueError, match="smoothing"):
        model.sample(actor, smoothing=1.0)


def test_foot_lock_is_the_folders_default_a_keyword_wins_and_the_reactor_holds_feet_as_sample(model, actor):
    by_folder = model.sample(actor, seed=2)  # sampling.json: foot_lock true
    assert np.abs(model.sample(actor, seed=2, foot_lock=True) - by_folder).max() == 0
    assert np.abs(model.sample(actor, seed=2, foot_lock=False) - by_folder).max() > 1e-3
    r = model.reactor(seed=2, beta=0, guidance="none", foot_lock=True)
    got = np.stack([r.push(frame) for frame in actor])
    expected = model.sample(actor, seed=2, beta=0, guidance="none", foot_lock=True)[..., 3:]
    assert np.abs(got - expected).max() <= 1e-4


def test_a_reactor_used_from_two_threads_takes_turns_and_a_repeat_in_a_batch_is_refused(model, actor):
    # The GIL is released while a frame runs: two threads pushing into one session raced on its
    # caches. Each session now has a lock, so the pushes take turns: all frames are counted, every
    # reply is finite, and the session goes on as one that got the same frames in some order.
    r = model.reactor(seed=1)
    replies, errors = [], []

    def pusher(frames):
        try:
            for f in frames:
                replies.append(r.push(f))
        except Exception as e:  # noqa: BLE001 (the test reports whatever a race raises)
            errors.append(e)
    threads = [threading.Thread(target=pusher, args=(actor[k::2],)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    assert r.frames == len(actor) and len(replies) == len(actor)
    assert all(np.isfinite(x).all() for x in replies)
    with pytest.raises(ValueError, match="again"):
        arflow.Reactor.push_batch([r, r], np.stack([actor[0], actor[0]]))
    assert r.frames == len(actor)


def test_int8_weights_equal_the_command_lines_and_stay_near_fp32(model, actor):
    lines = "".join(json.dumps(frame.tolist()) + "\n" for frame in actor)
    out = cli("stream", "--model", SHIPPED, "--weights", "int8", "--seed", 4, stdin=lines.encode())
    expected = np.array([json.loads(line) for line in out.decode().splitlines()], dtype=np.float32)
    int8 = arflow.load(SHIPPED, weights="int8")
    r = int8.reactor(seed=4)
    got = np.stack([r.push(frame) for frame in actor])
    assert np.abs(got - expected).max() <= 1e-4
    reference = model.reactor(seed=4)
    fp32 = np.stack([reference.push(frame) for frame in actor])
    assert np.abs(arflow.fk(got) - arflow.fk(fp32)).max() > 1e-5  # int8 rounds ...
    assert np.abs(arflow.fk(got) - arflow.fk(fp32)).max() < 0.05  # ... to within 5 cm on the shipped model
    with pytest.raises(ValueError, match="weights"):
        arflow.load(SHIPPED, weights="int4")


# ---------------------------------------------------------------- readers, writers, kinematics, physics


def test_read_h5_gives_what_h5py_gives(data):
    ours = arflow.read_h5(data / "synth_train.h5")
    with h5py.File(data / "synth_train.h5", "r") as f:
        assert set(ours) == set(f.keys()) and len(ours) == 20
        for key in f.keys():
            assert np.array_equal(ours[key], f[key][()])
        assert list(ours.classes) == json.loads(f.attrs["classes"])
    assert sorted(set(ours.labels.values())) == list(range(len(ours.classes)))


def test_fk_equals_the_command_line_and_export_npz_is_what_numpy_loads(data, tmp_path):
    pair = next(iter(arflow.read_h5(data / "synth_test.h5").values()))
    np.save(tmp_path / "pair.npy", pair)
    cli("fk", "--motion", tmp_path / "pair.npy", "--out", tmp_path / "joints.npy")
    joints = arflow.fk(pair)
    assert joints.shape == (40, 2, 55, 3)
    assert np.abs(joints - np.load(tmp_path / "joints.npy")).max() <= 1e-6
    assert np.abs(arflow.fk(pair[..., 3:].copy()) - joints[:, 1]).max() <= 1e-6
    arflow.export_npz(tmp_path / "ours.npz", pair)
    cli("export", "--motion", tmp_path / "pair.npy", "--out", tmp_path / "cli.npz")
    ours, theirs = np.load(tmp_path / "ours.npz"), np.load(tmp_path / "cli.npz")
    assert sorted(ours.files) == sorted(theirs.files) and "reactor_body_pose" in ours.files
    for name in ours.files:
        assert np.array_equal(ours[name], theirs[name])
    assert np.array_equal(ours["actor_transl"], pair[:, 55, :3])


def test_bvh_round_trip_and_the_command_lines_bvh(actor, tmp_path):
    arflow.write_bvh(tmp_path / "a.bvh", actor)
    person, fps = arflow.read_bvh(tmp_path / "a.bvh", return_fps=True)
    assert fps == pytest.approx(30.0)
    assert np.abs(arflow.fk(person) - arflow.fk(actor)).max() <= 1e-4  # same joints (Euler angles in text)
    np.save(tmp_path / "a.npy", actor)
    cli("export", "--motion", tmp_path / "a.npy", "--format", "bvh", "--out", tmp_path / "cli.bvh")
    assert (tmp_path / "cli.bvh").read_text() == (tmp_path / "a.bvh").read_text()


CMU = "/usr/share/assimp/models/BVH/01_03.bvh"  # Debian's assimp-testmodels (scripts/setup-deps.sh)


def test_a_real_cmu_clip_is_retargeted_and_a_reactor_answers_all_of_it(model):
    person, fps = arflow.read_bvh(CMU, return_fps=True)
    assert fps == pytest.approx(30.0) and person.shape == (1128, 56, 3)
    expected = np.load(_retargeted_by_the_cli())
    assert np.abs(person - expected).max() == 0  # the one reader behind both
    r = model.reactor(seed=2)
    partner = np.stack([r.push(frame) for frame in person])
    assert np.isfinite(partner).all() and r.frames == 1128
    distance = np.linalg.norm(person[:, 55, [0, 2]] - partner[:, 55, [0, 2]], axis=1)
    assert 0.3 < distance.min() and distance.max() < 4.0, (distance.min(), distance.max())


def _retargeted_by_the_cli():
    import tempfile
    out = os.path.join(tempfile.mkdtemp(), "cmu.npy")
    cli("retarget", "--in", CMU, "--out", out)
    return out


def test_physics_metrics_see_two_bodies_in_one_place(actor):
    apart = np.concatenate([actor, actor.copy()], -1)
    apart[:, 55, 3] += 3.0  # the copy 3 m to the side
    together = np.concatenate([actor, actor], -1)
    far, near = arflow.physics.intersection(apart), arflow.physics.intersection(together)
    assert far["if_percent"] == 0 and far["iv_cm3"] == 0
    assert near["if_percent"] == 100 and near["iv_cm3"] > 1000
    m = arflow.physics.metrics(together)
    assert m["frames"] == 40 and m["skate_cm"] == arflow.physics.skate(together) >= 0


def test_benchmark_pair_is_the_synth_commands_and_the_viewer_page_is_written(tmp_path):
    pair, name, style = arflow.benchmark_pair("hug", seed=7, frames=30)
    assert pair.shape == (30, 56, 6) and name == "hug" and style >= 0
    assert np.array_equal(pair, arflow.benchmark_pair(arflow.benchmark_classes().index("hug"), 7, 30)[0])
    arflow.write_viewer(tmp_path / "v.html", {"hug": pair})
    assert "three" in (tmp_path / "v.html").read_text()[:100000].lower()


def test_evaluate_gives_the_rows_of_eval_json(model, data, tmp_path):
    cli("eval", "--model", SHIPPED, "--data", data / "synth_test.h5", "--train-data", data / "synth_train.h5",
        "--samples", 4, "--seed", 1, "--json", tmp_path / "eval.json")
    expected = json.loads((tmp_path / "eval.json").read_text())
    got = arflow.evaluate(model, data / "synth_test.h5", train_h5=data / "synth_train.h5", samples=4, seed=1)
    assert [r["name"] for r in got["rows"]] == [r["name"] for r in expected["rows"]]
    for ours, theirs in zip(got["rows"], expected["rows"]):
        assert ours["mpjpe_m"] == pytest.approx(theirs["mpjpe_m"], abs=1e-5)
        assert ours["frechet"] == pytest.approx(theirs["frechet"], rel=1e-4, abs=1e-5)


# ---------------------------------------------------------------- errors, threads, Ctrl-C


def test_bad_inputs_raise_with_the_libraries_message(model, actor, tmp_path):
    with pytest.raises(ValueError, match=r"actor: has shape \[40, 55, 3\]"):
        model.sample(actor[:, :55])
    nan = actor.copy()
    nan[3, 4, 1] = np.nan
    with pytest.raises(ValueError, match="actor: holds NaN or Inf"):
        model.sample(nan)
    with pytest.raises(ValueError, match="actor: must be a numpy array or a torch tensor"):
        model.sample([[0.0]])
    with pytest.raises(ValueError, match="beta: must be in"):
        model.sample(actor, beta=2.0)
    with pytest.raises(ValueError, match="guidance"):
        model.sample(actor, guidance="sideways")
    with pytest.raises(FileNotFoundError, match="no/such/run/config.json: cannot open"):
        arflow.load(tmp_path / "no" / "such" / "run")
    with pytest.raises(FileNotFoundError):
        arflow.read_h5(tmp_path / "none.h5")
    with pytest.raises(ValueError, match="frame"):
        model.reactor().push(actor[:2])


def test_a_truncated_file_and_a_run_of_another_shape_raise(data, tmp_path):
    whole = (data / "synth_test.h5").read_bytes()
    (tmp_path / "cut.h5").write_bytes(whole[: len(whole) // 2])
    with pytest.raises(ValueError, match="cut.h5"):
        arflow.read_h5(tmp_path / "cut.h5")
    run = tmp_path / "other"
    run.mkdir()
    config = json.loads(open(os.path.join(SHIPPED, "config.json")).read())
    config["model"]["layers"] += 1  # weights of another architecture than the config says
    (run / "config.json").write_text(json.dumps(config))
    (run / "model.pt").write_bytes(open(os.path.join(SHIPPED, "model.pt"), "rb").read())
    with pytest.raises(ValueError, match="model.pt"):
        arflow.load(run)
    (run / "model.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(ValueError, match="model.pt"):
        arflow.load(run)


def test_another_thread_runs_while_sample_works(model, actor):
    ticks, done = [0], threading.Event()

    def count():
        while not done.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    long_actor = np.concatenate([actor] * 3)  # 120 frames
    thread = threading.Thread(target=count)
    thread.start()
    started = time.monotonic()
    model.sample(long_actor, count=8)
    elapsed = time.monotonic() - started
    done.set()
    thread.join()
    # with the GIL held the counter would not move at all during the call
    assert elapsed > 0.05 and ticks[0] > 0.2 * elapsed / 0.001, (ticks[0], elapsed)


def test_ctrl_c_interrupts_a_long_call_and_python_gets_ctrl_c_back(model, data):
    recognizer = os.path.join(SOURCE, "models", "synth-recognizer")
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):  # 20 repeats of 1000 pairs: minutes, were it not stopped
        arflow.evaluate(model, data / "synth_test.h5", recognizer=recognizer, samples=1000, repeats=20)
    assert time.monotonic() - started < 60
    timer.join()
    with pytest.raises(KeyboardInterrupt):  # Python's own handler is back
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(5)
    assert arflow.evaluate(model, data / "synth_test.h5", train_h5=data / "synth_train.h5", samples=2)["rows"]


def test_the_librarys_warnings_are_python_warnings(actor, tmp_path):
    """The library does not print (log.h): its warnings reach Python's `warnings`, its notes the
    logger "arflow". A fresh process, since each warning is given once per process."""
    np.save(tmp_path / "longer.npy", np.concatenate([actor, actor]))  # 80 frames; the model's clips are 60
    script = (
        "import logging, sys, warnings, numpy as np, arflow\n"
        "model = arflow.load(sys.argv[1])\n"
        "with warnings.catch_warnings(record=True) as seen:\n"
        "    warnings.simplefilter('always')\n"
        "    model.sample(np.load(sys.argv[2]), seed=1)\n"
        "print('|'.join(f'{w.category.__name__}: {w.message}' for w in seen))\n")
    r = subprocess.run([sys.executable, "-c", script, SHIPPED, str(tmp_path / "longer.npy")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "UserWarning: the motion has 80 frames; the model was trained on clips of 60" in r.stdout, r.stdout
    assert "arflow: warning" not in r.stderr, r.stderr  # not printed besides
