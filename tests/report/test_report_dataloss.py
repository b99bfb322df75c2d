"""Issue 27, data loss and escapes: the report replaces only a report folder it wrote holding
nothing else, and the run ids and run folders it reads from a batch folder stay inside it."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pandas as pd
import pytest

from _support import REPO, complete_run_folder, one_line, synthetic_folder, tree
from drivermodel.batch.store import write_summary
from drivermodel.cli import main as cli_main
from drivermodel.errors import InputError
from drivermodel.report.build import build_report
from drivermodel.report.out_folder import MARKER


def no_temporaries(folder: Path) -> bool:
    return not [p for p in folder.iterdir() if p.name.startswith(".") and "tmp-" in p.name]


# ---- the report folder: replaced only if the report wrote it and it holds nothing else -----
def test_a_folder_of_the_users_files_with_a_report_html_is_refused_and_kept(tmp_path, capsys):
    batch = tmp_path / "b"
    synthetic_folder(batch)
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "report.html").write_text("my own page")  # today's test for "a report folder"
    (mine / "notes.txt").write_text("precious")
    (mine / "data").mkdir()
    (mine / "data" / "x.csv").write_text("1,2\n")
    before = tree(mine)
    assert cli_main(["report", str(batch), "--out", str(mine)]) == 2
    line = one_line(capsys)
    assert f"--out = '{mine}'" in line and MARKER in line and "another --out" in line
    assert tree(mine) == before and no_temporaries(tmp_path)


def test_the_report_replaces_its_own_folder_but_not_one_the_user_added_to(tmp_path, capsys):
    synthetic_folder(tmp_path)
    report = tmp_path / "report"
    build_report(tmp_path)
    marker = json.loads((report / MARKER).read_text())
    assert "report.html" in marker["files"] and "metrics.csv" in marker["files"]
    build_report(tmp_path)  # its own folder, holding only what it wrote: replaced
    assert (report / "report.html").is_file() and (report / MARKER).is_file()
    (report / "my_notes.txt").write_text("precious")
    before = tree(report)
    assert cli_main(["report", str(tmp_path)]) == 2
    line = one_line(capsys)
    assert "my_notes.txt is not the report's" in line and "--out" in line
    assert tree(report) == before and no_temporaries(tmp_path)
    (report / "my_notes.txt").unlink()
    (report / "views").mkdir()  # a folder the report did not write (it wrote no viewers)
    with pytest.raises(InputError, match="views is not the report's"):
        build_report(tmp_path)


def test_a_report_folder_without_the_marker_or_a_linked_out_is_refused(tmp_path, capsys):
    batch = tmp_path / "b"
    synthetic_folder(batch)
    old = tmp_path / "old"  # a report folder as written before the marker
    build_report(batch, old)
    (old / MARKER).unlink()
    before = tree(old)
    assert cli_main(["report", str(batch), "--out", str(old)]) == 2
    assert f"no {MARKER}" in one_line(capsys) and tree(old) == before
    (old / MARKER).write_text("{not json")  # a damaged marker is no marker
    assert cli_main(["report", str(batch), "--out", str(old)]) == 2
    assert f"no {MARKER}" in one_line(capsys)
    link = tmp_path / "link"
    link.symlink_to(batch)  # replacing the link would not delete its files, but is not ours
    assert cli_main(["report", str(batch), "--out", str(link)]) == 2
    assert "symbolic link" in one_line(capsys) and link.is_symlink()
    afile = tmp_path / "afile"
    afile.write_text("x")
    assert cli_main(["report", str(batch), "--out", str(afile)]) == 2
    assert "this is a file" in one_line(capsys) and afile.read_text() == "x"
    empty = tmp_path / "empty"
    empty.mkdir()
    assert cli_main(["report", str(batch), "--out", str(empty)]) == 0  # an empty one is taken
    assert (empty / "report.html").is_file()


def test_the_rule_is_in_the_report_help(capsys):
    with pytest.raises(SystemExit):
        cli_main(["report", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert MARKER in text and "refused" in text and "never replaced" in text


# ---- run ids and run folders: plain names inside the batch folder -------------------------
@pytest.fixture(scope="module")
def real_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The folder of one real (short) run of the all-way stop, to copy into batch folders."""
    from drivermodel.scenario import load_scenario
    from drivermodel.sim import run_scenario

    s = load_scenario(REPO / "scenarios" / "allway_stop.toml", {"run.duration": 20.0})
    result = run_scenario(s, tmp_path_factory.mktemp("real") / "runs")
    assert result.status in ("ok", "collision"), result.message
    return result.run_dir


def batch_of(real_run: Path, batch: Path, run_id: str | None = None) -> pd.DataFrame:
    """A batch folder holding a copy of the real run (as ``run_id``, default its own) with its
    plan and summary table as ``drivermodel batch`` writes them."""
    rid = run_id or real_run.name
    shutil.copytree(real_run, batch / "runs" / rid)
    plan = [{"run_id": rid, "labels": {}, "overrides": {}}]
    (batch / "plan.json").write_text(json.dumps(plan))
    return write_summary(batch, plan)


