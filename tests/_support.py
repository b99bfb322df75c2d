"""Helpers shared by tests (importable because pytest puts tests/ on the path)."""

from __future__ import annotations

import os
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
#: the scenario the batch-file tests build their batches on
BATCH_BASE = REPO / "scenarios" / "allway_stop.toml"


def batch_file(folder: Path, body: str, base: Path = BATCH_BASE, name: str = "b.toml") -> Path:
    """A batch file ``folder/name`` of scenario ``base`` with ``body`` after its [batch] table."""
    path = folder / name
    path.write_text(f'[batch]\nname = "b"\nscenario = "{base}"\n{body}')
    return path


def one_line(capsys) -> str:
    """The one non-blank line a refused command wrote to stderr (no traceback)."""
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


def tree(folder: Path) -> dict[str, bytes]:
    """Every file under ``folder`` with its bytes (to show nothing changed)."""
    return {
        p.relative_to(folder).as_posix(): p.read_bytes() for p in folder.rglob("*") if p.is_file()
    }


def cli_env() -> dict[str, str]:
    """Environment for running ``python -m drivermodel.cli`` from a test, installed or not."""
    env = dict(os.environ)
    src = str(REPO / "src")
    env["PYTHONPATH"] = src + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    return env


def run_summaries(scenario: Path, grid: list[dict], out: Path, workers: int = 2) -> list[dict]:
    """Run ``scenario`` once per override dict in ``grid`` on ``workers`` processes (each its
    own libsumo) into ``out``; the run summaries, in grid order. Failed runs raise."""
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    jobs = [(str(scenario), over, str(out)) for over in grid]
    with ProcessPoolExecutor(workers, mp_context=mp.get_context("spawn")) as ex:
        summaries = list(ex.map(_run_one, jobs))
    bad = [s for s in summaries if s["status"] == "failed"]
    assert not bad, bad[0]["message"]
    return summaries


def _run_one(job: tuple[str, dict, str]) -> dict:
    from drivermodel.scenario import load_scenario
    from drivermodel.sim import run_scenario

    scenario, over, out = job
    return run_scenario(load_scenario(scenario, over), out).summary


def complete_run_folder(run_dir: Path) -> None:
    """The traces and geometry of the run-folder contract (``sim.run_files``) beside a
    hand-written ``summary.json``: two ego samples, one foe sample, one lane, one conflict
    zone and the reference path, the smallest folder every reader accepts."""
    import json

    import pandas as pd

    pd.DataFrame(
        {"t": [0.0, 0.1], "phase": ["waiting", "turning"], "x": [0.0, 0.1], "y": [0.0, 0.0],
         "psi": [0.0, 0.0], "speed": [0.0, 1.0]}
    ).to_parquet(run_dir / "timeseries.parquet")  # fmt: skip
    pd.DataFrame(
        {"t": [0.0], "id": ["f0"], "x": [5.0], "y": [5.0], "psi": [0.0], "speed": [1.0],
         "length": [5.0], "width": [1.8]}
    ).to_parquet(run_dir / "foes.parquet")  # fmt: skip
    geometry = {
        "lanes": {"a_0": [[-10.0, 0.0], [10.0, 0.0]]},
        "conflict_zones": [{"id": "z0", "polygon": [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]}],
        "reference_path": [[0.0, 0.0], [10.0, 0.0]],
    }
    (run_dir / "geometry.json").write_text(json.dumps(geometry))


def synthetic_folder(out: Path, n: int = 6) -> list[dict]:
    """A batch folder as ``drivermodel batch`` leaves it: plan.json, run folders (their
    ``summary.json``, hand-written), summary table."""
    import json

    from drivermodel.batch.store import write_summary

    plan = []
    for i in range(n):
        ph = "aggressive" if i % 2 else "conservative"
        rid = f"r{i}"
        d = out / "runs" / rid
        d.mkdir(parents=True)
        summary = {
            "run_id": rid, "status": "ok", "seed": i // 2, "scenario": "allway_stop",
            "network": "allway_stop", "accepted_gap_tta": 4.0 + i, "min_pet": 1.0 + i,
            "swing_width": 0.2 + 0.01 * i, "collision_sumo": False, "went": True,
        }  # fmt: skip
        (d / "summary.json").write_text(json.dumps(summary))
        plan.append({"run_id": rid, "labels": {"phenotype": ph}, "overrides": {}})
    (out / "plan.json").write_text(json.dumps(plan))
    write_summary(out, plan)
    return plan


def ramp_hold_back(t: float, ramp: float, peak: float) -> tuple[float, float, float]:
    """A scripted wheel target at t [s]: 0 -> peak [rad] in a minimum-jerk ramp of ramp [s],
    held 1 s, back to 0 in another ramp; (angle [rad], rate [rad/s], acceleration [rad/s^2])."""
    from drivermodel.body.regrip import min_jerk

    if t < ramp:
        s, ds, dds = min_jerk(t / ramp)
        return peak * s, peak * ds / ramp, peak * dds / ramp**2
    if t < ramp + 1.0:
        return peak, 0.0, 0.0
    s, ds, dds = min_jerk((t - ramp - 1.0) / ramp)
    return peak * (1 - s), -peak * ds / ramp, -peak * dds / ramp**2


def truncate(path: Path) -> None:
    """Cut a file to half its bytes (a damaged file: a write that stopped midway)."""
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])


def retype_column(path: Path, column: str, value: object) -> None:
    """Rewrite a Parquet trace with ``column`` holding ``value`` (another type) in every row."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pq.read_table(path)
    i = table.schema.get_field_index(column)
    pq.write_table(table.set_column(i, column, pa.array([value] * len(table))), path)
