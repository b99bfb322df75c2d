"""Planar geometry of vehicle footprints: oriented rectangles, polygons and polylines.

All functions are vectorised with numpy over a leading axis (usually time). Coordinates are in
metres in the SUMO network frame; headings ``psi`` are mathematical (0 = +x, counter-clockwise
positive) in radians.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from drivermodel.polyline import Polyline

Array = NDArray[np.float64]

#: corner order of a footprint: front-left, rear-left, rear-right, front-right (counter-clockwise)
_CORNER_SIGNS = np.array([[0.5, 0.5], [-0.5, 0.5], [-0.5, -0.5], [0.5, -0.5]])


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
    lx = _CORNER_SIGNS[:, 0] * length[..., None]  # [m] along the heading
    ly = _CORNER_SIGNS[:, 1] * width[..., None]  # [m] to the left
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


def points_in_polygon(points: Array, poly: Array) -> NDArray[np.bool_]:
    """Even-odd rule: which of ``points`` (..., 2) lie inside the simple polygon ``poly`` (m, 2)."""
    x, y = points[..., 0, None], points[..., 1, None]
    x0, y0 = poly[:, 0], poly[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    crosses = (y0 > y) != (y1 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_at = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    return ((crosses & (x < x_at)).sum(-1) % 2) == 1


def _segments_cross(p0: Array, p1: Array, q0: Array, q1: Array) -> NDArray[np.bool_]:
    """Whether segments p0-p1 and q0-q1 intersect (broadcasting, proper or touching)."""

    def orient(a: Array, b: Array, c: Array) -> Array:
        return np.sign(
            (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1])
            - (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0])
        )

    o1, o2 = orient(p0, p1, q0), orient(p0, p1, q1)
    o3, o4 = orient(q0, q1, p0), orient(q0, q1, p1)
    # collinear overlaps are caught by the vertex-inside tests of the caller
    return (o1 * o2 <= 0) & (o3 * o4 <= 0) & ~((o1 == 0) & (o2 == 0))


def rects_hit_polygon(rects: Array, poly: ArrayLike) -> NDArray[np.bool_]:
    """Whether each footprint in ``rects`` (T, 4, 2) intersects the simple polygon (m, 2).

    The polygon may be non-convex. True if a corner lies inside the polygon, a polygon vertex
    lies inside the rectangle, or two edges cross.
    """
    poly = np.asarray(poly, dtype=float)
    hit = points_in_polygon(rects, poly).any(-1)
    # polygon vertices inside each (convex) rectangle: all edge cross products >= 0 (CCW corners)
    e = np.roll(rects, -1, axis=-2) - rects  # (T, 4, 2)
    rel = poly[None, None, :, :] - rects[:, :, None, :]  # (T, 4, m, 2)
    cross = e[:, :, None, 0] * rel[..., 1] - e[:, :, None, 1] * rel[..., 0]
    hit |= (cross >= 0).all(1).any(-1)
    r0, r1 = rects[:, :, None, :], np.roll(rects, -1, axis=-2)[:, :, None, :]
    q0, q1 = poly[None, None, :, :], np.roll(poly, -1, axis=0)[None, None, :, :]
    hit |= _segments_cross(r0, r1, q0, q1).any((-1, -2))
    return hit


def distance_to_polyline(points: Array, line: ArrayLike) -> Array:
    """Unsigned distance [m] of ``points`` (..., 2) to a polyline (K, 2), its ends clamped."""
    shape = points.shape[:-1]
    _, off = Polyline(np.asarray(line, dtype=float)).project_many(points, ends="clamp")
    return np.abs(off).reshape(shape)
