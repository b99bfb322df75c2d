"""Conflicts between paths that meet: areas from the swept footprints, PET, SSAM's types, and
TTC and DRAC from a prediction along each road user's own path.

Definitions (footprints are oriented rectangles at the recorded samples, as :mod:`.conflict`):

- **Path**: where a road user's footprint centre went over the run (its recorded track, a
  polyline in arclength). A road user is predicted along its own path, not along its heading.
- **Conflict area** of the ego and a foe: the part of the intersection of the two swept
  footprints (the union of each one's footprints over the run) where their headings differ by
  at least ``rear_end_angle``; one area per connected part. Found as the pairs of samples
  (ego i, foe j) whose footprints overlap (at any two times), grouped into connected sets of
  pairs. Where the paths run together (headings within ``rear_end_angle``: one follows the
  other on the same lane) there is no area: that is a rear-end situation, below.
- **PET** (post-encroachment time, Allen, Shin & Cooper 1978) of an area: from the first road
  user's footprint leaving the area to the second one's entering it; 0 when both are in the area
  at once. A road user is in the area while its footprint overlaps the other's swept footprint
  there; entries and exits are bisected between samples to ``bisect_tol``.
- **Type** (SSAM, Gettman et al. 2008, FHWA-HRT-08-051, by the conflict angle): the angle
  between the two headings at the area's centre (the pair of samples whose footprint centres'
  midpoint is nearest the mean of those midpoints over the area's pairs):
  rear-end below ``rear_end_angle`` (30 deg), crossing above ``crossing_angle`` (85 deg), and
  between them lane-change / merge (``"merge"`` here).
- **Path-based TTC** (time to collision, Hayward 1972) at a sample: each road user moves along
  its own path from where it is, at its current speed and acceleration (stopping at speed 0,
  :func:`travelled`); TTC is the first tau in [0, ttc_horizon] at which the two footprints on
  their paths overlap (grid of ``ttc_dt``, then bisected), inf if they do not. Per area event,
  the minimum over the samples up to the second road user's entry, at most ``ttc_horizon``
  before it.
- **DRAC** (deceleration rate to avoid a crash, Cooper & Ferguson 1976) of an area event at a
  sample with a finite TTC: the smaller of the decelerations to stop short of the predicted
  contact, v^2 / (2 d), d the distance travelled to it in TTC, of the road users heading
  towards the other there (the crash is avoided if either of those stops; a leader that
  stops is still run into).
- **Rear-end** (one road user on the other's path behind it, headings within
  ``rear_end_angle``): the gap along the leader's path, g = s_lead - s_follow - (L_lead +
  L_follow) / 2, closes by the predicted travels: TTC is the first tau with g + x_lead(tau) -
  x_follow(tau) = 0 (:func:`rear_end_ttc`), DRAC the follower's (v_f - v_l)^2 / (2 g) while it
  closes (Archer 2005, after Cooper & Ferguson 1976). One event per spell of following with a
  finite TTC; a rear-end event has no PET.
- An event is a **conflict** when its PET is below ``conflict_pet`` or its minimum TTC below
  ``conflict_ttc``.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd
from scipy import ndimage

from drivermodel.metrics.conflict import _bisect
from drivermodel.metrics.footprint import Array, convex_overlap, points_in_polygon, rect_corners
from drivermodel.metrics.params import MetricParams
from drivermodel.metrics.tracks import Track
from drivermodel.polyline import Polyline

#: the columns of ``conflicts.parquet``, one row per event
EVENT_COLUMNS = (
    "foe", "foe_movement", "type", "zone", "t", "pet", "first", "angle", "ttc_min",
    "t_ttc_min", "drac_max", "conflict", "x", "y",
)  # fmt: skip
TYPES = ("crossing", "merge", "rear_end")


@dataclass(frozen=True)
class ConflictEvent:
    """One meeting of the ego's path and a foe's (a row of ``conflicts.parquet``)."""

    foe: str  # the foe's id
    foe_movement: str  # its approach and exit edge, "<approach>-><exit>" ("" if unknown)
    type: str  # "crossing" | "merge" | "rear_end" (SSAM's types by the angle)
    zone: str  # the run's conflict zone (geometry.json) holding the area's centre, "" if none
    t: float  # [s] the second road user's entry into the area (rear-end: the min TTC's time)
    pet: float  # [s] post-encroachment time (nan for a rear-end event)
    first: str  # "ego" or "foe": which one passed first (rear-end: which one leads)
    angle: float  # [deg] the conflict angle, 0-180
    ttc_min: float  # [s] the lowest path-based TTC (inf: never on a collision course)
    t_ttc_min: float  # [s] when (nan if inf)
    drac_max: float  # [m/s^2] the highest DRAC (0 if never on a collision course)
    conflict: bool  # pet < conflict_pet or ttc_min < conflict_ttc
    x: float  # [m] the area's centre (rear-end: midway between the two at t)
    y: float  # [m]


def travelled(v: Array | float, a: Array | float, tau: Array | float) -> Array:
    """[m] distance covered in ``tau`` [s] from speed ``v`` [m/s] at a constant acceleration
    ``a`` [m/s^2], stopping (not reversing) when the speed reaches 0."""
    v, a, tau = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (v, a, tau)))
    v = np.maximum(v, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        t_stop = np.where(a < 0.0, v / -a, np.inf)  # [s]
    tt = np.minimum(tau, t_stop)
    return v * tt + 0.5 * a * tt**2


def rear_end_ttc(
    gap: float, v_lead: float, a_lead: float, v_follow: float, a_follow: float, horizon: float
) -> float:
    """[s] first tau in [0, horizon] at which g + x_lead(tau) - x_follow(tau) = 0, x the
    :func:`travelled` distances; inf if the gap never closes, 0 if ``gap`` <= 0.

    Exact: the gap is a quadratic in tau between the two stopping times, solved piece by piece.
    """
    if gap <= 0.0:
        return 0.0
    stops = [v / -a for v, a in ((v_lead, a_lead), (v_follow, a_follow)) if a < 0.0 and v > 0.0]
    knots = sorted({0.0, horizon, *(s for s in stops if 0.0 < s < horizon)})
    for t0, t1 in zip(knots[:-1], knots[1:], strict=True):
        # on (t0, t1) each road user moves at a constant acceleration or stands
        g0 = gap + float(travelled(v_lead, a_lead, t0) - travelled(v_follow, a_follow, t0))
        vl, al = _state(v_lead, a_lead, t0)
        vf, af = _state(v_follow, a_follow, t0)
        # g(t0 + u) = g0 + (vl - vf) u + (al - af) u^2 / 2
        qa, qb, qc = 0.5 * (al - af), vl - vf, g0
        roots = _quadratic_roots(qa, qb, qc)
        hit = [u for u in roots if 0.0 <= u <= t1 - t0]
        if hit:
            return t0 + min(hit)
    return math.inf


def _state(v: float, a: float, t: float) -> tuple[float, float]:
    """Speed [m/s] and acceleration [m/s^2] at ``t`` of a road user that stops at speed 0."""
    if a < 0.0 and (v <= 0.0 or t >= v / -a):
        return 0.0, 0.0
    return max(v + a * t, 0.0), a


def _quadratic_roots(qa: float, qb: float, qc: float) -> list[float]:
    if abs(qa) < 1e-12:
        return [-qc / qb] if abs(qb) > 1e-12 else []
    disc = qb * qb - 4.0 * qa * qc
    if disc < 0.0:
        return []
    r = math.sqrt(disc)
    return [(-qb - r) / (2.0 * qa), (-qb + r) / (2.0 * qa)]


@dataclass(frozen=True)
class _Path:
    """A track's footprint centre as a path: knots at strictly increasing arclength."""

    s_of_sample: Array  # [m] arclength of every sample
    s: Array  # [m] arclength of the knots
    x: Array  # [m]
    y: Array  # [m]
    psi: Array  # [rad] heading at the knots (unwrapped)
    knot_first: Array  # the first sample at each knot
    knot_last: Array  # the last sample at each knot (before the next knot's first)

    @classmethod
    def of(cls, tr: Track) -> _Path:
        s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(tr.cx), np.diff(tr.cy)))])
        # a sample that moved less than 1 mm since the one before joins that one's knot, so
        # the knots' arclength increases strictly (a standing road user is one knot)
        keep = np.concatenate([[True], np.diff(s) > 1e-3])
        first = np.flatnonzero(keep)
        last = np.concatenate([first[1:] - 1, [len(s) - 1]])
        s_k = s[first]
        return cls(s, s_k, tr.cx[first], tr.cy[first], tr.psi[first], first, last)

    def pose_at(self, q: Array) -> tuple[Array, Array, Array]:
        """Centre x, y [m] and heading [rad] at arclength ``q`` [m]; past the end, straight on."""
        if len(self.s) == 1:
            c, s_ = math.cos(self.psi[0]), math.sin(self.psi[0])
            d = q - self.s[0]
            return self.x[0] + c * d, self.y[0] + s_ * d, np.full(np.shape(q), self.psi[0])
        x = np.interp(q, self.s, self.x)
        y = np.interp(q, self.s, self.y)
        psi = np.interp(q, self.s, self.psi)
        beyond = np.maximum(q - self.s[-1], 0.0)
        return (
            x + beyond * math.cos(self.psi[-1]),
            y + beyond * math.sin(self.psi[-1]),
            psi,
        )


