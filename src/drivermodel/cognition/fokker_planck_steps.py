"""The grid solver's time stepping (:mod:`drivermodel.cognition.fokker_planck`): the BDF2
systems I - gamma L of each step, and the loop that solves them.

- :func:`coefficients`: the rows of I - gamma L per step and attention state and the outflow
  weights (or, for the compiled loop, the few terms the rows are made of);
- :func:`march`: the time loop. The plain drift runs :func:`march_compiled` (numba: the rows
  built in the loop, one tridiagonal solve per step and condition by the Thomas algorithm,
  without pivoting) or, without numba, one LAPACK gtsv per step for all conditions at once;
  the attention-gated pair one banded LAPACK gbsv per step (:func:`solve_gated`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import lapack

from drivermodel._jit import jit
from drivermodel.cognition.model import DecisionModel


def drift_and_bound(
    model: DecisionModel, tta: NDArray, dist: NDArray, row: NDArray, t: NDArray
) -> tuple[NDArray, NDArray, NDArray]:
    """Drift A, bound b and db/dt [1/s] at times ``t`` (n,) for each condition, (n, nc): the
    trial's TTA(t) = tta - t and d(t) = dist (1 - t / tta), ``row`` its right-of-way flag."""
    T = t[:, None]
    TTA = tta[None, :] - T
    D_ = dist[None, :] * (1.0 - T / tta[None, :])
    A = np.asarray(model.drift.rate_array(T, TTA, D_, row[None, :]), dtype=float)
    b = np.asarray(model.bound.height_array(T, TTA), dtype=float)
    eps = 1e-6
    b_plus = model.bound.height_array(T + eps, TTA - eps)
    bp = (b_plus - model.bound.height_array(T - eps, TTA + eps)) / (2 * eps)  # db/dt [1/s]
    return A, b, bp


def coefficients(model, tta, dist, row, t_end, h_step, M, compact=False):
    """Per step (ending at t_end, length h_step): I - gamma L as (lower, diag, upper) for each
    attention state, and the outflow weights, all (n_steps, nc, ...). gamma = 2/3 h_step (BDF2).

    ``compact``: instead of the rows, the (n_steps, nc) terms they are made of, for the compiled
    loop: (P, Q, D/h, w_up, w_lo, gamma) with V/(2h) = P + Q y the face velocity."""
    h = 2.0 / M
    y_face = -1.0 + h * (np.arange(M) + 0.5)  # faces between nodes i and i+1, i = 0..M-1
    A, b, bp = drift_and_bound(model, tta, dist, row, t_end)
    if np.any(b <= 0):
        raise ValueError("the bound must stay > 0 over the window")
    c = np.asarray(model.noise.sigma_array(t_end), dtype=float)[:, None]
    Dh = (c**2 / (2.0 * b**2))[:, :, None] / h  # (diffusion coefficient in y) / h
    gamma = (2.0 / 3.0) * h_step[:, None, None]
    lapse_on, _ = model.drift.lapse_rates()
    y_l, y_r = y_face[:-1], y_face[1:]  # the faces left and right of each interior node
    shape = (len(t_end), tta.size, M - 1)
    out = []
    states = [(A, Dh)]  # attending
    if lapse_on > 0:  # lapsed: no drift, the noise scaled (its variance by the square)
        states.append((np.zeros_like(A), Dh * model.drift.lapse_noise_factor() ** 2))
    for a_s, Dh in states:
        # L q_i = -(F_{i+1/2} - F_{i-1/2})/h,  F = V (q_i + q_{i+1})/2 - D (q_{i+1} - q_i)/h,
        # with the face velocity V = A/b - (b'/b) y linear in y: V/(2h) = P + Q y
        P = (a_s / b * (0.5 / h))[:, :, None]
        Q = (-bp / b * (0.5 / h))[:, :, None]
        if compact:  # the compiled loop builds the rows itself from these (n_steps, nc) terms
            Vh_top = P[..., 0] + Q[..., 0] * y_face[-1]
            Vh_bot = P[..., 0] + Q[..., 0] * y_face[0]
            w_up = Vh_top * h + Dh[..., 0]
            w_lo = Dh[..., 0] - Vh_bot * h
            out.append((P[..., 0], Q[..., 0], Dh[..., 0], w_up, w_lo, gamma[:, 0, 0]))
            continue
        gQ = gamma * Q
        lower = np.multiply(-gQ, y_l, out=np.empty(shape))
        lower -= gamma * (P + Dh / h)
        upper = np.multiply(gQ, y_r, out=np.empty(shape))
        upper += gamma * (P - Dh / h)
        # diagonal: 1 + gamma (V_r - V_l)/(2h) + 2 gamma D/h^2, the same at every node
        diag = np.empty(shape)
        diag[...] = 1.0 + gamma * (Q * h + 2.0 * Dh / h)
        Vh_top = P[..., 0] + Q[..., 0] * y_face[-1]
        Vh_bot = P[..., 0] + Q[..., 0] * y_face[0]
        w_up = Vh_top * h + Dh[..., 0]  # outflow through y = +1 per unit q at the last node
        w_lo = Dh[..., 0] - Vh_bot * h
        out.append((lower, diag, upper, w_up, w_lo))
    return out


