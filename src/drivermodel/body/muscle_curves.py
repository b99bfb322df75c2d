"""Hill-type musculotendon units: Thelen 2003 curves and activation dynamics (eq 8-9).

Contraction (eq 10-14, 30) and the muscle bank: ``muscles``.

Curves (Thelen 2003, "Adjustment of muscle mechanics model parameters to simulate dynamic
contractions in older adults", J Biomech Eng 125: 70-77, as implemented in OpenSim's
Thelen2003Muscle; shape constants from arm26.osim):
- active force-length  f_L = exp(-(l~ - 1)^2 / gamma)                       (Thelen eq 4)
- passive force-length f_PE = (exp(k_PE (l~ - 1)/eps0_M) - 1)/(exp(k_PE) - 1), 0 below l~ = 1
- tendon f_T = F_toe/(e^k_toe - 1) (e^(k_toe eps/eps_toe) - 1) for eps <= eps_toe,
  k_lin (eps - eps_toe) + F_toe above; F_toe = 0.33, k_toe = 3, eps_toe = 0.609 eps0_T,
  k_lin = 1.712/eps0_T                                                          (Thelen eq 5)
- force-velocity: Thelen's eq 6 (velocity from force), solved here for the force:
  shortening  f_V = (k + v)/(k - v/A_f),
  lengthening f_V = (c v F_len + k (F_len - 1))/(c v + k (F_len - 1)), c = 2 + 2/A_f,
  with k = (0.25 + 0.75 a) v_max l_opt  [m/s].
Pennation at constant fibre-layer thickness h = l_opt sin(alpha_opt).

Activation (eq 8-9), three named models, each with an exact step for u held over the step:
- ``paper`` (the paper's eq 8-9): da/dt = (u - a)/tau(u, a) (eq 8), with the *time constant*
  interpolated in u while activating, tau = (tau_act - tau_deact) u + tau_deact for u >= a, and
  tau = tau_deact while deactivating, u < a (eq 9). With u held, tau and the branch are constant
  over the step (a moves monotonically towards u and never crosses it), so the update
  a = u + (a0 - u) exp(-dt/tau) is exact.
- ``zajac``: da/dt = (u - a)(c1 u + c2), c2 = 1/tau_deact, c1 = 1/tau_act - c2 (Zajac 1989 /
  He et al. 1991): the *rate* is interpolated in u and there is no deactivation branch; for u
  held it is linear in a, so its exponential update is exact too. At tau_act = 0.01 s,
  tau_deact = 0.04 s it is faster than the paper's: u = 0.5 rising 16 ms vs 25 ms, u = 0.2
  falling 25 ms vs 40 ms.
- ``thelen``: OpenSim's first-order form (Thelen 2003, after Winters 1995) da/dt = (u - a)/tau,
  tau = tau_act (0.5 + 1.5 a) if u > a else tau_deact / (0.5 + 1.5 a), advanced with tau frozen
  over the step (not exact: tau depends on a).
All three have the steady state a = u, which eq 29's excitation law relies on.
"""

from __future__ import annotations

import math

import numpy as np

from drivermodel._jit import jit

F_TOE = 0.33  # Thelen 2003 tendon toe-region force (normalised)
K_TOE = 3.0  # Thelen 2003 tendon toe-region shape factor
MIN_COS_ALPHA = 0.1  # pennation is capped at acos(0.1), as OpenSim caps it below 90 deg


@jit
def f_active_length(l_norm, gamma):
    """Thelen 2003 active force-length (eq 4)."""
    d = l_norm - 1.0
    return math.exp(-d * d / gamma)


@jit
def f_passive(l_norm, k_pe, eps0_m):
    """Thelen 2003 passive force-length, zero below the optimal length."""
    if l_norm <= 1.0:
        return 0.0
    return (math.exp(k_pe * (l_norm - 1.0) / eps0_m) - 1.0) / (math.exp(k_pe) - 1.0)