def _angle_deg(a: Array, b: Array) -> Array:
    """[deg] the unsigned angle between headings ``a`` and ``b`` [rad], 0-180."""
    d = np.angle(np.exp(1j * (np.asarray(a) - np.asarray(b))))
    return np.degrees(np.abs(d))


@dataclass(frozen=True)
class _Meeting:
    """The two paths and the pairs (ego knot i, foe knot j) whose footprints overlap, with
    their headings' angle [deg]."""

    pe: _Path
    pf: _Path
    i: Array
    j: Array
    angle: Array


def _meeting(ego: Track, foe: Track) -> _Meeting:
    pe, pf = _Path.of(ego), _Path.of(foe)
    return _Meeting(pe, pf, *_knot_overlaps(ego, pe, foe, pf))


def _knot_overlaps(ego: Track, pe: _Path, foe: Track, pf: _Path) -> tuple[Array, Array, Array]:
    """Pairs (ego knot, foe knot) whose footprints overlap, with their headings' angle [deg]."""
    r = 0.5 * (math.hypot(ego.length, ego.width) + math.hypot(foe.length, foe.width))
    ii, jj = [], []
    chunk = 512
    for k0 in range(0, len(pe.s), chunk):
        ex, ey = pe.x[k0 : k0 + chunk, None], pe.y[k0 : k0 + chunk, None]
        near = (ex - pf.x[None, :]) ** 2 + (ey - pf.y[None, :]) ** 2 <= r * r
        i, j = np.nonzero(near)
        ii.append(i + k0)
        jj.append(j)
    i = np.concatenate(ii) if ii else np.zeros(0, int)
    j = np.concatenate(jj) if jj else np.zeros(0, int)
    if len(i):
        a = rect_corners(pe.x[i], pe.y[i], pe.psi[i], ego.length, ego.width)
        b = rect_corners(pf.x[j], pf.y[j], pf.psi[j], foe.length, foe.width)
        hit = convex_overlap(a, b)
        i, j = i[hit], j[hit]
    return i, j, _angle_deg(pe.psi[i], pf.psi[j])


