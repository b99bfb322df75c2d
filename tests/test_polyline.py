"""The one path type: projection with each end rule, against closed forms and brute force."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drivermodel.polyline import Polyline, as_polyline

L_PATH = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])  # east 10 m, then north 10 m


def test_project_signed_offset_left_positive() -> None:
    p = Polyline(L_PATH)
    assert p.project(4.0, 1.5) == pytest.approx((4.0, 1.5))
    assert p.project(4.0, -2.0) == pytest.approx((4.0, -2.0))
    # second leg heads north: east of it is to the right
    assert p.project(11.0, 5.0) == pytest.approx((15.0, -1.0))


def test_end_rules_extend_and_clamp() -> None:
    p = Polyline(L_PATH)
    # extend: the end segments continue straight
    assert p.project(-3.0, 1.0, ends="extend") == pytest.approx((-3.0, 1.0))
    assert p.project(10.0, 12.0, ends="extend") == pytest.approx((22.0, 0.0))
    assert p.point_at(-2.0, ends="extend") == pytest.approx((-2.0, 0.0))
    assert p.point_at(23.0, ends="extend") == pytest.approx((10.0, 13.0))
    # clamp: the path ends at its end points; the distance is to the end point, the sign
    # that of the end segment's side
    assert p.project(-3.0, 4.0, ends="clamp") == pytest.approx((0.0, 5.0))
    assert p.project(9.0, 12.0, ends="clamp") == pytest.approx((20.0, math.sqrt(5.0)))
    assert p.point_at(-2.0, ends="clamp") == pytest.approx((0.0, 0.0))
    assert p.point_at(23.0, ends="clamp") == pytest.approx((10.0, 10.0))
    with pytest.raises(ValueError, match="ends"):
        p.project(0.0, 0.0, ends="wrap")  # type: ignore[arg-type]


def _brute_force(xy: np.ndarray, x: float, y: float) -> tuple[float, float]:
    """Nearest of 1 mm samples of the path (clamped ends), independent of Polyline."""
    seg = np.hypot(*np.diff(xy, axis=0).T)
    s_nodes = np.concatenate(([0.0], np.cumsum(seg)))
    s = np.arange(0.0, s_nodes[-1], 1e-3)
    px, py = np.interp(s, s_nodes, xy[:, 0]), np.interp(s, s_nodes, xy[:, 1])
    k = int(np.argmin((px - x) ** 2 + (py - y) ** 2))
    return float(s[k]), math.hypot(px[k] - x, py[k] - y)


@pytest.mark.parametrize("ends", ["extend", "clamp"])
def test_scalar_and_vectorised_projection_agree_and_match_brute_force(ends: str) -> None:
    rng = np.random.default_rng(3)
    t = np.linspace(0.0, math.pi / 2, 9)
    xy = np.column_stack([10 * np.cos(t), 10 * np.sin(t)])  # a quarter circle
    p = Polyline(xy)
    pts = rng.uniform(-5, 15, size=(200, 2))
    s_v, off_v = p.project_many(pts, ends=ends)
    for (x, y), sv, ov in zip(pts, s_v, off_v, strict=True):
        s, off = p.project(x, y, ends=ends)
        assert (s, off) == pytest.approx((sv, ov), abs=1e-9)
        if 0.0 < s < p.length:  # inside the path both rules are the nearest point
            s_b, d_b = _brute_force(xy, x, y)
            assert abs(off) == pytest.approx(d_b, abs=1e-3)
            assert s == pytest.approx(s_b, abs=2e-3)


def test_heading_and_duplicates() -> None:
    p = Polyline(np.array([[0.0, 0.0], [0.0, 0.0], [0.0, 5.0], [-5.0, 5.0]]))
    assert len(p.xy) == 3  # the repeated vertex is dropped
    assert p.heading_at(2.0) == pytest.approx(math.pi / 2)
    assert p.heading_at(7.0) == pytest.approx(math.pi)
    assert p.length == pytest.approx(10.0)


def test_as_polyline_cache_follows_content() -> None:
    xy = L_PATH.copy()
    a = as_polyline(xy)
    assert as_polyline(xy) is a
    xy[2, 1] = 20.0
    assert as_polyline(xy) is not a
    assert as_polyline(a) is a


def _project_many_numpy(p: Polyline, pts: np.ndarray, ends: str) -> tuple[np.ndarray, np.ndarray]:
    """The vectorised numpy form ``project_many`` had before it was compiled (independent of
    the kernel): every segment's clamped nearest point, the first closest one."""
    a, ab, seg2 = p.xy[:-1], np.diff(p.xy, axis=0), p._seg2
    rel = pts[:, None, :] - a[None, :, :]
    u = (rel * ab).sum(-1) / seg2
    lo, hi = np.zeros(len(a)), np.ones(len(a))
    if ends == "extend":
        lo[0], hi[-1] = -np.inf, np.inf
    u = np.clip(u, lo, hi)
    d2 = ((pts[:, None, :] - (a + u[..., None] * ab)) ** 2).sum(-1)
    k = d2.argmin(-1)
    i = np.arange(len(pts))
    cross = ab[k, 0] * rel[i, k, 1] - ab[k, 1] * rel[i, k, 0]
    dist = np.sqrt(d2[i, k])
    return p.s[k] + u[i, k] * np.sqrt(seg2[k]), np.where(cross >= 0, dist, -dist)


@pytest.mark.parametrize("ends", ["extend", "clamp"])
def test_compiled_project_many_equals_the_numpy_form_to_the_bit(ends: str) -> None:
    """Random polylines and points, with points on vertices (ties between two segments) and a
    repeated vertex: the compiled pass gives exactly the numpy form's s and offsets."""
    rng = np.random.default_rng(11)
    for _ in range(200):
        n = int(rng.integers(2, 30))
        xy = np.cumsum(rng.normal(size=(n, 2)) * 5.0, axis=0)
        if n > 3:
            xy[2] = xy[1]  # a zero-length segment
        p = Polyline(xy)
        pts = rng.normal(size=(100, 2)) * 30.0 + xy.mean(0)
        pts[:5] = xy[rng.integers(0, n, 5)]
        s, off = p.project_many(pts, ends=ends)
        s_ref, off_ref = _project_many_numpy(p, pts, ends)
        np.testing.assert_array_equal(s, s_ref)
        np.testing.assert_array_equal(off, off_ref)
