"""The body step as one compiled call: excitations, activation, paths, contraction, torques,
constrained multibody and integration (issue 17: ~60 numpy calls, then three native calls
with Python between them, now one).

Integration: activation exact/exponential, fibres backward Euler (``muscles``), multibody
semi-implicit Euler v += a dt, q += v dt (all joints revolute, so q + v dt is
``pin.integrate``), a from ``planar.constrained_acceleration``.

The kernel's packs are indexed by the named offsets below (``IC_*``, ``FC_*``), by
``muscles.S_*`` / ``P_*`` (muscle states and parameters) and ``paths.PI_*`` / ``PF_*`` (path
geometry), which the caller (``body.Body``) fills by the same names.
"""

from __future__ import annotations

from drivermodel._jit import jit
from drivermodel.body.muscles import (
    S_A,
    S_F_P,
    S_FORCE,
    S_K_F,
    S_L_M,
    S_L_MT,
    S_U,
    S_V_M,
    S_V_MT,
    activation_kernel,
    contraction_kernel,
)
from drivermodel.body.paths import (
    N_TH,
    PF_ELBOW,
    PF_PT_X,
    PF_PT_Y,
    PF_W_CX,
    PF_W_CY,
    PF_W_R,
    PI_PT_BODY,
    PI_SEG_A,
    PI_SEG_B,
    PI_SEG_M,
    PI_SEG_W,
    PI_W_BODY,
    PI_W_SIDE,
    PI_W_TURNS,
    path_kernel,
    table_path_kernel,
)
from drivermodel.body.planar import constrained_acceleration

# int pack: tendon model, activation model (kernel codes), muscles per arm, path points,
# path segments, wraps, muscle paths (``params.MUSCLE_PATHS``: 0 geometry, 1 table)
(
    IC_TENDON, IC_ACTIVATION, IC_N_MUSCLES, IC_N_POINTS, IC_N_SEGMENTS, IC_N_WRAPS, IC_PATHS,
    N_IC,
) = range(8)  # fmt: skip
# float pack: body step [s], K_a (eq 29), tau_act, tau_deact [s], minimum activation, wheel
# damping [N m s/rad], stiffness [N m/rad], external wheel torque [N m], wheel radius [m],
# wheel inertia [kg m^2], then the path table's header (``paths.TH_*``, N_TH floats)
(
    FC_DT, FC_K_A, FC_TAU_ACT, FC_TAU_DEACT, FC_A_MIN, FC_DAMPING, FC_STIFFNESS, FC_TAU_EXT,
    FC_RADIUS, FC_INERTIA, FC_TABLE,
) = range(11)  # fmt: skip
N_FC = FC_TABLE + N_TH


@jit
def _geometry_paths(ic, qa, va, st, dl_dq, pi, pf):
    """The paths from the wrap geometry (``paths.path_kernel``) on the kernel's packs."""
    n_m, n_p, n_s, n_w = ic[IC_N_MUSCLES], ic[IC_N_POINTS], ic[IC_N_SEGMENTS], ic[IC_N_WRAPS]
    path_kernel(
        qa,
        va,
        pi[PI_PT_BODY, :n_p],
        pf[PF_PT_X, :n_p],
        pf[PF_PT_Y, :n_p],
        pi[PI_SEG_A, :n_s],
        pi[PI_SEG_B, :n_s],
        pi[PI_SEG_M, :n_s],
        pi[PI_SEG_W, :n_s],
        pi[PI_W_BODY, :n_w],
        pf[PF_W_CX, :n_w],
        pf[PF_W_CY, :n_w],
        pf[PF_W_R, :n_w],
        pi[PI_W_SIDE, :n_w],
        pi[PI_W_TURNS, :n_w],
        pf[PF_ELBOW, 0],
        pf[PF_ELBOW, 1],
        n_m,
        st[S_L_MT],
        st[S_V_MT],
        dl_dq,
    )


