"""The one path type: a 2-D polyline with arclength, projection and look-ahead queries.

Used by every layer that follows or measures a path: the vehicle's controllers, the traffic's
turn and movement paths (``traffic.network.TurnPath`` adds the lanes), and the metrics. It
imports nothing of drivermodel, so ``vehicle``, ``traffic`` and ``metrics`` may all use it.

Arclength ``s`` runs from the first vertex [m]; headings are mathematical angles [rad]
(0 = +x, counter-clockwise positive); a lateral offset is positive to the left of the direction
of travel. Built once (numpy), queried per step with plain floats.

**End rule.** Every query that can fall beyond an end says what happens there:

- ``"extend"``: the path continues straight along its first / last segment, so ``s`` may be
  < 0 or > ``length`` and the lateral offset is measured from that extension. A car that
  overruns the end keeps a well-defined reference; the controllers use this.
- ``"clamp"``: the path ends at its end points: ``s`` stays in [0, ``length``] and a point
  beyond an end is measured from the end point (its distance, with the sign of the side of
  the end segment). The metrics use this (a footprint corner past the path's end is that far
  from the path, not from its extension).
"""

from __future__ import annotations

import bisect
import math
from typing import Literal

import numpy as np

from drivermodel._jit import jit

Ends = Literal["extend", "clamp"]
_EPS = 1e-12


def _check_ends(ends: str) -> None:
    if ends not in ("extend", "clamp"):
        raise ValueError(f"ends = {ends!r}: expected 'extend' or 'clamp'")


