"""How accurate and how fast are the muscle paths from a table? (issue 17)

    python analysis/path_tables.py [--runs DIR ...] [--steps 0.5,1,2] [--json OUT]

By default the body recomputes every musculotendon path from its wrap geometry at every 1 ms
body step (``body.paths.path_kernel``, two fifths of the body step). ``driver.params.body.
muscle_paths = "table"`` reads them from a table in the arm's two joint angles instead
(``body.paths.path_table`` and ``table_path_kernel``, whose comments give the method and its
sources). This study measures that table against the geometry.

Measured:
- the error in length [m] and in moment arm [m] at random points of the box;
- the same along the joint trajectories of stored coupled runs (``--runs``: run folders
  whose time series have ``q_shoulder`` and ``q_elbow``, the right arm's);
- the time per call in a compiled loop of the geometry and of the table for two arms, side
  by side in one process;
- the table's memory.

The box is the shipped one (``paths.TABLE_BOX``; the body uses the geometry outside it);
trajectory samples outside it are counted and left out.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))

from drivermodel._jit import jit  # noqa: E402
from drivermodel.body.body import Body  # noqa: E402
from drivermodel.body.params import BodyParams  # noqa: E402
from drivermodel.body.paths import (  # noqa: E402
    TABLE_BOX,
    path_geometry,
    path_kernel,
    path_table,
    table_path_kernel,
)


def geometry(body: Body, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Exact l (K, M) [m] and dl/dq (K, M, 2) [m/rad] at K (shoulder, elbow) points [rad]."""
    return path_geometry(body.paths.packed, q)


def build_table(body: Body, box: tuple[float, float, float, float], h: float) -> dict:
    """The shipped table (``paths.path_table``) of step h [rad] over the box [rad]."""
    (nodes, valid), header = path_table(body.paths, h, box)
    return {"nodes": nodes, "valid": valid, "header": header}


