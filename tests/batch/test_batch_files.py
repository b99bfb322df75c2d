"""Batch files: expansion of grids, levels and lists; one-line errors for bad files."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from _support import REPO, cli_env
from drivermodel.batch import load_batch
from drivermodel.errors import InputError

BATCHES = REPO / "scenarios" / "batches"


def write(tmp_path: Path, text: str, name: str = "b.toml") -> Path:
    """A batch file in tmp_path whose base scenario is the repository's all-way stop."""
    base = (REPO / "scenarios" / "allway_stop.toml").as_posix()
    path = tmp_path / name
    path.write_text(text.replace("BASE", base))
    return path


def test_baseline_batch_expands_levels_times_seeds():
    b = load_batch(BATCHES / "baseline.toml")
    assert b.name == "baseline" and b.axes == ("phenotype",)
    assert len(b.runs) == 2 * 4
    assert [r.labels["phenotype"] for r in b.runs[:5]] == ["conservative"] * 4 + ["aggressive"]
    first = b.runs[0].scenario
    assert first.run.seed == 1 and first.run.duration == 40.0
    assert first.driver.params["critical_gap"] == 8.0
    assert len({r.run_id for r in b.runs}) == len(b.runs)
    # the run id is a function of the resolved scenario: the same file gives the same ids
    again = load_batch(BATCHES / "baseline.toml")
    assert [r.run_id for r in again.runs] == [r.run_id for r in b.runs]


def test_grid_product_nested_tables_and_explicit_list(tmp_path):
    b = load_batch(
        write(
            tmp_path,
            """
[batch]
scenario = "BASE"
n_seeds = 2
first_seed = 5
[grid.demand]
scale = [1.0, 1.5]
[grid]
"network.variant" = ["allway_stop", "priority"]
""",
        )
    )
    assert b.name == "b" and len(b.runs) == 2 * 2 * 2
    assert {r.scenario.run.seed for r in b.runs} == {5, 6}
    assert {(r.labels["scale"], r.labels["variant"]) for r in b.runs} == {
        (1.0, "allway_stop"),
        (1.0, "priority"),
        (1.5, "allway_stop"),
        (1.5, "priority"),
    }
    assert all(r.scenario.demand.scale == r.labels["scale"] for r in b.runs)
    b = load_batch(
        write(
            tmp_path,
            """
[batch]
scenario = "BASE"
[[runs]]
"run.seed" = 3
labels = { phenotype = "a" }
[[runs]]
run = { seed = 4, duration = 10.0 }
""",
        )
    )
    assert [r.scenario.run.seed for r in b.runs] == [3, 4]
    assert b.runs[0].labels == {"phenotype": "a"} and b.runs[1].scenario.run.duration == 10.0


BAD = [
    ("[batch]\nscenario = 'BASE'\n[gird]\nx = [1]\n", "gird", "not a section"),
    ("[batch]\nscenario = 'BASE'\nseed = [1]\n", "batch.seed", "not a field of batch"),
    ("[batch]\nname = 'x'\n", "batch.scenario", "base scenario"),
    ("[batch]\nscenario = 'nope.toml'\n", "batch.scenario", "cannot read this scenario file"),
    ("[batch]\nscenario = 'BASE'\nseeds = [1, -2]\n", "batch.seeds", "integers >= 0"),
    ("[batch]\nscenario = 'BASE'\nseeds = []\n", "batch.seeds", "non-empty"),
    ("[batch]\nscenario = 'BASE'\nseeds = [1, 1]\n", "batch.seeds", "distinct"),
    ("[batch]\nscenario = 'BASE'\nn_seeds = 0\n", "batch.n_seeds", ">= 1"),
    ("[batch]\nscenario = 'BASE'\n[grid]\n'demand.scale' = []\n", "grid.demand.scale", "non-empty"),
    (
        "[batch]\nscenario = 'BASE'\n[grid]\n'demand.scale' = [1.0, -1.0]\n",
        "grid.demand.scale",
        "",
    ),
    ("[batch]\nscenario = 'BASE'\n[grid]\n'drivr.name' = ['x']\n", "grid.drivr", "not a field"),
    ("[batch]\nscenario = 'BASE'\n[set]\n'run.duration' = -1.0\n", "set.run.duration", ""),
    (
        "[batch]\nscenario = 'BASE'\n[levels.phenotype]\n"
        "fast = { 'driver.params.critical_gap' = 'x' }\n",
        "levels.phenotype.fast.driver.params.critical_gap",
        "",
    ),
    ("[batch]\nscenario = 'BASE'\n[levels]\nphenotype = 3\n", "levels.phenotype", "level ="),
    (
        "[batch]\nscenario = 'BASE'\n[grid]\n'demand.scale' = [1.0]\n[[runs]]\n'run.seed' = 1\n",
        "runs",
        "either",
    ),
    (
        "[batch]\nscenario = 'BASE'\nseeds = [1]\n[[runs]]\n'run.seed' = 2\n",
        "runs[0].run.seed",
        "no run.seed",
    ),
    ("[batch]\nscenario = 'BASE'\n[grid]\n'demand.scale' = [1.0, 1.0]\n", "grid", "appears twice"),
    ("[batch\nscenario = 'BASE'\n", "a batch file in valid TOML", "line 1"),
]


@pytest.mark.parametrize(("text", "field", "words"), BAD)
def test_bad_batch_files_give_one_line_errors(tmp_path, text, field, words):
    path = write(tmp_path, text)
    with pytest.raises(InputError) as info:
        load_batch(path)
    msg = str(info.value)
    assert "\n" not in msg
    assert msg.startswith(f"{path}: {field}"), msg
    assert words in msg


def test_cli_bad_batch_exit_code_2_without_traceback(tmp_path):
    path = write(tmp_path, "[batch]\nscenario = 'BASE'\nseeds = 'all'\n")
    proc = subprocess.run(
        [sys.executable, "-m", "drivermodel.cli", "batch", str(path), "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        env=cli_env(),
        timeout=120,
    )
    assert proc.returncode == 2
    assert proc.stderr.strip().count("\n") == 0
    assert "batch.seeds" in proc.stderr and "Traceback" not in proc.stderr


@pytest.mark.parametrize("path", sorted(BATCHES.glob("*.toml")), ids=lambda p: p.name)
def test_every_shipped_batch_file_loads(path):
    batch = load_batch(path)
    assert batch.runs and len({r.run_id for r in batch.runs}) == len(batch.runs)


def test_set_can_clear_a_table_to_switch_drivers(tmp_path):
    b = load_batch(
        write(
            tmp_path,
            """
[batch]
scenario = "BASE"
[set]
"driver.params" = {}
[grid]
"driver.params.turn_speed" = [5.0, 7.0]
""",
        )
    )
    # the base's critical_gap is gone, the grid's value is there
    assert [r.scenario.driver.params for r in b.runs] == [{"turn_speed": 5.0}, {"turn_speed": 7.0}]