def _occupancy(
    tr: Track,
    path: _Path,
    knots: Array,
    other: Track,
    other_path: _Path,
    other_knots: Array,
    tol: float,
) -> tuple[float, float]:
    """[s] when ``tr``'s footprint enters and leaves the area: its ``knots`` overlap the
    other's footprints at ``other_knots`` (the other's swept footprint there)."""
    corners = rect_corners(
        other_path.x[other_knots], other_path.y[other_knots], other_path.psi[other_knots],
        other.length, other.width,
    )  # fmt: skip

    def inside(t: float) -> bool:
        return bool(convex_overlap(tr.corners_at(t)[0][None], corners).any())

    i0 = int(path.knot_first[knots.min()])
    i1 = int(path.knot_last[knots.max()])
    t_in = tr.t[i0] if i0 == 0 else _bisect(inside, tr.t[i0 - 1], tr.t[i0], tol)
    if i1 == len(tr.t) - 1:
        t_out = tr.t[i1]
    else:
        t_out = _bisect(lambda s: not inside(s), tr.t[i1], tr.t[i1 + 1], tol)
    return float(t_in), float(t_out)


def _predicted_overlap(
    ego: Track, pe: _Path, ea: Array, foe: Track, pf: _Path, fa: Array, t: Array, tau: Array
) -> tuple[Array, Array, Array]:
    """Overlap of the footprints predicted along their paths from times ``t`` (m,) by ``tau``
    (m, k), and the distances [m] each has travelled then."""
    out = []
    for tr, path, acc in ((ego, pe, ea), (foe, pf, fa)):
        s0 = np.interp(t, tr.t, path.s_of_sample)
        v = np.interp(t, tr.t, tr.speed)
        a = np.interp(t, tr.t, acc)
        d = travelled(v[:, None], a[:, None], tau)
        x, y, psi = path.pose_at(s0[:, None] + d)
        out.append((x, y, psi, d))
    (ex, ey, epsi, de), (fx, fy, fpsi, df) = out
    r = 0.5 * (math.hypot(ego.length, ego.width) + math.hypot(foe.length, foe.width))
    near = (ex - fx) ** 2 + (ey - fy) ** 2 <= r * r
    hit = np.zeros(near.shape, dtype=bool)
    if near.any():
        a = rect_corners(ex[near], ey[near], epsi[near], ego.length, ego.width)
        b = rect_corners(fx[near], fy[near], fpsi[near], foe.length, foe.width)
        hit[near] = convex_overlap(a, b)
    return hit, de, df


