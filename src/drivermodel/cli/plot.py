"""``drivermodel plot RUN_DIR [--out PNG]``: the ego's and foes' paths and the main time series."""

from __future__ import annotations

import argparse
from pathlib import Path


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("plot", help="plot one run folder to a PNG", description=__doc__)
    p.add_argument("run_dir", type=Path, help="a run folder written by `drivermodel run`")
    p.add_argument("--out", type=Path, default=None, help="PNG path (default: RUN_DIR/run.png)")
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    from drivermodel.metrics.outcome import control_lost_text, shown_status
    from drivermodel.plotting import check_figure_path, load_run, plot_run

    if args.out is not None:
        check_figure_path(args.out)
    summary = load_run(args.run_dir)[0]
    out = plot_run(args.run_dir, args.out)
    lost = control_lost_text(summary)
    print(f"wrote {out}: {shown_status(summary)}{' (' + lost + ')' if lost else ''}")
    return 0
