"""Issue 15: one writer per batch folder, atomic summaries, damaged folders, reserved and huge
batches, and the batch's error wording (issue 17). No Dask cluster is started."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time

import pandas as pd
import pytest

from _support import (
    BATCH_BASE,
    REPO,
    batch_file,
    cli_env,
    complete_run_folder,
    one_line,
    synthetic_folder,
)
from drivermodel.batch import load_batch, run_batch
from drivermodel.batch.spec import MAX_RUNS, RESERVED
from drivermodel.batch.store import LOCK_NAME, batch_lock, write_summary
from drivermodel.cli import main as cli_main
from drivermodel.errors import InputError
from drivermodel.report.build import build_report

BASE = BATCH_BASE


# ---- one writer per folder ----------------------------------------------------------------
def test_a_second_batch_on_a_locked_folder_is_refused_and_touches_nothing(tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    holder = subprocess.Popen(  # another process holds the folder's lock, as a running batch
        [sys.executable, "-c",
         "import sys, time; from pathlib import Path; from drivermodel.batch.store import "
         "batch_lock; lock = batch_lock(Path(sys.argv[1])); print('held', flush=True); "
         "time.sleep(60)", str(out)],
        stdout=subprocess.PIPE, text=True, env=cli_env(),
    )  # fmt: skip
    try:
        assert holder.stdout.readline().strip() == "held"
        (out / "runs").mkdir()
        inflight = out / "runs" / f".x-s1-abc.tmp-{holder.pid}"  # the other's run in flight
        inflight.mkdir()
        path = batch_file(tmp_path, "seeds = [1]\n")
        t0 = time.perf_counter()
        rc = cli_main(["batch", str(path), "--out", str(out), "--no-progress"])
        assert rc == 2 and time.perf_counter() - t0 < 30
        line = one_line(capsys)
        assert "another drivermodel batch" in line and LOCK_NAME in line
        assert inflight.is_dir()  # its temporaries are not ours to clean
        assert sorted(p.name for p in out.iterdir()) == [LOCK_NAME, "runs"]  # nothing written
    finally:
        holder.kill()
        holder.wait()
    # once the holder is gone (however it ended) the lock is free again
    batch_lock(out).release()


def test_the_lock_is_released_after_a_batch(tmp_path):
    def never(scenario, runs_dir):  # pragma: no cover - every run is skipped
        raise AssertionError("ran")

    path = batch_file(tmp_path, "seeds = [1]\n")
    batch = load_batch(path)
    out = tmp_path / "out"
    runs = out / "runs" / batch.runs[0].run_id
    runs.mkdir(parents=True)
    (runs / "summary.json").write_text(json.dumps({"status": "ok", "swing_width": 0.1}))
    res = run_batch(batch, out, progress=False, run_fn=never)
    assert res.skipped == (batch.runs[0].run_id,) and not res.executed
    batch_lock(out).release()  # free


# ---- atomic summaries, damaged folders, rebuild -------------------------------------------
def test_summary_writes_are_atomic(tmp_path, monkeypatch):
    plan = synthetic_folder(tmp_path)
    before = (tmp_path / "summary.parquet").read_bytes()

    def disk_full(fd):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", disk_full)
    with pytest.raises(OSError):
        write_summary(tmp_path, plan[:2])
    assert (tmp_path / "summary.parquet").read_bytes() == before  # the old one, whole
    assert not [p for p in tmp_path.iterdir() if ".tmp-" in p.name]  # no temporary left


@pytest.mark.parametrize("damage", [b"", b"garbage" * 10, "truncate"])
def test_report_on_a_damaged_summary_names_it_and_rebuild_repairs_it(tmp_path, capsys, damage):
    synthetic_folder(tmp_path)
    table = tmp_path / "summary.parquet"
    good = pd.read_parquet(table)
    data = table.read_bytes()
    table.write_bytes(data[: len(data) // 2] if damage == "truncate" else damage)
    with pytest.raises(InputError) as info:
        build_report(tmp_path)
    msg = info.value.one_line()
    assert msg.startswith(f"{table}: a readable summary table")
    assert f"drivermodel report --rebuild {tmp_path}" in msg
    assert not (tmp_path / "report").exists()
    assert cli_main(["report", str(tmp_path)]) == 2
    assert "summary.parquet" in one_line(capsys)
    # the rebuild re-reads the run folders: the same table as before the damage
    assert cli_main(["report", str(tmp_path), "--rebuild"]) == 0
    pd.testing.assert_frame_equal(pd.read_parquet(table), good)
    assert (tmp_path / "report" / "report.html").is_file()


def test_report_on_a_damaged_plan_or_batch_copy_is_one_line(tmp_path, capsys):
    synthetic_folder(tmp_path)
    (tmp_path / "plan.json").write_text("{not json")
    assert cli_main(["report", str(tmp_path)]) == 2
    assert one_line(capsys).startswith(f"drivermodel: error: {tmp_path / 'plan.json'}: ")
    synthetic_folder(tmp_path / "b")
    (tmp_path / "b" / "batch.toml").write_bytes(b"\xff\xfe[report")
    assert cli_main(["report", str(tmp_path / "b")]) == 2
    assert "batch.toml: a UTF-8 text file" in one_line(capsys)


def test_report_never_leaves_a_partial_report_folder(tmp_path, monkeypatch):
    synthetic_folder(tmp_path)
    build_report(tmp_path)
    first = (tmp_path / "report" / "report.html").read_bytes()
    import importlib

    build = importlib.import_module("drivermodel.report.build")

    def boom(*a, **k):
        raise RuntimeError("killed half-way")

    monkeypatch.setattr(build, "acceptance_figure", boom)
    monkeypatch.setattr(build, "trajectory_figure", boom)
    with pytest.raises(RuntimeError):
        build_report(tmp_path)
    assert (tmp_path / "report" / "report.html").read_bytes() == first  # the old one, whole
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(".")) == []
    with pytest.raises(RuntimeError):
        build_report(tmp_path, tmp_path / "new")
    assert not (tmp_path / "new").exists()


def test_report_refuses_to_replace_a_folder_that_is_not_a_report(tmp_path, capsys):
    synthetic_folder(tmp_path / "b")
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "thesis.tex").write_text("precious")
    assert cli_main(["report", str(tmp_path / "b"), "--out", str(mine)]) == 2
    assert "--out" in one_line(capsys) and (mine / "thesis.tex").read_text() == "precious"


# ---- batch files --------------------------------------------------------------------------
@pytest.mark.parametrize("axis", ["status", "run_id", "run_dir", "message", "seed"])
def test_reserved_axis_names_are_refused(tmp_path, axis):
    assert axis in RESERVED
    path = batch_file(tmp_path, f'seeds = [1]\n[levels.{axis}]\na = {{ "run.duration" = 10.0 }}\n')
    msg = pytest.raises(InputError, load_batch, path).value.one_line()
    assert msg.startswith(f"{path}: levels.{axis} = '{axis}': an axis name that is not a column")
    grid = batch_file(tmp_path, f"seeds = [1]\n[grid.x]\n{axis} = [1, 2]\n")
    assert "reserved" in pytest.raises(InputError, load_batch, grid).value.one_line()


def test_a_scalar_in_grid_is_refused(tmp_path):
    path = batch_file(tmp_path, 'seeds = [1]\n[grid]\n"demand.scale" = 1.0\n')
    msg = pytest.raises(InputError, load_batch, path).value.one_line()
    assert msg == f"{path}: grid.demand.scale = 1.0: a non-empty list of values"
    nested = batch_file(tmp_path, "seeds = [1]\n[grid.demand]\nscale = 1.0\n")
    assert (
        "grid.demand.scale = 1.0" in pytest.raises(InputError, load_batch, nested).value.one_line()
    )


def test_huge_batches_are_refused_before_anything_is_expanded(tmp_path):
    t0 = time.perf_counter()
    path = batch_file(tmp_path, "n_seeds = 1000000000000\n")
    assert "at most" in pytest.raises(InputError, load_batch, path).value.one_line()
    values = ", ".join(str(0.5 + i / 1000) for i in range(MAX_RUNS // 2 + 1))
    path = batch_file(tmp_path, f'n_seeds = 2\n[grid]\n"run.after_exit" = [{values}]\n')
    msg = pytest.raises(InputError, load_batch, path).value.one_line()
    assert f"at most {MAX_RUNS} runs per batch (up to" in msg and "--allow-large" in msg
    assert time.perf_counter() - t0 < 20  # counted, not expanded


def test_a_preset_typo_in_a_batch_names_the_batch_file_and_the_field(tmp_path):
    base = REPO / "scenarios" / "coupled_allway.toml"
    path = batch_file(
        tmp_path,
        'seeds = [1]\n[levels.phenotype]\nx = { "driver.params.preset" = "neutral-weka" }\n',
        base,
    )
    msg = pytest.raises(InputError, load_batch, path).value.one_line()
    assert msg.startswith(f"{path}: levels.phenotype.x.driver.params.preset = 'neutral-weka': ")
    assert "driver.params. " not in msg and str(base) not in msg


def test_odd_out_and_unreachable_scheduler_are_one_line(tmp_path, capsys):
    path = batch_file(tmp_path, "seeds = [1]\n")
    afile = tmp_path / "afile"
    afile.write_text("x")
    assert cli_main(["batch", str(path), "--out", str(afile), "--no-progress"]) == 2
    assert "--out" in one_line(capsys)
    assert cli_main(["batch", str(path), "--out", "/proc/nope", "--no-progress"]) == 2
    assert "--out" in one_line(capsys)
    t0 = time.perf_counter()
    out = tmp_path / "o"
    rc = cli_main(["batch", str(path), "--out", str(out), "--scheduler", "tcp://127.0.0.1:1"])
    assert rc == 2 and time.perf_counter() - t0 < 20
    assert "--scheduler" in one_line(capsys) and not out.exists()
    assert cli_main(["run", str(BASE), "--out", str(afile)]) == 2
    assert "--out" in one_line(capsys)


def test_report_on_damaged_run_folders_warns_and_lists_them(tmp_path, capsys):
    synthetic_folder(tmp_path)
    for i in range(6):  # complete the run folders the report reads
        complete_run_folder(tmp_path / "runs" / f"r{i}")
    assert cli_main(["report", str(tmp_path)]) == 0
    assert "warning" not in capsys.readouterr().err
    (tmp_path / "runs" / "r1" / "timeseries.parquet").write_bytes(b"garbage")
    import shutil

    shutil.rmtree(tmp_path / "runs" / "r2")
    assert cli_main(["report", str(tmp_path)]) == 0
    err = capsys.readouterr().err
    assert "warning: 2 finished run folder(s) missing or damaged" in err
    text = (tmp_path / "report" / "report.html").read_text()
    assert "Damaged run folders" in text
    assert "runs/r1/timeseries.parquet: a readable run trace in Parquet" in text
    assert "no folder runs/r2" in text