def path_ttc(
    ego: Track, foe: Track, t: Array, p: MetricParams, ego_accel: Array | None = None
) -> tuple[Array, Array]:
    """Path-based TTC [s] (inf: none within ``ttc_horizon``) and DRAC [m/s^2] of the ego and a
    foe at the times ``t`` (see the module docstring)."""
    pe, pf = _Path.of(ego), _Path.of(foe)
    ea = _accel(ego, ego_accel)
    fa = _accel(foe, None)
    t = np.asarray(t, dtype=float)
    ttc = np.full(len(t), np.inf)
    drac = np.zeros(len(t))
    if len(t) == 0:
        return ttc, drac
    k = int(math.ceil(p.ttc_horizon / p.ttc_dt)) + 1
    grid = np.minimum(p.ttc_dt * np.arange(k), p.ttc_horizon)[None, :].repeat(len(t), 0)
    hit, _, _ = _predicted_overlap(ego, pe, ea, foe, pf, fa, t, grid)
    has = hit.any(1)
    if not has.any():
        return ttc, drac
    rows = np.flatnonzero(has)
    j = np.argmax(hit[rows], axis=1)
    hi = grid[rows, j]
    lo = np.maximum(hi - p.ttc_dt, 0.0)
    at0 = j == 0
    n_bisect = max(1, int(math.ceil(math.log2(p.ttc_dt / p.bisect_tol))))
    tr_ = t[rows]
    for _ in range(n_bisect):
        mid = 0.5 * (lo + hi)
        ov, _, _ = _predicted_overlap(ego, pe, ea, foe, pf, fa, tr_, mid[:, None])
        ov = ov[:, 0]
        hi, lo = np.where(ov, mid, hi), np.where(ov, lo, mid)
    hi = np.where(at0, 0.0, hi)
    ttc[rows] = hi
    _, de, df = _predicted_overlap(ego, pe, ea, foe, pf, fa, tr_, hi[:, None])
    ve = np.interp(tr_, ego.t, ego.speed)
    vf = np.interp(tr_, foe.t, foe.speed)
    # at the predicted contact, only a road user heading towards the other avoids it by
    # stopping (a leader that stops is still run into)
    ex, ey, epsi = pe.pose_at(np.interp(tr_, ego.t, pe.s_of_sample) + de[:, 0])
    fx, fy, fpsi = pf.pose_at(np.interp(tr_, foe.t, pf.s_of_sample) + df[:, 0])
    e_towards = (fx - ex) * np.cos(epsi) + (fy - ey) * np.sin(epsi) > 0
    f_towards = (ex - fx) * np.cos(fpsi) + (ey - fy) * np.sin(fpsi) > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        # Cooper & Ferguson 1976: the constant deceleration that stops it within d
        need_e = np.where(e_towards & (de[:, 0] > 0), ve**2 / (2.0 * de[:, 0]), np.inf)
        need_f = np.where(f_towards & (df[:, 0] > 0), vf**2 / (2.0 * df[:, 0]), np.inf)
    need = np.minimum(need_e, need_f)
    drac[rows] = np.where(hi > 0, np.where(np.isfinite(need), need, 0.0), 0.0)
    return ttc, drac


