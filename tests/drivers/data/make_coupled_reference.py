"""Write the coupled driver's fixed-seed reference traces (``coupled_reference_*.csv.gz``).

Generated once by the code *before* the compiled body step of issue 17 (commit 1cde531 of
main); ``tests/drivers/test_coupled_reference.py`` holds the current code to these traces.
Rerun only on a deliberate change of the model's results:

    python tests/drivers/data/make_coupled_reference.py
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import pandas as pd

from drivermodel.scenario import load_scenario
from drivermodel.sim import run_scenario

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[2]
#: (scenario, overrides): a two-way-stop left turn (two hands, no regrip) and the tight
#: default-corner left turn with hand-over-hand regrips and curvature preview
CASES = {
    "twoway": (
        "coupled_twoway.toml",
        {
            "run.seed": 6,
            "run.duration": 20.0,
            "driver.params.preset": "aggressive-strong",
            # the decision model these traces were written with (the shipped `aggressive`
            # until issue 14 replaced it with the fitted end of the participants' spread)
            "driver.params.phenotype": "aggressive_illustrative",
        },
    ),
    "tight_left": ("coupled_allway_default_left.toml", {"run.seed": 1, "run.duration": 20.0}),
}
COLUMNS = (
    "t", "x", "y", "psi", "speed", "wheel_angle", "wheel_rate", "pedal", "lateral_offset",
    "dv", "go_signal", "q_shoulder", "q_elbow", "act_r_DELT1", "act_l_BIClong", "rim_angle_l",
)  # fmt: skip


#: the path form the references were written with: the wrap geometry at every body step (the
#: default until 2026-12-24, when the table in the joint angles became it)
GEOMETRY = {"driver.params.body.muscle_paths": "geometry"}
#: the task the references were written with: the wheel error handed to the arms unsaturated
#: (``task_error_max`` above pi; the default saturates it at 1 rad since 2026-12-25)
UNSATURATED = {"driver.params.body.task_error_max": 1e6}
#: the control law the references were written with: the per-arm task law (``cmc``, the
#: default until the closed-chain ``constrained`` law became it, 2026-12-25)
PER_ARM = {"driver.params.body.control_law": "cmc"}


def trace(name: str, extra: dict | None = None) -> pd.DataFrame:
    """The case's trace (``COLUMNS``) with the scenario's defaults and ``extra`` overrides."""
    scenario, overrides = CASES[name]
    s = load_scenario(
        REPO / "scenarios" / scenario, {"output.ssm": False, **overrides, **(extra or {})}
    )
    with tempfile.TemporaryDirectory() as tmp:
        r = run_scenario(s, tmp)
        if r.status == "failed":
            raise RuntimeError(r.message)
        ts = pd.read_parquet(Path(r.run_dir) / "timeseries.parquet")
    return ts[list(COLUMNS)].reset_index(drop=True)


if __name__ == "__main__":
    for case in CASES:
        out = HERE / f"coupled_reference_{case}.csv.gz"
        trace(case, {**GEOMETRY, **UNSATURATED, **PER_ARM}).to_csv(
            out, index=False, float_format="%.17g"
        )
        print(out)
