"""The envelopment threshold study (issue #17): how the S5 classification under the capture-quality
index depends on ``capture.envelopment_threshold``, read from a robustness sweep's kept logs.

    netsim sweep configs/sweeps/robustness.yaml --out runs/sweeps/robustness --workers 2 --keep-logs
    python tools/envelopment_threshold.py runs/sweeps/robustness [--thresholds 0.5 0.7 0.8 0.9 0.95 0.99]

For every point it computes the index series once (netsim.metrics.capture.envelopment_series, the
metric's own code) and classifies it at each threshold (the metric's own classification), beside the
CoM-in-hull criterion. Prints a Markdown table: per case the index at first contact, its median over
the samples in contact, its maximum, and the outcome at each threshold; then, per threshold, how many
cases change outcome against the CoM criterion.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from netsim.log.reader import read_log
from netsim.metrics import capture as cap


def study(log, thresholds: list[float]) -> dict:
    track = cap.TargetTrack(log)
    contact = log.channel("target")
    T = min(track.n, len(log.t), len(contact["t_s"]))
    t = log.t[:T]
    in_contact = contact["target_contacts"][:T] > 0
    th = cap.thresholds(log)
    held = cap.in_contact_window(t, in_contact, th["contact_loss_time"])
    ratio = cap.mouth_radius_ratio(log, track, T)
    closed = ratio < th["closed_mouth_radius"] if ratio is not None else None
    quality, com_inside = cap.envelopment_series(log, track, log.pos[:T], held, th["quality_period"], closed)
    dist = np.linalg.norm(cap.net_centre_of_mass(log)[:T] - track.c[:T], axis=1)
    first = cap._first(t, in_contact)
    out = {"first_contact_s": first,
           "index_at_first_contact": float(quality[int(np.argmax(in_contact))]) if in_contact.any() else None,
           "index_median_in_contact": float(np.median(quality[held])) if held.any() else None,
           "index_max": float(quality.max(initial=0.0)),
           "com_in_hull": cap._classification(t, com_inside, in_contact, dist, th, first)["capture_outcome"]}
    for x in thresholds:
        out[x] = cap._classification(t, held & (quality >= x - 1e-12), in_contact, dist, th, first)["capture_outcome"]
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", type=Path, help="a sweep folder whose points kept their run.mcap")
    ap.add_argument("--thresholds", type=float, nargs="*", default=[0.5, 0.7, 0.8, 0.9, 0.95, 0.99])
    a = ap.parse_args()
    import pyarrow.parquet as pq

    rows = pq.read_table(a.folder / "results.parquet").to_pylist()
    head = ["scenario", "case", "index at first contact", "median in contact", "max", "CoM in hull",
            *(f"index ≥ {x:g}" for x in a.thresholds)]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    changed = {x: 0 for x in a.thresholds}
    results = []
    for r in rows:
        log_file = a.folder / "points" / r["key"] / "run.mcap"
        if not log_file.is_file():
            continue
        s = study(read_log(log_file), a.thresholds)
        results.append({**{k: r.get(k) for k in ("label.scenario", "label.case")}, **{str(k): v for k, v in s.items()}})
        for x in a.thresholds:
            changed[x] += s[x] != s["com_in_hull"]
        f = lambda v: "—" if v is None else f"{v:.2f}"  # noqa: E731
        print(f"| {r.get('label.scenario')} | {r.get('label.case')} | {f(s['index_at_first_contact'])} "
              f"| {f(s['index_median_in_contact'])} | {f(s['index_max'])} | {s['com_in_hull']} | "
              + " | ".join(s[x] for x in a.thresholds) + " |", flush=True)
    print()
    print("| threshold | cases whose outcome differs from the CoM criterion |")
    print("|---|---|")
    for x in a.thresholds:
        print(f"| {x:g} | {changed[x]} of {len(results)} |")
    (a.folder / "envelopment_threshold.json").write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