def _accel(tr: Track, accel: Array | None) -> Array:
    if accel is not None:
        return np.nan_to_num(np.asarray(accel, dtype=float))
    if tr.accel is not None:
        return np.nan_to_num(np.asarray(tr.accel, dtype=float))
    return np.zeros(len(tr.t))


def _zone_of(x: float, y: float, zones: dict[str, Array], movement: str) -> str:
    """The conflict zone holding (x, y) [m], the foe movement's own zones first (the lane-wide
    zones of different movements overlap); "" if none."""
    pt = np.array([[x, y]])
    order = sorted(zones, key=lambda z: not z.startswith(f"{movement}#"))
    return next((z for z in order if points_in_polygon(pt, zones[z])[0]), "")


def _type(angle: float, p: MetricParams) -> str:
    """SSAM's type by the conflict angle [deg] (FHWA-HRT-08-051)."""
    if angle < p.rear_end_angle:
        return "rear_end"
    return "crossing" if angle > p.crossing_angle else "merge"


def area_events(
    ego: Track,
    foe: Track,
    movement: str,
    zones: dict[str, Array],
    p: MetricParams,
    ego_accel: Array | None = None,
    meeting: _Meeting | None = None,
) -> list[ConflictEvent]:
    """The crossing and merge events of the ego and one foe (one per conflict area).

    Where two paths part after running together (a follower that turns off the ego's path),
    the footprints still overlap at an angle where they part; such a meeting is the end of
    the rear-end situation, not a conflict area: a meeting set of pairs that continues, in
    the same connected set, pairs of the paths running together that come before it on both
    paths is left out. (A merge's running-together pairs come after it.)
    """
    mt = meeting or _meeting(ego, foe)
    pe, pf, i, j, angle = mt.pe, mt.pf, mt.i, mt.j, mt.angle
    if len(i) == 0:
        return []
    together = angle < p.rear_end_angle
    full = np.zeros((len(pe.s), len(pf.s)), dtype=bool)
    full[i, j] = True
    whole, _ = ndimage.label(full, structure=np.ones((3, 3), dtype=int))
    meet = ~together
    grid = np.zeros_like(full)
    grid[i[meet], j[meet]] = True
    labels, n = ndimage.label(grid, structure=np.ones((3, 3), dtype=int))
    part_of = whole[i, j]
    lab = np.where(meet, labels[i, j], 0)
    out = []
    for c in range(1, n + 1):
        m = lab == c
        ki, kj = np.unique(i[m]), np.unique(j[m])
        before = together & (part_of == part_of[m][0]) & (i < ki.min()) & (j < kj.min())
        if before.any():  # two paths parting after running together
            continue
        e_in, e_out = _occupancy(ego, pe, ki, foe, pf, kj, p.bisect_tol)
        f_in, f_out = _occupancy(foe, pf, kj, ego, pe, ki, p.bisect_tol)
        first = "ego" if (e_in, e_out) <= (f_in, f_out) else "foe"
        if e_in <= f_out and f_in <= e_out:
            pet, t_event = 0.0, max(e_in, f_in)
        elif e_out < f_in:
            pet, t_event = f_in - e_out, f_in
        else:
            pet, t_event = e_in - f_out, e_in
        mx, my = 0.5 * (pe.x[i[m]] + pf.x[j[m]]), 0.5 * (pe.y[i[m]] + pf.y[j[m]])
        cx, cy = float(np.mean(mx)), float(np.mean(my))
        ang = float(angle[m][np.argmin(np.hypot(mx - cx, my - cy))])
        # the path-based TTC up to the second one's entry, at most a horizon before it
        t0 = max(ego.t[0], foe.t[0], t_event - p.ttc_horizon)
        t1 = min(ego.t[-1], foe.t[-1], t_event)
        ts = foe.t[(foe.t >= t0) & (foe.t <= t1)]
        ttc, drac = path_ttc(ego, foe, ts, p, ego_accel)
        k = int(np.argmin(ttc)) if len(ttc) else 0
        ttc_min = float(ttc[k]) if len(ttc) else math.inf
        out.append(
            ConflictEvent(
                foe=foe.id,
                foe_movement=movement,
                type=_type(ang, p),
                zone=_zone_of(cx, cy, zones, movement),
                t=float(t_event),
                pet=float(pet),
                first=first,
                angle=ang,
                ttc_min=ttc_min,
                t_ttc_min=float(ts[k]) if math.isfinite(ttc_min) else math.nan,
                drac_max=float(drac.max()) if len(drac) else 0.0,
                conflict=bool(pet < p.conflict_pet or ttc_min < p.conflict_ttc),
                x=cx,
                y=cy,
            )
        )
    return out


