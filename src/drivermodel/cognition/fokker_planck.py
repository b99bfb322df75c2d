"""Deterministic first-passage distributions on a grid: the Fokker-Planck equation.

For the gap-acceptance trial (TTA(t) = tta0 - t, d(t) = d0 (1 - t/tta0)) with time-varying
drift A(t), noise c(t) and bounds +-b(t). In the relative coordinate y = x / b(t), with
q(y, t) = b p(b y, t), the bounds are fixed at y = +-1 and the Fokker-Planck equation reads
    q_t = -d/dy [(A/b - (b'/b) y) q] + (c^2 / (2 b^2)) q_yy,  q(+-1, t) = 0,
(moving-boundary transformation of dp/dt = -A p_x + (c^2/2) p_xx). It is discretised with
conservative central differences on M cells and BDF2 in time (L-stable; the first step is
backward Euler), so that probability is conserved exactly: what leaves the grid is the
first-passage probability through that bound. The time loop of the plain drift is compiled
with numba (``_march_compiled``: per step and condition the rows of I - gamma L and one
tridiagonal solve by the Thomas algorithm, without pivoting; the tests hold it to LAPACK's
gtsv, which pivots);
without numba all conditions are solved at once in one banded system per time step (LAPACK
gtsv). The attention-gated pair uses one banded system per step (LAPACK gbsv).

Attention-gated drift (two-state chain attending <-> lapsed, rates from the drift component)
is solved exactly as a coupled pair of densities (interleaved, a pentadiagonal system). In a
lapse the drift is 0 and the diffusion scaled by the square of the drift component's noise
factor; at 0 the lapsed density only moves with the bounds (which never widen in these trials,
so its outflow is never negative).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.linalg import lapack

from drivermodel._jit import HAVE_NUMBA, jit
from drivermodel.cognition.model import DecisionModel

_CHUNK = 64  # conditions per banded solve (bounds the memory of the precomputed coefficients)


@dataclass(frozen=True)
class FptSolution:
    """First-passage probabilities per time step, per condition."""

    t: NDArray  # [s] step ends, (n_t + 1,), t[0] = 0
    p_up: NDArray  # [-] P(go bound crossed in (t[n-1], t[n]]), (n_cond, n_t)
    p_low: NDArray  # [-] same for the wait bound

    @property
    def undecided(self) -> NDArray:
        """P(no crossing by t[-1]) per condition."""
        return 1.0 - self.p_up.sum(axis=1) - self.p_low.sum(axis=1)


def _initial(model: DecisionModel, b0: NDArray, y: NDArray, h: float) -> NDArray:
    """Initial density q(y, 0) on the interior nodes, (n_cond, m), integrating to 1."""
    lo, hi = model.start.relative_range(b0)
    lo = np.asarray(lo, dtype=float)[:, None]
    hi = np.asarray(hi, dtype=float)[:, None]
    if np.any(lo <= -1) or np.any(hi >= 1):
        raise ValueError("the start point must lie strictly between the bounds")
    # point mass: split between the two nearest nodes (keeps mass and mean); range: cell overlap
    pos = (lo + 1.0) / h  # node index (node i at -1 + i h)
    i0 = np.floor(pos)
    f = pos - i0
    j = np.arange(1, y.size + 1)[None, :]
    point = ((j == i0) * (1.0 - f) + (j == i0 + 1) * f) / h
    overlap = np.clip(np.minimum(hi, y + h / 2) - np.maximum(lo, y - h / 2), 0.0, None)
    with np.errstate(invalid="ignore", divide="ignore"):
        spread = overlap / ((hi - lo) * h)
    q = np.where(hi > lo, spread, point)
    return q / (q.sum(axis=1, keepdims=True) * h)


def solve_fpt(
    model: DecisionModel,
    tta: ArrayLike,
    distance: ArrayLike,
    t_max: float = 2.5,
    dt: float = 0.01,
    n_cells: int = 50,
    start_substeps: int = 10,
    max_cfl: float = 1.5,
    max_substeps: int = 8,
    right_of_way: ArrayLike = False,
) -> FptSolution:
    """First-passage probabilities per step for each (tta [s], distance [m]) condition.

    ``right_of_way`` (bool, per condition or for all) is the evidence's right-of-way flag, held
    over the window (the drift's ``row_gap`` term).
    ``dt`` [s] is the output (and main integration) step; the first two steps, where the
    density is still a near-point mass and BDF2 would lose its order, are integrated with
    ``start_substeps`` sub-steps each. ``n_cells`` is M, the number of cells across the bounds.
    Central differences with BDF2 are not monotone: where the drift is so strong that the
    density crosses several cells per step, first-passage probabilities can come out negative.
    A chunk where that happens is solved again with steps small enough that, while probability
    is undecided, it crosses at most ``max_cfl`` cells per step (|V| dt / h, V the velocity in
    y), and the result is summed back into the ``dt`` bins; at most ``max_substeps`` per step
    (this bounds time and memory for extreme parameters, e.g. a bound collapsed to ~0 at the
    start, where the remaining round-off-level negatives are then set to 0).
    For the published model the defaults give the final go probability to ~2e-4 and the
    go-time CDF to < 5e-3 at every time (tests and benchmarks/cognition.py measure this).
    """
    tta = np.atleast_1d(np.asarray(tta, dtype=float))
    distance = np.atleast_1d(np.asarray(distance, dtype=float))
    row = np.atleast_1d(np.asarray(right_of_way, dtype=bool))
    tta, distance, row = np.broadcast_arrays(tta, distance, row)
    tta, distance, row = tta.ravel(), distance.ravel(), row.ravel()
    if np.any(tta <= 0) or np.any(distance < 0):
        raise ValueError("need tta > 0 and distance >= 0")
    n_t = int(round(t_max / dt))
    if n_t < 3 or n_cells < 4:
        raise ValueError("need t_max >= 3 dt and n_cells >= 4")
    parts = []
    for s in range(0, tta.size, _CHUNK):
        tt, dd, rr = tta[s : s + _CHUNK], distance[s : s + _CHUNK], row[s : s + _CHUNK]
        up, low = _solve_chunk(model, tt, dd, rr, n_t, dt, n_cells, start_substeps)
        if min(up.min(), low.min()) < -1e-7:  # too coarse where the mass leaves: refine
            undecided = 1.0 - np.cumsum(up + low, axis=1) + up + low  # at each step's start
            sub = _substeps(model, tt, dd, rr, n_t, dt, n_cells, max_cfl, undecided > 1e-6)
            sub = min(sub, max_substeps)
            if sub > 1:
                up, low = _solve_chunk(
                    model, tt, dd, rr, n_t * sub, dt / sub, n_cells, start_substeps
                )
                up = up.reshape(tt.size, n_t, sub).sum(-1)
                low = low.reshape(tt.size, n_t, sub).sum(-1)
        parts.append((up, low))
    p_up = np.concatenate([p[0] for p in parts])
    p_low = np.concatenate([p[1] for p in parts])
    return FptSolution(t=np.arange(n_t + 1) * dt, p_up=p_up, p_low=p_low)


def _substeps(model, tta, dist, row, n_t, dt, M, max_cfl, active) -> int:
    """Steps per output step so that |V| dt / h <= max_cfl (V = A/b - (b'/b) y, |y| <= 1)
    wherever ``active`` (nc, n_t) marks probability still undecided."""
    t = np.arange(n_t + 1) * dt
    T = t[:, None]
    TTA = tta[None, :] - T
    D_ = dist[None, :] * (1.0 - T / tta[None, :])
    A = np.asarray(model.drift.rate_array(T, TTA, D_, row[None, :]))
    b = np.asarray(model.bound.height_array(T, TTA), dtype=float)
    eps = 1e-6
    bp = (
        model.bound.height_array(T + eps, TTA - eps) - model.bound.height_array(T - eps, TTA + eps)
    ) / (2 * eps)
    with np.errstate(divide="ignore", invalid="ignore"):
        v = (np.abs(A) + np.abs(bp)) / b  # (n_t + 1, nc)
    v = np.maximum(v[:-1], v[1:]).T  # over each step, (nc, n_t)
    v_max = float(np.max(np.where(active, v, 0.0)))
    if not np.isfinite(v_max):
        raise ValueError("the bound must stay > 0 over the window")
    return max(1, int(np.ceil(v_max * dt / (2.0 / M) / max_cfl)))


def _coefficients(model, tta, dist, row, t_end, h_step, M, compact=False):
    """Per step (ending at t_end, length h_step): I - gamma L as (lower, diag, upper) for each
    attention state, and the outflow weights, all (n_steps, nc, ...). gamma = 2/3 h_step (BDF2).

    ``compact``: instead of the rows, the (n_steps, nc) terms they are made of, for the compiled
    loop: (P, Q, D/h, w_up, w_lo, gamma) with V/(2h) = P + Q y the face velocity."""
    h = 2.0 / M
    y_face = -1.0 + h * (np.arange(M) + 0.5)  # faces between nodes i and i+1, i = 0..M-1
    T = t_end[:, None]
    TTA = tta[None, :] - T
    D_ = dist[None, :] * (1.0 - T / tta[None, :])
    A = np.asarray(model.drift.rate_array(T, TTA, D_, row[None, :]), dtype=float)
    b = np.asarray(model.bound.height_array(T, TTA), dtype=float)
    if np.any(b <= 0):
        raise ValueError("the bound must stay > 0 over the window")
    eps = 1e-6
    b_plus = model.bound.height_array(T + eps, TTA - eps)
    bp = (b_plus - model.bound.height_array(T - eps, TTA + eps)) / (2 * eps)  # db/dt [1/s]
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


def _march(coef, q, q_prev, lapse):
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
        _march_compiled(P, Q, Dh, gamma, 2.0 / (m + 1), x0, xp, q_prev is not None, top[..., 0],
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
        q_new = _solve_gated(
            scale * sub, scale * dia - (scale - 1.0), scale * sup, g, lapse[0], lapse[1], rhs
        )
        top[n], bot[n] = q_new[:, -1], q_new[:, 0]
        q_prev, q = q, q_new
    return q, q_prev, top, bot


@jit
def _march_compiled(P, Q, Dh, gamma, h, x0, x_prev, has_prev, top, bot, last, before):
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


def _solve_chunk(model, tta, dist, row, n_t, dt, M, k):
    nc = tta.size
    h = 2.0 / M
    y = -1.0 + h * np.arange(1, M)  # interior nodes
    lapse_on, lapse_off = model.drift.lapse_rates()
    ns = 2 if lapse_on > 0 else 1
    b0 = np.asarray(model.bound.height_array(0.0, tta), dtype=float)
    q = np.zeros((nc, M - 1, ns))
    q[:, :, 0] = _initial(model, b0, y, h)
    if ns == 2:  # a decision may start in a lapse
        p_lapsed = model.drift.lapse_at_start()
        q[:, :, 1] = p_lapsed * q[:, :, 0]
        q[:, :, 0] *= 1.0 - p_lapsed
    # phase 1: [0, 2 dt] in 2k fine steps; phase 2: coarse BDF2 from the fine q(dt), q(2 dt)
    hf = dt / k
    t_fine = hf * np.arange(1, 2 * k + 1)
    t_coarse = dt * np.arange(3, n_t + 1)
    compact = ns == 1 and HAVE_NUMBA
    fine = _coefficients(model, tta, dist, row, t_fine, np.full(2 * k, hf), M, compact)
    coarse = _coefficients(model, tta, dist, row, t_coarse, np.full(n_t - 2, dt), M, compact)
    lap_f = (lapse_on, lapse_off, np.full(2 * k, 2.0 / 3.0 * hf))
    lap_c = (lapse_on, lapse_off, np.full(n_t - 2, 2.0 / 3.0 * dt))
    # the fine phase needs q at t = dt as well: run it in two halves
    qa, qa_prev, top1, bot1 = _march([tuple(a[:k] for a in cf) for cf in fine], q, None, lap_f)
    qb, qb_prev, top2, bot2 = _march([tuple(a[k:] for a in cf) for cf in fine], qa, qa_prev, lap_f)
    _, _, top3, bot3 = _march(coarse, qb, qa, lap_c)

    def weights(cf_list, i):  # outflow weights of each attention state, (n_steps, nc, ns)
        return np.stack([cf[i] for cf in cf_list], axis=-1)

    J_up_f = (weights(fine, 3) * np.concatenate([top1, top2])).sum(-1)  # (2k, nc) [1/s]
    J_lo_f = (weights(fine, 4) * np.concatenate([bot1, bot2])).sum(-1)
    J_up_c = (weights(coarse, 3) * top3).sum(-1)
    J_lo_c = (weights(coarse, 4) * bot3).sum(-1)
    return (
        _absorbed(J_up_f.T, J_up_c.T, hf, dt, k),
        _absorbed(J_lo_f.T, J_lo_c.T, hf, dt, k),
    )


def _bdf2_integral(J: NDArray, h: float, G1: NDArray | None, G0: NDArray) -> NDArray:
    """Cumulative absorbed mass G at each step end from outflows J (nc, n) by the BDF2 rule
    G_n = (4 G_{n-1} - G_{n-2} + 2 h J_n)/3 (backward Euler G_1 = G_0 + h J_1 if G1 is None)."""
    if G1 is None:
        G1 = G0 + h * J[:, :1]
        J = J[:, 1:]
        head = [G1]
    else:
        head = []
    if J.shape[1] == 0:
        return np.hstack(head)
    from scipy.signal import lfilter  # scipy.signal takes ~1.8 s to import: only when solving

    zi = np.hstack([4.0 / 3.0 * G1 - 1.0 / 3.0 * G0, -1.0 / 3.0 * G1])  # filter state
    G = lfilter([2 * h / 3], [1.0, -4.0 / 3.0, 1.0 / 3.0], J, axis=1, zi=zi)[0]
    return np.hstack(head + [G])


def _absorbed(J_fine: NDArray, J_coarse: NDArray, hf: float, dt: float, k: int) -> NDArray:
    """Mass absorbed in each output step (nc, n_t), with the same time rule as the density."""
    zero = np.zeros((J_fine.shape[0], 1))
    G_fine = _bdf2_integral(J_fine, hf, None, zero)  # at hf, 2hf, ..., 2 dt
    G1, G2 = G_fine[:, k - 1 : k], G_fine[:, 2 * k - 1 : 2 * k]
    G_coarse = _bdf2_integral(J_coarse, dt, G2, G1)  # at 3 dt, ..., n_t dt
    return np.diff(np.hstack([zero, G1, G2, G_coarse]), axis=1)


def _solve_gated(sub, dia, sup, gamma, lam, mu, rhs):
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
