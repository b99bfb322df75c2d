"""Batches on a real Dask LocalCluster with the real ``run_scenario`` (libsumo in each worker).

The injected run functions below wrap the real one, only to make one chosen run raise or kill
its worker: that isolates the batch's failure handling, the runs themselves are real.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import cloudpickle
import pandas as pd
import pytest

from _support import REPO, cli_env
from drivermodel.batch import load_batch, run_batch

# the workers cannot import this test module by name: ship its functions by value; and the
# spawned workers start from this process's sys.path, so put the repository root on it too,
# where pickles that still name the module ("tests.batch....") can find it
cloudpickle.register_pickle_by_value(sys.modules[__name__])
if str(REPO) not in sys.path:
    sys.path.append(str(REPO))

#: columns that legitimately differ between two executions of the same runs
VOLATILE = ("wall_time_s", "loop_wall_time_s", "timers_s", "pid")


def small_batch(tmp_path: Path, seeds: list[int], name: str = "b") -> Path:
    """A batch of short runs: 2 phenotype stand-ins x seeds on the all-way stop."""
    base = (REPO / "scenarios" / "allway_stop.toml").as_posix()
    path = tmp_path / f"{name}.toml"
    path.write_text(
        f"""
[batch]
name = "{name}"
scenario = "{base}"
seeds = {seeds}
[set]
"run.duration" = 20.0
"run.after_exit" = 0.5
[levels.phenotype]
conservative = {{ "driver.params.critical_gap" = 8.0 }}
aggressive = {{ "driver.params.critical_gap" = 4.5 }}
"""
    )
    return path


def stable(df: pd.DataFrame) -> pd.DataFrame:
    keep = [c for c in df.columns if not any(c.startswith(v) for v in VOLATILE)]
    return df[keep].sort_values("run_id").reset_index(drop=True)


def raise_on_seed_2(scenario, runs_dir):
    if scenario.run.seed == 2:
        raise RuntimeError("injected failure")
    from drivermodel.sim import run_scenario

    return run_scenario(scenario, runs_dir)


def fail_unless_warm(scenario, runs_dir):
    """The real run, after checking that the worker was warmed up before its first task."""
    step, coupled = (
        sys.modules.get(f"drivermodel.{m}") for m in ("body.step", "drivers.fused_steps")
    )
    loaded = (
        step is not None
        and coupled is not None
        and step.body_step_delayed.overloads  # the body's step kernel (Body.step)
        and coupled.body_vehicle_steps.overloads  # the coupled driver's fused steps
    )
    if not loaded or "libsumo" not in sys.modules:
        raise RuntimeError("worker not warmed up before its first task")
    from drivermodel.sim import run_scenario

    return run_scenario(scenario, runs_dir)


def die_on_seed_2(scenario, runs_dir):
    if scenario.run.seed == 2:  # mid-run, its temporary run folder half written
        (Path(runs_dir) / f".{scenario.run_id()}.tmp-{os.getpid()}").mkdir(exist_ok=True)
        os._exit(13)  # the worker process dies mid-task, as on an out-of-memory kill
    from drivermodel.sim import run_scenario

    return run_scenario(scenario, runs_dir)


def fail_unless_tls(scenario, runs_dir):
    """The real run, after checking that the worker reached its scheduler over TLS."""
    from distributed import get_worker

    address = get_worker().scheduler.address
    if not address.startswith("tls://"):
        raise RuntimeError(f"the local cluster listens without TLS: {address}")
    from drivermodel.sim import run_scenario

    return run_scenario(scenario, runs_dir)


@pytest.fixture(scope="module")
def reference(tmp_path_factory: pytest.TempPathFactory):
    """An uninterrupted batch of 8 runs on 2 workers, the reference for the other tests."""
    tmp = tmp_path_factory.mktemp("ref")
    batch = load_batch(small_batch(tmp, [1, 2, 3, 4]))
    res = run_batch(batch, tmp / "out", workers=2, progress=False)
    return batch, res, pd.read_parquet(res.summary_path)


def test_batch_of_8_on_local_cluster_with_2_workers(reference):
    batch, res, table = reference
    assert res.n_runs == 8 and len(res.executed) == 8 and not res.skipped
    assert not res.failed, table[["run_id", "status", "message"]]
    assert sorted(table["run_id"]) == sorted(r.run_id for r in batch.runs)
    assert set(table["status"]) <= {"ok", "collision"}
    # the batch label and the run's own summary are both in the table
    assert set(table["phenotype"]) == {"conservative", "aggressive"}
    assert (table["driver"] == "baseline").all()
    for run_dir in table["run_dir"]:
        d = res.out / run_dir
        assert (d / "timeseries.parquet").is_file() and (d / "summary.json").is_file()
    assert (res.out / "summary.csv").is_file()
    # no temporary folders left behind
    assert not [p for p in (res.out / "runs").iterdir() if p.name.startswith(".")]


def test_rerun_skips_finished_runs(reference, tmp_path):
    batch, res, table = reference
    again = run_batch(batch, res.out, workers=2, progress=False)
    assert again.executed == () and len(again.skipped) == 8
    assert stable(pd.read_parquet(again.summary_path)).equals(stable(table))


def test_results_do_not_depend_on_worker_count(reference, tmp_path):
    batch, _, table = reference
    one = run_batch(batch, tmp_path / "one", workers=1, progress=False)
    assert (
        stable(pd.read_parquet(one.summary_path))
        .drop(columns="run_dir")
        .equals(stable(table).drop(columns="run_dir"))
    )
    # the traces too, for one run
    rid = batch.runs[0].run_id
    a = pd.read_parquet(one.out / "runs" / rid / "timeseries.parquet")
    b = pd.read_parquet(reference[1].out / "runs" / rid / "timeseries.parquet")
    pd.testing.assert_frame_equal(a, b)


def test_workers_are_warmed_up_before_their_first_run(tmp_path):
    # the imports and numba's kernels load at the cluster's start, not in a worker's first run
    batch = load_batch(small_batch(tmp_path, [1]))
    res = run_batch(batch, tmp_path / "out", workers=2, progress=False, run_fn=fail_unless_warm)
    table = pd.read_parquet(res.summary_path)
    assert not res.failed, table["message"].tolist()
    assert set(table["status"]) <= {"ok", "collision"}


def test_the_local_cluster_listens_only_with_tls(tmp_path):
    # temporary certificates: no other process on the machine can join it or submit to it
    batch = load_batch(small_batch(tmp_path, [1]))
    res = run_batch(batch, tmp_path / "out", workers=1, progress=False, run_fn=fail_unless_tls)
    table = pd.read_parquet(res.summary_path)
    assert not res.failed, table["message"].tolist()


def test_raising_run_is_recorded_failed_and_the_others_finish(tmp_path):
    batch = load_batch(small_batch(tmp_path, [1, 2]))
    res = run_batch(batch, tmp_path / "out", workers=2, progress=False, run_fn=raise_on_seed_2)
    table = pd.read_parquet(res.summary_path).set_index("run_id")
    bad = [r.run_id for r in batch.runs if r.scenario.run.seed == 2]
    assert sorted(res.failed) == sorted(bad)
    for rid in bad:
        assert table.loc[rid, "status"] == "failed"
        assert "injected failure" in table.loc[rid, "message"]
        assert "RuntimeError" in (res.out / "runs" / rid / "error.txt").read_text()
    assert set(table.drop(index=bad)["status"]) <= {"ok", "collision"}
    # failed runs are kept on a plain rerun and rerun with retry_failed
    again = run_batch(batch, res.out, workers=1, progress=False)
    assert again.executed == ()
    retried = run_batch(batch, res.out, workers=1, progress=False, retry_failed=True)
    assert sorted(retried.executed) == sorted(bad) and not retried.failed


@pytest.mark.slow
def test_killed_worker_run_is_requeued_then_marked_failed(tmp_path):
    batch = load_batch(small_batch(tmp_path, [1, 2]))
    res = run_batch(
        batch, tmp_path / "out", workers=2, progress=False, allowed_failures=1, run_fn=die_on_seed_2
    )
    table = pd.read_parquet(res.summary_path).set_index("run_id")
    bad = [r.run_id for r in batch.runs if r.scenario.run.seed == 2]
    assert sorted(res.failed) == sorted(bad)
    for rid in bad:
        assert "KilledWorker" in table.loc[rid, "message"]
    # the dead workers' temporary run folders are removed when the batch ends
    assert not [p.name for p in (res.out / "runs").iterdir() if ".tmp-" in p.name]
    assert set(table.drop(index=bad)["status"]) <= {"ok", "collision"}


def _finished(runs: Path) -> set[str]:
    if not runs.is_dir():
        return set()
    out = set()
    for p in runs.iterdir():
        if not p.name.startswith(".") and (p / "summary.json").is_file():
            out.add(p.name)
    return out


@pytest.mark.slow
def test_resume_after_kill_runs_only_the_rest_with_identical_results(reference, tmp_path):
    batch, _, table = reference
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "drivermodel.cli", "batch", str(batch.file), "--out", str(out)]
    proc = subprocess.Popen(
        [*cmd, "--workers", "2", "--no-progress"],
        env=cli_env(),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,  # its own process group: the kill takes its workers too
    )
    try:
        deadline = time.monotonic() + 300
        while len(_finished(out / "runs")) < 3 and time.monotonic() < deadline:
            assert proc.poll() is None, "the batch ended before it could be interrupted"
            time.sleep(0.05)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    before = _finished(out / "runs")
    assert 3 <= len(before) < 8
    resumed = subprocess.run(
        [*cmd, "--workers", "2", "--no-progress"],
        env=cli_env(),
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert resumed.returncode == 0, resumed.stderr
    assert f"{8 - len(before)} run now, {len(before)} skipped" in resumed.stdout
    plan = json.loads((out / "plan.json").read_text())
    assert len(plan) == 8
    new = stable(pd.read_parquet(out / "summary.parquet"))
    assert new.equals(stable(table))


def test_report_of_a_real_batch(reference, tmp_path):
    from drivermodel.cli import main as cli_main

    _, res, table = reference
    assert cli_main(["report", str(res.out), "--out", str(tmp_path / "report")]) == 0
    html = (tmp_path / "report" / "report.html").read_text()
    # the three distributions that have values, and the trajectory overlay
    assert html.count("data:image/png;base64,") >= 3
    assert (tmp_path / "report" / "fig_trajectories.png").is_file()
    rates = pd.read_csv(tmp_path / "report" / "rates.csv")
    assert set(rates["phenotype"]) == {"conservative", "aggressive"}
    assert rates["runs"].sum() == len(table)
    metrics = pd.read_csv(tmp_path / "report" / "metrics.csv")
    swing = metrics[metrics["metric"] == "swing_width"]
    assert (swing["n"] == 4).all() and swing["mean"].notna().all()
    # no interval from fewer than 5 runs (issue 11): the page says so instead
    assert swing["ci_low"].isna().all() and swing["ci_high"].isna().all()
    assert "n=4: too few runs" in html


def test_batch_on_an_existing_scheduler(tmp_path):
    from distributed import Client, LocalCluster

    batch = load_batch(small_batch(tmp_path, [1]))
    with LocalCluster(
        n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        res = run_batch(
            batch, tmp_path / "out", scheduler=cluster.scheduler_address, progress=False
        )
        assert len(res.executed) == 2 and not res.failed
        # the cluster belongs to the caller: it is still there after the batch
        with Client(cluster.scheduler_address) as client:
            assert len(client.scheduler_info()["workers"]) == 1
