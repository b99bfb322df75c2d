"""What a newcomer meets first (issue 17): plain-text help, the run summary's wording, a run
without warnings and from any folder, the warm-up, and no test or source that needs a folder
outside the repository."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from _support import cli_env
from drivermodel.cli import build_parser, plain_text
from drivermodel.cli.run import _gap_text
from drivermodel.cli.warmup import packaged_demo

REPO = Path(__file__).resolve().parents[2]


def _cli(args: list[str], cwd: Path, env: dict[str, str] | None = None):
    return subprocess.run(
        [sys.executable, "-m", "drivermodel.cli", *args],
        cwd=cwd,
        env=env or cli_env(),
        capture_output=True,
        text=True,
        timeout=600,
    )


# --- --help ---------------------------------------------------------------------------------
def _helps() -> dict[str, str]:
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a.choices, dict))
    helps = {"drivermodel": parser.format_help()}
    helps.update({name: p.format_help() for name, p in sub.choices.items()})
    return helps


def test_every_help_is_plain_text():
    helps = _helps()
    assert {"warm-up", "run", "plot", "view", "fit", "batch", "report"} <= set(helps)
    for name, text in helps.items():
        assert "`" not in text, (name, text)
        assert not re.search(r":[a-z]+:", text.replace("default:", "")), (name, text)
    # the content survives: the markup is dropped, not the words inside it
    assert "drivermodel run SCENARIO [--out DIR] [--seed N]: one run" in " ".join(
        helps["run"].split()
    )
    assert "RUN_DIR/view.html" in helps["view"]


def test_fit_help_lists_the_decision_models_fittable_parameters():
    """``--free``'s help is completed when shown (``LazyHelpParser``): the names the decision
    model declares, and the per-participant default."""
    from drivermodel.cognition.fitting import FIT_PARAMETERS, PARTICIPANT_FREE

    text = " ".join(_helps()["fit"].split())
    assert f"(the published model's: {list(FIT_PARAMETERS)})" in text
    assert f"{','.join(PARTICIPANT_FREE)} per participant" in text


#: what the simulator imports; the help and a refused input wait for none of it
SIMULATOR_MODULES = ("pinocchio", "libsumo", "piqp", "dask", "distributed", "pandas", "matplotlib")
_IMPORTED = (
    "import sys\n"
    "from drivermodel.cli import main\n"
    "try:\n"
    "    code = main(sys.argv[1:])\n"
    "except SystemExit as e:\n"
    "    code = e.code\n"
    "print(code, *sorted(m for m in sys.modules if '.' not in m), file=sys.stderr)\n"
)


@pytest.mark.parametrize(
    "args,code,none_of",
    [
        (["--help"], 0, (*SIMULATOR_MODULES, "numba", "scipy", "pydantic")),
        # the decision model reads its trials with pandas; the body and the traffic stay out
        (["fit", "--help"], 0, ("pinocchio", "libsumo", "piqp", "dask", "matplotlib")),
        (["run", "BAD"], 2, SIMULATOR_MODULES),
        (["batch", "BAD"], 2, SIMULATOR_MODULES),
    ],
)
def test_help_and_a_refused_file_do_not_import_the_simulator(tmp_path, args, code, none_of):
    """The help comes in a fraction of a second and a bad file is refused in about one (they
    took 2-3 s, importing the whole simulator first): the modules each one loaded."""
    bad = tmp_path / "bad.toml"
    bad.write_text("x = 1\n")
    argv = [str(bad) if a == "BAD" else a for a in args]
    p = subprocess.run(
        [sys.executable, "-c", _IMPORTED, *argv],
        env=cli_env(), capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    last = p.stderr.strip().splitlines()[-1].split()
    assert int(last[0]) == code, p.stderr
    loaded = set(last[1:])
    assert "drivermodel" in loaded
    assert not loaded & set(none_of), sorted(loaded & set(none_of))


def test_plain_text_drops_rst_markup_only():
    assert plain_text("``a b``: see :mod:`x.y` and `z`, 2 * 3") == "a b: see x.y and z, 2 * 3"
    assert plain_text(None) is None


# --- the run summary ------------------------------------------------------------------------
def test_gap_text_says_when_nothing_conflicted():
    inf = float("inf")
    text = _gap_text({"went": True, "accepted_gap_tta": inf, "accepted_gap_distance": inf})
    assert "no conflicting road user when it went" in text and "inf" not in text
    assert _gap_text({"went": True, "accepted_gap_tta": 8.94, "accepted_gap_distance": 123.6}) == (
        "accepted gap 8.94 s / 123.6 m"
    )
    assert _gap_text({"went": False, "accepted_gap_tta": None}) == "accepted gap - / -"


def test_gap_acceptance_run_without_conflict_and_without_sumo_warning(tmp_path):
    """The gap-acceptance demo: the driver lets the car pass, then goes with nothing in conflict.
    A stale SUMO_HOME in the user's environment must not make SUMO warn."""
    env = dict(cli_env(), SUMO_HOME=str(tmp_path / "not_sumo"))
    out = _cli(["run", str(REPO / "scenarios/gap_acceptance.toml"), "--out", "o"], tmp_path, env)
    assert out.returncode == 0, out.stderr
    assert "no conflicting road user when it went" in out.stdout
    assert "inf s" not in out.stdout
    assert "SUMO_HOME" not in out.stderr and "XML validation" not in out.stderr, out.stderr


