"""One collision definition everywhere (issue 24), on a real run whose collision only the
footprints see: the four-way-stop demo, aggressive-weak, seed 10, with the per-arm control law
(``cmc``) and the wheel error handed to the arms unsaturated (the form before
``task_error_max``). Its arm loses the wheel
after the exit (``control_lost``) and the car, across the centre line, overlaps an oncoming
foe's footprint without SUMO reporting contact (measured 2026-12-25: ``collision_sumo``
false, ``collision_footprint`` true at 45.2 s). The summary, the one-line run report, the
plot's title, the viewer's status, the report and the four-way-stop table of docs/findings.md
all say "collision: yes", with its source and phase.
"""

from __future__ import annotations

import importlib.util
import json
import math
import shutil

import pandas as pd
import pytest

from _support import REPO
from drivermodel.cli import main as cli_main
from drivermodel.metrics.collision import collision_fields
from drivermodel.metrics.outcome import collided, collision_text
from drivermodel.scenario import load_scenario
from drivermodel.sim import run_scenario

SCEN = REPO / "scenarios"
#: the wheel error handed to the arms unsaturated (``task_error_max`` above pi, the former
#: form): with the default saturation at 1 rad this run keeps its lane and collides with nothing
CASE = {
    "driver.params.preset": "aggressive-weak",
    "run.seed": 10,
    "driver.params.body.task_error_max": 1e6,
    "driver.params.body.control_law": "cmc",  # the per-arm law, whose rim target aliases
}


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory):
    r = run_scenario(
        load_scenario(SCEN / "coupled_allway.toml", CASE), tmp_path_factory.mktemp("c")
    )
    assert r.status != "failed", r.message
    return r


def test_the_summary_has_one_answer(run) -> None:
    s = run.summary
    # the case: a collision the footprints see and SUMO does not
    assert s["collision_footprint"] is True and s["collision_sumo"] is False
    assert s["status"] == "ok"  # SUMO's view, kept as the status always was
    assert s["collision"] is True and collided(s)
    assert s["collision_source"] == "footprint"
    assert s["t_collision"] == s["t_collision_footprint"] and s["t_collision_sumo"] is None
    # after the exit: past the junction exit along the path, or handed back to SUMO
    assert s["collision_phase"] == "after_exit"
    assert s["t_collision"] > s["t_go"]
    assert collision_text(s) == f"yes (footprint, after the exit, t={s['t_collision']:.2f} s)"


def test_the_phase_from_the_trace() -> None:
    ts = pd.DataFrame(
        {
            "t": [0.0, 1.0, 2.0, 3.0, 4.0],
            "phase": ["approaching", "waiting", "turning", "turning", "exited"],
            "path_s": [0.0, 5.0, 10.0, 30.0, 40.0],
        }
    )
    geo = {"junction_exit_s": 25.0}
    phases = [
        collision_fields(True, t, False, None, ts, geo)["collision_phase"]
        for t in (0.5, 1.5, 2.5, 3.0, 4.0, 9.0)
    ]
    assert phases == [
        "approaching",
        "approaching",
        "turning",
        "after_exit",
        "after_exit",
        "after_exit",
    ]
    both = collision_fields(True, 3.0, True, 2.5, ts, geo)
    assert both["collision_source"] == "both" and both["t_collision"] == 2.5
    none = collision_fields(False, None, False, math.nan, ts, geo)
    assert none == {
        "collision": False,
        "collision_source": "",
        "collision_phase": "",
        "t_collision": none["t_collision"],
    }
    assert math.isnan(none["t_collision"])


def test_every_consumer_gives_the_same_answer(run, tmp_path, capsys) -> None:
    s = run.summary
    answer = f"collision: {collision_text(s)}"
    assert answer.startswith("collision: yes (footprint")
    # the one-line run report of drivermodel run (the same scenario and seed)
    scenario = tmp_path / "case.toml"
    text = (SCEN / "coupled_allway.toml").read_text()
    text = text.replace(
        'preset = "neutral-weak"',
        'preset = "aggressive-weak"\nbody = { task_error_max = 1e6, control_law = "cmc" }',
    ).replace("seed = 1\n", "seed = 10\n")
    scenario.write_text(text)
    assert cli_main(["run", str(scenario), "--out", str(tmp_path / "o")]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith(f"run {run.run_dir.name}: ")
    assert any(line.strip().startswith(answer + "  exit edge") for line in lines), lines
    # the plot's title
    from drivermodel.plotting import run_figure

    title = run_figure(run.run_dir).axes[0].get_title()
    assert answer in title.splitlines()
    # the viewer's status
    from drivermodel.view.data import build_payload

    meta = build_payload(run.run_dir)["meta"]
    assert f"collision: {meta['collision_text']}" == answer
    # the report: its runs table and its collision event read the same answer
    batch = tmp_path / "batch"
    (batch / "runs").mkdir(parents=True)
    shutil.copytree(run.run_dir, batch / "runs" / run.run_dir.name)
    row = {k: v for k, v in s.items() if not isinstance(v, dict | list)}
    pd.DataFrame([{**row, "run_dir": f"runs/{run.run_dir.name}"}]).to_parquet(
        batch / "summary.parquet", index=False
    )
    out = tmp_path / "report"
    assert cli_main(["report", str(batch), "--out", str(out)]) == 0
    page = (out / "report.html").read_text()
    runs = page[page.index("<h2>Runs") :]
    assert collision_text(s) in runs
    from drivermodel.report.tables import run_events

    assert run_events(pd.DataFrame([row]))["collision"].tolist() == [True]
    # the four-way-stop table of docs/findings.md (analysis/coupled_findings.py)
    spec = importlib.util.spec_from_file_location(
        "coupled_findings", REPO / "analysis" / "coupled_findings.py"
    )
    findings = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(findings)
    table = findings.allway_table({"aggressive-weak": {10: json.loads(json.dumps(s))}})
    head, _, cells = (line.split("|")[1:-1] for line in table.splitlines())
    col = {h.strip(): c.strip() for h, c in zip(head, cells, strict=True)}
    assert col["collisions"] == "1" and col["lost control"] == "1"
