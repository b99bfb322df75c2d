"""The compiled footprint-polygon test (``footprint.rects_hit_polygon``) against an independent
numpy form of the same three tests (corner in polygon, polygon vertex in rectangle, edges
crossing), written here as the metrics computed them before the kernel: equal on every case,
random non-convex polygons and footprints, and on a grid where corners and edges touch."""

from __future__ import annotations

import numpy as np
import pytest

from drivermodel.metrics.footprint import (
    convex_overlap,
    extrapolated_overlap,
    rect_corners,
    rects_hit_polygon,
)


def _points_in_polygon(points, poly):
    x, y = points[..., 0, None], points[..., 1, None]
    x0, y0 = poly[:, 0], poly[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    crosses = (y0 > y) != (y1 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_at = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    return ((crosses & (x < x_at)).sum(-1) % 2) == 1


def _segments_cross(p0, p1, q0, q1):
    def orient(a, b, c):
        return np.sign(
            (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1])
            - (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0])
        )

    o1, o2 = orient(p0, p1, q0), orient(p0, p1, q1)
    o3, o4 = orient(q0, q1, p0), orient(q0, q1, p1)
    return (o1 * o2 <= 0) & (o3 * o4 <= 0) & ~((o1 == 0) & (o2 == 0))


def _reference(rects, poly):
    hit = _points_in_polygon(rects, poly).any(-1)
    e = np.roll(rects, -1, axis=-2) - rects
    rel = poly[None, None, :, :] - rects[:, :, None, :]
    cross = e[:, :, None, 0] * rel[..., 1] - e[:, :, None, 1] * rel[..., 0]
    hit |= (cross >= 0).all(1).any(-1)
    r0, r1 = rects[:, :, None, :], np.roll(rects, -1, axis=-2)[:, :, None, :]
    q0, q1 = poly[None, None, :, :], np.roll(poly, -1, axis=0)[None, None, :, :]
    hit |= _segments_cross(r0, r1, q0, q1).any((-1, -2))
    return hit


def _star(rng: np.random.Generator, m: int) -> np.ndarray:
    """A simple, generally non-convex polygon: radii drawn per vertex around a centre."""
    angles = np.sort(rng.uniform(0, 2 * np.pi, m))
    r = rng.uniform(2.0, 10.0, m)
    return np.column_stack([r * np.cos(angles), r * np.sin(angles)])


@pytest.mark.parametrize("seed", range(5))
def test_equal_to_the_numpy_form_on_random_polygons(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n_hit = 0
    for _ in range(40):
        poly = _star(rng, int(rng.integers(3, 13)))
        t = 200
        rects = rect_corners(
            rng.uniform(-14, 14, t),
            rng.uniform(-14, 14, t),
            rng.uniform(-np.pi, np.pi, t),
            rng.uniform(0.5, 8.0, t),
            rng.uniform(0.5, 3.0, t),
        )
        got = rects_hit_polygon(rects, poly)
        np.testing.assert_array_equal(got, _reference(rects, poly))
        n_hit += int(got.sum())
    assert 0 < n_hit < 40 * 200  # both outcomes are exercised


def test_equal_to_the_numpy_form_where_corners_and_edges_touch() -> None:
    # axis-aligned footprints on a half-metre grid against an L-shaped polygon on the same grid:
    # shared edges, corners on edges, collinear overlaps
    ell = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [1.0, 1.0], [1.0, 3.0], [0.0, 3.0]])
    g = np.arange(-2.0, 6.01, 0.5)
    cx, cy = (a.ravel() for a in np.meshgrid(g, g))
    for length, width in ((1.0, 1.0), (2.0, 0.5), (0.5, 3.0)):
        rects = rect_corners(cx, cy, np.zeros_like(cx), length, width)
        got = rects_hit_polygon(rects, ell)
        np.testing.assert_array_equal(got, _reference(rects, ell))
    # a footprint that only touches the polygon's outer edge counts as a hit (touching overlaps)
    touching = rect_corners([4.5], [0.5], [0.0], [1.0], [1.0])  # its left edge on x = 4
    assert rects_hit_polygon(touching, ell).tolist() == [True]
    apart = rect_corners([4.6], [0.5], [0.0], [1.0], [1.0])
    assert rects_hit_polygon(apart, ell).tolist() == [False]


