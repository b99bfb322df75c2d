"""drivermodel warm-up: compile the muscle kernels once, so that no run or batch waits for it.

The per-step kernels of the body and the vehicle (and the decision model's Fokker-Planck
solver of drivermodel fit) are compiled by numba on their first use and cached on disk
(NUMBA_CACHE_DIR, by default ~/.cache/drivermodel/numba/<hash of the package's source>); a
compile takes 30-60 s, a cache load about a second. This command runs one coupled left turn of
the demo scenario shipped with the package (the coupled driver, both arms, in SUMO traffic)
into a temporary folder and deletes it, compiles the writable-array variant of each kernel
that the run called with a read-only array (the QP's fallback path), and solves one
gap-acceptance prediction. The run also builds the muscle-path table (``body/paths.py``) and
keeps it beside the compiled kernels. Run it once after installing or updating; afterwards it
takes a few seconds.
"""

from __future__ import annotations

import argparse
import sys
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


def compile_writable_variants() -> int:
    """Compile, for each of the package's kernels, the variant of each compiled signature with
    every read-only array argument writable; the number compiled.

    numba compiles one version per argument types, and an array's read-only flag is part of
    them: the QP passes piqp's read-only solution to a kernel that its fallback path calls with
    a writable array, so a run that needs the fallback would compile again.
    """
    from numba.core import types
    from numba.core.registry import CPUDispatcher

    n = 0
    for name, module in list(sys.modules.items()):
        if not name.startswith("drivermodel"):
            continue
        for kernel in list(vars(module).values()):
            if not isinstance(kernel, CPUDispatcher):
                continue
            for sig in list(kernel.signatures):
                writable = tuple(
                    a.copy(readonly=False) if isinstance(a, types.Array) and not a.mutable else a
                    for a in sig
                )
                if writable != tuple(sig) and writable not in kernel.signatures:
                    kernel.compile(writable)
                    n += 1
    return n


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
    if result.status == "failed":
        print(f"warm-up: the warm-up run failed: {result.message}")
        return 1
    compile_writable_variants()
    from drivermodel.cognition import predict_gap_acceptance

    predict_gap_acceptance("neutral", 5.0, 120.0)  # the Fokker-Planck kernel (drivermodel fit)
    wall = time.perf_counter() - t0
    what = "compiled and cached" if _jit.compiled_here() else "already cached"
    print(f"warm-up: the muscle kernels are {what} in {cache} ({wall:.1f} s)")
    return 0
