"""Conflict metrics from 2-D footprints: collision, PET, TTC, DRAC and foes' hard braking.

Definitions (footprints are oriented rectangles; poses are linearly interpolated between
samples, and zone entries/exits and TTC are refined by bisection to ``MetricParams.bisect_tol``):

- **Occupancy** of a conflict zone: the time intervals during which a footprint intersects the
  zone polygon (any overlap counts, not the centre).
- **PET** (post-encroachment time, Allen et al. 1978) of a zone and a foe: the time from the
  first road user's footprint leaving the zone to the second one's entering it. If both
  footprints occupy the zone at the same time, PET = 0. Per zone, the minimum over foes.
- **TTC** (time to collision, Hayward 1972) of the ego and a foe at time t: the first tau in
  [0, ttc_horizon] at which the two footprints, extrapolated from their poses at t with
  constant speed along constant headings, overlap; infinite if they do not. Overlap at tau = 0
  is a footprint collision (TTC = 0). ``min_ttc`` is the minimum over foes and over the samples
  after the ego left its waiting phase (so queueing foes behind a stopped ego do not count).
- **DRAC** (deceleration rate to avoid a crash, Cooper & Ferguson 1976) imposed on a foe: the
  constant deceleration that brings the foe's speed along its own heading down to the ego's
  velocity component along that heading before the contact, within the distance it closes in
  TTC: DRAC = max(0, v_foe - v_ego . h_foe) / (2 TTC). For a crossing ego this is
  v_foe / (2 TTC) (stop before the contact point); for a lead ego, (v_foe - v_ego) / (2 TTC).
  It grows without bound as TTC -> 0 just before a collision. SUMO's SSM uses, for crossing
  conflicts, the deceleration that makes the foe arrive after the ego has left, which for the
  same distance is at most the stopping one (``tests/metrics/test_metrics_ssm_crosscheck.py``).
  ``max_drac`` is the maximum over foes and over the samples after the ego left its waiting
  phase.
- **Hard braking**: an episode during which a foe within ``interaction_radius`` of the ego
  decelerates at ``hard_brake`` or more.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drivermodel.metrics.footprint import Array, extrapolated_overlap, rects_hit_polygon
from drivermodel.metrics.params import MetricParams
from drivermodel.metrics.tracks import Track


def _bisect(pred, t_false: float, t_true: float, tol: float) -> float:
    """The time where the scalar predicate turns from False (at t_false) to True (at t_true)."""
    while abs(t_true - t_false) > tol:
        mid = 0.5 * (t_false + t_true)
        if pred(mid):
            t_true = mid
        else:
            t_false = mid
    return t_true


def occupancy(track: Track, polygon: Array, tol: float) -> list[tuple[float, float]]:
    """Intervals [t_in, t_out] [s] during which the track's footprint intersects the polygon."""
    inside = rects_hit_polygon(track.corners(), polygon)
    if not inside.any():
        return []

    def hit(t: float) -> bool:
        return bool(rects_hit_polygon(track.corners_at(t), polygon)[0])

    t = track.t
    edges = np.diff(inside.astype(int))
    starts = list(np.flatnonzero(edges == 1) + 1)
    ends = list(np.flatnonzero(edges == -1))
    if inside[0]:
        starts.insert(0, 0)
    if inside[-1]:
        ends.append(len(t) - 1)
    out = []
    for i0, i1 in zip(starts, ends, strict=True):
        t_in = t[i0] if i0 == 0 else _bisect(hit, t[i0 - 1], t[i0], tol)
        t_out = t[i1] if i1 == len(t) - 1 else _bisect(lambda s: not hit(s), t[i1], t[i1 + 1], tol)
        out.append((float(t_in), float(t_out)))
    return out


def pet(ego: list[tuple[float, float]], foe: list[tuple[float, float]]) -> float:
    """PET [s] between two occupancy lists of one zone; 0 if they overlap, inf if one is empty."""
    best = np.inf
    for e_in, e_out in ego:
        for f_in, f_out in foe:
            if f_out < e_in:
                best = min(best, e_in - f_out)  # foe first, then ego
            elif e_out < f_in:
                best = min(best, f_in - e_out)  # ego first, then foe
            else:
                best = 0.0
    return float(best)


@dataclass(frozen=True)
class FoeConflict:
    """Conflict measures of the ego with one foe."""

    foe: str
    min_ttc: float  # [s] inf if never on a collision course
    t_min_ttc: float  # [s] time of min_ttc (nan if none)
    max_drac: float  # [m/s^2] 0 if never on a collision course
    collision: bool  # footprints overlapped at a sample
    t_collision: float  # [s] first overlap (nan if none)
    pet: dict[str, float]  # zone id -> PET [s] (inf if the foe never entered the zone)
    hard_brakes: int  # hard-braking episodes while within interaction_radius of the ego
    min_accel: float  # [m/s^2] lowest acceleration while interacting (nan if never near)