def test_track_corners_at_one_time_equal_the_vectorised_corners_to_the_bit() -> None:
    """``Track.corners_at(t)`` (the zone bisection's one-sample form) is ``corners([t])``."""
    from drivermodel.metrics.tracks import Track

    rng = np.random.default_rng(5)
    t = np.sort(rng.uniform(0.0, 30.0, 300))
    track = Track(
        "foe", t, rng.normal(size=300) * 50, rng.normal(size=300) * 50,
        np.unwrap(rng.uniform(-np.pi, np.pi, 300)), rng.uniform(0, 15, 300), 4.6, 1.9,
    )  # fmt: skip
    for q in [*rng.uniform(-1.0, 31.0, 500), *t[:20]]:
        np.testing.assert_array_equal(track.corners_at(float(q)), track.corners(np.array([q])))


def _extrapolated_reference(i, tau, a_pose, a_size, b_pose, b_size):
    """The TTC search's overlap test as the metrics computed it before the kernel: the two
    ``rect_corners`` at the extrapolated centres, then numpy's ``convex_overlap``."""
    ii = i[:, None]
    rects = []
    for (cx, cy, c, s, vx, vy), (length, width) in ((a_pose, a_size), (b_pose, b_size)):
        psi = np.arctan2(s, c)[ii]
        rects.append(rect_corners(cx[ii] + vx[ii] * tau, cy[ii] + vy[ii] * tau, psi, length, width))
    return convex_overlap(*rects)


def _poses(rng: np.random.Generator, n: int, spread: float) -> tuple[np.ndarray, ...]:
    psi = rng.uniform(-np.pi, np.pi, n)
    v = rng.uniform(0.0, 15.0, n)
    return (
        rng.uniform(-spread, spread, n), rng.uniform(-spread, spread, n),
        np.cos(psi), np.sin(psi), v * np.cos(psi), v * np.sin(psi),
    )  # fmt: skip


@pytest.mark.parametrize("seed", range(4))
def test_extrapolated_overlap_equals_the_numpy_form(seed: int) -> None:
    """Every (sample, tau) of random encounters, with the cos and sin of the headings recovered
    through arctan2 so that both forms build the same corners from the same headings."""
    rng = np.random.default_rng(seed)
    n = 400
    a, b = _poses(rng, n, 6.0), _poses(rng, n, 6.0)
    # the reference gets psi back through arctan2; hand both forms the cos/sin of that psi
    a = (a[0], a[1], np.cos(np.arctan2(a[3], a[2])), np.sin(np.arctan2(a[3], a[2])), *a[4:])
    b = (b[0], b[1], np.cos(np.arctan2(b[3], b[2])), np.sin(np.arctan2(b[3], b[2])), *b[4:])
    i = rng.integers(0, n, 150)
    tau = np.sort(rng.uniform(0.0, 6.0, (150, 25)), axis=1)
    got = extrapolated_overlap(i, tau, a, (4.5, 1.8), b, (5.0, 2.0))
    want = _extrapolated_reference(i, tau, a, (4.5, 1.8), b, (5.0, 2.0))
    assert got.shape == want.shape == (150, 25)
    assert np.array_equal(got, want)
    assert 0.02 < got.mean() < 0.98  # the draw has both overlaps and misses


def test_extrapolated_overlap_touching_and_not_a_number() -> None:
    """Touching footprints overlap (as in ``convex_overlap``); a NaN pose separates nothing,
    as numpy's max and min of a NaN projection compare false."""
    one, zero = np.ones(1), np.zeros(1)
    a = (zero, zero, one, zero, zero, zero)  # 1 x 1 square at the origin, standing
    for x, expect in ((1.0, True), (1.0 + 1e-9, False)):
        b = (np.array([x]), zero, one, zero, zero, zero)
        args = (np.array([0]), np.zeros((1, 1)), a, (1.0, 1.0), b, (1.0, 1.0))
        assert extrapolated_overlap(*args)[0, 0] == expect
        assert _extrapolated_reference(*args)[0, 0] == expect
    b = (np.array([np.nan]), zero, one, zero, zero, zero)
    args = (np.array([0]), np.zeros((1, 1)), a, (1.0, 1.0), b, (1.0, 1.0))
    assert extrapolated_overlap(*args)[0, 0] == _extrapolated_reference(*args)[0, 0]
