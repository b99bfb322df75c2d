"""Issue 12's networks: the default-radius four-way stop and a netgenerate grid rebuild to the
committed files, and their corners are tighter than the 12 m of the project's own networks."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from drivermodel.polyline import Polyline
from drivermodel.traffic.network import turn_path
from drivermodel.traffic.site import junction_node

BUILD = Path(__file__).resolve().parents[2] / "sumo_net" / "build.py"


def _build_module():
    spec = importlib.util.spec_from_file_location("sumo_net_build", BUILD)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("name", ["allway_stop_default", "netgenerate_grid"])
def test_rebuild_reproduces_committed_net(name: str, tmp_path: Path) -> None:
    build = _build_module()
    fn = build.build_netgenerate if name in build.NETGENERATE else build.build_variant
    out = fn(name, tmp_path)
    committed = (BUILD.parent / name / build.NET_NAME).read_text()
    assert build.strip_header(out.read_text()) == build.strip_header(committed)


def _min_radius(net: Path, approach: str, exit_: str) -> float:
    k = np.abs(Polyline(turn_path(net, approach, exit_).xy).curvature())
    return float(1.0 / k.max())


def test_default_radius_corners_are_tight() -> None:
    net = BUILD.parent / "allway_stop_default" / "intersection.net.xml"
    assert _min_radius(net, "S2C", "C2E") < 5.0  # [m] right turn (12 m networks: 9.7 m)
    assert _min_radius(net, "S2C", "C2W") < 9.0  # [m] left turn (12 m networks: 11.7 m)
    tp = turn_path(net, "S2C", "C2W")
    assert tp.lanes[0] == "S2C_1"  # two lanes: the left turn leaves from the left lane


def test_junction_node_of_any_network() -> None:
    grid = BUILD.parent / "netgenerate_grid" / "intersection.net.xml"
    assert junction_node(grid, "C1C2") == "C2"
    assert junction_node(BUILD.parent / "allway_stop" / "intersection.net.xml", "S2C") == "C"
