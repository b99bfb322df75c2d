"""The one time loop, its clocks, the recorder of traces, and a run of a scenario.

``run_scenario`` and ``RunResult`` are imported when first used (PEP 562): the batch store and
the report use :mod:`.run_folder` (the run folder's names and fields) without importing the
simulator.
"""

from __future__ import annotations

import importlib
from typing import Any

__all__ = ["RunResult", "run_scenario"]


def __getattr__(name: str) -> Any:
    if name not in __all__:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module("drivermodel.sim.run"), name)
    globals()[name] = value  # once: later look-ups are plain attributes
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
