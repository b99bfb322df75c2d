"""Fig 9 and Fig 10 of the source paper, from result files: the coupled driver's turn.

    python analysis/fig9_fig10.py RESULTS_DIR [--run] [--scenario FILE] [--seed N] [--out DIR]

RESULTS_DIR holds run folders of the coupled driver (``drivermodel run`` / ``run_scenario``);
the four of the presets aggressive/conservative x strong/weak on one scenario and seed are
drawn. With ``--run`` those four runs are made first (into RESULTS_DIR) from ``--scenario``
(default ``scenarios/coupled_twoway.toml``) with ``--seed``: the same traffic, the same seed.

- ``fig9.png`` (Fig 9): per preset, over time from the go, the drift [1/s] (with its coupling
  part dashed), the decision variable in units of the driver's bound at the go (the go signal's
  input; dotted: where the go signal reaches 1), and the shoulder and elbow control signals
  (the controller's null-space posture targets q_des [rad]).
- ``fig10.png`` (Fig 10): the four vehicle trajectories (CG) through the junction over the
  reference path (solid; dashed: the offset from the path drawn 10x larger), and the outward
  lateral offset along the turn, with the swing width and time at maximum intensity of each.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))
from drivermodel.plotting import load_run  # noqa: E402

EXAGGERATION = 10.0  # [-] lateral offsets drawn this many times larger (dashed, Fig 10)
PRESETS = ("aggressive-strong", "aggressive-weak", "conservative-strong", "conservative-weak")
COLOURS = {
    "aggressive-strong": "tab:red",
    "aggressive-weak": "salmon",
    "conservative-strong": "tab:blue",
    "conservative-weak": "lightskyblue",
}


def run_presets(results: Path, scenario: Path, seed: int) -> None:
    """Run the four presets on one scenario and seed into ``results``."""
    from drivermodel.scenario import load_scenario
    from drivermodel.sim import run_scenario

    for preset in PRESETS:
        s = load_scenario(scenario, {"driver.params.preset": preset, "run.seed": seed})
        r = run_scenario(s, results)
        print(f"{preset}: {r.status} ({r.message}) -> {r.run_dir}")


def find_runs(results: Path, scenario: str | None, seed: int | None) -> dict[str, Path]:
    """The newest run folder of each preset (optionally of one scenario name and seed)."""
    import json

    found: dict[str, tuple[float, Path]] = {}
    for summary in results.glob("*/summary.json"):
        s = json.loads(summary.read_text())
        preset = s.get("preset")
        if preset not in PRESETS or s.get("status") == "failed":
            continue
        if scenario is not None and s.get("scenario") != scenario:
            continue
        if seed is not None and s.get("seed") != seed:
            continue
        mtime = summary.stat().st_mtime
        if preset not in found or mtime > found[preset][0]:
            found[preset] = (mtime, summary.parent)
    missing = [p for p in PRESETS if p not in found]
    if missing:
        raise SystemExit(f"no run folder in {results} for {missing} (use --run)")
    runs = {p: found[p][1] for p in PRESETS}
    keys = {
        (
            json.loads((d / "summary.json").read_text())["scenario"],
            json.loads((d / "summary.json").read_text())["seed"],
        )
        for d in runs.values()
    }
    if len(keys) > 1:
        raise SystemExit(f"the newest runs differ in scenario/seed {sorted(keys)}: give --seed")
    return runs


def fig9(runs: dict[str, Path], out: Path) -> Path:
    fig, axes = plt.subplots(4, 4, figsize=(15, 10), sharex=True, sharey="row")
    t_end = 0.0
    for j, (preset, run) in enumerate(runs.items()):
        summary, ts, _, _ = load_run(run)
        t_go = summary.get("t_go")
        t = ts["t"].to_numpy() - (t_go or 0.0)
        turning = ts[ts["phase"] == "turning"]
        t_exit = turning["t"].max() - (t_go or 0.0) if len(turning) else None
        t_end = max(t_end, t_exit or 0.0)
        ax = axes[0, j]
        ax.plot(t, ts["drift"], color="k", lw=1, label="drift")
        ax.plot(t, ts["coupling_drift"], color="tab:purple", ls="--", lw=1, label="coupling part")
        ax.set_title(preset, color=COLOURS[preset])
        ax = axes[1, j]
        ax.plot(t, ts["x_rel"], color="k", lw=1, label="x / bound")
        full = ts["go_signal"].to_numpy() >= 1.0
        ax.plot(t[full], ts["x_rel"].to_numpy()[full], ".", ms=2, color="tab:red", label="g = 1")
        ax = axes[2, j]
        ax.plot(t, ts["q_des_shoulder"], color="tab:green", label="q_des shoulder")
        ax.plot(t, ts["q_shoulder"], color="tab:green", lw=0.7, alpha=0.6, label="q shoulder")
        ax = axes[3, j]
        ax.plot(t, ts["q_des_elbow"], color="tab:brown", label="q_des elbow")
        ax.plot(t, ts["q_elbow"], color="tab:brown", lw=0.7, alpha=0.6, label="q elbow")
        for row in axes[:, j]:
            row.axvline(0.0, color="tab:green", ls=":", lw=1)
            if t_exit is not None:
                row.axvline(t_exit, color="0.4", ls=":", lw=1)
        axes[3, j].set_xlabel("t - t_go [s]")
    for ax, label in zip(
        axes[:, 0],
        ("drift [1/s]", "decision variable [bounds]", "shoulder [rad]", "elbow [rad]"),
        strict=True,
    ):
        ax.set_ylabel(label)
        ax.legend(fontsize=7, loc="upper left")
    axes[0, 0].set_xlim(-2.0, t_end + 1.0)
    fig.suptitle("Fig 9: drift, decision variable and arm control signals (go at 0, exit dotted)")
    fig.tight_layout()
    path = out / "fig9.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def fig10(runs: dict[str, Path], out: Path) -> Path:
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(14, 6.5), width_ratios=(1.1, 1))
    geo = None
    for preset, run in runs.items():
        summary, ts, _, geo = load_run(run)
        turning = ts[ts["phase"] == "turning"]
        sw, tm = summary["swing_out"], summary["time_at_max_intensity"]
        moving = ts[ts["phase"] != "waiting"]
        label = f"{preset}: swing {sw:.3f} m, at max {tm:.2f} s"
        ax.plot(moving["x"], moving["y"], color=COLOURS[preset], lw=1.6, label=label)
        # the same trajectory with its offset from the reference path exaggerated
        ref = np.asarray(geo["reference_path"])
        ref_s = np.asarray(geo["path_s"])
        s_ = moving["path_s"].to_numpy()
        px, py = np.interp(s_, ref_s, ref[:, 0]), np.interp(s_, ref_s, ref[:, 1])
        tx, ty = np.gradient(ref[:, 0], ref_s), np.gradient(ref[:, 1], ref_s)
        nx, ny = -np.interp(s_, ref_s, ty), np.interp(s_, ref_s, tx)  # left normal
        off = EXAGGERATION * moving["lateral_offset"].to_numpy()
        ax.plot(px + off * nx, py + off * ny, color=COLOURS[preset], lw=1.0, ls="--")
        ax2.plot(turning["path_s"], -turning["lateral_offset"], color=COLOURS[preset], label=label)
    for lane_id, shape in geo["lanes"].items():
        xy = np.asarray(shape)
        internal = lane_id.startswith(":")
        ax.plot(*xy.T, color="0.7", lw=0.8 if internal else 8, alpha=0.5 if internal else 0.3)
    ref = np.asarray(geo["reference_path"])
    ax.plot(*ref.T, "k--", lw=1, label="reference path")
    ax.set_aspect("equal")
    ax.set_xlim(-25, 15)
    ax.set_ylim(-20, 15)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=8, loc="lower left")
    ax.set_title(f"Fig 10: vehicle trajectories (CG); dashed: offset x{EXAGGERATION:.0f}")
    ax2.axhline(0.0, color="k", lw=0.8)
    ax2.set_xlabel("arclength along the turn path [m]")
    ax2.set_ylabel("outward lateral offset [m] (> 0: wider)")
    ax2.set_title("swing over the turn (phase 'turning', inside the junction)")
    ax2.legend(fontsize=8)
    fig.tight_layout()
    path = out / "fig10.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", type=Path)
    ap.add_argument("--run", action="store_true", help="run the four presets first")
    ap.add_argument("--scenario", type=Path, default=REPO / "scenarios" / "coupled_twoway.toml")
    ap.add_argument("--seed", type=int, default=None, help="with --run: default 6")
    ap.add_argument("--out", type=Path, default=None, help="PNG folder (default RESULTS_DIR)")
    args = ap.parse_args(argv)
    args.seed_given = args.seed is not None
    if args.seed is None:
        args.seed = 6  # a seed whose accepted gaps are moving foes' (tests/drivers)
    name = None
    if args.run:
        import tomllib

        run_presets(args.results, args.scenario, args.seed)
        name = tomllib.loads(args.scenario.read_text())["name"]
    runs = find_runs(args.results, name, args.seed if args.run or args.seed_given else None)
    out = args.out or args.results
    out.mkdir(parents=True, exist_ok=True)
    for p in (fig9(runs, out), fig10(runs, out)):
        print(p)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
