#!/usr/bin/env python3
"""The tables of docs/ that come from committed data, made from it.

A table in a markdown file sits between two markers that name it:

    <!-- table: NAME -->
    | ... the table ... |
    <!-- /table -->

NAME is one of TABLES below: a renderer and the data files under docs/data/ it reads. Each table
says which model (folder and step) and which set made it, from the data itself.

    scripts/tables.py --check     exit 1 and name every table whose markdown differs from its data
    scripts/tables.py --write     rewrite every marked table from its data
    scripts/tables.py --show NAME print one table

A test (tests/CMakeLists.txt: Docs.TablesAreTheirData) runs --check, so that a table cannot drift
from its data, nor a label from the model that made it.
"""
import argparse
import glob
import json
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MARKER = re.compile(r"<!-- table: (?P<name>[\w.-]+) -->\n(?P<body>.*?)<!-- /table -->", re.S)


def load(path):
    with open(os.path.join(ROOT, path)) as f:
        return json.load(f)


def interval(m, decimals, bounds=True):
    """mean ± the repeats' interval, then the halves' bounds over persons when there are any."""
    if m is None:
        return "-"
    text = f"{m['mean']:.{decimals}f} ± {m['ci95']:.{decimals}f}"
    if bounds and m.get("persons95"):
        lo, hi = m["persons95"]
        text += f" [{lo:.{decimals}f}, {hi:.{decimals}f}]"
    return text


def percentile(values, q):
    """numpy.percentile's linear interpolation, q in [0, 1]."""
    values = sorted(values)
    position = q * (len(values) - 1)
    below = int(position)
    above = min(below + 1, len(values) - 1)
    return values[below] + (position - below) * (values[above] - values[below])


def paired_difference(a, b, decimals):
    """b - a of two metrics scored on the same halves (one run's rows, or runs with the same seed, test
    set, samples and repeats): the estimate and the 95 % bounds of the half-by-half differences."""
    if not a or not b or not a.get("halves") or not b.get("halves") or len(a["halves"]) != len(b["halves"]):
        return "-"
    diffs = [y - x for x, y in zip(a["halves"], b["halves"]) if x is not None and y is not None]
    if not diffs:
        return "-"
    estimate, centre = b["mean"] - a["mean"], sum(diffs) / len(diffs)
    lo, hi = (estimate + percentile(diffs, q) - centre for q in (0.025, 0.975))
    verdict = "" if lo <= 0 <= hi else " **"
    return f"{estimate:+.{decimals}f} [{lo:+.{decimals}f}, {hi:+.{decimals}f}]{verdict}"


def set_name(path):
    """The named set (docs/evaluation.md) a data path belongs to: its folder's name."""
    return os.path.basename(os.path.dirname(path)) + "/" + os.path.basename(path)


def recognition(files):
    """Rows of `arflow eval --recognizer` JSON files: Real and the baselines from the first file, each
    file's model row, with the halves' bounds in brackets."""
    runs = [load(f) for f in files]
    first = runs[0]
    head = ("| row | sampling | FID [halves] | FID paired | Acc | Acc alone [halves] | IF % | IV cm³ | skate cm | "
            "jitter mm |\n|---|---|---|---|---|---|---|---|---|---|\n")

    def line(row, sampling):
        return (f"| {row['name']} | {sampling} | {interval(row['fid'], 3)} | {interval(row['fid_paired'], 3, False)} | "
                f"{interval(row['accuracy'], 3, False)} | {interval(row['accuracy_alone'], 3)} | "
                f"{interval(row['if_percent'], 2, False)} | {interval(row['iv_cm3'], 1, False)} | "
                f"{interval(row['skate_cm'], 3)} | {interval(row['jitter_mm'], 2)} |\n")

    def sampling(run):
        return f"{run['steps']} steps, {run['guidance']}"

    def short(run):  # the steps and what its guidance has that the first run's has not
        extra = [word for word in run["guidance"].split() if word not in first["guidance"].split()]
        return f"{run['steps']} steps" + (f" ({' '.join(extra)})" if extra else "")

    def model_row(run):
        return dict(run["rows"][1], name=f"{run.get('model_folder', run['model'])} (step {run['model_step']})")

    body = line(first["rows"][0], "-")
    for run in runs:
        body += line(model_row(run), sampling(run))
    for row in first["rows"][2:]:
        body += line(row, "-")
    # Differences scored half by half on the same halves: each row against Real, then each model
    # row against the first; ** where the interval excludes 0.
    real = first["rows"][0]
    rows = [dict(model_row(run), name=f"{model_row(run)['name']}, {short(run)}") for run in runs] + first["rows"][2:]
    body += (f"\n| paired difference (halves; sampling: {sampling(first)}) | FID | Acc alone | skate cm | jitter mm |\n"
             "|---|---|---|---|---|\n")
    for row in rows:
        body += (f"| {row['name']} − Real | {paired_difference(real['fid'], row['fid'], 3)} | "
                 f"{paired_difference(real['accuracy_alone'], row['accuracy_alone'], 3)} | "
                 f"{paired_difference(real['skate_cm'], row['skate_cm'], 3)} | "
                 f"{paired_difference(real['jitter_mm'], row['jitter_mm'], 2)} |\n")
    for run in runs[1:]:
        a, b = model_row(runs[0]), model_row(run)
        body += (f"| {short(run)} − {short(runs[0])} | {paired_difference(a['fid'], b['fid'], 3)} | "
                 f"{paired_difference(a['accuracy_alone'], b['accuracy_alone'], 3)} | "
                 f"{paired_difference(a['skate_cm'], b['skate_cm'], 3)} | {paired_difference(a['jitter_mm'], b['jitter_mm'], 2)} |\n")
    sets = sorted({(set_name(r["test"]), set_name(r["reference"]), r["test_sequences"], r["samples"], r["repeats"],
                    r["halves"], r["recognizer"], r["alone_recognizer"]) for r in runs})
    caption = "".join(
        f"\nTest set {t} ({n} persons; {s} pairs × {k} repeats), reference {ref}, halves {h}; recognizer {rec}; "
        f"alone: {alone or 'none'}. ± over the repeats; [bounds] over halves of the persons; ** a paired "
        f"difference whose interval excludes 0.\n"
        for t, ref, n, s, k, h, rec, alone in sets)
    return head + body + caption


