"""``drivermodel batch BATCH.toml [--workers N] [--scheduler ADDR] [--out DIR]``: run a grid.

Finished runs in ``--out`` are skipped, so rerunning an interrupted batch runs only the rest;
``--retry-failed`` also reruns the failed ones. Exit code 1 if any run of the batch failed.
A folder holds one batch: a batch file whose runs differ from those of the batch already in
``--out`` is refused (exit 2) before anything is written; give another ``--out``.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("batch", help="run a batch of scenarios on Dask", description=__doc__)
    p.add_argument("batch", type=Path, help="batch TOML file (e.g. scenarios/batches/demo.toml)")
    p.add_argument(
        "--workers", type=int, default=None, help="local worker processes (default: cores)"
    )
    p.add_argument(
        "--scheduler", default=None, help="address of an existing Dask scheduler (tcp://host:port)"
    )
    p.add_argument(
        "--out",
        type=Path,
        default=None,
        help="output folder (default: results/<batch name>); one batch per folder: the same batch "
        "file resumes it, another is refused",
    )
    p.add_argument("--retry-failed", action="store_true", help="rerun runs recorded as failed")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument(
        "--allow-large",
        action="store_true",
        help="accept more than 10000 runs (up to 1000000; see drivermodel.batch.spec.MAX_RUNS)",
    )
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    from drivermodel.batch.spec import load_batch
    from drivermodel.errors import InputError

    if args.workers is not None and args.workers < 1:
        raise InputError(None, "--workers", args.workers, "an integer >= 1")
    batch = load_batch(args.batch, allow_large=args.allow_large)
    from drivermodel.batch.execute import run_batch  # Dask and the simulator: after the checks

    out = args.out if args.out is not None else Path("results") / batch.name
    res = run_batch(
        batch,
        out,
        workers=args.workers,
        scheduler=args.scheduler,
        retry_failed=args.retry_failed,
        progress=not args.no_progress,
    )
    print(
        f"batch {batch.name}: {res.n_runs} runs, {len(res.executed)} run now, "
        f"{len(res.skipped)} skipped (finished before), {len(res.failed)} failed, "
        f"{res.wall_time_s:.1f} s"
    )
    print(f"  summary: {res.summary_path} (and .csv)")
    return 1 if res.failed else 0