def march(coef, q, q_prev, lapse):
    """BDF2 steps (backward Euler first if q_prev is None) with per-step coefficients ``coef``
    (consumed: the arrays are overwritten).

    Returns the densities at the last two step ends and the node values next to each bound at
    every step end, (n_steps, nc, ns).
    """
    third = 1.0 / 3.0
    if len(coef[0]) == 6:  # compact terms: the compiled loop
        P, Q, Dh, _, _, gamma = coef[0]
        n_steps, nc = P.shape
        m = q.shape[1]
        top = np.empty((n_steps, nc, 1))
        bot = np.empty((n_steps, nc, 1))
        x0 = np.ascontiguousarray(q[..., 0])
        xp = np.zeros_like(x0) if q_prev is None else np.ascontiguousarray(q_prev[..., 0])
        last, before = np.empty((nc, m)), np.empty((nc, m))
        march_compiled(P, Q, Dh, gamma, 2.0 / (m + 1), x0, xp, q_prev is not None, top[..., 0],
                        bot[..., 0], last, before)  # fmt: skip
        return last[..., None], before[..., None], top, bot
    n_steps, nc, m = coef[0][1].shape
    ns = len(coef)
    top = np.empty((n_steps, nc, ns))
    bot = np.empty((n_steps, nc, ns))
    if ns == 1:
        # the coefficient arrays are consumed: modified here and overwritten by LAPACK
        lower, diag, upper = coef[0][:3]
        lower[:, :, 0] = 0.0  # no coupling between the stacked condition blocks
        upper[:, :, -1] = 0.0
        dl_all = lower.reshape(n_steps, -1)[:, 1:]  # rows are contiguous views
        du_all = upper.reshape(n_steps, -1)[:, :-1]
        d_all = diag.reshape(n_steps, -1)
        X = np.empty((n_steps, nc * m))
        x = q[..., 0].ravel()
        x_prev = None if q_prev is None else q_prev[..., 0].ravel()
        gtsv = lapack.dgtsv
        for n in range(n_steps):
            if x_prev is None:  # backward Euler: (I - h L) = I - 3/2 (gamma L)
                dl, d, du = 1.5 * dl_all[n], 1.5 * d_all[n] - 0.5, 1.5 * du_all[n]
                x_new = gtsv(dl, d, du, x)[3]
            else:  # the coefficient rows are used once: let LAPACK overwrite them
                rhs = x * (4.0 * third)
                rhs -= x_prev * third
                x_new = gtsv(dl_all[n], d_all[n], du_all[n], rhs, 1, 1, 1, 1)[3]
            X[n] = x_new
            x_prev, x = x, x_new
        X = X.reshape(n_steps, nc, m)
        top[..., 0], bot[..., 0] = X[:, :, -1], X[:, :, 0]
        q_last, q_before = x.reshape(nc, m, 1), x_prev.reshape(nc, m, 1)
        return q_last, q_before, top, bot
    for n in range(n_steps):
        be = q_prev is None
        rhs = q if be else (4.0 * q - q_prev) * third
        sub = np.stack([cf[0][n] for cf in coef], axis=-1)
        dia = np.stack([cf[1][n] for cf in coef], axis=-1)
        sup = np.stack([cf[2][n] for cf in coef], axis=-1)
        scale = 1.5 if be else 1.0
        g = lapse[2][n] * scale  # gamma of this step
        q_new = solve_gated(
            scale * sub, scale * dia - (scale - 1.0), scale * sup, g, lapse[0], lapse[1], rhs
        )
        top[n], bot[n] = q_new[:, -1], q_new[:, 0]
        q_prev, q = q, q_new
    return q, q_prev, top, bot


