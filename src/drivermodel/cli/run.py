"""``drivermodel run SCENARIO [--out DIR] [--seed N]``: one run, a short summary for a person."""

from __future__ import annotations

import argparse
from pathlib import Path

DEFAULT_SCENARIO = Path("scenarios/allway_stop.toml")


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help="run one scenario", description=__doc__)
    p.add_argument(
        "scenario",
        nargs="?",
        type=Path,
        default=DEFAULT_SCENARIO,
        help=f"scenario TOML file (default: {DEFAULT_SCENARIO})",
    )
    p.add_argument("--out", type=Path, default=Path("runs"), help="output folder (default: runs/)")
    p.add_argument("--seed", type=int, default=None, help="override the scenario's seed")
    p.set_defaults(func=main)


def _fmt(v: object, unit: str = "", digits: int = 2) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{digits}f}{unit}"
    return f"{v}{unit}"


def main(args: argparse.Namespace) -> int:
    from drivermodel.scenario import load_scenario
    from drivermodel.sim import run_scenario

    overrides = {"run.seed": args.seed} if args.seed is not None else None
    scenario = load_scenario(args.scenario, overrides)
    from drivermodel.io import writable_folder

    writable_folder(args.out)  # a one-line error for an odd --out, before the run
    result = run_scenario(scenario, args.out)
    s = result.summary
    print(f"run {s['run_id']}: {result.status} ({result.message})")
    if result.status != "failed":
        print(
            f"  driver {s.get('driver')} ({s.get('phenotype', '-')}, coupling "
            f"{s.get('coupling', '-')}), seed {s['seed']}, network {s.get('network')}"
        )
        print(
            f"  went: {s.get('went')}  wait {_fmt(s.get('wait_time'), ' s')}  decision "
            f"{_fmt(s.get('decision_time'), ' s')}  accepted gap "
            f"{_fmt(s.get('accepted_gap_tta'), ' s')} / "
            f"{_fmt(s.get('accepted_gap_distance'), ' m', 1)}"
        )
        print(
            f"  collision: {s.get('collision_sumo')}  exit edge reached: "
            f"{s.get('ego_on_exit_edge')}  max |lateral offset| "
            f"{_fmt(s.get('max_abs_lateral_offset'), ' m')}"
        )
        print(
            f"  simulated {_fmt(s.get('sim_time_s'), ' s', 1)} in "
            f"{_fmt(s.get('wall_time_s'), ' s')} wall"
        )
    print(f"  results: {result.run_dir}")
    return 1 if result.status == "failed" else 0
