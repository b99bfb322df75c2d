"""The result store without a cluster: failure records, idempotent tasks, the summary table."""

from __future__ import annotations

import json
import os
from pathlib import Path
from types import SimpleNamespace

import pandas as pd

from _support import REPO
from drivermodel.batch import FINISHED, execute_run, run_status, summary_table, write_failed_run
from drivermodel.batch.store import clean_stale
from drivermodel.scenario import load_scenario


def scenario(seed: int = 1):
    return load_scenario(REPO / "scenarios" / "allway_stop.toml", {"run.seed": seed})


def boom(scenario, runs_dir):
    raise ValueError("bad things\nsecond line")


def test_a_raising_run_becomes_a_complete_failed_folder(tmp_path):
    s = scenario()
    out = execute_run(s, str(tmp_path), run_fn=boom)
    assert out["status"] == "failed" and out["message"].startswith("ValueError: bad things")
    d = tmp_path / s.run_id()
    summary = json.loads((d / "summary.json").read_text())
    assert summary["status"] == "failed" and summary["message"] == "ValueError: bad things"
    assert summary["seed"] == 1 and summary["run_id"] == s.run_id()
    assert "Traceback" in (d / "error.txt").read_text()
    assert load_scenario(d / "scenario.toml").run_id() == s.run_id()  # resolved and reloadable
    assert [p.name for p in tmp_path.iterdir()] == [s.run_id()]  # no temporary folder left


def test_finished_runs_are_not_run_again(tmp_path):
    s = scenario()
    calls = []

    def ok(scenario, runs_dir):
        calls.append(scenario.run_id())
        d = Path(runs_dir) / scenario.run_id()
        d.mkdir(exist_ok=True)
        (d / "summary.json").write_text(json.dumps({"status": "ok"}))
        return SimpleNamespace(status="ok", message="fine")

    assert execute_run(s, str(tmp_path), run_fn=ok)["status"] == "ok"
    again = execute_run(s, str(tmp_path), run_fn=ok)
    assert again["message"] == "already finished" and calls == [s.run_id()]
    assert run_status(tmp_path, s.run_id()) in FINISHED
    # a failed record is replaced atomically by a rerun (retry)
    write_failed_run(tmp_path, s, "x")
    assert run_status(tmp_path, s.run_id()) == "failed"
    execute_run(s, str(tmp_path), run_fn=ok)
    assert run_status(tmp_path, s.run_id()) == "ok" and len(calls) == 2


def test_stale_temporaries_are_removed(tmp_path):
    import subprocess
    import sys

    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()  # its pid is a process that has ended
    live = os.getppid()  # the process that started pytest: alive
    (tmp_path / f".abc.tmp-{dead.pid}").mkdir()
    (tmp_path / f".abd.tmp-{dead.pid}-0a1b2c3d").mkdir()  # write_failed_run's form
    (tmp_path / f".abe.tmp-{live}").mkdir()  # another process's run in flight: kept
    (tmp_path / ".abf.tmp-x").mkdir()  # not ours to judge: kept
    (tmp_path / ".abc.old-9").mkdir()
    (tmp_path / "abc").mkdir()
    removed = sorted(clean_stale(tmp_path))
    assert removed == [".abc.old-9", f".abc.tmp-{dead.pid}", f".abd.tmp-{dead.pid}-0a1b2c3d"]
    left = sorted(p.name for p in tmp_path.iterdir())
    assert left == [f".abe.tmp-{live}", ".abf.tmp-x", "abc"]


def test_summary_table_types_labels_and_missing_runs(tmp_path):
    runs = tmp_path / "runs"
    for rid, summary in {
        "a": {"status": "ok", "min_ttc": None, "went": True, "timers_s": {"loop": 1.0}},
        "b": {"status": "ok", "min_ttc": 2.5, "went": False, "phenotype": "baseline"},
    }.items():
        (runs / rid).mkdir(parents=True)
        (runs / rid / "summary.json").write_text(json.dumps({"run_id": rid, **summary}))
    plan = [
        {"run_id": "a", "labels": {"phenotype": "aggressive"}},
        {"run_id": "b", "labels": {"phenotype": "conservative"}},
        {"run_id": "c", "labels": {"phenotype": "conservative"}},
    ]
    df = summary_table(tmp_path, plan)
    assert list(df["status"]) == ["ok", "ok", "missing"]
    assert list(df["phenotype"]) == ["aggressive", "conservative", "conservative"]
    assert df["min_ttc"].dtype == float and pd.isna(df.loc[0, "min_ttc"])
    assert df.loc[0, "timers_s.loop"] == 1.0
    df.to_parquet(tmp_path / "t.parquet")  # mixed None/number columns round-trip
    assert pd.read_parquet(tmp_path / "t.parquet")["min_ttc"].iloc[1] == 2.5
    # a run whose summary has no metrics: they come from metrics.json beside it, and fill in
    # the summary's nulls (JSON has no inf: "no TTC ever" is null in a summary, inf in ours)
    (runs / "a" / "metrics.json").write_text('{"swing_width": 0.3, "min_ttc": Infinity}')
    df = summary_table(tmp_path, plan)
    assert df.loc[0, "swing_width"] == 0.3 and df.loc[0, "min_ttc"] == float("inf")
    # a folder that is not a run: the error is recorded, the table is still written
    error = df.loc[1, "metrics_error"]
    assert "runs/b/" in error and "cannot read" in error and "No such file" in error
