"""Planar geometry of vehicle footprints: oriented rectangles, polygons and polylines.

All functions are vectorised with numpy over a leading axis (usually time). Coordinates are in
metres in the SUMO network frame; headings ``psi`` are mathematical (0 = +x, counter-clockwise
positive) in radians.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from drivermodel._jit import jit
from drivermodel.polyline import Polyline

Array = NDArray[np.float64]

#: corner order of a footprint: front-left, rear-left, rear-right, front-right (counter-clockwise)
CORNER_SIGNS = np.array([[0.5, 0.5], [-0.5, 0.5], [-0.5, -0.5], [0.5, -0.5]])
CORNER_SIGNS_TUPLES = tuple((float(a), float(b)) for a, b in CORNER_SIGNS)  # the same, as floats


def rect_corners(
    cx: ArrayLike, cy: ArrayLike, psi: ArrayLike, length: ArrayLike, width: ArrayLike
) -> Array:
    """Corners of oriented rectangles centred at (cx, cy) with heading psi, shape (..., 4, 2).

    ``length`` is along the heading, ``width`` across it [m]; the corners go counter-clockwise.
    """
    cx, cy, psi, length, width = np.broadcast_arrays(
        *(np.asarray(a, dtype=float) for a in (cx, cy, psi, length, width))
    )
    c, s = np.cos(psi)[..., None], np.sin(psi)[..., None]
    lx = CORNER_SIGNS[:, 0] * length[..., None]  # [m] along the heading
    ly = CORNER_SIGNS[:, 1] * width[..., None]  # [m] to the left
    x = cx[..., None] + c * lx - s * ly
    y = cy[..., None] + s * lx + c * ly
    return np.stack([x, y], axis=-1)


def convex_overlap(a: Array, b: Array) -> NDArray[np.bool_]:
    """Whether convex polygons a (..., n, 2) and b (..., m, 2) overlap (separating axis theorem).

    Touching counts as overlapping. Works for any convex polygon with vertices in order.
    """
    out = np.ones(np.broadcast_shapes(a.shape[:-2], b.shape[:-2]), dtype=bool)
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=-2) - poly
        normals = np.stack([-edges[..., 1], edges[..., 0]], axis=-1)  # (..., k, 2)
        pa = np.einsum("...kd,...nd->...kn", normals, a)
        pb = np.einsum("...kd,...nd->...kn", normals, b)
        separated = (pa.max(-1) < pb.min(-1)) | (pb.max(-1) < pa.min(-1))  # (..., k)
        out &= ~separated.any(-1)
    return out


def extrapolated_overlap(
    i: NDArray[np.int64],
    tau: Array,
    a_pose: tuple[Array, ...],
    a_size: tuple[float, float],
    b_pose: tuple[Array, ...],
    b_size: tuple[float, float],
) -> NDArray[np.bool_]:
    """Whether two footprints overlap once extrapolated from samples ``i`` (m,) by ``tau``
    (m, k) [s] at constant velocity: (m, k).

    A pose is (cx, cy, cos psi, sin psi, vx, vy) per sample [m, m, -, -, m/s, m/s], a size
    (length, width) [m]. The same as ``convex_overlap`` of the two ``rect_corners`` at the
    extrapolated centres (the TTC search's test), with the same float operations in the same
    order, in one compiled pass without the (m, k, 4, 2) temporaries (``_extrapolated_overlap``;
    ``tests/metrics/test_metrics_footprint_kernel.py`` checks it against that form).
    """
    i = np.ascontiguousarray(i, dtype=np.int64)
    tau = np.ascontiguousarray(tau, dtype=float)
    out = np.empty(tau.shape, dtype=np.bool_)
    poses = np.ascontiguousarray(np.stack([*a_pose, *b_pose]), dtype=float)  # (12, T)
    sizes = np.array([*a_size, *b_size], dtype=float)
    _extrapolated_overlap(i, tau, poses, sizes, np.empty((2, 4, 2)), out)
    return out


@jit
def _separated_on_normals(p, a, b):
    """Whether an edge normal of polygon p (4, 2) separates the 4-gons a and b (SAT)."""
    for k in range(4):
        nx = -(p[(k + 1) % 4, 1] - p[k, 1])
        ny = p[(k + 1) % 4, 0] - p[k, 0]
        a_min = a_max = nx * a[0, 0] + ny * a[0, 1]
        b_min = b_max = nx * b[0, 0] + ny * b[0, 1]
        nan = a_min != a_min or b_min != b_min
        for n in range(1, 4):
            pa = nx * a[n, 0] + ny * a[n, 1]
            pb = nx * b[n, 0] + ny * b[n, 1]
            nan = nan or pa != pa or pb != pb
            a_min = min(a_min, pa)
            a_max = max(a_max, pa)
            b_min = min(b_min, pb)
            b_max = max(b_max, pb)
        # a NaN projection separates nothing (numpy's max and min of it are NaN)
        if not nan and (a_max < b_min or b_max < a_min):
            return True
    return False


@jit
def _extrapolated_overlap(i, tau, poses, sizes, corners, out):
    for r in range(i.shape[0]):
        n = i[r]
        for k in range(tau.shape[1]):
            t = tau[r, k]
            for f in range(2):  # the two footprints, as rect_corners builds them
                cx = poses[6 * f, n] + poses[6 * f + 4, n] * t
                cy = poses[6 * f + 1, n] + poses[6 * f + 5, n] * t
                c = poses[6 * f + 2, n]
                s = poses[6 * f + 3, n]
                length = sizes[2 * f]
                width = sizes[2 * f + 1]
                for j in range(4):
                    lx = CORNER_SIGNS[j, 0] * length  # [m] along the heading
                    ly = CORNER_SIGNS[j, 1] * width  # [m] to the left
                    corners[f, j, 0] = cx + c * lx - s * ly
                    corners[f, j, 1] = cy + s * lx + c * ly
            a = corners[0]
            b = corners[1]
            out[r, k] = not (_separated_on_normals(a, a, b) or _separated_on_normals(b, a, b))


def points_in_polygon(points: Array, poly: Array) -> NDArray[np.bool_]:
    """Even-odd rule: which of ``points`` (..., 2) lie inside the simple polygon ``poly`` (m, 2)."""
    x, y = points[..., 0, None], points[..., 1, None]
    x0, y0 = poly[:, 0], poly[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    crosses = (y0 > y) != (y1 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_at = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    return ((crosses & (x < x_at)).sum(-1) % 2) == 1


def rects_hit_polygon(rects: Array, poly: ArrayLike) -> NDArray[np.bool_]:
    """Whether each footprint in ``rects`` (T, 4, 2) intersects the simple polygon (m, 2).

    The polygon may be non-convex. True if a corner lies inside the polygon (even-odd rule, as
    ``points_in_polygon``), a polygon vertex lies inside the rectangle, or two edges cross.
    One compiled pass (``_rects_hit_polygon``): the conflict metrics call this for every
    footprint sample and every step of their bisections.
    """
    rects = np.ascontiguousarray(rects, dtype=float)
    poly = np.ascontiguousarray(poly, dtype=float)
    out = np.zeros(rects.shape[0], dtype=np.bool_)
    _rects_hit_polygon(rects, poly, out)
    return out


@jit
def _orient(ax, ay, bx, by, cx, cy):
    """Sign of the cross product (b - a) x (c - a): +1 left turn, -1 right turn, 0 collinear."""
    v = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    return 1.0 if v > 0.0 else (-1.0 if v < 0.0 else 0.0)


@jit
def _rects_hit_polygon(rects, poly, out):
    m = poly.shape[0]
    for i in range(rects.shape[0]):
        r = rects[i]
        hit = False
        # a corner inside the polygon: even-odd rule
        for k in range(4):
            x, y = r[k, 0], r[k, 1]
            inside = False
            for j in range(m):
                x0, y0 = poly[j, 0], poly[j, 1]
                x1, y1 = poly[(j + 1) % m, 0], poly[(j + 1) % m, 1]
                if (y0 > y) != (y1 > y):
                    if x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
                        inside = not inside
            if inside:
                hit = True
                break
        # a polygon vertex inside the (convex, counter-clockwise) rectangle
        if not hit:
            for j in range(m):
                px, py = poly[j, 0], poly[j, 1]
                all_left = True
                for k in range(4):
                    ex = r[(k + 1) % 4, 0] - r[k, 0]
                    ey = r[(k + 1) % 4, 1] - r[k, 1]
                    if not (ex * (py - r[k, 1]) - ey * (px - r[k, 0]) >= 0.0):
                        all_left = False
                        break
                if all_left:
                    hit = True
                    break
        # two edges cross (proper or touching; collinear overlaps are caught above)
        if not hit:
            for k in range(4):
                ax, ay = r[k, 0], r[k, 1]
                bx, by = r[(k + 1) % 4, 0], r[(k + 1) % 4, 1]
                for j in range(m):
                    cx, cy = poly[j, 0], poly[j, 1]
                    dx, dy = poly[(j + 1) % m, 0], poly[(j + 1) % m, 1]
                    o1 = _orient(ax, ay, bx, by, cx, cy)
                    o2 = _orient(ax, ay, bx, by, dx, dy)
                    o3 = _orient(cx, cy, dx, dy, ax, ay)
                    o4 = _orient(cx, cy, dx, dy, bx, by)
                    if o1 * o2 <= 0.0 and o3 * o4 <= 0.0 and not (o1 == 0.0 and o2 == 0.0):
                        hit = True
                        break
                if hit:
                    break
        out[i] = hit


def distance_to_polyline(points: Array, line: ArrayLike) -> Array:
    """Unsigned distance [m] of ``points`` (..., 2) to a polyline (K, 2), its ends clamped."""
    shape = points.shape[:-1]
    _, off = Polyline(np.asarray(line, dtype=float)).project_many(points, ends="clamp")
    return np.abs(off).reshape(shape)
