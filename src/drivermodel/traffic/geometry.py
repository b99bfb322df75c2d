"""Planar geometry for conflict areas: lane footprints and convex polygons (numpy only).

Projection onto a path and queries along it are ``drivermodel.polyline.Polyline``'s. Polylines
here are ``(N, 2)`` arrays of vertices [m]; ``s`` is arclength from the first vertex [m].
Headings are mathematical angles [rad]: 0 = +x (east), counter-clockwise positive. Polygons
are ``(M, 2)`` vertex arrays in counter-clockwise order without a repeated closing vertex.

Conflict areas are built from lane *footprints*: each polyline segment is widened into a
rectangle of the lane width (``segment_quads``); two footprints overlap where any pair of
their rectangles does (convex clipping, Sutherland & Hodgman 1974).
"""

from __future__ import annotations

import math

import numpy as np

_EPS = 1e-12


def arclength(xy: np.ndarray) -> np.ndarray:
    """Cumulative arclength [m] at each vertex of the polyline ``xy`` (starts at 0)."""
    seg = np.hypot(*np.diff(xy, axis=0).T)
    return np.concatenate(([0.0], np.cumsum(seg)))


def dedupe(xy: np.ndarray, tol: float = 1e-6) -> np.ndarray:
    """Polyline without consecutive vertices closer than ``tol`` [m]."""
    keep = np.concatenate(([True], np.hypot(*np.diff(xy, axis=0).T) > tol))
    return xy[keep]


def resample(xy: np.ndarray, step: float) -> np.ndarray:
    """Polyline resampled at about ``step`` [m], keeping the original vertices."""
    out = [xy[0]]
    for a, b in zip(xy[:-1], xy[1:], strict=True):
        n = max(1, math.ceil(float(np.hypot(*(b - a))) / step))
        for k in range(1, n + 1):
            out.append(a + (b - a) * (k / n))
    return np.asarray(out)


def segment_quads(xy: np.ndarray, half_width: float) -> list[np.ndarray]:
    """One counter-clockwise rectangle per segment: the segment widened by ``half_width`` [m]."""
    quads = []
    for a, b in zip(xy[:-1], xy[1:], strict=True):
        d = b - a
        length = float(np.hypot(*d))
        if length < _EPS:
            continue
        nrm = np.array([-d[1], d[0]]) / length * half_width  # left normal
        quads.append(np.array([a - nrm, b - nrm, b + nrm, a + nrm]))
    return quads


def polygon_area(poly: np.ndarray) -> float:
    """Signed area [m^2] (shoelace formula); > 0 for counter-clockwise vertices."""
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def clip_convex(subject: np.ndarray, clip: np.ndarray) -> np.ndarray:
    """Intersection of polygon ``subject`` with convex counter-clockwise polygon ``clip``.

    Sutherland & Hodgman (1974) re-entrant clipping. Returns an ``(K, 2)`` array, ``K = 0``
    when they do not overlap.
    """
    out = [p for p in subject]
    m = len(clip)
    for j in range(m):
        if not out:
            break
        c0, c1 = clip[j], clip[(j + 1) % m]
        e = c1 - c0

        def inside(p: np.ndarray, c0: np.ndarray = c0, e: np.ndarray = e) -> bool:
            return e[0] * (p[1] - c0[1]) - e[1] * (p[0] - c0[0]) >= -1e-12

        src, out = out, []
        for k, cur in enumerate(src):
            prev = src[k - 1]
            cin, pin = inside(cur), inside(prev)
            if cin != pin:
                dp = cur - prev
                denom = e[0] * dp[1] - e[1] * dp[0]
                t = (e[1] * (prev[0] - c0[0]) - e[0] * (prev[1] - c0[1])) / denom
                out.append(prev + t * dp)
            if cin:
                out.append(cur)
    return np.asarray(out).reshape(-1, 2)


def convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull of ``points`` (Andrew's monotone chain)."""
    pts = sorted({(round(float(p[0]), 9), round(float(p[1]), 9)) for p in points})
    if len(pts) <= 2:
        return np.asarray(pts, dtype=float).reshape(-1, 2)

    def cross(o: tuple, a: tuple, b: tuple) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[tuple] = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list[tuple] = []
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.asarray(lower[:-1] + upper[:-1], dtype=float)


def point_in_convex(poly: np.ndarray, x: float, y: float) -> bool:
    """True if ``(x, y)`` lies in (or on) the convex counter-clockwise polygon ``poly``."""
    e = np.roll(poly, -1, axis=0) - poly
    c = e[:, 0] * (y - poly[:, 1]) - e[:, 1] * (x - poly[:, 0])
    return bool(np.all(c >= -1e-9))


def footprint_overlaps(
    xy_a: np.ndarray, half_a: float, xy_b: np.ndarray, half_b: float
) -> list[np.ndarray]:
    """Overlap pieces (convex polygons) of two widened polylines' segment rectangles."""
    quads_b = segment_quads(xy_b, half_b)
    pieces = []
    for qa in segment_quads(xy_a, half_a):
        lo_a, hi_a = qa.min(axis=0), qa.max(axis=0)
        for qb in quads_b:
            if np.any(qb.max(axis=0) < lo_a) or np.any(qb.min(axis=0) > hi_a):
                continue  # bounding boxes apart
            piece = clip_convex(qa, qb)
            if len(piece) >= 3 and abs(polygon_area(piece)) > 1e-6:
                pieces.append(piece)
    return pieces
