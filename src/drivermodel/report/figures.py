"""The report's figures (matplotlib, Agg): ECDFs of the measures per group with their
thresholds, the gap-acceptance curves, and the trajectories zoomed on the junction."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only; no display needed on a cluster node
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from drivermodel.errors import InputError  # noqa: E402
from drivermodel.report.batch_folder import finished_runs, run_folder  # noqa: E402
from drivermodel.report.stats import ecdf  # noqa: E402
from drivermodel.sim.run_files import read_geometry, read_trace  # noqa: E402

_STYLES = ("-", "--", ":", "-.")


def group_label(df: pd.DataFrame, cols: list[str] | None = None) -> pd.Series:
    """Per run, the values of its group columns that vary in the batch, joined by " / "."""
    cols = cols if cols is not None else [c for c in ("phenotype", "coupling") if c in df]
    parts = [c for c in cols if c in df and df[c].nunique(dropna=False) > 1]
    if not parts:
        parts = [c for c in cols[:1] if c in df]
    if not parts:
        return pd.Series("all", index=df.index)
    return df[parts].astype(str).agg(" / ".join, axis=1)


def _style(df: pd.DataFrame, cols: list[str]) -> dict[str, tuple[str, str]]:
    """Group label -> (colour by the first group column, line style by the second)."""
    labels = group_label(df, cols)
    first = df[cols[0]].astype(str) if cols and cols[0] in df else labels
    second = df[cols[1]].astype(str) if len(cols) > 1 and cols[1] in df else None
    colours = {v: f"C{i}" for i, v in enumerate(sorted(first.unique()))}
    styles = (
        {v: _STYLES[i % 4] for i, v in enumerate(sorted(second.unique()))}
        if second is not None
        else {}
    )
    out = {}
    for i in df.index:
        out[labels[i]] = (
            colours[first[i]],
            styles.get(second[i], "-") if second is not None else "-",
        )
    return dict(sorted(out.items()))


def ecdf_figure(
    df: pd.DataFrame,
    column: str,
    xlabel: str,
    path: Path,
    cols: list[str],
    lines: dict[str, float] | None = None,
    nan_as_never: bool = False,
) -> Path | None:
    """ECDF of ``column`` over the finished runs of each group, one line per group.

    Runs whose value is inf (it never happened: no conflict, open road) are counted in n but
    never reached, so the curve tops out below 1 and F(threshold) is the share of runs below
    the threshold, the event rate of the table. With ``nan_as_never`` a missing value (e.g. the
    wait of a driver that never went) counts as never too. ``lines``: label -> x of threshold
    lines. None without any finite value.
    """
    if column not in df:
        return None
    v_all = pd.to_numeric(df[column], errors="coerce").astype(float)
    if nan_as_never:
        v_all = v_all.fillna(np.inf)
    if not np.isfinite(v_all).any():
        return None
    labels = group_label(df, cols)
    styles = _style(df, cols)
    fig, ax = plt.subplots(figsize=(7.2, 4.2))
    for g, (colour, ls) in styles.items():
        v = v_all[labels == g].to_numpy(float)
        v = v[~np.isnan(v)]
        x, f = ecdf(v)
        n_never = int(np.isinf(v).sum())
        name = f"{g} (n={len(v)}, {n_never} never)" if n_never else f"{g} (n={len(v)})"
        if len(x):
            ax.step(
                np.r_[x[0], x], np.r_[0.0, f], where="post", color=colour, ls=ls, lw=1.6, label=name
            )
        else:
            ax.plot([], [], color=colour, ls=ls, label=name)
    for k, (text, x0) in enumerate((lines or {}).items()):
        ax.axvline(x0, color="0.3", lw=1.0, ls=(0, (4, 2 + 2 * k)))
        ax.annotate(
            text, (x0, 1.0), xytext=(3, -12 - 11 * k), textcoords="offset points", fontsize=8
        )
    ax.set_xlabel(xlabel)
    ax.set_ylabel("share of runs at or below x")
    ax.set_ylim(0, 1.05)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right", ncol=2 if len(styles) > 4 else 1)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def acceptance_figure(curves: list[dict], path: Path) -> Path | None:
    """p(accept | gap) per critical-gap group: observed proportions (points, area ~ n), the
    logistic fit with its 95 % band, the ML and Raff critical gaps, the HCM base value."""
    curves = [c for c in curves if c["curve"]["n"]]
    if not curves:
        return None
    n = len(curves)
    ncol = min(n, 4)
    nrow = int(np.ceil(n / ncol))
    fig, axes = plt.subplots(
        nrow, ncol, figsize=(3.0 * ncol + 0.6, 2.9 * nrow + 0.4), squeeze=False
    )
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    for ax, c in zip(axes.flat, curves, strict=False):
        cur = c["curve"]
        grid = c["grid"]
        if cur["band"] is not None:
            ax.fill_between(grid, cur["band"][0], cur["band"][1], color="C0", alpha=0.2, lw=0)
        if cur["fit"] is not None:
            ax.plot(grid, cur["fit"], color="C0", lw=1.5, label="logistic fit")
        if cur["bins"]:
            b = np.array(cur["bins"], float)
            ax.scatter(
                b[:, 0],
                b[:, 1],
                s=8 + 6 * b[:, 2],
                color="k",
                alpha=0.7,
                zorder=3,
                label="observed",
            )
        for key, colour, name in (("mle", "C3", "ML"), ("raff", "C2", "Raff")):
            v = c.get(key, np.nan)
            if np.isfinite(v):
                ax.axvline(v, color=colour, lw=1.2, label=f"{name} {v:.1f} s")
        if np.isfinite(c.get("hcm", np.nan)):
            ax.axvline(c["hcm"], color="0.4", ls="--", lw=1.0, label=f"HCM {c['hcm']:.1f} s")
        ax.set_title(f"{c['label']} ({cur['n']} gaps)", fontsize=9)
        ax.set_xlim(0, grid[-1])
        ax.set_ylim(-0.03, 1.03)
        ax.set_xlabel("offered gap, TTA at its start [s]", fontsize=8)
        ax.set_ylabel("p(accept)", fontsize=8)
        ax.tick_params(labelsize=8)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _read(run: Path, name: str, columns: list[str]) -> pd.DataFrame | None:
    """A run's trace's ``columns`` (:func:`drivermodel.sim.run_files.read_trace`), or None
    if the file fails its reader (the run is listed as damaged by the report)."""
    try:
        return read_trace(run, name, columns)
    except InputError:
        return None


def trajectory_figure(
    batch_dir: Path,
    df: pd.DataFrame,
    path: Path,
    cols: list[str],
    chosen: str | None = None,
    max_runs: int = 400,
) -> Path | None:
    """Left: the junction (conflict zones and their margin), every finished run's ego path
    after the go with a start marker and a direction arrow, and the foes of one chosen run
    (``chosen``, a run id; e.g. the run with the lowest PET) with their start markers. Right:
    the lateral offset from the reference path along the path, per run, where the groups'
    differences (centimetres to decimetres) are visible."""
    done = finished_runs(df).head(max_runs)
    if done.empty:
        return None
    labels = group_label(done, cols)
    styles = _style(done, cols)
    fig, (ax, ax2) = plt.subplots(
        1, 2, figsize=(11.5, 5.4), gridspec_kw={"width_ratios": (1, 1.25)}
    )
    geometry = None
    plotted = 0
    for (_, row), g in zip(done.iterrows(), labels, strict=True):
        run = run_folder(batch_dir, row["run_id"], row.get("run_dir"))
        ts = _read(run, "timeseries.parquet", ["x", "y", "phase", "path_s", "lateral_offset"])
        if ts is None:
            continue
        if geometry is None and (run / "geometry.json").is_file():
            try:
                geometry = read_geometry(run)
            except InputError:
                pass
        moving = ts[ts["phase"] != "waiting"]
        if len(moving) < 2:
            continue
        colour, ls = styles[g]
        x, y = moving["x"].to_numpy(float), moving["y"].to_numpy(float)
        ax.plot(x, y, color=colour, ls=ls, lw=0.8, alpha=0.7)
        ax.plot(x[0], y[0], "o", color=colour, ms=3)
        ax2.plot(moving["path_s"], moving["lateral_offset"], color=colour, ls=ls, lw=0.8, alpha=0.7)
        plotted += 1
    if not plotted:
        plt.close(fig)
        return None
    lo = hi = None
    if geometry is not None:
        for line in (geometry.get("lanes") or {}).values():
            xy = np.asarray(line, float)
            ax.plot(xy[:, 0], xy[:, 1], color="0.8", lw=0.6, zorder=0)
        zones = [np.asarray(z["polygon"], float) for z in geometry.get("conflict_zones") or []]
        for poly in zones:
            ax.fill(poly[:, 0], poly[:, 1], color="tab:orange", alpha=0.2, lw=0)
        ref = np.asarray(geometry.get("reference_path") or [], float)
        if len(ref):
            ax.plot(ref[:, 0], ref[:, 1], "k--", lw=0.8, label="reference path")
            k = len(ref) // 2
            ax.annotate(
                "",
                ref[min(k + 3, len(ref) - 1)],
                ref[k],
                arrowprops={"arrowstyle": "->", "lw": 1.5},
            )
        pts = np.concatenate(zones) if zones else ref
        if len(pts):
            lo, hi = pts.min(0) - 6.0, pts.max(0) + 6.0  # [m] the junction with a margin
            centre, half = (lo + hi) / 2, (hi - lo).max() / 2
            ax.set_xlim(centre[0] - half, centre[0] + half)
            ax.set_ylim(centre[1] - half, centre[1] + half)
        for key, name in (("stop_line_s", "stop line"), ("junction_exit_s", "junction exit")):
            if key in geometry:
                ax2.axvline(float(geometry[key]), color="0.5", lw=0.8, ls=":")
                ax2.annotate(
                    name,
                    (float(geometry[key]), 0),
                    xytext=(2, 4),
                    textcoords="offset points",
                    fontsize=7,
                )
    if chosen is not None:
        rows = done[done["run_id"] == chosen]
        if len(rows):
            first = rows.iloc[0]
            run = run_folder(batch_dir, first["run_id"], first.get("run_dir"))
            foes = _read(run, "foes.parquet", ["t", "id", "x", "y"])
            ts = _read(run, "timeseries.parquet", ["t", "phase"])
            if foes is not None and ts is not None:
                t0 = ts.loc[ts["phase"] != "waiting", "t"]
                t_go = float(t0.iloc[0]) if len(t0) else float(ts["t"].iloc[0])
                near = foes[(foes["t"] >= t_go - 2.0) & (foes["t"] <= t_go + 12.0)]
                for i, (_, f) in enumerate(near.groupby("id", sort=False)):
                    fx, fy = f["x"].to_numpy(float), f["y"].to_numpy(float)
                    ax.plot(
                        fx,
                        fy,
                        color="0.25",
                        lw=1.0,
                        alpha=0.8,
                        label=f"foes of {chosen[:22]}" if i == 0 else None,
                    )
                    ax.plot(fx[0], fy[0], "s", color="0.25", ms=3)
                    if len(fx) > 1:
                        ax.annotate(
                            "",
                            (fx[-1], fy[-1]),
                            (fx[-2], fy[-2]),
                            arrowprops={"arrowstyle": "->", "color": "0.25"},
                        )
    for g, (colour, ls) in styles.items():
        ax.plot([], [], color=colour, ls=ls, label=g)
        ax2.plot([], [], color=colour, ls=ls, label=g)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("ego paths after the go (dots: where each started moving)", fontsize=9)
    ax.legend(fontsize=6, loc="upper left", framealpha=0.85)
    ax.grid(alpha=0.3)
    ax2.set_xlabel("distance along the reference path [m]")
    ax2.set_ylabel("lateral offset from the reference path [m]")
    ax2.set_title("offset from the reference path (the groups' differences)", fontsize=9)
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=6, loc="best", ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
