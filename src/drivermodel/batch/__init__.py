"""Scenario batches: batch files (grids or lists of runs), Dask execution, the result store.

``load_batch(path) -> Batch`` validates and expands a batch file (:mod:`.spec`);
``run_batch(batch, out, ...)`` runs what is not finished yet on a Dask cluster and writes the
summary table (:mod:`.execute`); :mod:`.store` knows the folder layout.

The names below are imported when first used (PEP 562), so that checking a batch file does
not wait for Dask's and the simulator's imports: a bad file is refused in about a second.
"""

from __future__ import annotations

import importlib
from typing import Any

#: name -> the module that defines it
_WHERE = {
    "BatchResult": "drivermodel.batch.execute",
    "default_workers": "drivermodel.batch.execute",
    "execute_run": "drivermodel.batch.execute",
    "run_batch": "drivermodel.batch.execute",
    "Batch": "drivermodel.batch.spec",
    "RunSpec": "drivermodel.batch.spec",
    "load_batch": "drivermodel.batch.spec",
    "FINISHED": "drivermodel.batch.store",
    "run_status": "drivermodel.batch.store",
    "summary_table": "drivermodel.batch.store",
    "write_failed_run": "drivermodel.sim.run_folder",
}

__all__ = sorted(_WHERE)


def __getattr__(name: str) -> Any:
    if name not in _WHERE:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(_WHERE[name]), name)
    globals()[name] = value  # once: later look-ups are plain attributes
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_WHERE))
