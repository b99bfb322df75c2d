"""Batched Monte Carlo of the gap-acceptance trial: N trials at once, vectorised.

The setting of Zgonnikov, Abbink & Markkula (2022): one oncoming car appears at time-to-arrival
tta0 [s] and distance d0 [m] and approaches at constant speed d0/tta0, so
TTA(t) = tta0 - t and d(t) = d0 (1 - t/tta0). The same Euler-Maruyama + Brownian-bridge scheme
as :mod:`drivermodel.cognition.process`; a trial's decision is the first bound crossed before
``window`` [s]; its response time is the crossing time plus the non-decision time.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from drivermodel.cognition.model import DecisionModel


@dataclass(frozen=True)
class TrialBatch:
    """Outcomes of N simulated trials."""

    choice: NDArray  # [-] +1 go bound, -1 wait bound, 0 no crossing within the window
    t_decision: NDArray  # [s] bound-crossing time (nan if none)
    rt: NDArray  # [s] response time = t_decision + non-decision time (nan if none)
    tta: NDArray  # [s] condition of each trial
    distance: NDArray  # [m] condition of each trial

    @property
    def go(self) -> NDArray:
        """Go responses within the window (crossing the go bound, response time <= window)."""
        return self.choice == 1


def simulate_gap_trials(
    model: DecisionModel,
    tta: ArrayLike,
    distance: ArrayLike,
    n_trials: int,
    rng: np.random.Generator,
    window: float = 2.5,
    dt: float = 1e-3,
    bridge: bool = True,
) -> TrialBatch:
    """Simulate ``n_trials`` trials; ``tta`` [s] and ``distance`` [m] broadcast to n_trials."""
    tta0 = np.broadcast_to(np.asarray(tta, dtype=float), (n_trials,)).copy()
    d0 = np.broadcast_to(np.asarray(distance, dtype=float), (n_trials,)).copy()
    speed_ratio = d0 / tta0  # [m/s] approach speed
    b_start = model.bound.height_array(0.0, tta0)
    x = model.start.sample_array(rng, b_start)
    lapse_on, lapse_off = model.drift.lapse_rates()
    gated = lapse_on > 0
    lapse_noise = model.drift.lapse_noise_factor() if gated else 1.0  # [-] on the noise
    p_on = -np.expm1(-lapse_on * dt)
    p_off = -np.expm1(-lapse_off * dt)
    choice = np.zeros(n_trials, dtype=np.int8)
    t_dec = np.full(n_trials, np.nan)
    sq = np.sqrt(dt)
    n_steps = int(round(window / dt))
    # few distinct conditions (the usual case): tabulate drift and bound per condition and step
    pairs, cond = np.unique(np.stack([tta0, d0], axis=1), axis=0, return_inverse=True)
    cond = cond.ravel()
    tabulate = pairs.shape[0] * (n_steps + 1) <= 20_000_000
    if tabulate:
        ts = (np.arange(n_steps + 1) * dt)[None, :]
        p_tta, p_d = pairs[:, :1], pairs[:, 1:]
        A_tab = np.asarray(model.drift.rate_array(ts, p_tta - ts, p_d * (1 - ts / p_tta)), float)
        B_tab = np.asarray(model.bound.height_array(ts, p_tta - ts), float)
    c_t = np.asarray(model.noise.sigma_array(np.arange(n_steps) * dt), dtype=float)
    # working set: the trials still undecided, compacted when half of them have finished
    idx = np.arange(n_trials)
    tt, dd, vv, cc = tta0, d0, speed_ratio, cond
    u_prev = b_start  # the bound at the start of the step (= the end of the previous one)
    attending = np.ones(n_trials, dtype=bool)
    p_start = model.drift.lapse_at_start()  # [-] probability of starting in a lapse
    if p_start > 0:  # drawn only then (other models' random streams unchanged)
        attending = rng.random(n_trials) >= p_start
    alive = np.ones(n_trials, dtype=bool)
    for i in range(n_steps):
        t = i * dt
        n_alive = int(alive.sum())
        if n_alive == 0:
            break
        if n_alive < 0.5 * idx.size:
            keep = np.flatnonzero(alive)
            idx, tt, dd, vv, cc, x, attending, u_prev = (
                a[keep] for a in (idx, tt, dd, vv, cc, x, attending, u_prev)
            )
            alive = np.ones(idx.size, dtype=bool)
        n = idx.size
        if tabulate:
            a = A_tab[cc, i]
            u1 = B_tab[cc, i + 1]
        else:
            a = model.drift.rate_array(t, tt - t, dd - vv * t)
            u1 = model.bound.height_array(t + dt, tt - t - dt)
        if gated:
            r = rng.random(n)
            attending = np.where(attending, r >= p_on, r < p_off)
            a = np.where(attending, a, 0.0)
        c = c_t[i]
        if lapse_noise != 1.0:  # per trial: the noise of a lapsed trial is scaled
            c = np.where(attending, c, c * lapse_noise)
        x0 = x
        x1 = x0 + a * dt + (c * sq) * rng.standard_normal(n)
        u0 = u_prev
        up = x1 >= u1
        lo = x1 <= -u1
        bridged = np.zeros(n, dtype=bool)
        if bridge:
            # crossing probability of the Brownian bridge, only where it is not negligible
            with np.errstate(divide="ignore", invalid="ignore"):
                k = -2.0 / (c * c * dt)  # -inf where a lapse holds the variable (c = 0)
                g_up = k * np.maximum(u0 - x0, 0.0) * (u1 - x1)
                g_lo = k * np.maximum(x0 + u0, 0.0) * (x1 + u1)
            r = rng.random(n)
            cand = ~(up | lo) & ((g_up > -40.0) | (g_lo > -40.0))  # (NaN where c = 0: False)
            near = np.flatnonzero(cand)
            p_up = np.exp(g_up[near])
            p_lo = np.exp(g_lo[near])
            b_up = r[near] < p_up
            b_lo = ~b_up & (r[near] < p_up + p_lo)
            bridged[near] = b_up | b_lo
            up[near] |= b_up
            lo[near] |= b_lo
        x = x1
        hit = (up | lo) & alive
        if hit.any():
            hi = np.flatnonzero(hit)
            h = idx[hi]
            is_up = up[hi]
            # crossing time: linear interpolation for a step that ends beyond the bound,
            # the middle of the step for a bridge crossing
            du = u1[hi] - u0[hi]
            x0h, x1h, u0h = x0[hi], x1[hi], u0[hi]
            with np.errstate(divide="ignore", invalid="ignore"):
                num = np.where(is_up, u0h - x0h, x0h + u0h)
                den = np.where(is_up, (x1h - x0h) - du, (x0h - x1h) - du)
                frac = np.clip(np.nan_to_num(num / den, nan=1.0, posinf=1.0, neginf=0.0), 0, 1)
            frac = np.where(den > 0, frac, 0.0)
            frac = np.where(bridged[hi], 0.5, frac)
            choice[h] = np.where(is_up, 1, -1)
            t_dec[h] = t + dt * frac
            alive[hi] = False
        u_prev = u1
    rt = t_dec + model.ndt.sample_array(rng, n_trials)
    late = (choice != 0) & (rt > window)  # responded after the window: no decision observed
    choice = np.where(late, 0, choice).astype(np.int8)
    rt = np.where(choice != 0, rt, np.nan)
    t_dec = np.where(choice != 0, t_dec, np.nan)
    return TrialBatch(choice=choice, t_decision=t_dec, rt=rt, tta=tta0, distance=d0)
