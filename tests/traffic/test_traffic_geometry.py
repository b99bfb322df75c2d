"""Polygon and footprint operations against closed forms (projection: tests/test_polyline.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drivermodel.traffic import geometry as geo


def test_arclength_of_a_right_triangle_path() -> None:
    xy = np.array([[0.0, 0.0], [3.0, 0.0], [3.0, 4.0]])
    np.testing.assert_allclose(geo.arclength(xy), [0.0, 3.0, 7.0])


def test_clip_convex_squares_and_disjoint() -> None:
    a = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])
    b = a + 1.0
    inter = geo.clip_convex(a, b)
    assert geo.polygon_area(inter) == pytest.approx(1.0)
    assert len(geo.clip_convex(a, a + 5.0)) == 0
    # a rotated square inside a larger one is unchanged
    r = np.array([[1.0, 0.5], [1.5, 1.0], [1.0, 1.5], [0.5, 1.0]])
    assert geo.polygon_area(geo.clip_convex(r, a)) == pytest.approx(geo.polygon_area(r))


def test_convex_hull_and_point_in_convex() -> None:
    pts = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5], [0.2, 0.7]], dtype=float)
    hull = geo.convex_hull(pts)
    assert len(hull) == 4 and geo.polygon_area(hull) == pytest.approx(1.0)
    assert geo.point_in_convex(hull, 0.5, 0.5)
    assert not geo.point_in_convex(hull, 1.5, 0.5)


def test_perpendicular_lane_footprints_overlap_in_a_square() -> None:
    # two straight 3.2 m wide lanes crossing at right angles overlap in a 3.2 x 3.2 square
    a = np.array([[-10.0, 0.0], [10.0, 0.0]])
    b = np.array([[0.0, -10.0], [0.0, 10.0]])
    pieces = geo.footprint_overlaps(a, 1.6, b, 1.6)
    assert sum(geo.polygon_area(p) for p in pieces) == pytest.approx(3.2 * 3.2)
    # crossing at 60 degrees: a rhombus of area w^2 / sin(60)
    c = np.array([[-10 * math.cos(math.pi / 3), -10 * math.sin(math.pi / 3)], [5.0, 8.660254]])
    area = sum(geo.polygon_area(p) for p in geo.footprint_overlaps(a, 1.6, c, 1.6))
    assert area == pytest.approx(3.2**2 / math.sin(math.pi / 3), rel=1e-6)


def test_resample_keeps_vertices_and_spacing() -> None:
    xy = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 0.25]])
    r = geo.resample(xy, 0.3)
    assert geo.arclength(r)[-1] == pytest.approx(1.25)
    assert np.max(np.hypot(*np.diff(r, axis=0).T)) <= 0.3 + 1e-12
    assert any(np.allclose(p, [1.0, 0.0]) for p in r)
