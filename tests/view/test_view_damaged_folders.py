"""``view`` and ``plot`` on a damaged run folder, and their options out of range: one line
naming the file (or option) and what is wrong, exit 2, nothing written, no block on a FIFO."""

from __future__ import annotations

import json
import os
import shutil
import time
from pathlib import Path

import pandas as pd
import pyarrow.parquet as pq
import pytest

from _support import one_line, retype_column, tree, truncate
from drivermodel.cli import main as cli_main


def _json_edit(path: Path, **changes: object) -> None:
    data = json.loads(path.read_text())
    data.update(changes)
    path.write_text(json.dumps(data))


#: damage -> (file it is in, words the refusal must hold)
DAMAGES = {
    "summary_empty": ("summary.json", lambda p: p.write_bytes(b""), "empty"),
    "summarytruncated": ("summary.json", truncate, "in JSON"),
    "summary_not_json": ("summary.json", lambda p: p.write_bytes(b"\xff\xfebinary"), "UTF-8"),
    "summary_a_list": ("summary.json", lambda p: p.write_text("[1, 2]"), "a JSON object"),
    "summary_wrong_kind": (
        "summary.json",
        lambda p: _json_edit(p, ego_length="4.5"),
        "ego_length = '4.5': a number",
    ),
    "summary_no_status": ("summary.json", lambda p: _json_edit(p, status=None), "status"),
    "geometry_empty": ("geometry.json", lambda p: p.write_bytes(b""), "empty"),
    "geometrytruncated": ("geometry.json", truncate, "in JSON"),
    "geometry_a_number": ("geometry.json", lambda p: p.write_text("3"), "a JSON object"),
    "geometry_no_lanes": ("geometry.json", lambda p: p.write_text("{}"), "lanes"),
    "geometry_flat_path": (
        "geometry.json",
        lambda p: _json_edit(p, reference_path=[1, 2, 3]),
        "reference_path",
    ),
    "geometry_zone_nan": (
        "geometry.json",
        lambda p: p.write_text(
            p.read_text().replace('"polygon": [[', '"polygon": [[NaN, NaN], [', 1)
        ),
        "conflict_zones[0].polygon",
    ),
    "timeseries_empty": ("timeseries.parquet", lambda p: p.write_bytes(b""), "empty"),
    "timeseriestruncated": ("timeseries.parquet", truncate, "Parquet"),
    "timeseries_text_x": ("timeseries.parquet", lambda p: retype_column(p, "x", "far"), "column x"),
    "timeseries_no_pose": (
        "timeseries.parquet",
        lambda p: pd.DataFrame({"t": [0.0]}).to_parquet(p),
        "columns",
    ),
    "timeseries_no_samples": (
        "timeseries.parquet",
        lambda p: pq.write_table(pq.read_table(p).slice(0, 0), p),
        "rows = 0",
    ),
    "foestruncated": ("foes.parquet", truncate, "Parquet"),
    "foes_numeric_id": ("foes.parquet", lambda p: retype_column(p, "id", 7), "column id"),
    "foes_text_speed": (
        "foes.parquet",
        lambda p: retype_column(p, "speed", "fast"),
        "column speed",
    ),
}


@pytest.fixture(scope="module")
def damaged(collision_run: Path, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """One copy of a real run folder per damage (traces and summary only: no SUMO outputs)."""
    root = tmp_path_factory.mktemp("damaged")
    out = {}
    for name, (file, damage, _) in DAMAGES.items():
        d = root / name
        d.mkdir()
        for f in ("summary.json", "timeseries.parquet", "foes.parquet", "geometry.json"):
            shutil.copy(collision_run / f, d / f)
        damage(d / file)
        out[name] = d
    return out


@pytest.mark.timeout(60)
@pytest.mark.parametrize("command", ["view", "plot"])
@pytest.mark.parametrize("name", sorted(DAMAGES))
def test_a_damaged_run_file_is_one_line_naming_it(damaged, name, command, capsys) -> None:
    run = damaged[name]
    before = tree(run)
    t0 = time.perf_counter()
    assert cli_main([command, str(run)]) == 2
    line = one_line(capsys)
    file, _, words = DAMAGES[name]
    assert str(run / file) in line and words in line, line
    assert tree(run) == before  # no view.html, no run.png
    assert time.perf_counter() - t0 < 20


@pytest.mark.timeout(20)
@pytest.mark.parametrize("command", ["view", "plot"])
@pytest.mark.parametrize("file", ["summary.json", "geometry.json", "foes.parquet"])
def test_a_fifo_or_device_in_a_run_folder_does_not_block(
    collision_run, tmp_path, command, file, capsys
) -> None:
    run = tmp_path / "run"
    shutil.copytree(collision_run, run)
    (run / file).unlink()
    os.mkfifo(run / file)  # opening it for reading would block until a writer comes
    assert cli_main([command, str(run)]) == 2
    assert "regular" in one_line(capsys)
    (run / file).unlink()
    (run / file).symlink_to("/dev/zero")  # reading it would grow without end
    assert cli_main([command, str(run)]) == 2
    assert "regular" in one_line(capsys)
    assert not (run / "view.html").exists() and not (run / "run.png").exists()


@pytest.mark.timeout(20)
@pytest.mark.parametrize(
    "args, words",
    [
        (["--fps", "inf"], "--fps = inf: a number in (0, 1000]"),
        (["--fps", "nan"], "--fps = nan"),
        (["--fps", "0"], "--fps = 0.0"),
        (
            ["--video", "x.gif", "--video-fps", "1e6"],
            "--video-fps = 1000000.0: a number in (0, 60]",
        ),
        (["--video", "x.gif", "--video-fps", "inf"], "--video-fps = inf"),
        (["--video", "/proc/x.gif"], "--video = '/proc/x.gif': a file in a writable folder"),
        (["--out", "/proc/v.html"], "--out = '/proc/v.html': a file in a writable folder"),
        (["--video", "x.avi"], "--video = '.avi'"),
    ],
)
def test_view_options_out_of_range_are_refused_before_writing(
    collision_run, tmp_path, args, words, capsys
) -> None:
    run = tmp_path / "run"
    shutil.copytree(collision_run, run)
    before = tree(run)
    args = [str(tmp_path / a) if a.startswith("x.") else a for a in args]
    t0 = time.perf_counter()
    assert cli_main(["view", str(run), *args]) == 2
    assert words in one_line(capsys)
    assert tree(run) == before and not list(tmp_path.glob("x.*"))  # not even view.html
    assert time.perf_counter() - t0 < 20


@pytest.mark.timeout(20)
@pytest.mark.parametrize("name", ["x.txt", "x", "x.PNG.gz"])
def test_plot_out_that_is_not_a_figure_is_refused(collision_run, tmp_path, name, capsys) -> None:
    run = tmp_path / "run"
    shutil.copytree(collision_run, run)
    before = tree(run)
    out = tmp_path / name
    assert cli_main(["plot", str(run), "--out", str(out)]) == 2
    assert "--out" in (line := one_line(capsys)) and ".png, .pdf, .svg" in line
    assert tree(run) == before and not out.exists()
    assert (
        cli_main(["plot", str(run), "--out", str(tmp_path / "x.svg")]) == 0
    )  # the rule's other side
    assert (tmp_path / "x.svg").read_bytes().lstrip().startswith(b"<?xml")