class Polyline:
    """Polyline ``xy`` (N >= 2 points, [m], world frame); consecutive duplicates are dropped."""

    def __init__(self, xy: np.ndarray) -> None:
        a = np.asarray(xy, dtype=float)
        if a.ndim != 2 or a.shape[1] != 2 or a.shape[0] < 2 or not np.all(np.isfinite(a)):
            raise ValueError(f"Polyline: expected a finite (N, 2) array with N >= 2, got {a.shape}")
        seg = np.hypot(*np.diff(a, axis=0).T)
        keep = np.concatenate(([True], seg > 1e-9))
        a = a[keep]
        if a.shape[0] < 2:
            raise ValueError("Polyline: all points coincide")
        d = np.diff(a, axis=0)
        seg = np.hypot(d[:, 0], d[:, 1])
        self.xy = a  # [m] (N, 2)
        self.s = np.concatenate(([0.0], np.cumsum(seg)))  # [m] arclength at each vertex
        self.length = float(self.s[-1])  # [m]
        self._d = d
        self._seg2 = np.maximum((d * d).sum(-1), _EPS)  # [m^2] squared segment lengths
        # plain-float copies for the per-step queries
        self._px = a[:, 0].tolist()
        self._py = a[:, 1].tolist()
        self._sl = self.s.tolist()
        self._tx = (d[:, 0] / seg).tolist()  # unit tangent of each segment
        self._ty = (d[:, 1] / seg).tolist()
        self._n = len(self._px) - 1  # number of segments
        # rows x, y, arclength of each vertex and the unit tangent of the segment it starts
        # (0 at the last vertex): the compiled look-ahead's (``_goal_point``) copy
        self._vertices = np.zeros((5, self._n + 1))
        for row, values in enumerate((self._px, self._py, self._sl, self._tx, self._ty)):
            self._vertices[row, : len(values)] = values
        # per segment: start x, y, direction dx, dy, squared length, length, start arclength
        self._segs = np.ascontiguousarray(
            np.column_stack(
                [a[:-1, 0], a[:-1, 1], d[:, 0], d[:, 1], self._seg2, np.sqrt(self._seg2),
                 self.s[:-1]]
            )
        )  # fmt: skip

    # ------------------------------------------------------------------ projection
    def project(self, x: float, y: float, ends: Ends = "extend") -> tuple[float, float]:
        """Closest point of the path to (x, y): its arclength ``s`` [m] and the signed lateral
        offset [m] of (x, y) from it (positive = left of the path direction), with the end rule
        ``ends`` (module docstring). Exact over all segments (no search state), compiled: about
        a microsecond for the ~10-50 vertices of a junction path, called every control step."""
        extend = ends == "extend"
        if not extend:
            _check_ends(ends)
        s, lateral = _project(self._segs, float(x), float(y), extend)
        return s, lateral

    def project_many(
        self, points: np.ndarray, ends: Ends = "clamp"
    ) -> tuple[np.ndarray, np.ndarray]:
        """``project`` for many points at once: arclengths ``s`` [m] and signed lateral offsets
        [m] of ``points`` (K, 2), with the end rule ``ends``. One compiled pass
        (``_project_many``; the metrics call it for every corner of every footprint sample)."""
        _check_ends(ends)
        pts = np.ascontiguousarray(np.asarray(points, dtype=float).reshape(-1, 2))
        s = np.empty(len(pts))
        offset = np.empty(len(pts))
        _project_many(self._segs, pts, ends == "extend", s, offset)
        return s, offset

    # ------------------------------------------------------------------ along the path
    def _segment(self, s: float) -> int:
        return min(max(bisect.bisect_right(self._sl, s) - 1, 0), self._n - 1)

    def point_at(self, s: float, ends: Ends = "extend") -> tuple[float, float]:
        """[m] The point at arclength ``s``, with the end rule ``ends``."""
        if ends != "extend":
            _check_ends(ends)
            s = min(max(s, 0.0), self.length)
        j = self._segment(s)
        ax, ay, s0 = self._px[j], self._py[j], self._sl[j]
        f = (s - s0) / (self._sl[j + 1] - s0)  # < 0 or > 1 on the extensions
        return ax + f * (self._px[j + 1] - ax), ay + f * (self._py[j + 1] - ay)

    def heading_at(self, s: float) -> float:
        """[rad] Math heading of the segment holding arclength ``s`` (the end segments'
        beyond the ends)."""
        j = self._segment(s)
        return math.atan2(self._ty[j], self._tx[j])

    def goal_point(self, x: float, y: float, s0: float, distance: float) -> tuple[float, float]:
        """The first point on the path beyond arclength ``s0`` whose Euclidean distance from
        (x, y) is ``distance`` [m] (the pure-pursuit goal point, Coulter 1992), on the path
        extended beyond its end. If (x, y) is already farther than ``distance`` from the path,
        the point at s0 + distance. Compiled (``_goal_point``, the arithmetic of ``point_at``):
        the controllers call it every control step."""
        return _goal_point(self._vertices, float(x), float(y), float(s0), float(distance))

    def curvature(self) -> np.ndarray:
        """[1/m] Signed curvature at each vertex (Menger: 4 area / product of the sides of
        each vertex triangle; left turns positive; 0 at the end points)."""
        a = self.xy
        k = np.zeros(len(a))
        if len(a) >= 3:
            p0, p1, p2 = a[:-2], a[1:-1], a[2:]
            cross = (p1[:, 0] - p0[:, 0]) * (p2[:, 1] - p0[:, 1]) - (p1[:, 1] - p0[:, 1]) * (
                p2[:, 0] - p0[:, 0]
            )
            d01 = np.hypot(*(p1 - p0).T)
            d12 = np.hypot(*(p2 - p1).T)
            d02 = np.hypot(*(p2 - p0).T)
            k[1:-1] = 2.0 * cross / (d01 * d12 * d02)
        return k


@jit
def _project(segs: np.ndarray, x: float, y: float, extend: bool) -> tuple[float, float]:
    """Nearest point over every segment (rows of ``Polyline._segs``): (s [m], lateral [m])."""
    best = math.inf
    best_s = 0.0
    best_cross = 0.0
    last = segs.shape[0] - 1
    for i in range(segs.shape[0]):
        ax, ay, dx, dy, l2, length, s0 = (
            segs[i, 0], segs[i, 1], segs[i, 2], segs[i, 3], segs[i, 4], segs[i, 5], segs[i, 6]
        )  # fmt: skip
        px, py = x - ax, y - ay
        t = (px * dx + py * dy) / l2
        if t < 0.0 and (i > 0 or not extend):
            t = 0.0
        elif t > 1.0 and (i < last or not extend):
            t = 1.0
        qx, qy = px - t * dx, py - t * dy
        d2 = qx * qx + qy * qy
        if d2 < best:
            best, best_s, best_cross = d2, s0 + t * length, dx * py - dy * px
    lateral = math.copysign(math.sqrt(best), best_cross) if best > 0 else 0.0
    return best_s, lateral