def evaluate(body: Body, table: dict, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
    """l (K, M) [m] and dl/dq (K, M, 2) [m/rad] as a body with the table gets them at K
    points (K, 2) [rad]: the table, or the geometry in a cell left to it; and how many points
    got the geometry."""
    m = table["nodes"].shape[2]
    out_l, out_dl = np.zeros((len(q), m)), np.zeros((len(q), m, 2))
    args = (table["nodes"], table["valid"], table["header"])
    n_geometry = 0
    for k in range(len(q)):  # point by point (the kernel answers for all its arms at once)
        one = np.ascontiguousarray(q[k : k + 1])
        if not table_path_kernel(one, np.zeros_like(one), *args, out_l[k], np.zeros(m), out_dl[k]):
            gl, gd = geometry(body, one)
            out_l[k], out_dl[k] = gl[0], gd[0]
            n_geometry += 1
    return out_l, out_dl, n_geometry


def errors(body: Body, table: dict, q: np.ndarray) -> dict:
    """Max and RMS errors of l [m] and of the moment arms [m] at the points q (K, 2)."""
    lg, dg = geometry(body, q)
    lt, dt, n_geometry = evaluate(body, table, q)
    el, ed = np.abs(lt - lg), np.abs(dt - dg)
    return {
        "points": int(len(q)),
        "points_in_geometry_cells": n_geometry,
        "length_max_m": float(el.max()),
        "length_rms_m": float(np.sqrt((el**2).mean())),
        "moment_arm_max_m": float(ed.max()),
        "moment_arm_rms_m": float(np.sqrt((ed**2).mean())),
        "moment_arm_p99_m": float(np.quantile(ed, 0.99)),
        "moment_arm_scale_m": float(np.abs(dg).max()),  # the largest moment arm there
    }


@jit
def _loop_geometry(n, q, qd, args, out_l, out_v, out_dl):
    for _ in range(n):
        path_kernel(q, qd, *args, out_l, out_v, out_dl)


@jit
def _loop_table(n, q, qd, nodes, valid, header, out_l, out_v, out_dl):
    for _ in range(n):
        table_path_kernel(q, qd, nodes, valid, header, out_l, out_v, out_dl)


def timing(body: Body, table: dict, n: int = 20000, rounds: int = 7) -> dict:
    """[us] per call for two arms, geometry and table alternately, best of ``rounds``."""
    q = np.ascontiguousarray(
        [[math.radians(95.0), math.radians(80.0)], [math.radians(92.0), math.radians(85.0)]]
    )
    qd = np.zeros_like(q)
    m = body.paths.packed.n_muscles
    gl, gv, gd = np.zeros(2 * m), np.zeros(2 * m), np.zeros((2 * m, 2))
    tl, tv, td = np.zeros(2 * m), np.zeros(2 * m), np.zeros((2 * m, 2))
    args = body.paths._args
    nodes, valid, header = table["nodes"], table["valid"], table["header"]
    _loop_geometry(10, q, qd, args, gl, gv, gd)
    _loop_table(10, q, qd, nodes, valid, header, tl, tv, td)
    best_g = best_t = math.inf
    for _ in range(rounds):
        t0 = time.perf_counter()
        _loop_geometry(n, q, qd, args, gl, gv, gd)
        t1 = time.perf_counter()
        _loop_table(n, q, qd, nodes, valid, header, tl, tv, td)
        t2 = time.perf_counter()
        best_g, best_t = min(best_g, t1 - t0), min(best_t, t2 - t1)
    return {
        "geometry_us": 1e6 * best_g / n,
        "table_us": 1e6 * best_t / n,
        "ratio": best_g / best_t,
    }


def trajectories(dirs: list[Path]) -> np.ndarray:
    """(K, 2) right-arm (shoulder, elbow) samples [rad] of the stored runs under ``dirs``."""
    import pandas as pd

    out = []
    for d in dirs:
        for f in sorted(Path(d).rglob("timeseries.parquet")):
            ts = pd.read_parquet(f, columns=None)
            if {"q_shoulder", "q_elbow"} <= set(ts.columns):
                out.append(ts[["q_shoulder", "q_elbow"]].to_numpy(float))
    return np.concatenate(out) if out else np.zeros((0, 2))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=Path, nargs="*", default=[], help="stored run folders")
    ap.add_argument("--steps", default="0.5,1,2", help="grid steps [degrees]")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    body = Body(BodyParams(two_hands=True))
    box = TABLE_BOX
    traj = trajectories(args.runs)
    inside = (
        (traj[:, 0] >= box[0]) & (traj[:, 0] <= box[1]) & (traj[:, 1] >= box[2])
        & (traj[:, 1] <= box[3])
    )  # fmt: skip
    n_out = int((~inside).sum())
    traj = traj[inside]
    rng = np.random.default_rng(0)
    random_q = np.column_stack(
        [rng.uniform(box[0], box[1], 5000), rng.uniform(box[2], box[3], 5000)]
    )
    print(
        f"box: shoulder {math.degrees(box[0]):.0f}-{math.degrees(box[1]):.0f} deg, elbow "
        f"{math.degrees(box[2]):.0f}-{math.degrees(box[3]):.0f} deg; "
        f"{len(traj)} trajectory samples from {len(args.runs)} folder(s) ({n_out} outside)"
    )
    out: dict = {"box_rad": box, "trajectory_samples_outside": n_out, "steps": {}}
    for step in (float(s) for s in args.steps.split(",")):
        table = build_table(body, box, math.radians(step))
        row = {
            "nodes": int(table["nodes"].shape[0] * table["nodes"].shape[1]),
            "memory_mb": table["nodes"].nbytes / 1e6,
            "cells_left_to_geometry": int((table["valid"] == 0).sum()),
            "cells": int(table["valid"].size),
            "random": errors(body, table, random_q),
            "trajectories": errors(body, table, traj) if len(traj) else None,
            "timing": timing(body, table),
        }
        out["steps"][step] = row
        r, t, tm = row["random"], row["trajectories"], row["timing"]
        print(
            f"h = {step:g} deg: {row['nodes']} nodes, {row['memory_mb']:.1f} MB, "
            f"{row['cells_left_to_geometry']} of {row['cells']} cells left to the geometry; "
            f"two arms {tm['geometry_us']:.2f} us geometry vs {tm['table_us']:.2f} us table "
            f"({tm['ratio']:.1f}x)"
        )
        for name, e in (("random points", r), ("trajectories", t)):
            if e is None:
                continue
            print(
                f"    {name:>13}: length max {e['length_max_m'] * 1e6:.2f} um "
                f"(rms {e['length_rms_m'] * 1e6:.3f}); moment arm max "
                f"{e['moment_arm_max_m'] * 1e3:.3f} mm, p99 {e['moment_arm_p99_m'] * 1e3:.4f} "
                f"mm, rms {e['moment_arm_rms_m'] * 1e3:.4f} mm "
                f"(largest moment arm {e['moment_arm_scale_m'] * 1e3:.1f} mm; "
                f"{e['points_in_geometry_cells']} of {e['points']} points in geometry cells)"
            )
    if args.json:
        args.json.write_text(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
