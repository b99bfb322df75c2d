"""Figures of one run, drawn from its run folder only (no simulation is needed)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drivermodel.errors import InputError
from drivermodel.metrics.outcome import collision_text, control_lost_text, shown_status

#: the figure formats ``plot_run`` writes (``--out``'s suffix)
FIGURE_SUFFIXES = (".png", ".pdf", ".svg")


def load_run(run_dir: str | Path) -> tuple[dict, pd.DataFrame, pd.DataFrame, dict]:
    """(summary, timeseries, foes, geometry) of a run folder, each file read and checked
    (:func:`drivermodel.sim.run_files.read_run`: a damaged file is one InputError line)."""
    from drivermodel.sim.run_files import RUN_FILES, read_run

    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise InputError(run_dir, "folder", "<missing>", "a run folder written by drivermodel run")
    for name in RUN_FILES:
        if not (run_dir / name).exists():
            raise InputError(run_dir, name, "<missing>", "a run folder written by drivermodel run")
    return tuple(read_run(run_dir))  # type: ignore[return-value]


def check_figure_path(out: str | Path) -> Path:
    """``out`` if its suffix is a figure format :func:`plot_run` writes, else an InputError."""
    out = Path(out)
    if out.suffix.lower() not in FIGURE_SUFFIXES:
        accepted = "a figure file ending in " + ", ".join(FIGURE_SUFFIXES)
        raise InputError(None, "--out", str(out), accepted)
    return out


def plot_run(run_dir: str | Path, out: str | Path | None = None) -> Path:
    """Write a PNG: the intersection with the ego's and foes' paths, and the main series."""
    import matplotlib.pyplot as plt

    run_dir = Path(run_dir)
    out = check_figure_path(out) if out is not None else run_dir / "run.png"
    fig = run_figure(run_dir)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def plot_title(summary: dict) -> str:
    """The plot's title: the run and its shown status (:func:`metrics.outcome.shown_status`),
    then the collision answer (:func:`metrics.outcome.collision_text`) and, for a run that
    lost the car, when and why."""
    lost = control_lost_text(summary)
    return (
        f"{summary.get('scenario')} - {summary.get('driver')} "
        f"({summary.get('phenotype', '')}) seed {summary.get('seed')}: {shown_status(summary)}"
        f"\ncollision: {collision_text(summary)}" + (f"\n{lost}" if lost else "")
    )


def run_figure(run_dir: str | Path) -> Any:
    """The figure of :func:`plot_run` (a matplotlib ``Figure``; the caller closes it)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    summary, ts, foes, geo = load_run(Path(run_dir))
    fig = plt.figure(figsize=(13, 7.5))
    gs = fig.add_gridspec(4, 2, width_ratios=(1.15, 1))
    ax = fig.add_subplot(gs[:, 0])
    for lane_id, shape in geo["lanes"].items():
        xy = np.asarray(shape)
        internal = lane_id.startswith(":")
        ax.plot(
            xy[:, 0],
            xy[:, 1],
            color="0.75" if internal else "0.55",
            lw=0.8 if internal else 9,
            alpha=0.6 if internal else 0.35,
            solid_capstyle="butt",
            zorder=1,
        )
    for zone in geo["conflict_zones"]:
        poly = np.asarray(zone["polygon"])
        ax.fill(poly[:, 0], poly[:, 1], color="tab:orange", alpha=0.25, zorder=2)
    ref = np.asarray(geo["reference_path"])
    ax.plot(ref[:, 0], ref[:, 1], "k--", lw=1, label="reference turn path", zorder=3)
    for i, (_, f) in enumerate(foes.groupby("id", sort=False)):
        ax.plot(f["x"], f["y"], color="tab:blue", lw=1, alpha=0.6, label="foes" if i == 0 else None)
    moving = ts[ts["phase"] != "waiting"]
    ax.plot(ts["x"], ts["y"], color="tab:red", lw=2.2, label="ego (CG)", zorder=4)
    if len(moving):
        ax.plot(moving["x"].iloc[0], moving["y"].iloc[0], "o", color="tab:red", zorder=5)
    ax.set_aspect("equal")
    ax.set_xlim(-40, 40)
    ax.set_ylim(-40, 40)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(loc="upper right", fontsize=8)
    lost = control_lost_text(summary)
    ax.set_title(plot_title(summary), color="tab:red" if lost else "black")

    t = ts["t"].to_numpy()
    series = [
        ("speed [m/s]", [("speed", "ego speed")]),
        ("wheel angle [rad]", [("wheel_angle", "steering wheel")]),
        ("gap TTA [s]", [("gap_tta", "first conflicting foe")]),
        ("lateral offset [m]", [("lateral_offset", "from reference path")]),
    ]
    if "dv" in ts.columns:
        series[2] = ("decision", [("dv", "decision variable"), ("bound_upper", "bound")])
    for row, (label, cols) in enumerate(series):
        a = fig.add_subplot(gs[row, 1])
        for col, name in cols:
            if col in ts.columns:
                y = ts[col].to_numpy(dtype=float)
                a.plot(t, np.where(np.isfinite(y), y, np.nan), label=name)
        if summary.get("t_go") is not None:
            a.axvline(summary["t_go"], color="tab:green", ls=":", lw=1)
        if lost and summary.get("control_lost_time") is not None:
            a.axvline(summary["control_lost_time"], color="tab:red", ls="--", lw=1)
        a.set_ylabel(label, fontsize=8)
        a.legend(fontsize=7, loc="upper right")
        if row < len(series) - 1:
            a.tick_params(labelbottom=False)
    a.set_xlabel("t [s]")
    fig.tight_layout()
    return fig
