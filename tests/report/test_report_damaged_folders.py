"""``report`` (and a resumed ``batch``) on a batch folder with damaged files: a damaged run is
listed as damaged (the report is written), a damaged batch file is one line and exit 2; a FIFO
or a device in the folder never blocks; nothing is written or left that the command does not
own."""

from __future__ import annotations

import json
import os
import time

import pandas as pd
import pytest

from _support import (
    batch_file,
    complete_run_folder,
    one_line,
    retype_column,
    synthetic_folder,
    tree,
    truncate,
)
from drivermodel.batch.store import LOCK_NAME, run_status, summary_table, write_summary
from drivermodel.cli import main as cli_main

#: damage of one run's file -> (file, words the report's line on the run must hold)
RUN_DAMAGES = {
    "geometry_empty": ("geometry.json", lambda p: p.write_bytes(b""), "empty"),
    "geometry_truncated": ("geometry.json", truncate, "in JSON"),
    "geometry_shape": ("geometry.json", lambda p: p.write_text('{"lanes": []}'), "lanes"),
    "timeseries_empty": ("timeseries.parquet", lambda p: p.write_bytes(b""), "empty"),
    "timeseries_truncated": ("timeseries.parquet", truncate, "Parquet"),
    "timeseries_text_t": ("timeseries.parquet", lambda p: retype_column(p, "t", "0"), "column t"),
    "foes_no_id": (
        "foes.parquet",
        lambda p: pd.DataFrame({"t": [0.0]}).to_parquet(p),
        "columns",
    ),
    "foes_fifo": ("foes.parquet", lambda p: (p.unlink(), os.mkfifo(p)), "regular"),
    "geometry_device": (
        "geometry.json",
        lambda p: (p.unlink(), p.symlink_to("/dev/zero")),
        "regular",
    ),
}


def _batch(tmp_path):
    plan = synthetic_folder(tmp_path)
    for d in (tmp_path / "runs").iterdir():
        complete_run_folder(d)
        summary = json.loads((d / "summary.json").read_text())  # the viewer draws the ego
        (d / "summary.json").write_text(json.dumps(summary | {"ego_length": 5, "ego_width": 2}))
    write_summary(tmp_path, plan)
    return tmp_path


@pytest.mark.timeout(60)
@pytest.mark.parametrize("views", [False, True])
@pytest.mark.parametrize("name", sorted(RUN_DAMAGES))
def test_a_damaged_run_file_lists_the_run_as_damaged(tmp_path, name, views, capsys) -> None:
    out = _batch(tmp_path)
    file, damage, words = RUN_DAMAGES[name]
    damage(out / "runs" / "r3" / file)
    t0 = time.perf_counter()
    assert cli_main(["report", str(out), *(["--views"] if views else [])]) == 0
    assert time.perf_counter() - t0 < 20
    err = capsys.readouterr().err  # stdout holds the table; stderr the one warning
    lines = [ln for ln in err.splitlines() if ln.strip() and not ln.startswith("compiling")]
    assert len(lines) == 1 and "Traceback" not in err, err  # (the viewer's arms may compile)
    line = lines[0]
    assert "warning: 1 finished run folder(s) missing or damaged" in line
    assert f"runs/r3/{file}" in line and words in line, line
    text = (out / "report" / "report.html").read_text()
    assert "Damaged run folders" in text and f"runs/r3/{file}" in text
    if views:  # the others' viewers are written, the damaged run's is not
        written = sorted(p.stem for p in (out / "report" / "views").glob("*.html"))
        assert written == ["r0", "r1", "r2", "r4", "r5"]


@pytest.mark.parametrize(
    "content, words",
    [(b"", "empty"), (b'{"status": "ok"', "in JSON"), (b"[]", "a JSON object")],
)
def test_a_damaged_run_summary_makes_the_run_damaged(tmp_path, content, words) -> None:
    out = _batch(tmp_path)
    (out / "runs" / "r1" / "summary.json").write_bytes(content)
    plan = json.loads((out / "plan.json").read_text())
    df = summary_table(out, plan).set_index("run_id")
    assert df.loc["r1", "status"] == "damaged"
    assert "runs/r1/summary.json" in df.loc["r1", "message"] and words in df.loc["r1", "message"]
    assert run_status(out / "runs", "r1") is None  # a resumed batch runs it again
    assert (df.drop(index="r1")["status"] == "ok").all()


@pytest.mark.timeout(20)
@pytest.mark.parametrize("file", ["plan.json", "runs/r0/summary.json", "runs/r0/geometry.json"])
def test_a_fifo_in_a_batch_folder_never_blocks_report_rebuild(tmp_path, file, capsys) -> None:
    out = _batch(tmp_path)
    (out / file).unlink()
    os.mkfifo(out / file)  # opening it for reading would block until a writer comes
    rc = cli_main(["report", str(out), "--rebuild"])
    if file == "plan.json":  # the batch's own file: refused
        assert rc == 2 and "regular" in one_line(capsys)
        assert not (out / "report").exists()
    else:  # a run's: the run is damaged, the report written
        assert rc == 0 and "regular" in capsys.readouterr().err
        assert (out / "report" / "report.html").is_file()


@pytest.mark.timeout(20)
def test_a_plan_that_is_a_device_is_refused_without_reading_it(tmp_path, capsys) -> None:
    out = _batch(tmp_path)
    (out / "plan.json").unlink()
    (out / "plan.json").symlink_to("/dev/zero")  # read whole, it would grow without end
    before = tree(out)
    assert cli_main(["report", str(out), "--rebuild"]) == 2
    assert "plan.json" in (line := one_line(capsys)) and "regular" in line
    assert tree(out) == before and not (out / LOCK_NAME).exists()


@pytest.mark.timeout(20)
def test_a_resumed_batch_on_a_fifo_plan_is_refused(tmp_path, capsys) -> None:
    out = tmp_path / "out"
    out.mkdir()
    os.mkfifo(out / "plan.json")
    path = batch_file(tmp_path, "seeds = [1]\n")
    assert cli_main(["batch", str(path), "--out", str(out), "--no-progress"]) == 2
    assert "plan.json" in (line := one_line(capsys)) and "regular" in line
    assert sorted(p.name for p in out.iterdir()) == ["plan.json"]


def test_rebuild_without_a_plan_writes_nothing_and_leaves_no_lock(tmp_path, capsys) -> None:
    out = _batch(tmp_path)
    (out / "plan.json").unlink()
    before = tree(out)
    assert cli_main(["report", str(out), "--rebuild"]) == 2
    assert "plan.json" in one_line(capsys)
    assert tree(out) == before and not (out / LOCK_NAME).exists()


def test_a_summary_table_without_rows_is_refused(tmp_path, capsys) -> None:
    out = _batch(tmp_path)
    table = out / "summary.parquet"
    pd.read_parquet(table).iloc[0:0].to_parquet(table, index=False)
    before = tree(out)
    assert cli_main(["report", str(out)]) == 2
    line = one_line(capsys)
    assert str(table) in line and "rows = 0" in line and "at least one run" in line
    assert tree(out) == before  # no report folder