def test_a_run_id_in_the_summary_table_cannot_write_a_viewer_outside(tmp_path, capsys, real_run):
    batch = tmp_path / "a" / "b"
    df = batch_of(real_run, batch)
    df.loc[0, "run_id"] = "../../../X"  # its run_dir still names the real run folder
    df.to_parquet(batch / "summary.parquet", index=False)
    assert cli_main(["report", str(batch), "--views"]) == 2
    line = one_line(capsys)
    assert f"{batch / 'summary.parquet'}: run_id (row 1) = '../../../X': a run id" in line
    assert "--rebuild" in line
    assert not list(tmp_path.rglob("*.html")) and not (batch / "report").exists()
    df.loc[0, "run_id"] = real_run.name
    df.loc[0, "run_dir"] = "../elsewhere"  # a run folder outside
    df.to_parquet(batch / "summary.parquet", index=False)
    assert cli_main(["report", str(batch)]) == 2
    assert f"run_dir (run {real_run.name}) = '../elsewhere'" in one_line(capsys)
    for bad in ("/etc", "..", ".hidden", "a/b", "", "x\x00y", "-rf"):
        df.loc[0, "run_id"], df.loc[0, "run_dir"] = bad, None
        df.to_parquet(batch / "summary.parquet", index=False)
        with pytest.raises(InputError, match="run_id"):
            build_report(batch)
    assert not (batch / "report").exists()


def test_a_run_id_in_the_plan_cannot_read_or_write_outside(tmp_path, capsys, real_run):
    batch = tmp_path / "a" / "b"
    batch_of(real_run, batch)
    victim = tmp_path / "victim"  # a finished run's folder outside the batch folder, without
    shutil.copytree(real_run, victim)  # its metrics: the rebuild would compute and write them
    summary = json.loads((victim / "summary.json").read_text())
    summary.pop("swing_width")
    (victim / "summary.json").write_text(json.dumps(summary))
    before = tree(tmp_path)
    for rid in ("../../victim", str(victim), "/etc"):
        (batch / "plan.json").write_text(json.dumps([{"run_id": rid, "labels": {}}]))
        before["a/b/plan.json"] = (batch / "plan.json").read_bytes()
        assert cli_main(["report", str(batch), "--rebuild"]) == 2
        line = one_line(capsys)
        assert line.startswith(f"drivermodel: error: {batch / 'plan.json'}: [0].run_id = ")
        assert "a run id" in line
        assert tree(tmp_path) == before  # no metrics.json, no summary rebuilt, no report
        assert not (victim / "metrics.json").exists() and not (batch / "report").exists()
    twice = [{"run_id": real_run.name, "labels": {}}] * 2
    (batch / "plan.json").write_text(json.dumps(twice))
    assert cli_main(["report", str(batch), "--rebuild"]) == 2
    line = one_line(capsys)
    assert f"[1].run_id = '{real_run.name}': each run once" in line


# ---- values read from a summary are of their kind; one row per run ------------------------
def test_a_boolean_that_is_text_in_the_summary_table_is_refused(tmp_path, capsys):
    synthetic_folder(tmp_path)
    table = tmp_path / "summary.parquet"
    df = pd.read_parquet(table)
    df["collision_sumo"] = "no"  # as edited by hand: each would count as a collision
    df.to_parquet(table, index=False)
    assert cli_main(["report", str(tmp_path)]) == 2
    line = one_line(capsys)
    assert f"{table}: collision_sumo (run r0) = 'no': true or false" in line
    assert not (tmp_path / "report").exists()
    df = pd.read_parquet(table)
    df["collision_sumo"], df["min_pet"] = False, df["min_pet"].astype(str)
    df.to_parquet(table, index=False)  # text is not a number (it would be left out silently)
    with pytest.raises(InputError, match=r"min_pet \(run r0\) = '1.0': a number"):
        build_report(tmp_path)


def test_a_boolean_that_is_text_in_a_run_summary_makes_the_run_damaged(tmp_path, capsys):
    synthetic_folder(tmp_path)
    for d in (tmp_path / "runs").iterdir():  # complete the run folders the report reads
        complete_run_folder(d)
    path = tmp_path / "runs" / "r2" / "summary.json"
    summary = json.loads(path.read_text())
    path.write_text(json.dumps(summary | {"collision_sumo": "no"}))
    assert cli_main(["report", str(tmp_path), "--rebuild"]) == 0
    err = capsys.readouterr().err
    assert "1 finished run folder(s) missing or damaged" in err
    assert "runs/r2/summary.json: collision_sumo = 'no': true or false" in err
    df = pd.read_parquet(tmp_path / "summary.parquet").set_index("run_id")
    assert df.loc["r2", "status"] == "damaged"
    rates = pd.read_csv(tmp_path / "report" / "rates.csv")
    conservative = rates.set_index("phenotype").loc["conservative"]  # r0, r2, r4: one group
    assert conservative["runs"] == 3 and conservative["collision_k"] == 0  # r2 not a collision
    assert conservative["collision_n"] == 2  # nor counted as finished
    assert "collision_sumo = &#x27;no&#x27;" in (tmp_path / "report" / "report.html").read_text()


def test_duplicate_rows_in_the_summary_table_are_refused(tmp_path, capsys):
    synthetic_folder(tmp_path)
    table = tmp_path / "summary.parquet"
    df = pd.read_parquet(table)
    pd.concat([df, df.iloc[[3]]], ignore_index=True).to_parquet(table, index=False)
    assert cli_main(["report", str(tmp_path)]) == 2
    line = one_line(capsys)
    assert f"{table}: run_id = 'r3': one row per run (rows [4, 7] are all run 'r3')" in line
    assert "--rebuild" in line and not (tmp_path / "report").exists()
    assert cli_main(["report", str(tmp_path), "--rebuild"]) == 0  # the repair it names
    assert len(pd.read_parquet(table)) == 6