def rear_end_events(
    ego: Track,
    foe: Track,
    movement: str,
    p: MetricParams,
    ego_accel: Array | None = None,
    meeting: _Meeting | None = None,
) -> list[ConflictEvent]:
    """The rear-end events of the ego and one foe: one per spell in which one follows the
    other on the same path with a finite TTC (see the module docstring)."""
    mt = meeting or _meeting(ego, foe)
    pe, pf, j, angle = mt.pe, mt.pf, mt.j, mt.angle
    same = angle < p.rear_end_angle
    if not same.any():
        return []
    on_path = np.zeros(len(pf.s), dtype=bool)
    on_path[j[same]] = True
    # the foe's samples at which it is on the ego's path, inside the ego's time range
    sample_on = on_path[np.searchsorted(pf.knot_first, np.arange(len(foe.t)), side="right") - 1]
    sample_on &= (foe.t >= ego.t[0]) & (foe.t <= ego.t[-1])
    idx = np.flatnonzero(sample_on)
    if len(idx) == 0:
        return []
    t = foe.t[idx]
    ea, fa = _accel(ego, ego_accel), _accel(foe, None)
    s_e = np.interp(t, ego.t, pe.s_of_sample)
    # the foe's place along the ego's path: its centre projected onto it
    pts = np.column_stack([foe.cx[idx], foe.cy[idx]])
    if len(pe.s) > 1:
        line = Polyline(np.column_stack([pe.x, pe.y]))
        s_f = pe.s[0] + line.project_many(pts, ends="extend")[0]  # behind its start: < 0
    else:
        s_f = np.full(len(idx), pe.s[0])
    v_e, a_e = np.interp(t, ego.t, ego.speed), np.interp(t, ego.t, ea)
    v_f, a_f = foe.speed[idx], fa[idx]
    ego_leads = s_e >= s_f
    gap = np.abs(s_e - s_f) - 0.5 * (ego.length + foe.length)
    ttc = np.empty(len(t))
    drac = np.zeros(len(t))
    for n in range(len(t)):
        if ego_leads[n]:
            lead, follow = (v_e[n], a_e[n]), (v_f[n], a_f[n])
        else:
            lead, follow = (v_f[n], a_f[n]), (v_e[n], a_e[n])
        ttc[n] = rear_end_ttc(gap[n], *lead, *follow, p.ttc_horizon)
        closing = follow[0] - lead[0]
        if gap[n] > 0 and closing > 0:
            drac[n] = closing**2 / (2.0 * gap[n])  # Archer 2005, after Cooper & Ferguson 1976
    # spells: consecutive foe samples on the path with the same leader
    brk = np.flatnonzero((np.diff(idx) != 1) | (np.diff(ego_leads.astype(int)) != 0)) + 1
    out = []
    for seg in np.split(np.arange(len(t)), brk):
        if len(seg) == 0 or not np.isfinite(ttc[seg]).any():
            continue
        k = seg[int(np.argmin(ttc[seg]))]
        ttc_min = float(ttc[k])
        out.append(
            ConflictEvent(
                foe=foe.id,
                foe_movement=movement,
                type="rear_end",
                zone="",
                t=float(t[k]),
                pet=math.nan,
                first="ego" if ego_leads[k] else "foe",
                angle=float(_angle_deg(np.interp(t[k], ego.t, ego.psi), foe.psi[idx[k]])),
                ttc_min=ttc_min,
                t_ttc_min=float(t[k]),
                drac_max=float(drac[seg].max()),
                conflict=bool(ttc_min < p.conflict_ttc),
                x=float(0.5 * (np.interp(t[k], ego.t, ego.cx) + foe.cx[idx[k]])),
                y=float(0.5 * (np.interp(t[k], ego.t, ego.cy) + foe.cy[idx[k]])),
            )
        )
    return out


