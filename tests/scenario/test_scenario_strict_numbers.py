"""Numbers that are numbers, and every range checked when the scenario is loaded: a string is
not a number, a boolean not a scale or a seed, integers within bounds, the driver's, body's
and phenotype's values within their ranges, an empty file or an unknown top-level field
refused, TOML depth counted over dotted keys. Validation only (no SUMO run), except the
command-line check that nothing is written."""

from __future__ import annotations

import time

import pytest

from _support import REPO, one_line
from drivermodel.cli import main as cli_main
from drivermodel.errors import InputError
from drivermodel.scenario import load_scenario

SCEN = REPO / "scenarios"
BASELINE = SCEN / "allway_stop.toml"
COUPLED = SCEN / "coupled_allway.toml"


def refused(path, overrides: dict) -> InputError:
    return pytest.raises(InputError, load_scenario, path, overrides).value


@pytest.mark.parametrize(
    "path, field, value, words",
    [
        (COUPLED, "driver.params.k_couple", "inf", "a finite number"),
        (COUPLED, "driver.params.k_couple", "1e400", "a finite number"),
        (COUPLED, "driver.params.x_on", "7.1", "a finite number"),
        (COUPLED, "driver.params.cognition", {"theta": "9"}, "a finite number"),
        (BASELINE, "driver.params.critical_gap", "7.1", "a finite number"),
        (BASELINE, "driver.params.turn_speed", True, "a finite number"),
        (BASELINE, "demand.scale", True, "a finite number"),
        (BASELINE, "demand.scale", "1", "a finite number"),
        (BASELINE, "run.seed", True, "a whole number"),
        (BASELINE, "run.seed", "3", "a whole number"),
        (BASELINE, "run.seed", 2.0, "a whole number"),
        (BASELINE, "run.seed", 9223372036854775807, "a whole number of magnitude below"),
        (BASELINE, "run.duration", 9223372036854775807, "a whole number of magnitude below"),
        (BASELINE, "output.fcd", "yes", "true or false"),
        (BASELINE, "output.fcd", 1, "true or false"),
    ],
)
def test_a_string_or_boolean_is_not_a_number(path, field, value, words) -> None:
    err = refused(path, {field: value})
    assert err.field.startswith(field) and words in err.one_line(), err.one_line()


def test_a_number_given_as_a_number_still_loads() -> None:
    s = load_scenario(COUPLED, {"driver.params.k_couple": 3, "run.seed": 2**31 - 1})
    assert s.driver.typed_params().k == 3.0 and s.run.seed == 2**31 - 1
    assert "k_couple = 3" in s.to_toml()  # the resolved scenario holds the number


@pytest.mark.parametrize(
    "field, value",
    [
        ("driver.params.body.delay", 1e8),  # a 3.6 TiB delay buffer
        ("driver.params.body.path_table_step", 1e-7),  # a 3.9 PiB path table
        ("driver.params.body.wheel_radius", 0.0),
        ("driver.params.body.wheel_inertia", -0.05),
        ("driver.params.body.hand_length", -0.3),
        ("driver.params.body.k_x", -100.0),
        ("driver.params.body.strength_scale", 1e-300),
        ("driver.params.body.k_a", -1.0),
        ("driver.params.k_couple", 1e8),
        ("driver.params.k_couple", -1e8),
        ("driver.params.lookahead", 0.0),
        ("driver.params.lookahead", 1e6),
        ("driver.params.v_max", 9e8),
        ("driver.params.posture_levels", [0.0, 0.5, 7.0]),
        ("driver.params.arm_control_period", 0.015),  # not a multiple of the 10 ms step
    ],
)
def test_driver_and_body_values_are_range_checked_at_load(field, value) -> None:
    err = refused(COUPLED, {field: value})
    line = err.one_line()
    assert err.field == field and ("in" in line or "multiple" in line), line


@pytest.mark.parametrize(
    "field, value",
    [("driver.params.turn_speed", 9e8), ("driver.params.lookahead", 0.0),
     ("driver.params.exit_speed", 1e6), ("driver.params.min_stop_time", 1e6)],
)  # fmt: skip
def test_baseline_values_are_range_checked_at_load(field, value) -> None:
    assert refused(BASELINE, {field: value}).field == field


