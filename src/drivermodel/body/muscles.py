"""Hill-type musculotendon units: contraction (eq 10-14 elastic, eq 30 rigid tendon), the bank.

The force curves and activation dynamics (eq 8-9) are in ``muscle_curves`` (re-exported here).

Contraction: ``rigid`` tendon (eq 30): the fibre length follows from l(q); f_T = K_f a + f_p.
``elastic`` tendon (eq 10-14): the fibre length l_M is a state; each body step solves the
equilibrium f_T(l_MT - l_M cos alpha) = (a f_L f_V + f_PE) F_max cos alpha with the fibre
velocity (l_M' - l_M)/dt (backward Euler, safeguarded Newton), stable at any activation and
step, unlike the explicit integration of Thelen's inverted force-velocity relation.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from drivermodel._jit import jit
from drivermodel.body.muscle_curves import (
    F_TOE,
    K_TOE,
    MIN_COS_ALPHA,
    _cos_alpha,
    activation_kernel,
    activation_step_analytic,
    f_active_length,
    f_passive,
    f_tendon,
    f_velocity,
    thelen_step_time,
)
from drivermodel.body.muscle_set import SHOULDER_REFERENCE_ANGLE
from drivermodel.body.params import ACTIVATION_MODELS, TENDON_MODELS, BodyParams
from drivermodel.body.paths import MusclePaths

__all__ = [
    "ACTIVATION_MODELS", "TENDON_MODELS", "MuscleArrays", "MuscleBank", "activation_kernel",
    "activation_step_analytic", "contraction_kernel", "equilibrium_fibre_length",
    "f_active_length", "f_passive", "f_tendon", "f_velocity", "muscle_arrays", "param_block",
    "thelen_step_time",
]  # fmt: skip


# rows of ``MuscleBank.state`` and of ``MuscleBank.params`` (the fields of MuscleArrays, in
# order): named offsets shared by the fused body kernel and its caller
S_A, S_L_M, S_U, S_FORCE, S_K_F, S_F_P, S_V_M, S_L_MT, S_V_MT, N_STATE = range(10)
(
    P_F_MAX, P_L_OPT, P_L_SLACK, P_HEIGHT, P_V_MAX, P_A_F, P_F_LEN, P_GAMMA, P_K_PE, P_EPS0_M,
    P_EPS0_T, N_PARAMS,
) = range(12)  # fmt: skip


@dataclass(frozen=True)
class MuscleArrays:
    """Per-muscle parameters as arrays (rows: arm-major)."""

    f_max: np.ndarray  # [N]
    l_opt: np.ndarray  # [m]
    l_slack: np.ndarray  # [m]
    height: np.ndarray  # [m] fibre-layer thickness l_opt sin(alpha_opt)
    v_max: np.ndarray  # [l_opt/s] max contraction velocity (arm26: 10)
    a_f: np.ndarray  # force-velocity shape (arm26: 0.3)
    f_len: np.ndarray  # max normalised lengthening force (arm26: 1.8)
    gamma: np.ndarray  # active force-length shape (arm26 KshapeActive 0.5)
    k_pe: np.ndarray  # passive shape (arm26 KshapePassive 4)
    eps0_m: np.ndarray  # passive strain at F_max (arm26 FmaxMuscleStrain 0.6)
    eps0_t: np.ndarray  # tendon strain at F_max (arm26 FmaxTendonStrain 0.033)


@jit
def _residual(x, l_m0, dt, a, l_mt, i, mp):
    """Tendon minus fibre force [N] at a candidate new fibre length x (backward Euler), and
    its derivative d/dx [N/m] (analytic, for Newton's method); then f_L, f_PE, f_T and
    cos(alpha) at x, computed as ``contraction_kernel`` computes them at the solution (so the
    solution's are reused, not recomputed). mp: the parameter block (rows ``P_*``)."""
    h = mp[P_HEIGHT, i]
    lo = mp[P_L_OPT, i]
    ls = mp[P_L_SLACK, i]
    s = h / x
    c2 = 1.0 - s * s
    if c2 < MIN_COS_ALPHA * MIN_COS_ALPHA:
        ca = MIN_COS_ALPHA
        dca = 0.0
    else:
        ca = math.sqrt(c2)
        dca = h * h / (x * x * x * ca)
    strain = (l_mt - x * ca - ls) / ls
    dstrain = -(ca + x * dca) / ls
    # tendon (Thelen eq 5) and its slope
    e0 = mp[P_EPS0_T, i]
    eps_toe = 0.609 * e0
    if strain <= 0.0:
        ft = 0.0
        dft = 0.0
    elif strain <= eps_toe:
        scale = F_TOE / (math.exp(K_TOE) - 1.0)
        ex = math.exp(K_TOE * strain / eps_toe)
        ft = scale * (ex - 1.0)
        dft = scale * K_TOE / eps_toe * ex
    else:
        ft = 1.712 / e0 * (strain - eps_toe) + F_TOE
        dft = 1.712 / e0
    ln = x / lo
    gamma = mp[P_GAMMA, i]
    fl = f_active_length(ln, gamma)
    dfl = -2.0 * (ln - 1.0) / gamma * fl / lo
    k_pe, eps0_m = mp[P_K_PE, i], mp[P_EPS0_M, i]
    if ln > 1.0:
        exq = math.exp(k_pe * (ln - 1.0) / eps0_m)
        fpe = (exq - 1.0) / (math.exp(k_pe) - 1.0)
        dfpe = k_pe / eps0_m * exq / (math.exp(k_pe) - 1.0) / lo
    else:
        fpe = 0.0
        dfpe = 0.0
    v = (x - l_m0) / dt
    k = (0.25 + 0.75 * a) * mp[P_V_MAX, i] * lo
    af = mp[P_A_F, i]
    fln = mp[P_F_LEN, i]
    if v <= -k:
        fv = 0.0
        dfv = 0.0
    elif v <= 0.0:
        den = k - v / af
        fv = (k + v) / den
        dfv = k * (1.0 + 1.0 / af) / (den * den)
    else:
        c = 2.0 + 2.0 / af
        den = c * v + k * (fln - 1.0)
        fv = (c * v * fln + k * (fln - 1.0)) / den
        dfv = c * k * (fln - 1.0) * (fln - 1.0) / (den * den)
    fm = a * fl * fv + fpe
    dfm = a * (dfl * fv + fl * dfv / dt) + dfpe
    f_max = mp[P_F_MAX, i]
    r = f_max * (ft - fm * ca)
    dr = f_max * (dft * dstrain - dfm * ca - fm * dca)
    return r, dr, fl, fpe, ft, ca


@jit
def _elastic_fibre(dt, a, l_mt, x0, vm0, i, mp):
    """Elastic tendon (eq 10-14): the new fibre length by backward Euler (safeguarded Newton,
    bisection when a step leaves the bracket) from x0 [m], the last fibre velocity vm0 [m/s]
    the first guess. Returns (x, solved, f_L, f_PE, f_T, cos(alpha)): with ``solved`` the
    curves are those at x (from its residual), else the caller computes them."""
    l_opt, v_max, h = mp[P_L_OPT, i], mp[P_V_MAX, i], mp[P_HEIGHT, i]
    # bracket: faster shortening than v_max l_opt gives no active force (r > 0); a fibre long
    # enough to slacken the tendon gives no tendon force (r <= 0)
    lo = max(0.05 * l_opt, x0 - v_max * l_opt * dt)
    w = l_mt - mp[P_L_SLACK, i]
    hi = min(3.0 * l_opt, math.sqrt(w * w + h * h) if w > 0.0 else 3.0 * l_opt)
    if hi <= lo:
        lo = 0.05 * l_opt
        hi = 3.0 * l_opt
    x = x0 + vm0 * dt  # first guess: the last fibre velocity held
    if x <= lo or x >= hi:
        x = min(max(x0, lo + 1e-3 * (hi - lo)), hi - 1e-3 * (hi - lo))
    if w <= 0.0:  # the musculotendon is shorter than the tendon: slack, no force
        x = x0
    fl = fpe = ft = ca = 0.0
    for _ in range(40 if w > 0.0 else 0):
        r, slope, fl, fpe, ft, ca = _residual(x, x0, dt, a, l_mt, i, mp)
        if abs(r) < 1e-6 * mp[P_F_MAX, i] or hi - lo < 1e-12:  # [N] 1e-6 F_max (< 1 mN)
            return x, True, fl, fpe, ft, ca
        if r > 0.0:  # tendon pulls harder than the fibre resists: fibre lengthens
            lo = x
        else:
            hi = x
        xn = x - r / slope if slope < 0.0 else 0.5 * (lo + hi)
        if xn <= lo or xn >= hi:
            xn = 0.5 * (lo + hi)
        x = xn
    return x, False, fl, fpe, ft, ca


@jit
def contraction_kernel(tendon, dt, a, l_mt, v_mt, l_m, mp, out_force, out_kf, out_fp, out_vm):
    """Advance fibre states over dt [s] and write tendon forces [N] and the QP's K_f, f_p [N].

    mp: the parameter block (``MuscleBank.params``, rows ``P_*``). K_f = F_max f_L f_V
    cos(alpha) (f_V at a = 1) and f_p = F_max f_PE cos(alpha) at the new fibre state, so that
    f_T ~ K_f a + f_p (eq 30-31). The two tendon models differ in the fibre length and the
    force; the outputs from them are one code.
    """
    for i in range(a.shape[0]):
        f_max, l_opt, h = mp[P_F_MAX, i], mp[P_L_OPT, i], mp[P_HEIGHT, i]
        vs = mp[P_V_MAX, i] * l_opt
        if tendon == 0:  # rigid tendon (eq 30): l_M cos(alpha) = l_MT - l_slack
            w = l_mt[i] - mp[P_L_SLACK, i]
            if w < 1e-4 * l_opt:
                w = 1e-4 * l_opt
            x = math.sqrt(w * w + h * h)
            ca = w / x
            vm = v_mt[i] * ca
            ln = x / l_opt
            fl = f_active_length(ln, mp[P_GAMMA, i])
            fpe = f_passive(ln, mp[P_K_PE, i], mp[P_EPS0_M, i])
            fv = f_velocity(vm, a[i], vs, mp[P_A_F, i], mp[P_F_LEN, i])
            force = f_max * (a[i] * fl * fv + fpe) * ca
        else:  # elastic tendon (eq 10-14): backward Euler on the fibre length
            x0 = l_m[i]
            x, solved, fl, fpe, ft, ca = _elastic_fibre(dt, a[i], l_mt[i], x0, out_vm[i], i, mp)
            vm = (x - x0) / dt
            if not solved:  # the curves at x
                ca = _cos_alpha(x, h)
                ln = x / l_opt
                fl = f_active_length(ln, mp[P_GAMMA, i])
                fpe = f_passive(ln, mp[P_K_PE, i], mp[P_EPS0_M, i])
                strain = (l_mt[i] - x * ca - mp[P_L_SLACK, i]) / mp[P_L_SLACK, i]
                ft = f_tendon(strain, mp[P_EPS0_T, i])
            force = f_max * ft
        l_m[i] = x
        out_force[i] = force
        out_kf[i] = f_max * fl * f_velocity(vm, 1.0, vs, mp[P_A_F, i], mp[P_F_LEN, i]) * ca
        out_fp[i] = f_max * fpe * ca
        out_vm[i] = vm


def equilibrium_fibre_length(arrays: MuscleArrays, a: np.ndarray, l_mt: np.ndarray) -> np.ndarray:
    """Static fibre lengths [m] (zero fibre velocity) for the elastic tendon, by a long solve."""
    n = a.shape[0]
    l_m = np.sqrt(np.maximum(l_mt - arrays.l_slack, 1e-4 * arrays.l_opt) ** 2 + arrays.height**2)
    out = np.zeros(n)
    scratch = (np.zeros(n), np.zeros(n), np.zeros(n))
    mp = param_block(arrays)
    for _ in range(3):  # with dt huge the f-v term vanishes: the solve is the static equilibrium
        contraction_kernel(1, 1e6, a, l_mt, np.zeros(n), l_m, mp, out, *scratch)
    return l_m


def param_block(arrays: MuscleArrays) -> np.ndarray:
    """(N_PARAMS, n) the per-muscle parameters as one block, rows ``P_*`` (the kernels')."""
    return np.ascontiguousarray(
        np.vstack([getattr(arrays, f.name) for f in dataclasses.fields(MuscleArrays)])
    )


class MuscleBank:
    """All muscles of the body: states (activation, fibre length), outputs preallocated."""

    # rows of the state block (see ``state``)
    A, L_M, U, FORCE, K_F, F_P, V_M, L_MT, V_MT, N_ROWS = (
        S_A, S_L_M, S_U, S_FORCE, S_K_F, S_F_P, S_V_M, S_L_MT, S_V_MT, N_STATE,
    )  # fmt: skip

    def __init__(
        self,
        arrays: MuscleArrays,
        tendon: str,
        activation: str,
        tau_act: float,
        tau_deact: float,
        a_min: float,
    ) -> None:
        self.arrays = arrays
        self.tendon = TENDON_MODELS[tendon]
        self.activation_model = ACTIVATION_MODELS[activation]
        self.tau_act = tau_act  # [s]
        self.tau_deact = tau_deact  # [s]
        self.a_min = a_min
        n = arrays.f_max.shape[0]
        # one contiguous block, so a fused kernel takes all states in one argument
        self.state = np.zeros((self.N_ROWS, n))
        self.a = self.state[self.A]  # activations
        self.a[:] = a_min
        self.l_m = self.state[self.L_M]  # [m] fibre lengths (state of the elastic tendon)
        self.l_m[:] = arrays.l_opt
        self.u = self.state[self.U]  # excitations
        self.force = self.state[self.FORCE]  # [N] tendon forces
        self.k_f = self.state[self.K_F]  # [N] per unit activation (eq 31)
        self.f_p = self.state[self.F_P]  # [N] passive part
        self.v_m = self.state[self.V_M]  # [m/s] fibre velocities
        self.params = param_block(arrays)  # (N_PARAMS, n), rows P_*

    def reset(self, a: np.ndarray, l_mt: np.ndarray) -> None:
        """Set activations and put fibres in static equilibrium at musculotendon lengths l_mt."""
        self.a[:] = np.clip(a, self.a_min, 1.0)
        self.l_m[:] = equilibrium_fibre_length(self.arrays, self.a, l_mt)
        self.contract(1e-3, l_mt, np.zeros_like(l_mt))

    def activate(self, dt: float, u: np.ndarray) -> None:
        """Advance activations over dt [s] under excitations u."""
        activation_kernel(
            self.activation_model, dt, u, self.a, self.tau_act, self.tau_deact, self.a_min
        )

    def contract(self, dt: float, l_mt: np.ndarray, v_mt: np.ndarray) -> None:
        """Advance fibres over dt [s] at musculotendon lengths [m] and velocities [m/s]."""
        contraction_kernel(
            self.tendon, dt, self.a, l_mt, v_mt, self.l_m, self.params, self.force, self.k_f,
            self.f_p, self.v_m,
        )  # fmt: skip


def muscle_arrays(p: BodyParams, n_arms: int) -> MuscleArrays:
    """The per-muscle parameters of ``n_arms`` identical arms (rows arm-major) from ``p``.

    A muscle without a tendon slack length (``l_slack=None``) gets the one that puts its fibre
    at its optimal length at ``SHOULDER_REFERENCE_ANGLE`` (muscle_set docstring).
    """
    specs = p.muscles
    f_max = np.array([m.f_max for m in specs]) * p.strength_scale
    l_opt = np.array([m.l_opt for m in specs])
    alpha = np.array([m.alpha_opt for m in specs])
    slack = np.array([np.nan if m.l_slack is None else m.l_slack for m in specs])
    if np.isnan(slack).any():  # derived slack lengths: fibre optimal at the reference posture
        ref = MusclePaths(specs, 1)
        ref.update(np.array([[SHOULDER_REFERENCE_ANGLE, 1.5]]), np.zeros((1, 2)))
        derived = ref.length - l_opt * np.cos(alpha)
        slack = np.where(np.isnan(slack), derived, slack)
    short = [m.name for m, s in zip(specs, slack, strict=True) if s < 0.2 * m.l_opt]
    if short:  # a path too short for its fibres: the muscle would be slack over its range
        raise ValueError(f"tendon slack length below 0.2 l_opt for {short}: lengthen the path")
    n = len(specs)

    def rep(x: np.ndarray | float) -> np.ndarray:
        return np.tile(np.broadcast_to(np.asarray(x, float), (n,)), n_arms).copy()

    return MuscleArrays(
        rep(f_max),
        rep(l_opt),
        rep(slack),
        rep(l_opt * np.sin(alpha)),
        rep(p.v_max),
        rep(p.a_f),
        rep(p.f_len),
        rep(p.k_shape_active),
        rep(p.k_shape_passive),
        rep(p.eps0_muscle),
        rep(p.eps0_tendon),
    )