def conflict_events(
    ego: Track,
    foes: list[Track],
    movements: dict[str, str],
    zones: dict[str, Array],
    p: MetricParams,
    ego_accel: Array | None = None,
) -> pd.DataFrame:
    """Every conflict event of the ego with the foes, sorted by time (``EVENT_COLUMNS``).

    ``movements``: foe id -> its movement (``foes.parquet``'s ``movement``; "" if unknown).
    """
    events: list[ConflictEvent] = []
    for f in foes:
        mv = movements.get(f.id, "")
        mt = _meeting(ego, f)
        events += area_events(ego, f, mv, zones, p, ego_accel, mt)
        events += rear_end_events(ego, f, mv, p, ego_accel, mt)
    table = pd.DataFrame([asdict(e) for e in events], columns=list(EVENT_COLUMNS))
    return table.sort_values(["t", "foe"], kind="stable").reset_index(drop=True)


def event_summary(events: pd.DataFrame) -> dict[str, float | int]:
    """The summary's conflict fields from the events (module docstring; inf: none, nan never)."""
    out: dict[str, float | int] = {}
    meet = events[events["type"].isin(("crossing", "merge"))]
    out["min_pet"] = float(meet["pet"].min()) if len(meet) else math.inf  # [s]
    # [s], [m/s^2] over every event, each type
    out["min_ttc_path"] = float(events["ttc_min"].min()) if len(events) else math.inf
    out["max_drac_path"] = float(events["drac_max"].max()) if len(events) else 0.0
    for kind in TYPES:
        ev = events[events["type"] == kind]
        if kind != "rear_end":
            out[f"min_pet_{kind}"] = float(ev["pet"].min()) if len(ev) else math.inf  # [s]
        out[f"min_ttc_{kind}"] = float(ev["ttc_min"].min()) if len(ev) else math.inf  # [s]
        out[f"max_drac_{kind}"] = float(ev["drac_max"].max()) if len(ev) else 0.0  # [m/s^2]
        out[f"n_conflicts_{kind}"] = int(ev["conflict"].sum())  # [-]
    return out