def cell(row, key, decimals):
    """A recognizer-free row's value of `key` with its bounds over halves of the persons, or "-"."""
    if row.get(key) is None:
        return "-"
    bounds = row.get("persons95", {}).get(key)
    text = f"{row[key]:.{decimals}f}"
    return text + (f" [{bounds[0]:.{decimals}f}, {bounds[1]:.{decimals}f}]" if bounds else "")


def paired_cells(a, b, columns):
    """b − a of two recognizer-free rows, half by half, one cell per (key, title, decimals) column."""
    return [paired_difference({"mean": a[k], "halves": a["halves"].get(k)}, {"mean": b[k], "halves": b["halves"].get(k)}, d)
            for k, _, d in columns]


def halves_caption(runs):
    """The sets and halves of recognizer-free runs, one line per distinct combination."""
    sets = sorted({(set_name(r["test"]), set_name(r["reference"]), r["sequences"], r["halves"]) for r in runs})
    return "".join(f"\nTest set {t} (the first {n} persons), Fréchet against {ref}, halves {h}; [bounds] over halves "
                   f"of the persons; ** a paired difference whose interval excludes 0.\n" for t, ref, n, h in sets)


def generation(files):
    """Rows of recognizer-free `arflow eval` JSON files (joint errors, the Frechet distance on joint
    descriptors, the physical metrics): Real from the first file, each file's model row with its
    sampling, then each model row against the first file's, half by half."""
    runs = [load(f) for f in files]
    first = runs[0]
    columns = [("mpjpe_m", "MPJPE m", 4), ("frechet", "Fréchet", 3), ("diversity", "Div.", 2), ("if_percent", "IF %", 1),
               ("iv_cm3", "IV cm³", 0), ("skate_cm", "skate cm", 3), ("jitter_mm", "jitter mm", 2),
               ("contact_share", "contact", 3)]
    if any(run.get("per_actor", 0) >= 2 for run in runs):  # eval --per-actor K: the model's spread per actor
        columns.append(("per_actor_spread", f"spread per actor (K {max(r.get('per_actor', 0) for r in runs)})", 3))
        for run in runs:
            run["rows"][1]["per_actor_spread"] = run["per_actor_diversity"] if run.get("per_actor", 0) >= 2 else None

    def name(run):
        folder = os.path.basename(run.get("model_folder", run["model"]).rstrip("/"))
        return f"{folder} (step {run['model_step']}), {run['steps']} steps, {run['guidance']}"

    body = "| row | " + " | ".join(c[1] for c in columns) + " |\n|---|" + "---|" * len(columns) + "\n"
    body += "| " + first["rows"][0]["name"] + " | " + " | ".join(cell(first["rows"][0], k, d) for k, _, d in columns) + " |\n"
    for run in runs:
        body += "| " + name(run) + " | " + " | ".join(cell(run["rows"][1], k, d) for k, _, d in columns) + " |\n"
    body += "\n| paired difference (halves) | " + " | ".join(c[1] for c in columns) + " |\n|---|" + "---|" * len(columns) + "\n"
    a = first["rows"][1]
    for run in runs[1:]:
        b = run["rows"][1]
        pair = paired_cells(a, b, columns)
        body += f"| {name(run)} − first row's model | " + " | ".join(pair) + " |\n"
    caption = halves_caption(runs)
    return body + caption


