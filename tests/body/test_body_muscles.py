"""Thelen 2003 curves at their published points; activation models vs their step responses."""

import math

import numpy as np
import pytest

from drivermodel.body.muscles import (
    ACTIVATION_MODELS,
    MuscleArrays,
    activation_kernel,
    activation_step_analytic,
    contraction_kernel,
    f_active_length,
    f_passive,
    f_tendon,
    f_velocity,
    param_block,
    thelen_step_time,
)


def test_thelen_curves_published_values() -> None:
    # active force-length: 1 at optimum, exp(-1) at l~ = 1 +- sqrt(gamma)
    assert f_active_length(1.0, 0.45) == pytest.approx(1.0)
    assert f_active_length(1.0 + math.sqrt(0.45), 0.45) == pytest.approx(math.exp(-1.0))
    # passive: 0 at optimum, 1 at the strain eps0_M (Thelen: 0.6 young adults)
    assert f_passive(1.0, 5.0, 0.6) == 0.0
    assert f_passive(1.6, 5.0, 0.6) == pytest.approx(1.0)
    # tendon: F_toe = 0.33 at eps_toe = 0.609 eps0, ~1 at eps0 (0.04), linear above
    assert f_tendon(0.609 * 0.04, 0.04) == pytest.approx(0.33)
    assert f_tendon(0.04, 0.04) == pytest.approx(1.0, abs=1e-3)
    assert f_tendon(0.0, 0.04) == 0.0
    # force-velocity: 1 isometric, 0 at -v_max (a = 1), -> F_len when lengthening fast
    assert f_velocity(0.0, 1.0, 1.0, 0.25, 1.4) == pytest.approx(1.0)
    assert f_velocity(-1.0, 1.0, 1.0, 0.25, 1.4) == pytest.approx(0.0)
    assert f_velocity(1e6, 1.0, 1.0, 0.25, 1.4) == pytest.approx(1.4, rel=1e-4)
    # max shortening speed scales with activation, (0.25 + 0.75 a) v_max
    assert f_velocity(-0.625, 0.5, 1.0, 0.25, 1.4) == pytest.approx(0.0, abs=1e-12)


def _step_response(code: int, a0: float, u: float, dt: float, n: int) -> np.ndarray:
    a = np.array([a0])
    out = []
    for _ in range(n):
        activation_kernel(code, dt, np.array([u]), a, 0.01, 0.04, 0.0)
        out.append(a[0])
    return np.array(out)