@jit
def _project_many(segs, pts, extend, out_s, out_offset):
    """``Polyline.project_many`` on ``Polyline._segs``: per point, the segment whose clamped
    nearest point is closest (the first of equals), and there s [m] and the offset [m], signed
    by the side (beyond a clamped end the nearest point is the end point: the sign still
    follows the side of the end segment, which is what "left of the path" means there)."""
    n = segs.shape[0]
    for p in range(pts.shape[0]):
        x, y = pts[p, 0], pts[p, 1]
        best = math.inf
        k = -1
        best_u = best_rx = best_ry = 0.0
        for i in range(n):
            ax, ay, dx, dy, l2 = segs[i, 0], segs[i, 1], segs[i, 2], segs[i, 3], segs[i, 4]
            rx, ry = x - ax, y - ay
            u = (rx * dx + ry * dy) / l2
            lo = -math.inf if (extend and i == 0) else 0.0
            hi = math.inf if (extend and i == n - 1) else 1.0
            if u < lo:
                u = lo
            elif u > hi:
                u = hi
            ex = x - (ax + u * dx)
            ey = y - (ay + u * dy)
            d2 = ex * ex + ey * ey
            if k < 0 or d2 < best or d2 != d2:
                best, k, best_u, best_rx, best_ry = d2, i, u, rx, ry
                if d2 != d2:
                    break  # a nan is the minimum, the first one (as numpy's argmin)
        cross = segs[k, 2] * best_ry - segs[k, 3] * best_rx
        dist = math.sqrt(best)
        out_offset[p] = dist if cross >= 0 else -dist
        out_s[p] = segs[k, 6] + best_u * segs[k, 5]


@jit
def _point_at(v: np.ndarray, s: float) -> tuple[float, float, int]:
    """``Polyline.point_at`` (ends "extend") on ``Polyline._vertices``, and its segment."""
    n = v.shape[1] - 1
    j = min(max(np.searchsorted(v[2], s, side="right") - 1, 0), n - 1)  # ``_segment``
    ax, ay, s0 = v[0, j], v[1, j], v[2, j]
    f = (s - s0) / (v[2, j + 1] - s0)  # < 0 or > 1 on the extensions
    return ax + f * (v[0, j + 1] - ax), ay + f * (v[1, j + 1] - ay), j


@jit
def _goal_point(v: np.ndarray, x: float, y: float, s0: float, distance: float):
    """``Polyline.goal_point`` on ``Polyline._vertices``."""
    n = v.shape[1] - 1
    px, py, _ = _point_at(v, s0)
    r2 = distance * distance
    e = math.sqrt((px - x) ** 2 + (py - y) ** 2)
    if e >= distance:
        gx, gy, _ = _point_at(v, s0 + distance)
        return gx, gy
    # every path point within arclength distance - e of s0 is inside the circle: skip them
    s0 += distance - e
    px, py, j = _point_at(v, s0)
    while True:
        # segment j from (px, py) (inside the circle) forward; the last one is a ray
        end_inside = False
        if j < n - 1:
            ex, ey = v[0, j + 1], v[1, j + 1]
            end_inside = (ex - x) ** 2 + (ey - y) ** 2 < r2
        if not end_inside:
            # |p + u t - c| = distance, take the positive root (p is inside)
            tx, ty = v[3, j], v[4, j]
            qx, qy = px - x, py - y
            b = qx * tx + qy * ty
            c = qx * qx + qy * qy - r2
            u = -b + math.sqrt(b * b - c)
            return px + u * tx, py + u * ty
        j += 1
        px, py = v[0, j], v[1, j]


def as_polyline(path: Polyline | np.ndarray) -> Polyline:
    """``path`` itself if it is a :class:`Polyline`, else one built from the (N, 2) array. The
    last array converted is cached (compared by its bytes, so an array changed in place is
    rebuilt), so a controller called every step with the same array does not rebuild it."""
    if isinstance(path, Polyline):
        return path
    key = np.ascontiguousarray(path, dtype=float).tobytes()
    if _cache.get("key") == key:
        return _cache["path"]  # type: ignore[return-value]
    p = Polyline(path)
    _cache["key"] = key
    _cache["path"] = p
    return p


_cache: dict[str, object] = {}