@jit
def f_tendon(strain, eps0_t):
    """Thelen 2003 tendon force-strain (eq 5), normalised by F_max."""
    if strain <= 0.0:
        return 0.0
    eps_toe = 0.609 * eps0_t
    if strain <= eps_toe:
        return F_TOE / (math.exp(K_TOE) - 1.0) * (math.exp(K_TOE * strain / eps_toe) - 1.0)
    return 1.712 / eps0_t * (strain - eps_toe) + F_TOE


@jit
def f_velocity(v, a, v_scale, a_f, f_len):
    """Thelen 2003 force-velocity factor at fibre velocity v [m/s] (> 0 lengthening).

    v_scale = v_max l_opt [m/s]; the max shortening speed is (0.25 + 0.75 a) v_scale.
    """
    k = (0.25 + 0.75 * a) * v_scale
    if v <= 0.0:
        if v <= -k:
            return 0.0
        return (k + v) / (k - v / a_f)
    c = 2.0 + 2.0 / a_f
    return (c * v * f_len + k * (f_len - 1.0)) / (c * v + k * (f_len - 1.0))


@jit
def _cos_alpha(l_m, h):
    s = h / l_m
    c2 = 1.0 - s * s
    if c2 < MIN_COS_ALPHA * MIN_COS_ALPHA:
        return MIN_COS_ALPHA
    return math.sqrt(c2)


@jit
def activation_kernel(model, dt, u, a, tau_act, tau_deact, a_min):
    """Advance activations a in place over dt [s] with excitations u held (clipped to [0, 1])."""
    for i in range(a.shape[0]):
        ui = min(max(u[i], 0.0), 1.0)
        ai = a[i]
        if model == 0:  # paper eq 8-9: a' = (u - a)/tau(u, a)
            if ui >= ai:
                tau = (tau_act - tau_deact) * ui + tau_deact  # [s] eq 9, activating
            else:
                tau = tau_deact  # [s] eq 9, deactivating
            ai = ui + (ai - ui) * math.exp(-dt / tau)  # exact: tau constant while u is held
        elif model == 2:  # Zajac 1989: a' = (u - a)(c1 u + c2)
            c2 = 1.0 / tau_deact
            rate = (1.0 / tau_act - c2) * ui + c2  # [1/s]
            ai = ui + (ai - ui) * math.exp(-rate * dt)
        else:  # Thelen 2003 / Winters: a' = (u - a)/tau(a, u)
            if ui > ai:
                tau = tau_act * (0.5 + 1.5 * ai)
            else:
                tau = tau_deact / (0.5 + 1.5 * ai)
            ai = ui + (ai - ui) * math.exp(-dt / tau)
        a[i] = min(max(ai, a_min), 1.0)


def activation_step_analytic(
    model: str, t: np.ndarray, a0: float, u: float, tau_act: float, tau_deact: float
) -> np.ndarray:
    """Closed-form activation after a step in excitation to u at t = 0 (``paper``, ``zajac``).

    paper (eq 8-9): a(t) = u + (a0 - u) exp(-t/tau), tau = (tau_act - tau_deact) u + tau_deact
    if u >= a0 else tau_deact [s]. zajac: a(t) = u + (a0 - u) exp(-(c1 u + c2) t).
    Thelen's form has only an implicit solution; see ``thelen_step_time``.
    """
    if model == "paper":
        tau = (tau_act - tau_deact) * u + tau_deact if u >= a0 else tau_deact  # [s] eq 9
        return u + (a0 - u) * np.exp(-t / tau)
    if model == "zajac":
        c2 = 1.0 / tau_deact
        rate = (1.0 / tau_act - c2) * u + c2  # [1/s]
        return u + (a0 - u) * np.exp(-rate * t)
    raise ValueError(f"no closed form for {model!r}; for thelen use thelen_step_time")


def thelen_step_time(a: np.ndarray, a0: float, u: float, tau_act: float) -> np.ndarray:
    """Time [s] for Thelen's activation to rise from a0 to a (< u) under a step to u.

    Separating da/dt = (u - a)/(tau_act (0.5 + 1.5 a)) gives
    t = tau_act [ -(0.5 + 1.5 u) ln((u - a)/(u - a0)) - 1.5 (a - a0) ].
    """
    return tau_act * (-(0.5 + 1.5 * u) * np.log((u - a) / (u - a0)) - 1.5 * (a - a0))
