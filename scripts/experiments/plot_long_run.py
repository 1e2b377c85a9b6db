#!/usr/bin/python3
"""Draws scripts/experiments/long_run.sh's table: Fréchet distance, reactor MPJPE and IF against training steps,
and, where the run had a recognizer, the recognizer's FID and Acc: ARFlow and the diffusion baseline
in one picture, with the trivial baselines and the real data as lines. Usage: plot_long_run.py LONG_RUN.tsv OUT.png. Runs on Debian's /usr/bin/python3 with python3-matplotlib (installed
here when missing: it is only for this picture, not for the build or the tests)."""
import csv
import subprocess
import sys

try:
    import matplotlib
except ImportError:
    subprocess.run(["apt-get", "install", "-y", "-q", "--no-install-recommends", "python3-matplotlib"], check=True)
    import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
names = {"arflow": "ARFlow (RE-GUID)", "regennet": "diffusion baseline"}
panels = [("frechet", "Fréchet distance (joint descriptors)", True), ("mpjpe_m", "reactor MPJPE (m)", False),
          ("if_percent", "intersection frequency IF (%)", False)]
if any(r.get("fid") for r in rows):
    panels += [("fid", "recognizer FID", True), ("accuracy", "recognizer Acc", False)]
rows_scored = [r for r in rows if r.get("fid")]
fig, axes = plt.subplots(1, len(panels), figsize=(4.4 * len(panels), 4))
for ax, (key, title, log) in zip(axes, panels):
    for method, label in names.items():
        got = sorted((int(r["step"]), float(r[key])) for r in rows if r["method"] == method and r.get(key))
        if got:
            ax.plot([s for s, _ in got], [v for _, v in got], marker="o", label=label)
    if rows and key == "frechet":
        ax.axhline(float(rows[0]["mirrored_frechet"]), ls="--", c="grey", label="mirrored known person")
        ax.axhline(float(rows[0]["mean_frechet"]), ls=":", c="grey", label="mean partner")
    if rows_scored and key == "fid":
        ax.axhline(float(rows_scored[0]["mirrored_fid"]), ls="--", c="grey", label="mirrored known person")
        ax.axhline(float(rows_scored[0]["mean_fid"]), ls=":", c="grey", label="mean partner")
        ax.axhline(float(rows_scored[0]["real_fid"]), ls="--", c="black", label="real pairs")
    if rows and key == "if_percent":
        ax.axhline(float(rows[0]["real_if"]), ls="--", c="black", label="real pairs")
    if log:
        ax.set_yscale("log")
    ax.set_title(title)
    ax.set_xlabel("training steps")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
fig.suptitle("small config, make demo's data (2000 training pairs), 200 test actors", fontsize=10)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=100)
