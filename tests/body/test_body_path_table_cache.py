"""The muscle-path table kept on disk (``paths.path_table``): a process that finds it beside the
compiled kernels loads it instead of building it (~0.2 s), to the bit; a damaged or foreign file
is rebuilt and replaced; a cache folder that cannot be written costs only the build."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from drivermodel.body import paths as P
from drivermodel.body.muscle_set import default_muscles

STEP = math.radians(1.0)  # [rad]
SMALL_BOX = (math.radians(60.0), math.radians(80.0), math.radians(30.0), math.radians(50.0))


@pytest.fixture
def fresh(monkeypatch, tmp_path):
    """A cache folder of the test's own, and no table built in this process yet."""
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setattr(P, "_TABLES", {})
    return tmp_path / "cache"


def _files(root):
    return sorted((root / "path_tables").glob("*.npz")) if (root / "path_tables").exists() else []


def _equal(a, b) -> None:
    (na, va), ha = a
    (nb, vb), hb = b
    assert na.dtype == nb.dtype and va.dtype == vb.dtype
    np.testing.assert_array_equal(na, nb)
    np.testing.assert_array_equal(va, vb)
    np.testing.assert_array_equal(ha, hb)


def test_a_table_is_written_once_and_loaded_to_the_bit(fresh, monkeypatch) -> None:
    paths = P.MusclePaths(default_muscles(), 1)
    built = P.path_table(paths, STEP, SMALL_BOX)
    (file,) = _files(fresh)
    assert file.stat().st_mode & 0o777 == 0o644  # other users of a shared cache can read it
    P._TABLES.clear()  # a new process: nothing in memory

    def no_build(*_a, **_k):
        raise AssertionError("the table was built again instead of loaded")

    monkeypatch.setattr(P, "path_geometry", no_build)
    loaded = P.path_table(paths, STEP, SMALL_BOX)
    _equal(built, loaded)
    assert loaded[0][0].flags.c_contiguous and loaded[0][0].flags.writeable
    assert _files(fresh) == [file]


def test_each_geometry_step_and_box_has_its_own_file(fresh) -> None:
    paths = P.MusclePaths(default_muscles(), 1)
    P.path_table(paths, STEP, SMALL_BOX)
    P.path_table(paths, 2 * STEP, SMALL_BOX)
    moved = list(default_muscles())  # one path point 1 mm further along its body's x
    b, x, y = moved[0].points[0]
    moved[0] = dataclasses.replace(moved[0], points=((b, x + 0.001, y), *moved[0].points[1:]))
    P.path_table(P.MusclePaths(moved, 1), STEP, SMALL_BOX)
    assert len(_files(fresh)) == 3


@pytest.mark.parametrize("damage", ["truncated", "garbage", "other_shape"])
def test_a_damaged_file_is_rebuilt_and_replaced(fresh, damage) -> None:
    paths = P.MusclePaths(default_muscles(), 1)
    built = P.path_table(paths, STEP, SMALL_BOX)
    (file,) = _files(fresh)
    if damage == "truncated":
        file.write_bytes(file.read_bytes()[:1000])
    elif damage == "garbage":
        file.write_bytes(b"not a table")
    else:  # a well-formed file of other arrays under this name
        (nodes, valid), header = built
        np.savez(file, nodes=nodes[:-1], valid=valid[:-1], header=header)
    P._TABLES.clear()
    again = P.path_table(paths, STEP, SMALL_BOX)
    _equal(built, again)
    P._TABLES.clear()
    _equal(built, P.path_table(paths, STEP, SMALL_BOX))  # the replaced file loads
    assert _files(fresh) == [file]


def test_a_cache_folder_that_cannot_be_written_costs_only_the_build(monkeypatch, tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("")  # the cache folder's parent is a file: no folder can be made
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(blocker / "cache"))
    monkeypatch.setattr(P, "_TABLES", {})
    paths = P.MusclePaths(default_muscles(), 1)
    table = P.path_table(paths, STEP, SMALL_BOX)
    monkeypatch.setattr(P, "_TABLES", {})
    monkeypatch.delenv("NUMBA_CACHE_DIR")
    _equal(table, P.path_table(paths, STEP, SMALL_BOX))  # built again, the same
    assert list(tmp_path.iterdir()) == [blocker]
