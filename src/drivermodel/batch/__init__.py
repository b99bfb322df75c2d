"""Scenario batches: batch files (grids or lists of runs), Dask execution, the result store.

``load_batch(path) -> Batch`` validates and expands a batch file (:mod:`.spec`);
``run_batch(batch, out, ...)`` runs what is not finished yet on a Dask cluster and writes the
summary table (:mod:`.execute`); :mod:`.store` knows the folder layout.
"""

from drivermodel.batch.execute import BatchResult, default_workers, execute_run, run_batch
from drivermodel.batch.spec import Batch, RunSpec, load_batch
from drivermodel.batch.store import FINISHED, run_status, summary_table
from drivermodel.sim.run_folder import write_failed_run

__all__ = [
    "FINISHED",
    "Batch",
    "BatchResult",
    "RunSpec",
    "default_workers",
    "execute_run",
    "load_batch",
    "run_batch",
    "run_status",
    "summary_table",
    "write_failed_run",
]
