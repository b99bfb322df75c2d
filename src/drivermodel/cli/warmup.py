"""drivermodel warm-up: compile the muscle kernels once, so that no run or batch waits for it.

The body's per-step kernels are compiled by numba on their first use and cached on disk
(NUMBA_CACHE_DIR, by default ~/.cache/drivermodel/numba/<hash of the package's source>); a
compile takes ~30 s, a cache load ~1 s. This command runs one coupled left turn of the demo
scenario shipped with the package (the coupled driver, both arms, in SUMO traffic) into a
temporary folder, which compiles and caches every kernel a run or batch uses, then deletes it.
Run it once after installing or updating; afterwards it takes a few seconds.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from importlib import resources
from pathlib import Path

#: the scenario the warm-up runs: the packaged demo with the coupled driver
WARMUP_OVERRIDES = {"driver": {"name": "coupled", "params": {"preset": "neutral-weak"}}}


def packaged_demo() -> Path:
    """The demo scenario shipped inside the package (a copy of ``scenarios/allway_stop.toml``,
    with its network), usable from any working directory."""
    return Path(str(resources.files("drivermodel") / "demo" / "allway_stop.toml"))


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "warm-up",
        help="compile and cache the muscle kernels (once after installing)",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    import os

    from drivermodel import _jit
    from drivermodel.scenario import load_scenario
    from drivermodel.sim import run_scenario

    if not _jit.HAVE_NUMBA:
        print("warm-up: numba is not available (or DRIVERMODEL_NO_NUMBA=1): nothing to compile")
        return 0
    cache = os.environ.get("NUMBA_CACHE_DIR", "")
    t0 = time.perf_counter()
    scenario = load_scenario(packaged_demo(), WARMUP_OVERRIDES)
    with tempfile.TemporaryDirectory(prefix="drivermodel_warmup_") as tmp:
        result = run_scenario(scenario, tmp)
    wall = time.perf_counter() - t0
    if result.status == "failed":
        print(f"warm-up: the warm-up run failed: {result.message}")
        return 1
    what = "compiled and cached" if _jit.compiled_here() else "already cached"
    print(f"warm-up: the muscle kernels are {what} in {cache} ({wall:.1f} s)")
    return 0