def test_run_without_sumo_home_has_no_warning(tmp_path):
    env = cli_env()
    env.pop("SUMO_HOME", None)
    out = _cli(["run", str(REPO / "scenarios/allway_stop.toml"), "--out", "o"], tmp_path, env)
    assert out.returncode == 0, out.stderr
    assert "SUMO_HOME" not in out.stderr and "XML validation" not in out.stderr, out.stderr


def test_traffic_import_sets_sumo_home_from_the_wheel(tmp_path):
    env = dict(cli_env(), SUMO_HOME=str(tmp_path))
    code = "import os, drivermodel.traffic, sumo; print(os.environ['SUMO_HOME'] == sumo.SUMO_HOME)"
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=60
    )
    assert out.stdout.strip() == "True", out.stderr


# --- drivermodel run from any folder --------------------------------------------------------
def test_packaged_demo_is_the_repository_demo():
    demo = packaged_demo()
    assert demo.read_bytes() == (REPO / "scenarios/allway_stop.toml").read_bytes()
    net = demo.parent / "sumo_net/allway_stop/intersection.net.xml"
    assert net.read_bytes() == (REPO / "sumo_net/allway_stop/intersection.net.xml").read_bytes()


def test_run_with_no_argument_from_another_folder(tmp_path):
    assert not (tmp_path / "scenarios").exists()
    out = _cli(["run", "--out", "o"], tmp_path)
    assert out.returncode == 0, out.stderr
    assert f"scenario: {packaged_demo()} (the default)" in out.stdout
    (run_dir,) = (tmp_path / "o").iterdir()
    assert run_dir.name.startswith("allway_stop-s1-")
    assert (run_dir / "summary.json").is_file()


def test_run_with_no_argument_in_the_repository_uses_its_scenario(tmp_path):
    out = _cli(["run", "--out", str(tmp_path / "o")], REPO)
    assert out.returncode == 0, out.stderr
    assert "scenario: scenarios/allway_stop.toml (the default)" in out.stdout


# --- warm-up --------------------------------------------------------------------------------
def test_warm_up_runs_and_says_what_it_did(tmp_path):
    out = _cli(["warm-up"], tmp_path)
    assert out.returncode == 0, out.stderr
    m = re.search(r"muscle kernels are (compiled and cached|already cached) in \S+", out.stdout)
    assert m, out.stdout
    # it said "compiling" on stderr exactly when it compiled
    assert ("compiling the muscle kernels" in out.stderr) == (m.group(1) == "compiled and cached")


@pytest.mark.slow
def test_warm_up_compiles_once_and_a_coupled_run_then_compiles_nothing(tmp_path):
    env = dict(cli_env(), NUMBA_CACHE_DIR=str(tmp_path / "numba"))
    first = _cli(["warm-up"], tmp_path, env)
    assert first.returncode == 0, first.stderr
    assert "compiling the muscle kernels (first run only)..." in first.stderr
    assert "compiled and cached" in first.stdout
    # the demo batch's base scenario (two arms, coupled; its QP takes the fallback path, which
    # the warm-up's own run does not) needs nothing more
    run = _cli(["run", str(REPO / "scenarios/coupled_allway.toml"), "--out", "o"], tmp_path, env)
    assert run.returncode == 0, run.stderr
    assert "compiling" not in run.stderr, run.stderr
    again = _cli(["warm-up"], tmp_path, env)
    assert again.returncode == 0, again.stderr
    assert "already cached" in again.stdout and "compiling" not in again.stderr


# --- nothing outside the repository ---------------------------------------------------------
# a path into the sibling data folder, or up out of the repository from a file's parents
_SIBLING = re.compile(
    r"\.\./shared|/work/shared|[\"']shared[\"']|parents?(\[\d+\])?\s*/\s*[\"']\.\.[\"']"
)


def test_no_test_or_source_refers_to_a_sibling_folder():
    files = [
        *(REPO / "src").rglob("*.py"),
        *(REPO / "tests").rglob("*.py"),
        *(REPO / "tests").rglob("*.toml"),
        REPO / "pyproject.toml",
        REPO / ".ci" / "run",
    ]
    hits = [
        f"{f.relative_to(REPO)}:{i}: {line.strip()}"
        for f in files
        if f != Path(__file__).resolve()  # its patterns and their checks
        for i, line in enumerate(f.read_text().splitlines(), 1)
        if _SIBLING.search(line)
    ]
    assert not hits, "\n".join(hits)


def test_the_sibling_pattern_catches_the_old_uses():
    for line in (
        'SHARED = REPO.parent / "shared" / "data"',
        'MODEL = Path(__file__).resolve().parents[3] / ".." / "x"',
        "data = '../shared/data/a.csv'",
    ):
        assert _SIBLING.search(line), line
    assert not _SIBLING.search("Helpers shared by tests")