@pytest.mark.parametrize("model", ["paper", "zajac"])
@pytest.mark.parametrize("a0,u", [(0.01, 1.0), (0.8, 0.05), (0.2, 0.6), (0.6, 0.2)])
def test_activation_matches_its_closed_form_step_response(model: str, a0: float, u: float) -> None:
    dt, n = 1e-3, 200
    out = _step_response(ACTIVATION_MODELS[model], a0, u, dt, n)
    t = dt * np.arange(1, n + 1)
    expected = activation_step_analytic(model, t, a0, u, 0.01, 0.04)
    np.testing.assert_allclose(out, expected, rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize(
    "model,a0,u,tau",
    [
        # paper eq 9: tau = (tau_a - tau_d) u + tau_d rising, tau_d falling (issue 14's numbers)
        ("paper", 0.0, 0.5, (0.01 - 0.04) * 0.5 + 0.04),  # 25 ms
        ("paper", 0.0, 1.0, 0.01),  # tau_a at full excitation
        ("paper", 0.9, 0.2, 0.04),  # 40 ms: deactivation is tau_d whatever u
        ("paper", 0.9, 0.0, 0.04),
        # Zajac 1989: rate (1/tau_a - 1/tau_d) u + 1/tau_d
        ("zajac", 0.0, 0.5, 1.0 / (75.0 * 0.5 + 25.0)),  # 16 ms
        ("zajac", 0.9, 0.2, 1.0 / (75.0 * 0.2 + 25.0)),  # 25 ms
    ],
)
def test_activation_time_constant_of_a_step(model: str, a0: float, u: float, tau: float) -> None:
    """After one time constant the activation has covered 1 - 1/e of the step (first order)."""
    dt = 1e-6
    n = int(round(tau / dt))
    a = _step_response(ACTIVATION_MODELS[model], a0, u, tau / n, n)[-1]
    assert (a - a0) / (u - a0) == pytest.approx(1.0 - math.exp(-1.0), rel=1e-9)


def test_paper_and_zajac_differ_where_the_issue_says() -> None:
    """The paper's form (eq 8-9) is not Zajac's: 25 vs 16 ms rising to 0.5, 40 vs 25 ms falling
    to 0.2 (tau_a = 0.01 s, tau_d = 0.04 s); they agree only at u = 1 (both tau_a)."""
    t = np.array([0.02])
    paper = activation_step_analytic("paper", t, 0.0, 0.5, 0.01, 0.04)[0]
    zajac = activation_step_analytic("zajac", t, 0.0, 0.5, 0.01, 0.04)[0]
    assert paper == pytest.approx(0.5 * (1 - math.exp(-0.02 / 0.025)))
    assert zajac == pytest.approx(0.5 * (1 - math.exp(-0.02 / 0.016)))
    full = [activation_step_analytic(m, t, 0.0, 1.0, 0.01, 0.04)[0] for m in ("paper", "zajac")]
    assert full[0] == pytest.approx(full[1], rel=1e-12)


def test_no_closed_form_for_thelen() -> None:
    with pytest.raises(ValueError, match="thelen_step_time"):
        activation_step_analytic("thelen", np.array([0.01]), 0.0, 1.0, 0.01, 0.04)


def test_thelen_activation_matches_implicit_solution() -> None:
    dt, a0, u = 1e-5, 0.05, 0.9
    a = np.array([a0])
    ts, values = [], []
    for k in range(1, 3001):
        activation_kernel(ACTIVATION_MODELS["thelen"], dt, np.array([u]), a, 0.01, 0.04, 0.0)
        if k % 300 == 0:
            ts.append(k * dt)
            values.append(a[0])
    np.testing.assert_allclose(thelen_step_time(np.array(values), a0, u, 0.01), ts, rtol=2e-3)


def _one_muscle():
    arr = {
        k: np.array([v])
        for k, v in dict(
            f_max=600.0,
            l_opt=0.11,
            l_slack=0.1,
            height=0.11 * math.sin(0.2),
            v_max=10.0,
            a_f=0.3,
            f_len=1.8,
            gamma=0.5,
            k_pe=4.0,
            eps0_m=0.6,
            eps0_t=0.033,
        ).items()
    }
    return arr


def _block(p: dict) -> np.ndarray:
    return param_block(MuscleArrays(**p))


def test_elastic_tendon_reaches_force_equilibrium() -> None:
    p = _one_muscle()
    out = [np.zeros(1) for _ in range(4)]
    l_m = np.array([0.11])
    a = np.array([0.5])
    for _ in range(500):  # hold the musculotendon length: the fibre settles
        contraction_kernel(1, 1e-3, a, np.array([0.215]), np.zeros(1), l_m, _block(p), *out)
    force = out[0][0]
    ca = math.sqrt(1 - (p["height"][0] / l_m[0]) ** 2)
    fibre = (
        600.0
        * (0.5 * f_active_length(l_m[0] / 0.11, 0.5) + f_passive(l_m[0] / 0.11, 4.0, 0.6))
        * ca
    )
    assert force == pytest.approx(fibre, rel=1e-5)
    assert abs(out[3][0]) < 1e-6  # fibre at rest


def test_rigid_tendon_force_is_kf_a_plus_passive() -> None:
    p = _one_muscle()
    out = [np.zeros(1) for _ in range(4)]
    a = np.array([0.7])
    contraction_kernel(0, 1e-3, a, np.array([0.23]), np.zeros(1), np.zeros(1), _block(p), *out)
    force, k_f, f_p, _ = (o[0] for o in out)
    assert force == pytest.approx(k_f * 0.7 + f_p, rel=1e-12)  # eq 30 at zero velocity
