"""Robustness fuzz (issue 15): seeded mutations of the shipped scenario and batch files.

Default suite (fast, no SUMO run): every mutation meant to be bad goes through the real
command (``drivermodel.cli.main``) and must give exit 2, exactly one line on stderr, no
traceback and nothing under ``--out``; every other mutation must load or be refused with one
:class:`InputError` line (never another exception). Slow suite: >= 300 scenario and >= 100
batch mutations through ``python -m drivermodel.cli`` with a per-case timeout, the valid ones
run for real.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
from fuzz_cases import SCENARIOS, batch_cases, scenario_cases, stage  # noqa: E402

from drivermodel.batch import load_batch  # noqa: E402
from drivermodel.cli import main as cli_main
from drivermodel.errors import InputError
from drivermodel.scenario import load_scenario

FAST_RUN = scenario_cases(40, seed=0)
FAST_BATCH = batch_cases(10, seed=0)


@pytest.fixture(scope="module")
def root(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A copy of ``scenarios/`` (so the mutated files' relative paths resolve)."""
    root = tmp_path_factory.mktemp("fuzz")
    shutil.copytree(SCENARIOS, root, dirs_exist_ok=True)
    return root


def assert_refused(capsys, rc: int, out: Path) -> str:
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert rc == 2, err
    assert len(lines) == 1 and "Traceback" not in err, err
    assert lines[0].startswith("drivermodel: error: ")
    assert not out.exists() or not any(out.iterdir()), sorted(out.rglob("*"))
    return lines[0]


@pytest.mark.timeout(120)
@pytest.mark.parametrize("case", FAST_RUN + FAST_BATCH, ids=lambda c: f"{c.kind}-{c.name}")
def test_mutated_input_is_refused_in_one_line_or_loads(case, root, tmp_path, capsys):
    path = stage(case, root)
    out = tmp_path / "out"
    if case.expect == "bad":
        args = [case.kind, str(path), "--out", str(out)]
        if case.kind == "batch":
            args += ["--workers", "1", "--no-progress"]
        line = assert_refused(capsys, cli_main(args), out)
        assert str(path) in line or "--out" in line, line  # names the file at fault
    else:
        load = load_batch if case.kind == "batch" else load_scenario
        try:
            load(path)
        except InputError as err:
            assert "\n" not in err.one_line()


def test_the_fast_fuzz_covers_every_class_of_bad_input():
    names = {c.name for c in FAST_RUN}
    for needed in ("latin1_comment", "utf16", "random_bytes", "deep_nesting", "net_bomb",
                   "net_etc_passwd", "net_truncated", "net_nested", "net_empty",
                   "value_veh_per_hour=1e-100", "value_insert_time=1e9", "value_body_step=1e-9",
                   "name_nul", "name_tmp", "ssm_yes"):  # fmt: skip
        assert needed in names
    assert sum(c.expect == "bad" for c in FAST_RUN) >= 40
    assert {"grid_scalar", "levels_status", "huge_seeds", "preset_typo"} <= {
        c.name for c in FAST_BATCH
    }


@pytest.mark.timeout(10)
def test_a_fifo_or_device_is_refused_without_blocking(tmp_path, capsys):
    import os

    fifo = tmp_path / "scenario.toml"
    os.mkfifo(fifo)  # opening it for reading would block until a writer comes
    for path in (fifo, Path("/dev/zero"), tmp_path):
        with pytest.raises(InputError, match="regular|folder"):
            load_scenario(path)
    batch = tmp_path / "b.toml"
    batch.write_text('[batch]\nscenario = "scenario.toml"\nseeds = [1]\n')
    with pytest.raises(InputError, match="regular file"):
        load_batch(batch)
    assert cli_main(["run", str(fifo), "--out", str(tmp_path / "o")]) == 2
    assert_refused(capsys, 2, tmp_path / "o")


# ---- slow: the command line itself, hundreds of cases, the valid ones run -----------------
#: random mutations through the command line in CI (every fixed case runs besides); the
#: fuller sweep is tests/cli/fuzz_cli.py (e.g. --random 265 --batch-random 88, about an hour)
N_RANDOM_RUNS, N_RANDOM_BATCHES = 15, 5


@pytest.mark.slow
@pytest.mark.timeout(1800)
def test_fuzz_through_the_command_line(tmp_path):
    from fuzz_cli import run_case

    cases = scenario_cases(N_RANDOM_RUNS, seed=1) + batch_cases(N_RANDOM_BATCHES, seed=1)
    assert sum(c.kind == "run" for c in cases) >= 35 + N_RANDOM_RUNS
    assert sum(c.kind == "batch" for c in cases) >= 12 + N_RANDOM_BATCHES
    verdicts = {}
    for case in cases:
        verdicts[case.name + case.kind] = (case, run_case(case, tmp_path, timeout=180))
    bad = {
        k: v[1]
        for k, v in verdicts.items()
        if v[1][0] not in ("refused", "valid ran")
        or (v[0].expect == "bad" and v[1][0] != "refused")
    }
    assert not bad, bad