def _ttc_series(
    ego: Track, foe: Track, t: Array, active: Array, p: MetricParams, chunk: int = 128
) -> tuple[Array, Array, Array]:
    """TTC [s], DRAC [m/s^2] and current footprint overlap of ego and foe at the times ``t``.

    TTC is searched only at the ``active`` samples (vectorised over samples and a tau grid of
    step ``ttc_dt``, then bisected to ``bisect_tol``); elsewhere it is inf, or 0 on overlap.
    A contact shorter than ``ttc_dt`` between two grid points can be missed.
    """
    ex, ey, epsi, ev = ego.pose(t)
    fx, fy, fpsi, fv = foe.pose(t)
    ec, es, fc, fs = np.cos(epsi), np.sin(epsi), np.cos(fpsi), np.sin(fpsi)
    evx, evy = ev * ec, ev * es
    fvx, fvy = fv * fc, fv * fs

    ego_pose = (ex, ey, ec, es, evx, evy)
    foe_pose = (fx, fy, fc, fs, fvx, fvy)
    ego_size, foe_size = (ego.length, ego.width), (foe.length, foe.width)

    def overlap(i: Array, tau: Array) -> Array:
        """Overlap of the footprints extrapolated from samples i (m,) by tau (m, k)."""
        return extrapolated_overlap(i, tau, ego_pose, ego_size, foe_pose, foe_size)

    current = overlap(np.arange(len(t)), np.zeros((len(t), 1)))[:, 0]
    ttc = np.where(current, 0.0, np.inf)
    # the footprints can only overlap while their bounding circles do: solve
    # |d + w tau| = r for the circles' contact interval and search only inside it
    r = 0.5 * (np.hypot(ego.length, ego.width) + np.hypot(foe.length, foe.width))  # [m]
    dx, dy, wx, wy = fx - ex, fy - ey, fvx - evx, fvy - evy
    qa = wx**2 + wy**2
    qb = 2.0 * (dx * wx + dy * wy)
    qc = dx**2 + dy**2 - r**2
    disc = qb**2 - 4.0 * qa * qc
    moving_apart = qa < 1e-12  # no relative motion: the distance stays as it is
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.sqrt(np.maximum(disc, 0.0))
        t1 = np.where(moving_apart, np.where(qc <= 0, 0.0, np.inf), (-qb - root) / (2.0 * qa))
        t2 = np.where(moving_apart, np.where(qc <= 0, np.inf, -np.inf), (-qb + root) / (2.0 * qa))
    t1 = np.where(~moving_apart & (disc < 0), np.inf, np.maximum(t1, 0.0))
    t2 = np.minimum(t2, p.ttc_horizon)
    todo = np.flatnonzero(active & ~current & (t1 <= t2))
    n_grid = np.ceil((t2[todo] - t1[todo]) / p.ttc_dt).astype(int) + 1
    todo = todo[np.argsort(n_grid, kind="stable")]  # chunks of similar grid length
    n_bisect = max(1, int(np.ceil(np.log2(p.ttc_dt / p.bisect_tol))))
    for start in range(0, len(todo), chunk):
        i = todo[start : start + chunk]
        k = int(np.ceil((t2[i] - t1[i]).max() / p.ttc_dt)) + 1
        grid = t1[i, None] + p.ttc_dt * np.arange(k)[None, :]  # (m, k) [s]
        hits = overlap(i, grid) & (grid <= t2[i, None])
        has = hits.any(1)
        i, grid, j = i[has], grid[has], np.argmax(hits[has], axis=1)
        hi = grid[np.arange(len(i)), j]
        # no overlap at lo: the previous grid point, or (j = 0) before the circles touch
        lo = np.maximum(hi - p.ttc_dt, 0.0)
        for _ in range(n_bisect):  # the first tau of overlap, bisected on all samples at once
            mid = 0.5 * (lo + hi)
            ov = overlap(i, mid[:, None])[:, 0]
            hi, lo = np.where(ov, mid, hi), np.where(ov, lo, mid)
        ttc[i] = hi
    # DRAC: the foe's speed along its heading, less the ego's velocity component along it
    closing = fv - (evx * fc + evy * fs)
    with np.errstate(divide="ignore", invalid="ignore"):
        drac = np.where(np.isfinite(ttc) & (ttc > 0), np.maximum(closing, 0.0) / (2.0 * ttc), 0.0)
    return ttc, drac, current


def foe_conflict(
    ego: Track,
    foe: Track,
    zones: dict[str, Array],
    ego_occ: dict[str, list[tuple[float, float]]],
    moving_from: float,
    p: MetricParams,
) -> FoeConflict:
    """All conflict measures of the ego with one foe (see the module docstring)."""
    t = foe.t[(foe.t >= ego.t[0]) & (foe.t <= ego.t[-1])]
    # a zone the ego never occupied has PET inf whatever the foe did: skip its occupancy
    pets = {
        z: pet(ego_occ[z], occupancy(foe, poly, p.bisect_tol)) if ego_occ[z] else np.inf
        for z, poly in zones.items()
    }
    if len(t) == 0:
        return FoeConflict(foe.id, np.inf, np.nan, 0.0, False, np.nan, pets, 0, np.nan)
    moving = t >= moving_from
    ttc, drac, overlapping = _ttc_series(ego, foe, t, moving, p)
    collision = bool(overlapping.any())
    t_coll = float(t[np.argmax(overlapping)]) if collision else np.nan
    ttc_m = np.where(moving, ttc, np.inf)
    k = int(np.argmin(ttc_m))
    min_ttc = float(ttc_m[k])
    # hard braking of the foe while it interacts with the ego
    ex, ey, _, _ = ego.pose(t)
    fx, fy, _, _ = foe.pose(t)
    near = np.hypot(fx - ex, fy - ey) <= p.interaction_radius
    accel = np.interp(t, foe.t, foe.accel) if foe.accel is not None else np.full(len(t), np.nan)
    hard = near & (accel <= -p.hard_brake)
    episodes = int(hard[0]) + int(np.count_nonzero(np.diff(hard.astype(int)) == 1))
    return FoeConflict(
        foe=foe.id,
        min_ttc=min_ttc,
        t_min_ttc=float(t[k]) if np.isfinite(min_ttc) else np.nan,
        max_drac=float(np.max(np.where(moving, drac, 0.0))),
        collision=collision,
        t_collision=t_coll,
        pet=pets,
        hard_brakes=episodes,
        min_accel=float(np.min(accel[near])) if near.any() else np.nan,
    )