def long_run(files):
    """The checkpoints of a long run (scripts/experiments/long_run_dev200.sh: lr4_<method>_step<N>_<sampling>.json),
    step by step: the baseline's row, ARFlow's rows, then ARFlow − baseline on the same halves of the persons."""
    runs = [load(f) for f in files]
    for f, run in zip(files, runs):
        method, step, sampling = re.match(r".*/lr4_(\w+?)_step(\d+)_(\w+)\.json$", f).groups()
        run.update(method=method, step_n=int(step), sampling=sampling)
    runs.sort(key=lambda r: (r["step_n"], r["method"] != "regennet", r["sampling"]))
    columns = [("mpjpe_m", "MPJPE m", 4), ("frechet", "Fréchet", 3), ("per_actor_spread", "spread per actor (K 5)", 2),
               ("jitter_mm", "jitter mm", 2), ("skate_cm", "skate cm", 3), ("if_percent", "IF %", 1),
               ("contact_share", "contact", 3)]
    for run in runs:
        run["rows"][1]["per_actor_spread"] = run.get("per_actor_diversity")

    def name(run):
        label = "diffusion baseline" if run["method"] == "regennet" else "ARFlow"
        return f"{label}, {run['guidance']}"

    real = runs[0]["rows"][0]
    body = "| step | row | " + " | ".join(c[1] for c in columns) + " |\n|---|---|" + "---|" * len(columns) + "\n"
    body += "| - | " + real["name"] + " | " + " | ".join(cell(real, k, d) for k, _, d in columns) + " |\n"
    for run in runs:
        body += f"| {run['step_n']} | {name(run)} | " + " | ".join(cell(run["rows"][1], k, d) for k, _, d in columns) + " |\n"
    paired = [c for c in columns if c[0] != "per_actor_spread"]
    body += "\n| step | ARFlow − baseline (halves) | " + " | ".join(c[1] for c in paired) + " |\n|---|---|" + \
        "---|" * len(paired) + "\n"
    for run in runs:
        bases = [b for b in runs if b["step_n"] == run["step_n"] and b["method"] == "regennet"]
        for base in bases if run["method"] != "regennet" else []:
            a, b = base["rows"][1], run["rows"][1]
            pair = paired_cells(a, b, paired)
            body += f"| {run['step_n']} | {name(run)} − {name(base)} | " + " | ".join(pair) + " |\n"
    models = sorted({(r["method"], os.path.dirname(r["model_folder"].rstrip("/"))) for r in runs})
    caption = halves_caption(runs)
    caption += "Checkpoints: " + ", ".join(f"{m}: {'/'.join(folder.split('/')[-2:])}/step_N" for m, folder in models) + ".\n"
    return body + caption


def heldout_reads(files):
    """The ledger of held-out readings (docs/data/heldout_reads.tsv)."""
    with open(os.path.join(ROOT, files[0])) as f:
        rows = [line.rstrip("\n").split("\t") for line in f if line.strip()]
    head, rows = rows[0], rows[1:]
    out = "| " + " | ".join(head) + " |\n|" + "---|" * len(head) + "\n"
    return out + "".join("| " + " | ".join(r) + " |\n" for r in rows)


# The fine-tunes of scripts/experiments/smooth_and_grounded.sh: the control first, then the shipped
# model it started from and each loss term.
MOTION_TERM_RUNS = ("ft_ctrl", "shipped_s0", "ft_acc5", "ft_plant5", "ft_acc5_plant5", "ft_acc5_t6", "ft_plant5_t6",
                    "ft_both5_t6")

# scripts/experiments/bridge.sh: the straight-path control first, then the shipped model it started
# from and the bridge fine-tune, each with 5 partners per actor.
BRIDGE_RUNS = ("ft_bridge_ctrl", "shipped_pa5", "ft_bridge1", "ft_bridge03", "ft_bridge03r995")

