"""Safety and behaviour metrics of a run, from its traces and 2-D footprints.

``compute_run_metrics`` (pure, called by ``sim`` at the end of every run) gives the decision
metrics (:mod:`.decision`), the conflict metrics PET/TTC/DRAC/collision/hard braking
(:mod:`.conflict`), the conflict events of paths that meet (:mod:`.encounters`; with the
events themselves from ``run_metrics_and_conflicts``) and the manoeuvre metrics
(:mod:`.manoeuvre`); ``ssm_crosscheck`` compares
our PET and TTC with SUMO's SSM device output of the same run (:mod:`.ssm`).
"""

from drivermodel.metrics.params import MetricParams
from drivermodel.metrics.road import road_geometry
from drivermodel.metrics.run_metrics import (
    compute_run_metrics,
    conflict_table,
    foe_conflicts,
    metrics_from_run_dir,
    run_metrics_and_conflicts,
)
from drivermodel.metrics.ssm import read_ssm, ssm_crosscheck

__all__ = [
    "MetricParams",
    "compute_run_metrics",
    "conflict_table",
    "foe_conflicts",
    "metrics_from_run_dir",
    "read_ssm",
    "road_geometry",
    "run_metrics_and_conflicts",
    "ssm_crosscheck",
]