@jit
def muscle_torques(ic, fc, q, v, a_tilde, st, dl_dq, tau, pi, pf, mp, tab):
    """One body step's muscle work: eq 29 excitations, activation, paths, contraction, torques.

    Writes tau (wheel: external - damping - stiffness; arms: R f = -(dl/dq)^T f). The paths
    come from the table ``tab`` = (nodes, valid) (``paths.path_table``) where ``ic[IC_PATHS]``
    says so and every arm is in a valid cell of its box, else from the geometry.
    """
    n_m = ic[IC_N_MUSCLES]
    a, u, force = st[S_A], st[S_U], st[S_FORCE]
    k_a = fc[FC_K_A]
    for i in range(a.shape[0]):  # eq 29
        ui = a_tilde[i] + k_a * (a_tilde[i] - a[i])
        u[i] = min(max(ui, 0.0), 1.0)
    dt = fc[FC_DT]
    activation_kernel(ic[IC_ACTIVATION], dt, u, a, fc[FC_TAU_ACT], fc[FC_TAU_DEACT], fc[FC_A_MIN])
    n_arms = (q.shape[0] - 1) // 2
    qa = q[1:].reshape((n_arms, 2))
    va = v[1:].reshape((n_arms, 2))
    table = ic[IC_PATHS] == 1 and table_path_kernel(
        qa, va, tab[0], tab[1], fc[FC_TABLE : FC_TABLE + N_TH], st[S_L_MT], st[S_V_MT], dl_dq
    )
    if not table:
        _geometry_paths(ic, qa, va, st, dl_dq, pi, pf)
    contraction_kernel(
        ic[IC_TENDON], dt, a, st[S_L_MT], st[S_V_MT], st[S_L_M], mp, force, st[S_K_F],
        st[S_F_P], st[S_V_M],
    )  # fmt: skip
    for k in range(n_arms):
        t0 = 0.0
        t1 = 0.0
        for i in range(k * n_m, (k + 1) * n_m):
            t0 -= dl_dq[i, 0] * force[i]
            t1 -= dl_dq[i, 1] * force[i]
        tau[1 + 2 * k] = t0
        tau[2 + 2 * k] = t1
    tau[0] = fc[FC_TAU_EXT] - fc[FC_DAMPING] * v[0] - fc[FC_STIFFNESS] * q[0]


@jit
def body_step_kernel(
    dt, tau_ext, ic, fc, q, v, a_tilde, st, dl_dq, tau, pi, pf, mp, tab, geo, con, work, sol, acc
):
    """One body step of dt [s] in place (module docstring), external wheel torque tau_ext
    [N m] (both also written to fc); returns the wheel angle [rad].

    geo, con: ``planar`` geometry and grip rows; work, sol (``planar.N_WORK``,
    ``SOLVE_SCRATCH``) scratch; acc (nv) the accelerations.
    """
    fc[FC_DT] = dt
    fc[FC_TAU_EXT] = tau_ext
    muscle_torques(ic, fc, q, v, a_tilde, st, dl_dq, tau, pi, pf, mp, tab)
    constrained_acceleration(q, v, tau, geo, con, fc[FC_RADIUS], fc[FC_INERTIA], work, sol, acc)
    for i in range(q.shape[0]):  # semi-implicit Euler
        v[i] += acc[i] * dt
        q[i] += v[i] * dt
    return q[0]


@jit
def body_step_delayed(
    dt, tau_ext, ring_q, ring_v, ring_i, ic, fc, q, v, a_tilde, st, dl_dq, tau, pi, pf, mp,
    tab, geo, con, work, sol, acc,
):  # fmt: skip
    """``body_step_kernel``, then, with a sensorimotor delay (ring_i = (index, delay steps),
    delay steps > 0), the new (q, v) into the next slot of the delay ring (ring_q, ring_v)
    that the controller senses from. Returns the wheel angle [rad]. ``Body.step`` is this
    call; a caller that fuses body steps with its own in one compiled loop calls it too."""
    wheel = body_step_kernel(
        dt, tau_ext, ic, fc, q, v, a_tilde, st, dl_dq, tau, pi, pf, mp, tab, geo, con, work, sol,
        acc,
    )  # fmt: skip
    if ring_i[1] > 0:
        i = (ring_i[0] + 1) % ring_q.shape[0]
        ring_i[0] = i
        for j in range(q.shape[0]):
            ring_q[i, j] = q[j]
            ring_v[i, j] = v[j]
    return wheel
