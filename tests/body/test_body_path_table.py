"""Muscle paths from the table (``muscle_paths = "table"``, issue 17) against the wrap geometry:
exact at the nodes, within measured tolerances between them, moment arms that are the
derivative of the interpolated length, the geometry wherever the table does not answer, and a
coupled left turn in real SUMO that swings within 1 mm of the geometry's."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from drivermodel.body.body import Body
from drivermodel.body.muscle_set import default_muscles
from drivermodel.body.params import BodyParams
from drivermodel.body.paths import TABLE_BOX, TH_STEP, MusclePaths, path_table, table_path_kernel
from drivermodel.errors import InputError

REPO = Path(__file__).resolve().parents[2]
STEP = math.radians(1.0)  # [rad] the default grid step


@pytest.fixture(scope="module")
def paths() -> MusclePaths:
    return MusclePaths(default_muscles(), 1)


@pytest.fixture(scope="module")
def table(paths: MusclePaths):
    return path_table(paths, STEP)


def _geometry(paths: MusclePaths, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    paths.update(q.reshape(1, 2), np.zeros((1, 2)))
    return paths.length.copy(), paths.dl_dq.copy()


def _table(table, q: np.ndarray, qd: np.ndarray | None = None):
    (nodes, valid), header = table
    m = nodes.shape[2]
    out = np.zeros(m), np.zeros(m), np.zeros((m, 2))
    qd = np.zeros((1, 2)) if qd is None else qd.reshape(1, 2)
    ok = table_path_kernel(q.reshape(1, 2), qd, nodes, valid, header, *out)
    return ok, *out


def test_exact_at_the_nodes(paths, table) -> None:
    (nodes, _), header = table
    rng = np.random.default_rng(0)
    for _ in range(30):
        i, j = rng.integers(0, nodes.shape[0] - 1), rng.integers(0, nodes.shape[1] - 1)
        q = np.array([TABLE_BOX[0] + i * header[TH_STEP], TABLE_BOX[2] + j * header[TH_STEP]])
        ok, length, _, dl = _table(table, q)
        if not ok:  # a cell left to the geometry
            continue
        lg, dg = _geometry(paths, q)
        np.testing.assert_allclose(length, lg, rtol=0, atol=1e-15)
        np.testing.assert_allclose(dl, dg, rtol=1e-12, atol=1e-15)


def test_within_the_measured_tolerances_between_the_nodes(paths, table) -> None:
    """Over the whole box (``analysis/path_tables.py`` measured 0.07 um and 0.023 mm at most
    at 1 degree; the largest moment arm is 61 mm)."""
    rng = np.random.default_rng(1)
    lo0, hi0, lo1, hi1 = TABLE_BOX
    n_table = 0
    for _ in range(600):
        q = np.array([rng.uniform(lo0, hi0), rng.uniform(lo1, hi1)])
        ok, length, _, dl = _table(table, q)
        if not ok:
            continue
        n_table += 1
        lg, dg = _geometry(paths, q)
        assert np.abs(length - lg).max() < 2e-7  # [m]
        assert np.abs(dl - dg).max() < 5e-5  # [m/rad]
    assert n_table > 580  # only the cells across a jump of l(q) are left to the geometry


def test_moment_arms_are_the_derivative_of_the_tabulated_length(table) -> None:
    rng = np.random.default_rng(2)
    h = 1e-6
    for _ in range(20):
        q = np.array([rng.uniform(1.2, 2.3), rng.uniform(0.5, 2.2)])
        ok, _, vel, dl = _table(table, q, qd=np.array([0.7, -1.3]))
        assert ok
        for k in range(2):
            e = np.zeros(2)
            e[k] = h
            lp, lm = _table(table, q + e)[1], _table(table, q - e)[1]
            np.testing.assert_allclose(dl[:, k], (lp - lm) / (2 * h), atol=1e-8)
        np.testing.assert_allclose(vel, dl @ np.array([0.7, -1.3]), atol=1e-15)


def test_the_jump_where_the_triceps_enter_their_wrap_is_left_to_the_geometry(paths, table):
    """At ~146.5 deg of elbow flexion the triceps' path point enters the wrap circle and l(q)
    jumps; interpolating across it would be off by ~30 mm of moment arm. Those cells (and no
    others) are left to the geometry."""
    (_, valid), header = table
    rows = np.flatnonzero((valid == 0).any(0))
    elbow = np.degrees(TABLE_BOX[2] + header[TH_STEP] * rows)
    assert len(rows) == 1 and 145.0 <= elbow[0] <= 147.0, elbow
    assert (valid[:, rows[0]] == 0).all()
    q = np.array([1.5, math.radians(146.6)])
    ok, *_ = _table(table, q)
    assert not ok
    below, above = (
        _geometry(paths, np.array([1.5, math.radians(146.0)]))[0],
        _geometry(paths, np.array([1.5, math.radians(147.0)]))[0],
    )
    assert np.abs(above - below).max() > 1e-4  # the jump is real: > 0.1 mm of length


def test_outside_the_box_the_kernel_writes_nothing(table) -> None:
    for q in ([TABLE_BOX[0] - 0.01, 1.0], [1.0, TABLE_BOX[3] + 0.01]):
        (nodes, valid), header = table
        m = nodes.shape[2]
        out = np.full(m, 7.0), np.full(m, 7.0), np.full((m, 2), 7.0)
        qa = np.array([q])
        assert not table_path_kernel(qa, np.zeros((1, 2)), nodes, valid, header, *out)
        assert all((o == 7.0).all() for o in out)


def test_a_body_outside_the_box_steps_exactly_as_with_the_geometry() -> None:
    """An elbow fully extended (q elbow < 5 deg): the table does not answer and the body's
    step takes the geometry's paths, to the bit (one step: the grips then pull the arm back
    into the box)."""
    bodies = [Body(BodyParams(two_hands=True, muscle_paths=m)) for m in ("geometry", "table")]
    for b in bodies:
        b.q[4] = math.radians(2.0)  # the left elbow outside the box
        b.a_tilde[:] = 0.05
        b.step(1e-3, 0.0)
    np.testing.assert_array_equal(bodies[0].q, bodies[1].q)
    np.testing.assert_array_equal(bodies[0].paths.dl_dq, bodies[1].paths.dl_dq)
    np.testing.assert_array_equal(bodies[0].activations, bodies[1].activations)
    for b in bodies:  # inside the box the two differ (the table answers)
        b.q[4] = math.radians(60.0)
        b.step(1e-3, 0.0)
    assert not np.array_equal(bodies[0].paths.dl_dq, bodies[1].paths.dl_dq)


def test_a_wheel_turn_with_the_table_follows_the_geometrys_within_1e_6_rad() -> None:
    """3 s of the arms turning the wheel to 0.5 rad: the two path forms stay together."""
    bodies = [Body(BodyParams(two_hands=True, muscle_paths=m)) for m in ("geometry", "table")]
    for b in bodies:
        b.set_wheel_target(0.5, 0.0, 0.0)
    worst = 0.0
    for i in range(3000):
        for b in bodies:
            if i % 10 == 0:
                b.control(0.0)
            b.step(1e-3, 0.0)
        worst = max(worst, abs(bodies[0].wheel_angle - bodies[1].wheel_angle))
    assert 0.0 < worst < 1e-6  # [rad] (the paths differ, by ~1e-8 of the geometry's)
    assert abs(bodies[1].wheel_angle - 0.5) < 0.01


def test_a_bad_muscle_paths_value_is_refused_with_its_field() -> None:
    from drivermodel.scenario import load_scenario

    with pytest.raises(InputError) as err:
        load_scenario(
            REPO / "scenarios" / "coupled_twoway.toml",
            {"driver.params.body.muscle_paths": "spline"},
        )
    line = err.value.one_line()
    assert "driver.params.body.muscle_paths" in line and "'geometry', 'table'" in line


@pytest.mark.parametrize("preset", ["aggressive-strong", "conservative-weak"])
def test_a_coupled_left_turn_swings_within_1_mm_of_the_geometrys(tmp_path, preset) -> None:
    """Real SUMO, the Fig 10 measures' seed (6): the same decision, the swing and the time at
    maximum intensity within 1 mm and one traffic step of the geometry's."""
    from drivermodel.scenario import load_scenario
    from drivermodel.sim import run_scenario

    out = {}
    for form in ("geometry", "table"):
        s = load_scenario(
            REPO / "scenarios" / "coupled_twoway.toml",
            {
                "run.seed": 6,
                "run.duration": 30.0,
                "output.ssm": False,
                "driver.params.preset": preset,
                "driver.params.body.muscle_paths": form,
            },
        )
        r = run_scenario(s, tmp_path / form)
        assert r.status == "ok", r.message
        out[form] = r.summary
    g, t = out["geometry"], out["table"]
    assert g["t_go"] == t["t_go"]
    assert abs(g["swing_out"] - t["swing_out"]) < 1e-3  # [m]
    assert abs(g["time_at_max_intensity"] - t["time_at_max_intensity"]) <= 0.05 + 1e-9  # [s]
