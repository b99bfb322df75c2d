"""The coupled driver's fixed-seed traces equal the references written by the code before the
compiled body step (issue 17).

That step solves the constrained multibody exactly (``body/planar.py``) where Pinocchio's
``constraintDynamics`` ran a proximal solve, and computes the controller's terms in its own
order: the same accelerations within ~1e-12 (``tests/body/test_body_planar.py``). The
activation QP, solved to piqp's tolerance (eps_abs 2e-9, activations within ~1e-7 of the exact
optimum, ``body/qp.py``), turns such round-off into differences of its own accuracy, so the
traces are not equal bit for bit: measured, every column within 3e-7 on the two-way turn and
within 3e-6 on the tight turn with its regrips (the wheel rate, whose scale is ~3 rad/s), the
swing within 1e-7 m. Held here: every column within ``TOL`` = 2e-5, the lateral offset (the
swing's source) within ``TOL_SWING`` = 1e-5 m (issue 17 asks for the swing within 1 mm). These
runs take the muscle paths from the wrap geometry, as the references did.

The default muscle paths since 2026-12-24 come from a table in the joint angles
(``muscle_paths = "table"``, ``body/paths.py``): moment arms within 0.023 mm of the geometry's,
so the traces move by more than round-off. Measured against the same references: the swing
within 2.2 um (two-way) and 2.7 um (tight turn), the lateral offset within 1.5e-5 m and
5.8e-5 m at every sample; the other columns within 5e-3 of their scale (the tight turn's
regrips shift by a body step or so). Held for the default: the same number of samples, the
swing within ``TOL_SWING_TABLE`` = 1e-5 m and the lateral offset within ``TOL_OFFSET_TABLE`` =
2e-4 m at every sample.

Both tests give the arms the wheel error unsaturated, as when the references were written
(``UNSATURATED``: ``task_error_max`` above pi); the default saturates it at 1 rad, which
changes the two-way turn (``tests/body/test_body_task_error.py``), and the per-arm control law
they were written with (``PER_ARM``: ``control_law = "cmc"``; the default closed-chain law,
``body/constrained.py``, drives every turn differently).

The references (``data/coupled_reference_*.csv.gz``, ``data/make_coupled_reference.py``) were
written by main 1cde531, whose recorded ``wheel_rate`` lagged one sample (issue 16: the
driver's ``trace()`` set it after the loop had read it). The fixed driver records the rate of
its own sample, so its ``wheel_rate`` equals the reference's next row, and the first row's is
the body's rate at the start (0).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

DATA = Path(__file__).resolve().parent / "data"
TOL = 2e-5  # [column units] (module docstring)
TOL_SWING = 1e-5  # [m]
TOL_SWING_TABLE = 1e-5  # [m] the default path form's swing (module docstring)
TOL_OFFSET_TABLE = 2e-4  # [m] the default path form's lateral offset at every sample


def _maker():
    spec = importlib.util.spec_from_file_location("make_ref", DATA / "make_coupled_reference.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("case", ["twoway", "tight_left"])
def test_fixed_seed_trace_equals_the_reference(case: str) -> None:
    ref = pd.read_csv(DATA / f"coupled_reference_{case}.csv.gz")
    maker = _maker()
    new = maker.trace(case, {**maker.GEOMETRY, **maker.UNSATURATED, **maker.PER_ARM})
    assert len(new) == len(ref), (len(new), len(ref))
    for col in ref.columns:
        if col == "wheel_rate":
            continue
        np.testing.assert_allclose(new[col], ref[col], rtol=0.0, atol=TOL, err_msg=col)
    # the recorded wheel rate is the sample's own (the reference lags it by one row)
    rate_new, rate_ref = new["wheel_rate"].to_numpy(), ref["wheel_rate"].to_numpy()
    np.testing.assert_allclose(rate_new[:-1], rate_ref[1:], rtol=0.0, atol=TOL)
    assert rate_new[0] == 0.0
    assert np.max(np.abs(rate_new[:-1] - rate_ref[:-1])) > 0.1  # the lag was real: it differs
    # the swing: the largest outward (right of the path, a left turn) offset
    swing_new, swing_ref = -new["lateral_offset"].min(), -ref["lateral_offset"].min()
    assert swing_ref > 0.1
    assert abs(swing_new - swing_ref) < TOL_SWING, (swing_new, swing_ref)
    np.testing.assert_allclose(new["lateral_offset"], ref["lateral_offset"], atol=TOL_SWING)


@pytest.mark.parametrize("case", ["twoway", "tight_left"])
def test_the_default_table_paths_swing_within_10_um_of_the_reference(case: str) -> None:
    ref = pd.read_csv(DATA / f"coupled_reference_{case}.csv.gz")
    maker = _maker()
    new = maker.trace(
        case, {**maker.UNSATURATED, **maker.PER_ARM}
    )  # the default muscle paths: from the table
    assert len(new) == len(ref), (len(new), len(ref))
    offset_new, offset_ref = new["lateral_offset"].to_numpy(), ref["lateral_offset"].to_numpy()
    assert not np.array_equal(offset_new, offset_ref)  # the table is in use: not the geometry
    swing_new, swing_ref = -offset_new.min(), -offset_ref.min()
    assert abs(swing_new - swing_ref) < TOL_SWING_TABLE, (swing_new, swing_ref)
    np.testing.assert_allclose(offset_new, offset_ref, rtol=0.0, atol=TOL_OFFSET_TABLE)