def test_the_shipped_body_phenotypes_and_every_shipped_scenario_load() -> None:
    for preset in ("neutral-weak", "aggressive-strong", "conservative-weak", "distracted-weak"):
        load_scenario(COUPLED, {"driver.params.preset": preset})
    for path in sorted(SCEN.glob("*.toml")):
        load_scenario(path)


@pytest.mark.parametrize(
    "text, words",
    [
        (b"", "has none"),
        (b"\xef\xbb\xbf", "has none"),  # a BOM only
        (b"# nothing but a comment\n\n", "has none"),
        (b'source = "/etc/passwd"\n', "source = '/etc/passwd': not a known field"),
        (b'name = "x"\n[driver]\nname = "coupled"\n[driver.params]\nphenotype = ""\n', "not empty"),
        (b"[" + b".".join([b"a"] * 10000) + b"]\n", "nested at most 64 deep"),
        (b".".join([b"a"] * 10000) + b" = 1\n", "nested at most 64 deep"),
        (b"x = {" + b".".join([b"a"] * 100) + b" = 1}\n", "nested at most 64 deep"),
    ],
)
def test_empty_unknown_and_deep_files_are_refused_before_anything_is_written(
    tmp_path, text, words, capsys
) -> None:
    path = tmp_path / "s.toml"
    path.write_bytes(text)
    out = tmp_path / "out"
    t0 = time.perf_counter()
    assert cli_main(["run", str(path), "--out", str(out)]) == 2
    line = one_line(capsys)
    assert str(path) in line and words in line, line
    assert not out.exists() and time.perf_counter() - t0 < 20


def test_k_a_minus_one_is_refused_in_a_file(tmp_path, capsys) -> None:
    text = COUPLED.read_text().replace(
        "[driver.params]\n", "[driver.params]\nbody = { k_a = -1 }\n", 1
    )
    path = tmp_path / "s.toml"
    path.write_text(text)
    assert cli_main(["run", str(path), "--out", str(tmp_path / "out")]) == 2
    line = one_line(capsys)
    assert "driver.params.body.k_a = -1" in line and "a number in [0, 100]" in line
    assert not (tmp_path / "out").exists()


NET = REPO / "sumo_net" / "allway_stop" / "intersection.net.xml"
SHAPE = 'shape="-1.60,15.20 -1.60,-15.20"'  # a lane's shape in NET


def _no_junctions(text: str) -> str:
    import re

    text = re.sub(r"\n\s*<junction [^>]*/>", "", text)
    return re.sub(r"\n\s*<junction [^>]*[^/]>.*?</junction>", "", text, flags=re.S)


@pytest.mark.parametrize(
    "edit, words",
    [
        (lambda t: t.replace(SHAPE, 'shape="nan,15.20 -1.60,-15.20"', 1), "is not finite points"),
        (lambda t: t.replace(SHAPE, 'shape="-1.60,inf"', 1), "is not finite points"),
        (_no_junctions, "it has no junction"),
        (lambda t: t.replace('<edge id="N2C"', '<edge id="N2C&quot;/&gt;&lt;x"', 1),
         "XML-special character"),
        (lambda t: t.replace('<lane id=":C_1_0"', '<lane id=":C 1 0"', 1), "a space"),
    ],
)  # fmt: skip
def test_a_network_with_bad_shapes_ids_or_no_junction_is_refused(tmp_path, edit, words) -> None:
    text = NET.read_text()
    bad = edit(text)
    assert bad != text
    net = tmp_path / "n.net.xml"
    net.write_text(bad)
    err = refused(BASELINE, {"network.net_file": str(net)})
    assert err.field == "network.net_file" and words in err.one_line(), err.one_line()


@pytest.mark.parametrize("name", ["ego", "", "a b", "<x/>", "car&truck"])
def test_a_vtype_name_that_is_not_a_plain_id_is_refused(name) -> None:
    err = refused(BASELINE, {"demand.vtypes": {name: {}}})
    assert err.field == "demand.vtypes" and "a name other than 'ego'" in err.one_line()
