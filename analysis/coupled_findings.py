"""The coupled driver's findings as tables, from run folders (the numbers behind the tests).

    python analysis/coupled_findings.py RESULTS_DIR [--run --seeds 100-119 --insert-time 60]
    python analysis/coupled_findings.py RESULTS_DIR --allway [--run --seeds 1-20]

Two-way stop (default; ``--run`` makes the runs first: aggressive/conservative x strong/weak
on ``scenarios/coupled_twoway.toml``, 30 s, one run per seed): per preset how many went, mean
swing width [m], mean time at maximum intensity [s], mean wait [s], gaps accepted shorter than
7.1 s (HCM 2010 minor-road left-turn critical gap), collisions; then the paired (same seed,
both went) comparisons of the paper's findings.

Four-way stop (``--allway``; ``--run``: the four phenotypes with weak coupling and
aggressive/conservative with strong on ``scenarios/coupled_allway.toml``, 60 s, on two
processes): per preset the mean and median wait [s] (a driver that never went counts the
whole run), the share that went without priority (out of turn), that stalled (no go within
10 s of its turn), that went while a non-yielding road user was within HCM's 7.1 s, with a
PET below 1.5 s, collisions (SUMO contact or footprint overlap) and the runs that lost control;
then the Fig 9-10 comparisons (means over the runs that went).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))

PRESETS = ("aggressive-strong", "aggressive-weak", "conservative-strong", "conservative-weak")
ALLWAY_PRESETS = (
    "neutral-weak",
    "conservative-weak",
    "aggressive-weak",
    "distracted-weak",
    "conservative-strong",
    "aggressive-strong",
)
UNSAFE_TTA = 7.1  # [s]
ALLWAY_DURATION = 60.0  # [s] run.duration of coupled_allway.toml


def run_batch(results: Path, seeds: range, insert_time: float | None = None) -> None:
    from drivermodel.scenario import load_scenario
    from drivermodel.sim import run_scenario

    for preset in PRESETS:
        for seed in seeds:
            over = {"driver.params.preset": preset, "run.seed": seed, "run.duration": 30.0}
            if insert_time is not None:  # later: the flows have filled the roads
                over["ego.insert_time"] = insert_time
            s = load_scenario(REPO / "scenarios" / "coupled_twoway.toml", over)
            run_scenario(s, results)


def run_allway(results: Path, seeds: range) -> None:
    sys.path.insert(0, str(REPO / "tests"))
    from _support import run_summaries

    grid = [
        {"driver.params.preset": p, "run.seed": s, "output.ssm": False}
        for p in ALLWAY_PRESETS
        for s in seeds
    ]
    run_summaries(REPO / "scenarios" / "coupled_allway.toml", grid, results)


def load(
    results: Path, presets: tuple[str, ...] = PRESETS, scenario: str | None = None
) -> dict[str, dict[int, dict]]:
    out: dict[str, dict[int, dict]] = {}
    for f in results.glob("*/summary.json"):
        s = json.loads(f.read_text())
        if scenario is not None and s.get("scenario") != scenario:
            continue
        if s.get("preset") in presets and s.get("status") != "failed":
            out.setdefault(s["preset"], {})[s["seed"]] = s
    return out


def allway_table(data: dict[str, dict[int, dict]]) -> str:
    """The four-way stop per preset (see the module docstring), as a Markdown table: the
    collisions are the runs' one collision answer (``drivermodel.metrics.outcome.collided``:
    SUMO's contact or the footprints' overlap), lost control its ``control_lost``."""
    from drivermodel.metrics.outcome import collided, control_lost

    rows = [
        "| preset | n | mean wait [s] | median wait [s] | out of turn | stalled | unsafe go "
        "| PET < 1.5 s | collisions | lost control | swing [m] | time at max [s] |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for p in ALLWAY_PRESETS:
        runs = list(data.get(p, {}).values())
        if not runs:
            continue
        wait = np.array([r["wait_time"] if r.get("wait_time") is not None else ALLWAY_DURATION
                         for r in runs])  # fmt: skip
        went = [r for r in runs if r["went"]]

        def share(key: str, rs: list[dict] = runs) -> str:
            return f"{np.mean([bool(r.get(key)) for r in rs]):.0%}"

        pet = np.mean([(r.get("min_pet") if r.get("min_pet") is not None else np.inf) < 1.5
                       for r in runs])  # fmt: skip
        rows.append(
            f"| {p} | {len(runs)} | {wait.mean():.2f} | {np.median(wait):.2f} "
            f"| {share('went_without_priority')} | {share('stall_after_turn')} "
            f"| {share('went_while_unsafe')} | {pet:.0%} "
            f"| {sum(collided(r) for r in runs)} | {sum(control_lost(r) for r in runs)} "
            f"| {_mean(went, 'swing_out'):.3f} | {_mean(went, 'time_at_max_intensity'):.2f} |"
        )
    return "\n".join(rows)


def _mean(runs: list[dict], key: str) -> float:
    v = [r[key] for r in runs if r.get(key) is not None]
    return float(np.mean(v)) if v else float("nan")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", type=Path)
    ap.add_argument("--run", action="store_true")
    ap.add_argument("--seeds", default="100-119", help="first-last")
    ap.add_argument("--insert-time", type=float, default=None, help="[s] ego insertion")
    ap.add_argument("--allway", action="store_true", help="the four-way stop demo instead")
    args = ap.parse_args(argv)
    if args.allway:
        lo, hi = (int(x) for x in (args.seeds if args.seeds != "100-119" else "1-20").split("-"))
        if args.run:
            run_allway(args.results, range(lo, hi + 1))
        data = load(args.results, ALLWAY_PRESETS, "coupled_allway")
        print(allway_table(data))
        for a, b, key in (
            ("aggressive-weak", "conservative-weak", "swing_out"),
            ("aggressive-strong", "conservative-strong", "swing_out"),
            ("aggressive-strong", "aggressive-weak", "swing_out"),
            ("conservative-strong", "conservative-weak", "swing_out"),
            ("aggressive-strong", "conservative-strong", "time_at_max_intensity"),
        ):
            va = _mean([r for r in data.get(a, {}).values() if r["went"]], key)
            vb = _mean([r for r in data.get(b, {}).values() if r["went"]], key)
            print(f"{key}: {a} {va:.3f} vs {b} {vb:.3f} (ratio {va / vb:.2f})")
        return 0
    if args.run:
        lo, hi = (int(x) for x in args.seeds.split("-"))
        run_batch(args.results, range(lo, hi + 1), args.insert_time)
    from drivermodel.metrics.outcome import collided

    data = load(args.results)
    print(
        f"{'preset':>20} {'n':>3} {'went':>4} {'swing m':>8} {'t@max s':>8} {'wait s':>7}"
        f" {'unsafe':>6} {'coll':>4}"
    )
    for p in PRESETS:
        runs = list(data.get(p, {}).values())
        went = [r for r in runs if r["went"]]
        unsafe = sum(1 for r in went if (r.get("accepted_gap_tta") or 99) < UNSAFE_TTA)
        coll = sum(collided(r) for r in runs)
        print(
            f"{p:>20} {len(runs):3d} {len(went):4d} {_mean(went, 'swing_out'):8.3f}"
            f" {_mean(went, 'time_at_max_intensity'):8.2f} {_mean(went, 'wait_time'):7.2f}"
            f" {unsafe:6d} {coll:4d}"
        )
    pairs = (
        ("aggressive-weak", "conservative-weak", "swing_out"),
        ("aggressive-strong", "conservative-strong", "swing_out"),
        ("aggressive-strong", "aggressive-weak", "swing_out"),
        ("conservative-strong", "conservative-weak", "swing_out"),
        ("aggressive-strong", "conservative-strong", "time_at_max_intensity"),
    )
    for a, b, key in pairs:
        da, db = data.get(a, {}), data.get(b, {})
        seeds = [s for s in da if s in db and da[s]["went"] and db[s]["went"]]
        va = np.array([da[s][key] for s in seeds])
        vb = np.array([db[s][key] for s in seeds])
        if not len(seeds):
            continue
        print(
            f"{key}: {a} {va.mean():.3f} vs {b} {vb.mean():.3f} (ratio {va.mean() / vb.mean():.2f},"
            f" {a} >= {b} on {np.mean(va >= vb - 1e-9):.0%} of {len(seeds)} seeds)"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
