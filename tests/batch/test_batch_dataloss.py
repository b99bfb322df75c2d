"""Issue 27, data loss: a batch axis may not be named after a field of the summary table (it
would replace that field's values), and a batch folder holds one batch (a second batch file on
the same --out would replace its plan and summary and orphan its runs). No Dask cluster is
started: the runs of these batches are finished before, or refused."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from _support import BATCH_BASE, REPO, batch_file, one_line, tree
from drivermodel.batch import load_batch, run_batch
from drivermodel.batch.spec import RESERVED
from drivermodel.batch.store import _flat, reserved
from drivermodel.cli import main as cli_main
from drivermodel.errors import InputError
from drivermodel.sim.run_folder import LABEL_FIELDS, SUMMARY_FIELDS, field_kind, wrong_field

BASE = BATCH_BASE


# ---- no axis named after a summary field --------------------------------------------------
MEASURE_AXES = [
    ('[levels.collision_footprint]\na = { "run.duration" = 10.0 }\n',
     "levels.collision_footprint", "collision_footprint"),
    ("[grid.run]\nswing_width = [1.0, 2.0]\n", "grid.run.swing_width", "swing_width"),
    ('[[runs]]\nlabels = { min_pet = 1 }\n"run.duration" = 10.0\n', "runs[0].labels", "min_pet"),
    ('[levels."pet_E2C->C2S#0"]\na = { "run.duration" = 10.0 }\n',
     'levels.pet_E2C->C2S#0', "pet_E2C->C2S#0"),
    ('[levels."timers_s.loop"]\na = { "run.duration" = 10.0 }\n',
     "levels.timers_s.loop", "timers_s.loop"),
    ('[levels.went_while_unsafe]\na = { "run.duration" = 10.0 }\n',
     "levels.went_while_unsafe", "went_while_unsafe"),
]  # fmt: skip


@pytest.mark.parametrize("body, field, name", MEASURE_AXES)
def test_an_axis_named_after_a_measure_is_refused_when_the_batch_is_loaded(
    tmp_path, body, field, name
):
    path = batch_file(tmp_path, "seeds = [1]\n" + body)
    msg = pytest.raises(InputError, load_batch, path).value.one_line()
    assert msg.startswith(f"{path}: {field} = {name!r}: an axis name that is not a column")
    assert "rename the axis" in msg


def test_a_measure_axis_through_the_command_is_one_line_and_writes_nothing(tmp_path, capsys):
    body, field, name = MEASURE_AXES[0]
    path = batch_file(tmp_path, "seeds = [1]\n" + body)
    out = tmp_path / "out"
    assert cli_main(["batch", str(path), "--out", str(out), "--no-progress"]) == 2
    line = one_line(capsys)
    assert line.startswith(f"drivermodel: error: {path}: {field} = {name!r}: an axis name")
    assert not out.exists()


def test_the_driver_s_descriptions_stay_axis_names(tmp_path):
    body = '[levels.phenotype]\na = { "run.duration" = 10.0 }\nb = { "run.duration" = 12.0 }\n'
    assert load_batch(batch_file(tmp_path, "seeds = [1]\n" + body)).axes == ("phenotype",)
    grid = '[grid]\n"driver.params.critical_gap" = [4.0, 6.0]\n'
    assert load_batch(batch_file(tmp_path, "seeds = [1]\n" + grid)).axes == ("critical_gap",)


def test_a_plan_label_named_after_a_measure_is_refused(tmp_path, capsys):
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps([{"run_id": "r0", "labels": {"min_pet": 9}}]))
    assert cli_main(["report", str(tmp_path), "--rebuild"]) == 2
    line = one_line(capsys)
    assert f"{plan}: [0].labels = 'min_pet': a label that is not a field of the run's" in line
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan.json"]  # nothing written


@pytest.fixture(scope="module")
def real_summary(tmp_path_factory: pytest.TempPathFactory) -> dict:
    from drivermodel.scenario import load_scenario
    from drivermodel.sim import run_scenario

    s = load_scenario(BASE, {"run.duration": 20.0})
    return run_scenario(s, tmp_path_factory.mktemp("real")).summary


def _check_covers(summary: dict) -> None:
    assert summary["status"] in ("ok", "collision"), summary["message"]
    assert wrong_field(summary) is None  # every value of its declared kind
    for key in _flat(summary):
        assert field_kind(key) is not None, f"{key} is not in run_folder.SUMMARY_FIELDS"
        assert key in LABEL_FIELDS or reserved(key), key
    assert {k for k in summary if k not in LABEL_FIELDS} <= RESERVED | {
        k for k in summary if k.startswith(("pet_", "ego_entered_"))
    }


def test_reserved_covers_every_field_of_a_real_baseline_run(real_summary):
    _check_covers(real_summary)
    # what the list held when it was typed out by hand is still in it
    for old in ("run_id", "status", "message", "run_dir", "seed", "collision_sumo", "timers_s"):
        assert old in RESERVED
    assert set(SUMMARY_FIELDS) - LABEL_FIELDS <= RESERVED


@pytest.mark.slow
def test_reserved_covers_every_field_of_a_real_coupled_run(tmp_path):
    from drivermodel.scenario import load_scenario
    from drivermodel.sim import run_scenario

    s = load_scenario(REPO / "scenarios" / "coupled_allway.toml", {"run.duration": 20.0})
    summary = run_scenario(s, tmp_path).summary
    _check_covers(summary)
    # the two drivers' summaries together are the whole list (no field listed that no run has)
    assert set(SUMMARY_FIELDS) - set(summary) <= {"critical_gap"}


# ---- one batch per folder -----------------------------------------------------------------
def never(scenario, runs_dir):  # pragma: no cover - every run of these batches is finished
    raise AssertionError("ran")


def finished_batch(tmp_path: Path) -> tuple[Path, Path]:
    """A batch file of one run and its folder, the run finished (as after a whole batch)."""
    path = batch_file(tmp_path, "seeds = [1]\n", name="first.toml")
    batch = load_batch(path)
    out = tmp_path / "out"
    run = out / "runs" / batch.runs[0].run_id
    run.mkdir(parents=True)
    (run / "summary.json").write_text(json.dumps({"status": "ok", "swing_width": 0.1}))
    run_batch(batch, out, progress=False, run_fn=never)
    assert {"batch.toml", "plan.json", "summary.parquet"} <= {p.name for p in out.iterdir()}
    return path, out


def test_a_second_batch_file_on_a_finished_batch_s_folder_is_refused(tmp_path, capsys):
    first, out = finished_batch(tmp_path)
    before = tree(out)
    second = batch_file(tmp_path, "seeds = [2]\n", name="second.toml")
    assert cli_main(["batch", str(second), "--out", str(out), "--no-progress"]) == 2
    line = one_line(capsys)
    assert f": --out = '{out}': a new folder, or this batch's own folder to resume it" in line
    assert "holds another batch: its plan.json lists other runs, e.g. allway_stop-s1-" in line
    assert "give another --out" in line and "resume that batch" in line
    assert tree(out) == before  # its plan, summary, batch copy and runs as they were
    # the same batch file resumes it, as before: nothing to run
    assert cli_main(["batch", str(first), "--out", str(out), "--no-progress"]) == 0
    assert "1 runs, 0 run now, 1 skipped" in capsys.readouterr().out
    # a folder with another batch file and no plan (the plan was never written) is refused too
    (out / "plan.json").unlink()
    assert cli_main(["batch", str(second), "--out", str(out), "--no-progress"]) == 2
    assert "its batch.toml is another batch file" in one_line(capsys)
