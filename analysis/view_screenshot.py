"""A screenshot of a run's viewer, from the run folder, in headless Chromium.

    python analysis/view_screenshot.py RUN_DIR [--out PNG] [--t T] [--run SCENARIO]

Writes the run's viewer (``drivermodel view``) and photographs it at time ``T`` [s] (default:
the middle of the ``turning`` phase) with Debian's ``chromium`` driven by Playwright (the
``test`` extra). ``--run SCENARIO`` first runs that scenario into RUN_DIR's parent and uses
the new run folder. The figure of docs/outputs.md is
``python analysis/view_screenshot.py runs --run scenarios/coupled_allway.toml
--out analysis/figures/view_coupled_allway.png``.
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir", type=Path)
    ap.add_argument("--out", type=Path, default=Path("view.png"))
    ap.add_argument("--t", type=float, default=None, help="time shown [s]")
    ap.add_argument("--run", type=Path, default=None, help="run this scenario first")
    args = ap.parse_args()

    from playwright.sync_api import sync_playwright

    from drivermodel.view import write_view

    run_dir = args.run_dir
    if args.run is not None:
        from drivermodel.scenario import load_scenario
        from drivermodel.sim import run_scenario

        run_dir = run_scenario(load_scenario(args.run), run_dir).run_dir
    ts = pd.read_parquet(run_dir / "timeseries.parquet", columns=["t", "phase"])
    turning = ts.loc[ts["phase"] == "turning", "t"]
    t = args.t if args.t is not None else float(np.median(turning if len(turning) else ts["t"]))
    with tempfile.TemporaryDirectory() as tmp:
        html = write_view(run_dir, Path(tmp) / "view.html")
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=shutil.which("chromium"), args=ARGS)
            page = browser.new_page(viewport={"width": 1400, "height": 1000})
            page.goto(html.as_uri())
            page.evaluate(f"window.drivermodelViewer.seek(window.drivermodelViewer.frameAt({t}))")
            page.screenshot(path=str(args.out), clip={"x": 0, "y": 0, "width": 1400, "height": 800})
            browser.close()
    print(f"wrote {args.out} (t = {t:.2f} s)")


if __name__ == "__main__":
    main()