TABLES = {
    "dev-shipped": (recognition, ["docs/data/eval/dev_shipped_default.json", "docs/data/eval/dev_shipped_none.json"]),
    "dev-guidance-steps": (recognition, ["docs/data/eval/dev_steps_5.json", "docs/data/eval/dev_steps_10_scaled.json",
                                         "docs/data/eval/dev_steps_100_scaled.json",
                                         "docs/data/eval/dev_steps_10_whole.json",
                                         "docs/data/eval/dev_steps_100_whole.json",
                                         "docs/data/eval/dev_steps_100_scaled_beta0.json"]),
    "heldout-reads": (heldout_reads, ["docs/data/heldout_reads.tsv"]),
    "dev200-smoothing": (generation, [f"docs/data/eval/dev200/shipped_s{s}_default.json"
                                      for s in ("0", "0.5", "0.6", "0.65", "0.7")]),
    "dev200-smoothing-b0": (generation, [f"docs/data/eval/dev200/shipped_s{s}_b0.json"
                                         for s in ("0", "0.5", "0.6", "0.65", "0.7")]),
    "dev200-motion-terms": (generation, [f"docs/data/eval/dev200/{n}_default.json" for n in MOTION_TERM_RUNS]),
    "dev200-motion-terms-b0": (generation, [f"docs/data/eval/dev200/{n}_b0.json" for n in MOTION_TERM_RUNS]),
    "dev-smoothing": (recognition, ["docs/data/eval/dev_shipped_default.json", "docs/data/eval/dev_smoothing07.json"]),
    "held-smoothing": (recognition, ["docs/data/eval/held_smoothing0.json", "docs/data/eval/held_smoothing07.json"]),
    "dev200-foot-lock": (generation, ["docs/data/eval/dev200/shipped_s0.7_default.json",
                                      "docs/data/eval/dev200/shipped_s0.7_lock_default.json",
                                      "docs/data/eval/dev200/shipped_s0.7_b0.json",
                                      "docs/data/eval/dev200/shipped_s0.7_lock_b0.json"]),
    "dev200-bridge": (generation, [f"docs/data/eval/dev200/{n}_default.json" for n in BRIDGE_RUNS]),
    "dev200-bridge-b0": (generation, [f"docs/data/eval/dev200/{n}_b0.json" for n in BRIDGE_RUNS]),
    "dev200-long-run": (long_run, sorted(os.path.relpath(f, ROOT) for f in
                                         glob.glob(os.path.join(ROOT, "docs/data/eval/dev200/lr4_*_step*_*.json")))),
    "dev200-bridge-smoothing": (generation, [f"docs/data/eval/dev200/ft_bridge03_s{s}_default.json"
                                             for s in ("0.7", "0.8", "0.85")]),
    "dev200-bridge-smoothing-b0": (generation, [f"docs/data/eval/dev200/ft_bridge03_s{s}_b0.json"
                                                for s in ("0.7", "0.8", "0.85")]),
    "dev200-bridge-contact": (generation, ["docs/data/eval/dev200/lr4_arflow_step4000_default.json",
                                           "docs/data/eval/dev200/bridge4000_reguid_beta0_default.json",
                                           "docs/data/eval/dev200/bridge4000_none_beta002_default.json",
                                           "docs/data/eval/dev200/lr4_arflow_step4000_b0.json",
                                           "docs/data/eval/dev200/bridge4000_lambda1_default.json"]),
    "dev-foot-lock": (recognition, ["docs/data/eval/dev_smoothing07.json", "docs/data/eval/dev_footlock.json"]),
    "held-foot-lock": (recognition, ["docs/data/eval/held_smoothing07.json", "docs/data/eval/held_footlock.json"]),
}


def render(name):
    renderer, files = TABLES[name]
    return renderer(files)


def marked_tables():
    """(markdown file, table name, its text there) for every marker under docs/ and models/."""
    for path in sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")) + glob.glob(os.path.join(ROOT, "models", "*.md"))):
        with open(path) as f:
            for m in MARKER.finditer(f.read()):
                yield path, m.group("name"), m.group("body")


def main():
    global ROOT
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument("--check", action="store_true", help="fail if a marked table differs from its data")
    group.add_argument("--write", action="store_true", help="rewrite every marked table from its data")
    group.add_argument("--show", metavar="NAME", choices=sorted(TABLES), help="print one table")
    parser.add_argument("--root", help="the checkout whose docs/ and docs/data/ are read (default: this one)")
    args = parser.parse_args()
    if args.root:
        ROOT = os.path.abspath(args.root)
    if args.show:
        print(render(args.show), end="")
        return 0
    stale = []
    for path, name, body in marked_tables():
        if name not in TABLES:
            stale.append(f"{os.path.relpath(path, ROOT)}: unknown table '{name}' (scripts/tables.py TABLES)")
        elif body != render(name):
            stale.append(f"{os.path.relpath(path, ROOT)}: table '{name}' is not what its data makes")
    if args.write:
        for path in {p for p, _, _ in marked_tables()}:
            with open(path) as f:
                text = f.read()
            text = MARKER.sub(lambda m: f"<!-- table: {m.group('name')} -->\n{render(m.group('name'))}<!-- /table -->"
                              if m.group("name") in TABLES else m.group(0), text)
            with open(path, "w") as f:
                f.write(text)
        return 0
    for line in stale:
        print(line, file=sys.stderr)
    if stale:
        print("regenerate with scripts/tables.py --write (from the committed data under docs/data/)", file=sys.stderr)
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
