"""Which constraint rows pay for a rise of the books: the work of every kind of MuJoCo row, step by step,
and the threads that a step carried taut without a row (issue #17, docs/cable_net.md).

    python tools/row_work.py configs/zenit.yaml runs/zenit_skin_seams@50 --to 61 -V skin -V seams \\
        [--set sim.thread_retries=2] [--window 62.07 62.17]

Resumes the run from the checkpoint and steps it to ``--to`` with the engine (its hooks, reach and retries
as configured). After each step, the work of each row over the step is h f (J v0 + J v1) / 2 (the engine's
own books sum the same over all rows), grouped as: the net's threads, the threads' skin (contacts with a
flex), the knots' spheres (other contacts), other tendon limits (cords, tether segments), and everything
else (equality rows: the winch's servo). A thread whose spring energy jumps by more than ``--jump`` J in one
step is printed with its row state: a jump with no work of the thread rows behind it is a missed activation
(a kick beyond the reach). Prints the largest strain jumps, the work summed per kind, and, with
``--window``, every step of that window whose works exceed 2 mJ.
"""
from __future__ import annotations

import argparse

import mujoco
import numpy as np

from netsim.config_io import load_config
from netsim.scene import names
from netsim.sim import checkpoint as ckpt_io
from netsim.sim.simulate import make_engine

KINDS = ("threads", "skin", "knots", "other tendons", "other rows")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config")
    ap.add_argument("checkpoint", help="RUN_DIR@t of a run of this config")
    ap.add_argument("--to", type=float, required=True, help="step to this time [s]")
    ap.add_argument("-V", dest="variants", action="append", default=[])
    ap.add_argument("--set", dest="sets", action="append", default=[])
    ap.add_argument("--jump", type=float, default=0.05, help="report a thread's spring jumping more than this [J]")
    ap.add_argument("--window", type=float, nargs=2, default=None, help="print each step of [t0, t1] [s]")
    args = ap.parse_args()

    cfg = load_config(args.config, args.sets, args.variants)
    net, engine, _ = make_engine(cfg)
    ckpt_io.restore(engine, ckpt_io.load(ckpt_io.find(args.checkpoint)))
    m, d = engine.model, engine.data
    part = engine.net_part
    predictor = part._predictor
    tid = np.array([m.tendon(names.thread_tendon(k)).id for k in range(part.net.n_threads)])
    is_thread = np.zeros(m.ntendon, bool)
    is_thread[tid] = True
    K, rest = part.net.stiffness, part.net.rest_length
    limit, first_contact = int(mujoco.mjtConstraint.mjCNSTR_LIMIT_TENDON), int(mujoco.mjtConstraint.mjCNSTR_CONTACT_FRICTIONLESS)
    h = m.opt.timestep
    v0 = np.empty(m.nv)
    prev_x = np.maximum(d.ten_length[tid] - rest, 0.0)
    prev_spring = 0.5 * K * prev_x ** 2
    prev_offered = None
    times, strain, works = [], [], []
    while d.time < args.to - 0.5 * h:
        v0[:] = d.qvel
        engine.advance(1)
        n = d.nefc
        jv0, jv1 = np.zeros(n), np.zeros(n)
        if n:
            mujoco.mj_mulJacVec(m, d, jv0, v0)
            mujoco.mj_mulJacVec(m, d, jv1, d.qvel)
        w = 0.5 * h * d.efc_force[:n] * (jv0 + jv1)
        types, ids = d.efc_type[:n], d.efc_id[:n]
        kind = np.full(n, 4)
        tendon_row = types == limit
        kind[tendon_row] = np.where(is_thread[ids[tendon_row]], 0, 3)
        for i in np.flatnonzero(types >= first_contact):
            c = d.contact[ids[i]]
            kind[i] = 1 if (c.flex[0] >= 0 or c.flex[1] >= 0) else 2
        works.append(np.bincount(kind, weights=w, minlength=5))
        # ten_length is this step's step1's: the state it started from, so the jump is the previous step's, and
        # so are the rows to compare with (the works and offers of the step before)
        x = np.maximum(d.ten_length[tid] - rest, 0.0)
        spring = 0.5 * K * x * x
        jump = spring - prev_spring
        k = int(jump.argmax())
        if jump[k] > args.jump and predictor is not None and prev_offered is not None:
            print(f"step ending at t = {d.time - h:.3f} s: thread {k}'s spring +{jump[k]:.3f} J (slack at its start: "
                  f"{prev_x[k] <= 0}, offered a row: {prev_offered[k]}; ends {1e3 * x[k]:.2f} mm stretched, rate then "
                  f"{predictor.start_rate[k]:.2f} m/s)")
        prev_spring, prev_x = spring, x
        prev_offered = predictor.predicted.copy() if predictor is not None else None
        times.append(d.time)
        strain.append(spring.sum())
    t, S, W = np.array(times), np.array(strain), np.array(works)
    dS = np.diff(S)
    print("\n| step ending at t [s] | threads' springs jump [J] | " + " | ".join(f"work of {c} [J]" for c in KINDS) + " |")
    print("|---|---|" + "---|" * len(KINDS))
    for k in sorted(np.argsort(dS)[::-1][:8]):  # S[k + 1] - S[k] is step k's change (ten_length lags a step)
        print(f"| {t[k]:.3f} | {dS[k]:+.4f} | " + " | ".join(f"{v:+.4f}" for v in W[k]) + " |")
    print("\nwork summed over the run [J]: " + ", ".join(f"{c} {v:+.4f}" for c, v in zip(KINDS, W.sum(axis=0))))
    if args.window:
        win = (t >= args.window[0]) & (t <= args.window[1])
        print(f"\n{args.window[0]}-{args.window[1]} s, summed [J]: "
              + ", ".join(f"{c} {v:+.4f}" for c, v in zip(KINDS, W[win].sum(axis=0))))
        for k in np.flatnonzero(win):
            if np.abs(W[k]).max() > 2e-3:
                print(f"  t = {t[k]:.3f} s: " + ", ".join(f"{c} {v:+.4f}" for c, v in zip(KINDS, W[k])))


if __name__ == "__main__":
    main()
