"""Scenario files: valid demos load; each kind of bad input gives the one-line error."""

from __future__ import annotations

import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from _support import cli_env
from drivermodel.errors import InputError
from drivermodel.scenario import load_scenario, scenario_from_dict

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"


@pytest.mark.parametrize("name", ["allway_stop", "twoway_stop", "priority"])
def test_demo_scenarios_load(name: str) -> None:
    s = load_scenario(SCENARIOS / f"{name}.toml")
    assert s.net_file.is_file()
    assert s.network.variant == name
    assert s.rates.substeps() == (5, 10)


def test_resolved_scenario_round_trips(tmp_path: Path) -> None:
    s = load_scenario(SCENARIOS / "allway_stop.toml")
    out = tmp_path / "resolved.toml"
    out.write_text(s.to_toml())
    again = load_scenario(out)
    assert again.to_dict() == s.to_dict()
    assert again.run_id() == s.run_id()
    # the seed is part of the run id
    assert load_scenario(out, {"run.seed": 2}).run_id() != s.run_id()


def _load_edit(tmp_path: Path, edit) -> InputError:
    data = tomllib.loads((SCENARIOS / "allway_stop.toml").read_text())
    edit(data)
    src = SCENARIOS / "allway_stop.toml"  # so the network resolves
    with pytest.raises(InputError) as info:
        scenario_from_dict(data, source=src)
    msg = str(info.value)
    assert "\n" not in msg
    assert msg.startswith(str(src))
    return info.value


def test_missing_field(tmp_path: Path) -> None:
    err = _load_edit(tmp_path, lambda d: d["demand"]["flows"][0].pop("movement"))
    assert err.field == "demand.flows[0].movement"
    assert "required" in err.accepted


def test_wrong_type(tmp_path: Path) -> None:
    err = _load_edit(tmp_path, lambda d: d["rates"].update(traffic_step="fast"))
    assert err.field == "rates.traffic_step"
    assert err.value == "fast"
    assert "number" in err.accepted


def test_unknown_driver(tmp_path: Path) -> None:
    err = _load_edit(tmp_path, lambda d: d["driver"].update(name="robot"))
    assert err.field == "driver.name"
    assert err.value == "robot"
    assert "baseline" in err.accepted


def test_unknown_driver_parameter(tmp_path: Path) -> None:
    err = _load_edit(tmp_path, lambda d: d["driver"]["params"].update(critcal_gap=3))
    assert err.field == "driver.params.critcal_gap"
    assert "critical_gap" in err.accepted


def test_rates_not_integer_multiples(tmp_path: Path) -> None:
    err = _load_edit(tmp_path, lambda d: d["rates"].update(control_step=0.03))
    assert err.field == "rates.control_step"
    assert err.value == 0.03
    assert "whole number" in err.accepted
    err = _load_edit(tmp_path, lambda d: d["rates"].update(body_step=0.004))
    assert err.field == "rates.body_step"


def test_unknown_edge(tmp_path: Path) -> None:
    err = _load_edit(tmp_path, lambda d: d["demand"]["flows"][1].update(approach="X2C"))
    assert err.field == "demand.flows[1].approach"
    assert err.value == "X2C"
    assert "N2C" in err.accepted
    err = _load_edit(tmp_path, lambda d: d["ego"].update(approach="S2X"))
    assert err.field == "ego.approach"


def test_negative_demand(tmp_path: Path) -> None:
    err = _load_edit(tmp_path, lambda d: d["demand"]["flows"][2].update(veh_per_hour=-5))
    assert err.field == "demand.flows[2].veh_per_hour"
    assert err.value == -5
    assert err.accepted == "a number in [0, 3600.0]"  # the whole range, not just the bound broken


def test_unknown_field_and_variant(tmp_path: Path) -> None:
    err = _load_edit(tmp_path, lambda d: d["run"].update(sead=3))
    assert err.field == "run.sead"
    err = _load_edit(tmp_path, lambda d: d["network"].update(variant="roundabout"))
    assert err.field == "network.variant"
    assert "allway_stop" in err.accepted


def test_cli_bad_scenario_exit_2_one_line_no_traceback(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text(
        (SCENARIOS / "allway_stop.toml").read_text().replace('name = "baseline"', 'name = "robot"')
    )
    (tmp_path / "sumo_net").symlink_to(SCENARIOS.parent / "sumo_net")
    out = tmp_path / "out"
    proc = subprocess.run(
        [sys.executable, "-m", "drivermodel.cli", "run", str(bad), "--out", str(out)],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env=cli_env(),
    )
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert str(bad) in lines[0] and "driver.name" in lines[0] and "'robot'" in lines[0]
    assert "Traceback" not in proc.stderr
    assert not out.exists()  # nothing half-written


def test_cli_unparseable_toml(tmp_path: Path) -> None:
    bad = tmp_path / "broken.toml"
    bad.write_text("[run\nseed = 1\n")
    proc = subprocess.run(
        [sys.executable, "-m", "drivermodel.cli", "run", str(bad)],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env=cli_env(),
    )
    assert proc.returncode == 2
    assert len(proc.stderr.strip().splitlines()) == 1
    assert "valid TOML" in proc.stderr


def test_driver_params_validated_once_and_passed_through(monkeypatch) -> None:
    """[driver.params] is validated once, at load; the driver is built from that result
    (``DriverSpec.typed_params``), not from the raw table validated again."""
    import drivermodel.drivers as drivers

    calls: list[str] = []
    real = drivers.validate_driver

    def counting(name, params, file=None):  # noqa: ANN001, ANN202
        calls.append(name)
        return real(name, params, file)

    monkeypatch.setattr(drivers, "validate_driver", counting)
    s = load_scenario(SCENARIOS / "coupled_allway.toml")
    assert calls == ["coupled"]
    typed = s.driver.typed_params()
    assert typed is s.driver.typed_params() and calls == ["coupled"]  # not validated again
    assert typed.preset == s.driver.params.get("preset", typed.preset)
    # a copy with other parameters gets its own validation; equality ignores the typed copy
    other = s.driver.model_copy(update={"params": {"preset": "aggressive-strong"}})
    assert other.typed_params().preset == "aggressive-strong" and len(calls) == 2
    assert s == load_scenario(SCENARIOS / "coupled_allway.toml")
