#!/usr/bin/env python3
"""make bench's regression guard: our time over the PyTorch peer's, against the last record.

    scripts/bench_guard.py RESULT.json [--record bench/records/peer_ratios.json] [--update]

RESULT.json is `arflow bench --peer ... --json` (one run: ours and the peer's numbers side by side,
so the ratio does not depend on how busy or fast the machine was). Each ratio is ours / peer, so
lower is better. The record holds the ratios of the last recorded run, one set per LibTorch thread
count. Prints each ratio beside its record and exits 1 when one got worse than its record by more
than --tolerance (10 %); --update writes this run's ratios as the new record (do it when a run is
recorded in docs/benchmarks.md).
"""
import argparse
import datetime
import json
import os
import platform
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_RECORD = os.path.join(ROOT, "bench", "records", "peer_ratios.json")


def peer_ratios(result):
    """{name: ours / peer} of one `arflow bench --peer` JSON; {} without the peer."""
    peer = result.get("peer")
    if not peer:
        return {}
    pairs = {
        "training step 32x60": (result.get("train_step_s"), peer.get("train_b32_T60_step_s")),
        "offline 64x60, 5 steps": (result.get("offline", {}).get("5", {}).get("s"), peer.get("offline_b64_T60_5steps_s")),
    }
    for key, value in peer.items():
        if key.startswith("stream_naive_ms_frame"):
            frame = key[len("stream_naive_ms_frame"):]
            ours = result.get("stream", {}).get("none", {}).get(f"frame{frame}_ms")
            pairs[f"stream frame {frame} (cached vs peer naive)"] = (ours, value)
    return {name: ours / theirs for name, (ours, theirs) in pairs.items() if ours and theirs}


def compare(now, recorded, tolerance):
    """Lines of the table and the names that got worse by more than tolerance."""
    lines, worse = [], []
    for name, ratio in sorted(now.items()):
        before = recorded.get(name)
        if before is None:
            lines.append(f"  {name:44s} {ratio:7.3f}   (no record)")
            continue
        change = ratio / before - 1
        verdict = "WORSE" if change > tolerance else "ok"
        if verdict == "WORSE":
            worse.append(name)
        lines.append(f"  {name:44s} {ratio:7.3f}   record {before:7.3f}   {100 * change:+6.1f} %   {verdict}")
    return lines, worse


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("result", help="arflow bench --peer --json output")
    parser.add_argument("--record", default=DEFAULT_RECORD, help="the record of ratios (default: %(default)s)")
    parser.add_argument("--tolerance", type=float, default=0.10, help="how much worse is a regression (0.10 = 10 %%)")
    parser.add_argument("--update", action="store_true", help="write this run's ratios as the record")
    args = parser.parse_args()
    with open(args.result) as f:
        result = json.load(f)
    threads = f"threads {result.get('threads', '?')}"
    now = peer_ratios(result)
    if not now:
        print(f"bench guard ({threads}): no peer in {args.result}: nothing to compare")
        return 0
    record = {}
    if os.path.exists(args.record):
        with open(args.record) as f:
            record = json.load(f)
    entry = record.get(threads, {})
    print(f"bench guard ({threads}): ours / peer in this run against the record of {entry.get('date', 'never')} "
          f"({entry.get('machine', '-')}); lower is better")
    lines, worse = compare(now, entry.get("ratios", {}), args.tolerance)
    print("\n".join(lines))
    if args.update:
        record[threads] = {"date": datetime.date.today().isoformat(),
                           "machine": f"{os.cpu_count()} cores, {platform.processor() or platform.machine()}",
                           "config": result.get("config"), "ratios": now}
        os.makedirs(os.path.dirname(args.record), exist_ok=True)
        with open(args.record, "w") as f:
            json.dump(record, f, indent=1, sort_keys=True)
            f.write("\n")
        print(f"bench guard: wrote {args.record}")
        return 0
    if worse:
        print(f"bench guard: WORSE than the record by more than {100 * args.tolerance:.0f} %: " + "; ".join(worse))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
