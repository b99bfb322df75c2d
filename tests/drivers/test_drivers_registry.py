"""Every registered driver, in a real SUMO run: its declared trace columns are written, the
same scenario and seed give the same run, and a bad parameter is refused at load with the
path the user writes (``driver.params.X``) and the scenario file named."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from _support import REPO
from drivermodel.drivers import driver_names
from drivermodel.errors import InputError
from drivermodel.scenario import load_scenario
from drivermodel.sim import run_scenario
from drivermodel.sim.build import build_run

GAP = REPO / "scenarios" / "gap_acceptance.toml"  # one oncoming car: a short, real decision
WALL_FIELDS = {"wall_time_s", "loop_wall_time_s", "timers_s"}  # [s] wall clock: may differ


def _scenario(name: str, **overrides):
    base = {"driver.name": name, "driver.params": {}, "output.ssm": False, "run.seed": 3}
    return load_scenario(GAP, {**base, **overrides})


def test_the_registry_holds_the_shipped_drivers() -> None:
    assert set(driver_names()) >= {"baseline", "coupled"}


#: per driver, overrides under which every declared column has something to record: the
#: coupled driver's QP-fallback spell columns need a spell (a weakened arm)
EXERCISE = {"coupled": {"driver.params": {"body": {"strength_scale": 0.05}}}}


@pytest.mark.parametrize("name", driver_names())
def test_every_declared_trace_column_is_written(name: str, tmp_path: Path) -> None:
    scenario = _scenario(name, **EXERCISE.get(name, {}))
    parts = build_run(scenario, tmp_path / "sumo")
    with parts.traffic:
        driver = parts.make_driver()
        declared = tuple(driver.trace_columns)
        assert set(driver.trace()) == set(declared)  # trace() gives exactly what it declares
    r = run_scenario(scenario, tmp_path / "runs")
    assert r.status != "failed", r.message
    ts = pd.read_parquet(r.run_dir / "timeseries.parquet")
    missing = [c for c in declared if c not in ts.columns]
    assert not missing
    empty = [c for c in declared if ts[c].isna().all()]
    assert not empty, f"declared columns never filled: {empty}"


@pytest.mark.parametrize("name", driver_names())
def test_same_scenario_and_seed_give_the_same_run(name: str, tmp_path: Path) -> None:
    runs = [run_scenario(_scenario(name), tmp_path / d) for d in ("a", "b")]
    assert all(r.status != "failed" for r in runs), [r.message for r in runs]
    a, b = (pd.read_parquet(r.run_dir / "timeseries.parquet") for r in runs)
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    sa, sb = ({k: v for k, v in r.summary.items() if k not in WALL_FIELDS} for r in runs)
    assert sa.keys() == sb.keys()
    for k in sa:
        va, vb = sa[k], sb[k]
        if isinstance(va, float) and np.isnan(va):
            assert isinstance(vb, float) and np.isnan(vb), k
        else:
            assert va == vb, k


@pytest.mark.parametrize("name", driver_names())
def test_a_bad_parameter_is_refused_with_the_users_path(name: str) -> None:
    with pytest.raises(InputError) as err:
        _scenario(name, **{"driver.params": {"no_such_field": 1.0}})
    assert err.value.field == "driver.params.no_such_field"
    assert err.value.file.endswith("gap_acceptance.toml")
    assert "accepted" in err.value.accepted  # the accepted names are listed
