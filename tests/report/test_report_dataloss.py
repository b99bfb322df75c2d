"""Issue 27, data loss and escapes: the report replaces only a report folder it wrote holding
nothing else, and the run ids and run folders it reads from a batch folder stay inside it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from _support import synthetic_folder
from drivermodel.cli import main as cli_main
from drivermodel.errors import InputError
from drivermodel.report.build import build_report
from drivermodel.report.out_folder import MARKER


def one_line(capsys) -> str:
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


def tree(folder: Path) -> dict[str, bytes]:
    """Every file under ``folder`` with its bytes (to show nothing changed)."""
    return {
        p.relative_to(folder).as_posix(): p.read_bytes() for p in folder.rglob("*") if p.is_file()
    }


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
