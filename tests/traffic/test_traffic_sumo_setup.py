"""The SUMO route file and command line a session starts with (no simulation)."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from drivermodel.traffic.config import Ego, Flow, TrafficConfig, VType
from drivermodel.traffic.sumo_setup import routes_xml, sumo_command


def _cfg(net, **kw) -> TrafficConfig:
    flows = (
        Flow(approach="N2C", movement="through", veh_per_hour=360.0, begin=10.0),
        Flow(approach="E2C", movement="left", veh_per_hour=720.0, vtype="slow", end=100.0),
        Flow(approach="W2C", movement="right", veh_per_hour=0.0),
    )
    vtypes = {"car": VType(), "slow": VType(max_speed=8.0, sigma=0.2)}
    return TrafficConfig(net("allway_stop"), flows=flows, vtypes=vtypes, **kw)


def test_routes_have_poisson_flows_and_explicit_allway_wait(net) -> None:
    cfg = _cfg(net, allway_stop_wait=1.5)
    root = ET.fromstring(routes_xml(cfg, cfg.net_file))
    vtypes = {v.get("id"): v for v in root.iter("vType")}
    assert set(vtypes) == {"car", "slow", "ego"}
    assert all(v.get("jmAllwayStopWait") == "1.5" for v in vtypes.values())
    assert vtypes["slow"].get("maxSpeed") == "8.0" and vtypes["slow"].get("speedDev") == "0"
    routes = {r.get("id"): r.get("edges") for r in root.iter("route")}
    assert routes == {"r_N2C_C2S": "N2C C2S", "r_E2C_C2S": "E2C C2S"}
    flows = list(root.iter("flow"))
    assert len(flows) == 2  # the zero-demand flow is left out
    assert [f.get("begin") for f in flows] == ["0.0", "10.0"]  # sorted by begin
    e2c = flows[0]
    assert e2c.get("period") == "exp(0.2)" and e2c.get("type") == "slow"
    assert e2c.get("end") == "100.0"
    assert flows[1].get("period") == "exp(0.1)"


def test_command_has_the_required_options(net, tmp_path: Path) -> None:
    cfg = _cfg(net, seed=42, step_length=0.02, fcd=True, output_dir=tmp_path, end_time=90.0)
    cmd = sumo_command(cfg, cfg.net_file, tmp_path / "r.xml", tmp_path, "ego")
    opts = dict(zip(cmd[1::2], cmd[2::2], strict=True))
    assert opts["--seed"] == "42" and opts["--step-length"] == "0.02"
    assert opts["--collision.check-junctions"] == "true"
    assert opts["--collision.mingap-factor"] == "0"  # physical contact only
    assert opts["--time-to-teleport"] == "-1"
    assert opts["--collision-output"] == str(tmp_path / "collisions.xml")
    assert opts["--device.ssm.explicit"] == "ego"
    assert opts["--device.ssm.file"] == str(tmp_path / "ssm.xml")
    assert opts["--fcd-output"] == str(tmp_path / "fcd.xml")
    assert opts["--end"] == "90.0"
    no_ssm = sumo_command(
        TrafficConfig(cfg.net_file, ssm=False), cfg.net_file, tmp_path, tmp_path, "ego"
    )
    assert "--device.ssm.explicit" not in no_ssm and "--fcd-output" not in no_ssm


def test_unknown_movement_in_a_flow_is_rejected(net) -> None:
    cfg = TrafficConfig(
        net("allway_stop"), flows=(Flow(approach="C2N", movement="left", veh_per_hour=10.0),)
    )
    with pytest.raises(ValueError):
        routes_xml(cfg, cfg.net_file)
    assert Ego().approach == "S2C"