@jit
def march_compiled(P, Q, Dh, gamma, h, x0, x_prev, has_prev, top, bot, last, before):
    """The BDF2 time loop of the plain drift, compiled (numba): per step and condition, the rows
    of I - gamma L from the (n_steps, nc) terms P, Q (face velocity V/(2h) = P + Q y) and
    Dh = D/h, and one tridiagonal solve by the Thomas algorithm. Without a previous density the
    first step is backward Euler, I - h L = 1.5 (I - gamma L) - 0.5 I. Writes the node values
    next to each bound at every step end (top, bot: (n_steps, nc)) and the last two densities.
    """
    n_steps, nc = P.shape
    m = x0.shape[1]
    c_prime = np.empty(m)
    d_prime = np.empty(m)
    rhs = np.empty(m)
    x_old = np.empty(m)
    x = np.empty(m)
    third = 1.0 / 3.0
    for c in range(nc):
        for j in range(m):
            x[j] = x0[c, j]
            x_old[j] = x_prev[c, j]
        for n in range(n_steps):
            be = n == 0 and not has_prev
            scale = 1.5 if be else 1.0
            g = gamma[n] * scale
            p = P[n, c]
            qq = Q[n, c]
            dh = Dh[n, c]
            # diagonal: 1 + g (V_r - V_l)/(2h) + 2 g D/h^2 (for backward Euler too: 1.5 (1 +
            # gamma ...) - 0.5 = 1 + 1.5 gamma ...)
            b = 1.0 + g * (qq * h + 2.0 * dh / h)
            for j in range(m):
                if be:
                    rhs[j] = x[j]
                else:
                    rhs[j] = (4.0 * x[j] - x_old[j]) * third
            for j in range(m):
                y_l = -1.0 + h * (j + 0.5)  # the faces left and right of node j
                y_r = y_l + h
                if j == 0:
                    den = b
                    d_prime[0] = rhs[0] / den
                else:
                    a = -g * qq * y_l - g * (p + dh / h)
                    den = b - a * c_prime[j - 1]
                    d_prime[j] = (rhs[j] - a * d_prime[j - 1]) / den
                if j < m - 1:
                    c_prime[j] = (g * qq * y_r + g * (p - dh / h)) / den
            for j in range(m):
                x_old[j] = x[j]
            x[m - 1] = d_prime[m - 1]
            for j in range(m - 2, -1, -1):
                x[j] = d_prime[j] - c_prime[j] * x[j + 1]
            top[n, c] = x[m - 1]
            bot[n, c] = x[0]
        for j in range(m):
            last[c, j] = x[j]
            before[c, j] = x_old[j]


def solve_gated(sub, dia, sup, gamma, lam, mu, rhs):
    """Pentadiagonal solve for the interleaved (attending, lapsed) pair; coupling lam, mu [1/s].

    sub, dia, sup: the tridiagonal coefficients of I - gamma L for each state, (nc, m, ns).
    """
    nc, m, ns = rhs.shape
    N = nc * m * ns
    first_block = np.zeros((nc, m, ns), dtype=bool)
    first_block[:, 0, :] = True
    last_block = np.zeros((nc, m, ns), dtype=bool)
    last_block[:, -1, :] = True
    # full matrix I - gamma (L + K), K the switching generator; band storage for gbsv (kl = ku = 2)
    ab = np.zeros((7, N))  # 2 kl + ku + 1 rows; row kl + ku + i - j holds a[i, j]
    diag = dia.copy()
    diag[:, :, 0] += gamma * lam  # leaving attending
    diag[:, :, 1] += gamma * mu  # leaving lapsed
    kl = ku = 2
    idx = np.arange(N)
    ab[kl + ku, :] = diag.ravel()
    # a[i, i+2] = -gamma sup(i) (same state, next node); zero at the end of each condition block
    up2 = np.where(last_block, 0.0, sup).ravel()
    ab[kl + ku - 2, idx[2:]] = up2[:-2]
    lo2 = np.where(first_block, 0.0, sub).ravel()
    ab[kl + ku + 2, idx[:-2]] = lo2[2:]
    # coupling within a node: a[att, lap] = -gamma mu, a[lap, att] = -gamma lam
    c_up = np.zeros((nc, m, ns))
    c_up[:, :, 0] = -gamma * mu  # a[i, i+1] for i = att
    c_lo = np.zeros((nc, m, ns))
    c_lo[:, :, 1] = -gamma * lam  # a[i, i-1] for i = lap
    ab[kl + ku - 1, idx[1:]] = c_up.ravel()[:-1]
    ab[kl + ku + 1, idx[:-1]] = c_lo.ravel()[1:]
    _, _, x, info = lapack.dgbsv(kl, ku, ab, rhs.ravel())
    if info != 0:
        raise FloatingPointError(f"gbsv failed (info={info})")
    return x.reshape(nc, m, ns)
