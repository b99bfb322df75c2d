"""``drivermodel run SCENARIO [--out DIR] [--seed N]``: one run, a short summary for a person."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

#: the default scenario, relative to the working directory (a clone of the repository); from
#: anywhere else the same scenario shipped in the package (``drivermodel/demo/``) is run
DEFAULT_SCENARIO = Path("scenarios/allway_stop.toml")


def default_scenario() -> Path:
    """``scenarios/allway_stop.toml`` if it is here, else the package's copy of it."""
    if DEFAULT_SCENARIO.is_file():
        return DEFAULT_SCENARIO
    from drivermodel.cli.warmup import packaged_demo

    return packaged_demo()


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help="run one scenario", description=__doc__)
    p.add_argument(
        "scenario",
        nargs="?",
        type=Path,
        default=None,
        help=f"scenario TOML file (default: {DEFAULT_SCENARIO} if it exists in the working "
        "directory, else the same demo scenario shipped with the package)",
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


def _gap_text(s: dict) -> str:
    """The accepted gap; a go with no conflicting road user in sight has no gap (TTA inf)."""
    tta = s.get("accepted_gap_tta")
    if s.get("went") and isinstance(tta, float) and math.isinf(tta):
        return "accepted gap: none, no conflicting road user when it went"
    return f"accepted gap {_fmt(tta, ' s')} / {_fmt(s.get('accepted_gap_distance'), ' m', 1)}"


def main(args: argparse.Namespace) -> int:
    from drivermodel.scenario import load_scenario

    overrides = {"run.seed": args.seed} if args.seed is not None else None
    path = args.scenario
    if path is None:
        path = default_scenario()
        print(f"scenario: {path} (the default)")
    scenario = load_scenario(path, overrides)
    from drivermodel.io import writable_folder

    writable_folder(args.out)  # a one-line error for an odd --out, before the run
    from drivermodel.sim import run_scenario  # the simulator's imports: after the checks

    result = run_scenario(scenario, args.out)
    s = result.summary
    from drivermodel.metrics.outcome import collision_text, control_lost_text, shown_status

    lost = control_lost_text(s)
    print(f"run {s['run_id']}: {shown_status(s)} ({result.message}{'; ' + lost if lost else ''})")
    if result.status != "failed":
        print(
            f"  driver {s.get('driver')} ({s.get('phenotype', '-')}, coupling "
            f"{s.get('coupling', '-')}), seed {s['seed']}, network {s.get('network')}"
        )
        print(
            f"  went: {s.get('went')}  wait {_fmt(s.get('wait_time'), ' s')}  decision "
            f"{_fmt(s.get('decision_time'), ' s')}  {_gap_text(s)}"
        )
        print(
            f"  collision: {collision_text(s)}  exit edge reached: "
            f"{s.get('ego_on_exit_edge')}  max |lateral offset| "
            f"{_fmt(s.get('max_abs_lateral_offset'), ' m')}"
        )
        print(
            f"  simulated {_fmt(s.get('sim_time_s'), ' s', 1)} in "
            f"{_fmt(s.get('wall_time_s'), ' s')} wall"
        )
    print(f"  results: {result.run_dir}")
    return 1 if result.status == "failed" else 0
