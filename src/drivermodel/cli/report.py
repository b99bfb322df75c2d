"""``drivermodel report DIR [--out OUT] [--threshold NAME=VALUE ...] [--views]``: the safety
report of a batch (tables, figures, one self-contained report.html) and a per-group summary on
stdout; with ``--views`` each run's animated viewer too, linked from the report.

Thresholds default to the batch file's ``[report.thresholds]`` (see
``drivermodel.metrics.thresholds``); ``--threshold`` overrides them, e.g.
``--threshold pet_conflict=2.0`` for SUMO's SSM PET threshold.

The report folder (``--out``, default ``DIR/report``) is replaced as a whole, so it must be new,
empty, or a report folder this command wrote (marked by its ``.drivermodel-report`` file) that
holds nothing else: any other existing ``--out`` (a folder of your own files, a report folder
you added a file to, one written before the marker) is refused (exit 2) and left untouched.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("report", help="report on a batch's results", description=__doc__)
    p.add_argument("dir", type=Path, help="a batch output folder (with summary.parquet)")
    p.add_argument(
        "--out",
        type=Path,
        default=None,
        help="report folder (default: DIR/report): new, empty, or a report folder this "
        "command wrote (with its .drivermodel-report marker and nothing else); anything else "
        "is refused, never replaced",
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the bootstraps (default 0)")
    p.add_argument(
        "--threshold",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="override a threshold (repeatable), e.g. pet_conflict=2.0",
    )
    p.add_argument(
        "--views",
        action="store_true",
        help="also write each run's animated viewer (OUT/views/<run_id>.html), linked per run",
    )
    p.add_argument(
        "--rebuild",
        action="store_true",
        help="first rebuild DIR/summary.parquet (and .csv) from DIR/plan.json and the run "
        "folders (e.g. after a damaged summary)",
    )
    p.set_defaults(func=main)


def _cell(rate: float, lo: float, hi: float) -> str:
    if not math.isfinite(rate):
        return "-"
    if not math.isfinite(lo):
        return f"{rate:.2f} (too few)"
    return f"{rate:.2f} [{lo:.2f},{hi:.2f}]"


def summary_lines(report) -> list[str]:
    """The per-group table printed at the end: runs, the runs that lost control (counted
    apart, not in the rates), serious conflict and collision rates (Wilson 95 %), the
    critical gap (ML, Troutbeck 1992; Raff) and the mean wait."""
    s = report.summary
    cols = [c for c in ("phenotype", "coupling") if c in s.columns]
    head = (
        f"{'group':<26} {'runs':>4} {'lost':>4}  {'serious conflict':<19} {'collision':<19} "
        f"{'crit. gap ML/Raff [s]':<21} {'wait [s]':>8}"
    )
    lines = [head]
    rates = report.rates
    for i, r in s.iterrows():
        name = " / ".join(str(r[c]) for c in cols) or "all"
        rr = rates.iloc[i]
        serious = _cell(
            rr.get("serious_conflict_rate", math.nan),
            rr.get("serious_conflict_ci_low", math.nan),
            rr.get("serious_conflict_ci_high", math.nan),
        )
        coll = _cell(
            rr.get("collision_rate", math.nan),
            rr.get("collision_ci_low", math.nan),
            rr.get("collision_ci_high", math.nan),
        )
        ml, raff = r["critical_gap_ml"], r["critical_gap_raff"]
        gap = f"{ml:.1f}" if math.isfinite(ml) else "-"
        gap += f" / {raff:.1f}" if math.isfinite(raff) else " / -"
        wait = f"{r['wait_mean']:.1f}" if math.isfinite(r["wait_mean"]) else "-"
        lines.append(
            f"{name:<26} {int(r['runs']):>4} {int(r.get('control_lost', 0)):>4}  "
            f"{serious:<19} {coll:<19} {gap:<21} {wait:>8}"
        )
    from drivermodel.report.page import LOST_DEFINITION

    lines.append(f"lost: runs that lost control ({LOST_DEFINITION}), left out of the rates")
    return lines


def main(args: argparse.Namespace) -> int:
    from drivermodel.metrics.thresholds import parse_cli_thresholds
    from drivermodel.report.build import build, resolve_thresholds

    if args.rebuild:
        from drivermodel.batch.store import rebuild_summary

        if not args.dir.is_dir():
            from drivermodel.errors import InputError

            raise InputError(
                None, "DIR", str(args.dir), "a batch folder written by drivermodel batch"
            )
        table = rebuild_summary(args.dir)
        print(f"rebuilt {args.dir / 'summary.parquet'} from {len(table)} planned runs")
    thresholds = resolve_thresholds(args.dir, parse_cli_thresholds(args.threshold))
    report = build(args.dir, args.out, seed=args.seed, thresholds=thresholds, views=args.views)
    print("\n".join(summary_lines(report)))
    if report.damaged:
        import sys

        first = next(iter(sorted(report.damaged.items())))
        print(
            f"drivermodel: warning: {len(report.damaged)} finished run folder(s) missing or "
            f"damaged (e.g. {first[1]}), listed in the report: delete them and rerun the "
            "batch to redo them",
            file=sys.stderr,
        )
    print(f"report: {report.html}")
    return 0
