"""Issue 15 / 17: stale run ids, phenotype paths, networks, encodings, ranges and the wording of
the one-line errors. Validation only (no SUMO run)."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from _support import REPO
from drivermodel.errors import InputError
from drivermodel.scenario import MAX_TRAFFIC_STEPS, load_scenario

PHENOTYPE = REPO / "src" / "drivermodel" / "cognition" / "phenotypes" / "neutral.toml"


def coupled_with_phenotype_file(folder: Path, value: str = "mine.toml") -> Path:
    text = (REPO / "scenarios" / "coupled_allway.toml").read_text()
    text = text.replace("[driver.params]\n", f'[driver.params]\nphenotype = "{value}"\n', 1)
    path = folder / "scen.toml"
    path.write_text(text)
    return path


def test_editing_a_phenotype_file_changes_the_run_id(tmp_path):
    shutil.copy(PHENOTYPE, tmp_path / "mine.toml")
    path = coupled_with_phenotype_file(tmp_path)
    before = load_scenario(path).run_id()
    assert load_scenario(path).run_id() == before  # deterministic
    text = (tmp_path / "mine.toml").read_text().replace("alpha = 1.14", "alpha = 3.0")
    (tmp_path / "mine.toml").write_text(text)
    after = load_scenario(path).run_id()
    assert after != before  # a rerun does not reuse the result of the old phenotype


def test_the_run_id_depends_on_the_phenotype_content_not_its_path(tmp_path):
    for sub in ("a", "b"):
        (tmp_path / sub).mkdir()
        shutil.copy(PHENOTYPE, tmp_path / sub / "mine.toml")
    ids = {load_scenario(coupled_with_phenotype_file(tmp_path / s)).run_id() for s in "ab"}
    assert len(ids) == 1


def test_phenotype_paths_are_relative_to_the_scenario_file(tmp_path, monkeypatch):
    (tmp_path / "phen").mkdir()
    shutil.copy(PHENOTYPE, tmp_path / "phen" / "mine.toml")
    path = coupled_with_phenotype_file(tmp_path, "phen/mine.toml")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)  # not where the scenario is
    s = load_scenario(path)
    assert Path(s.driver.params["phenotype"]) == (tmp_path / "phen" / "mine.toml").resolve()
    # the resolved scenario written into a run folder loads again from anywhere
    again = tmp_path / "elsewhere" / "resolved.toml"
    again.write_text(s.to_toml())
    assert load_scenario(again).run_id() == s.run_id()
    missing = coupled_with_phenotype_file(tmp_path, "phen/nope.toml")
    with pytest.raises(InputError, match=r"driver\.params\.phenotype = 'phen/nope.toml'"):
        load_scenario(missing)


def scenario_text(**replace: str) -> str:
    text = (REPO / "scenarios" / "allway_stop.toml").read_text()
    for old, new in replace.items():
        assert old in text
        text = text.replace(old, new)
    return text


@pytest.mark.parametrize(
    "old, new, field, words",
    [
        ("length = 4.6", "length = inf", "demand.vtypes.car.length", "finite"),
        ("length = 4.6", "length = 1e6", "demand.vtypes.car.length", "a number in (0, 30]"),
        ("scale = 1.0 ", "scale = nan ", "demand.scale", "finite"),
        ("veh_per_hour = 240", "veh_per_hour = 1e-100", "demand.flows[0].veh_per_hour", "0.01"),
        ("veh_per_hour = 240", "veh_per_hour = 5000", "demand.flows[0].veh_per_hour", "3600"),
        ("scale = 1.0 ", "scale = 20.0 ", "demand.flows[0].veh_per_hour", "times demand.scale"),
        ("insert_time = 5.0", "insert_time = 1e8", "ego.insert_time", "a number in [0, 3600]"),
        ("body_step = 0.001", "body_step = 1e-9", "rates.body_step", "a number in [1e-05, 1.0]"),
        ("duration = 60.0", "duration = 1e5", "run.duration", "a number in (0, 3600]"),
        ("decel = 4.5", "decel = 9.5", "demand.vtypes.car", "emergency_decel"),
        ("ssm = true", 'ssm = "yes"', "output.ssm", "true or false"),
        ('name = "allway_stop"', 'name = ".a.tmp-b"', "name", "not starting with ."),
        ('name = "allway_stop"', 'name = "a\\u0000b"', "name", "characters"),
    ],
)
def test_absurd_values_are_refused_at_load(tmp_path, old, new, field, words):
    path = tmp_path / "s.toml"
    path.write_text(scenario_text(**{old: new}))
    with pytest.raises(InputError) as info:
        load_scenario(path)
    msg = info.value.one_line()
    assert msg.startswith(f"{path}: {field}"), msg
    assert words in msg and "\n" not in msg


def test_the_step_caps_bound_every_loop_of_a_run(tmp_path):
    """Fields each within range, together too many steps: refused, saying how many."""
    assert (3600 + 3600 + 600) / 0.05 < MAX_TRAFFIC_STEPS  # the longest run at the default
    path = tmp_path / "s.toml"
    path.write_text(
        scenario_text(
            **{
                "insert_time = 5.0": "insert_time = 3600.0",
                "duration = 60.0": "duration = 3600.0",
                "traffic_step = 0.05": "traffic_step = 0.001",
                "control_step = 0.01": "control_step = 0.001",
            }
        )
    )
    msg = pytest.raises(InputError, load_scenario, path).value.one_line()
    assert msg.startswith(f"{path}: rates.traffic_step = 0.001: at most {MAX_TRAFFIC_STEPS}")


@pytest.mark.parametrize(
    "content, words",
    [
        (b"", "empty"),
        (b"root:x:0:0:root:/root:/bin/bash\n", "not well-formed XML"),
        (b"<net>" + b"<a>" * 3000 + b"</a>" * 3000 + b"</net>", "nested more than"),
        (
            b'<?xml version="1.0"?><!DOCTYPE n [<!ENTITY a "aaaaaaaaaa">'
            b'<!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">]><net>&b;</net>',
            "DTDForbidden",
        ),
        (b'<?xml version="1.0"?><routes/>', "not <net>"),
        (b'<?xml version="1.0"?><net></net>', "no version"),
        (b'<?xml version="1.0"?><net version="0.9"></net>', "older than"),
        (b'<?xml version="1.0"?><net version="1.20"></net>', "no edges"),
    ],
)
def test_a_net_file_that_is_not_a_sumo_network_is_refused(tmp_path, content, words):
    (tmp_path / "x.net.xml").write_bytes(content)
    path = tmp_path / "s.toml"
    path.write_text(scenario_text(**{'variant = "allway_stop"': 'net_file = "x.net.xml"'}))
    with pytest.raises(InputError) as info:
        load_scenario(path)
    msg = info.value.one_line()
    assert msg.startswith(f"{path}: network.net_file = "), msg
    assert "a SUMO network .net.xml" in msg and words in msg


def test_a_truncated_network_and_a_missing_approach_edge(tmp_path):
    net = (REPO / "sumo_net" / "allway_stop" / "intersection.net.xml").read_bytes()
    (tmp_path / "x.net.xml").write_bytes(net[: len(net) // 2])
    path = tmp_path / "s.toml"
    path.write_text(scenario_text(**{'variant = "allway_stop"': 'net_file = "x.net.xml"'}))
    with pytest.raises(InputError, match="not well-formed XML"):
        load_scenario(path)
    path.write_text(scenario_text(**{'approach = "S2C"\nturn': 'approach = "Q2C"\nturn'}))
    with pytest.raises(InputError, match=r"ego\.approach = 'Q2C': an edge of"):
        load_scenario(path)


@pytest.mark.parametrize(
    "data, words",
    [
        ("# D\xe9mo\n".encode("latin-1"), "byte 3 is not UTF-8"),
        ('name = "x"\n'.encode("utf-16"), "byte 0 is not UTF-8"),
        (b"x = " + b"[" * 600 + b"]" * 600, "nested at most 64 deep"),
        (b"x = " + b"{a=" * 600 + b"1" + b"}" * 600, "nested at most 64 deep"),
    ],
)
def test_encodings_and_deep_nesting_are_one_line(tmp_path, data, words):
    path = tmp_path / "s.toml"
    path.write_bytes(data)
    with pytest.raises(InputError) as info:
        load_scenario(path)
    msg = info.value.one_line()
    assert msg.startswith(f"{path}: ") and words in msg and "\n" not in msg


def test_a_utf8_bom_is_accepted(tmp_path):
    path = tmp_path / "s.toml"
    path.write_bytes(b"\xef\xbb\xbf" + scenario_text().encode())
    assert load_scenario(path).name == "allway_stop"


# ---- issue 17: the wording of the errors --------------------------------------------------
def test_a_file_level_error_has_no_placeholder_field(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text("this = = not toml")
    msg = pytest.raises(InputError, load_scenario, path).value.one_line()
    assert "<file>" not in msg and msg.startswith(f"{path}: a scenario file in valid TOML")
    msg = pytest.raises(InputError, load_scenario, tmp_path / "none.toml").value.one_line()
    none = tmp_path / "none.toml"
    assert msg == f"{none}: cannot read this scenario file (No such file or directory)"


@pytest.mark.parametrize(
    "old, new, field, suggestion",
    [
        ("[run]", "[run]\ndurration = 3", "run.durration", "'duration'"),
        ("[ego]", "[ego]\ninsert_tme = 3", "ego.insert_tme", "'insert_time'"),
        ("sigma = 0.5 ", "sigmaa = 0.5 ", "demand.vtypes.car.sigmaa", "'sigma'"),
        ("critical_gap = 7.1", "critcal_gap = 7.1", "driver.params.critcal_gap", "'critical_gap'"),
    ],
)
def test_an_unknown_field_gets_the_closest_names(tmp_path, old, new, field, suggestion):
    path = tmp_path / "s.toml"
    path.write_text(scenario_text(**{old: new}))
    msg = pytest.raises(InputError, load_scenario, path).value.one_line()
    assert msg.startswith(f"{path}: {field} = "), msg
    assert f"did you mean {suggestion}?" in msg and "accepted: " in msg


def test_a_preset_typo_names_the_preset_field(tmp_path):
    text = (REPO / "scenarios" / "coupled_allway.toml").read_text()
    path = tmp_path / "s.toml"
    path.write_text(text.replace('preset = "neutral-weak"', 'preset = "neutral-weka"'))
    msg = pytest.raises(InputError, load_scenario, path).value.one_line()
    assert msg.startswith(f"{path}: driver.params.preset = 'neutral-weka': "), msg
    assert "driver.params. " not in msg


def test_files_referenced_by_a_scenario_must_be_regular(tmp_path):
    os.mkfifo(tmp_path / "mine.toml")
    path = coupled_with_phenotype_file(tmp_path)
    with pytest.raises(InputError, match="not a regular file"):
        load_scenario(path)


@pytest.mark.parametrize(
    "data, words",
    [(b"alpha = 1\n# \xe9\n", "byte 12 is not UTF-8"), (b"[drift\n", "valid TOML")],
)
def test_a_damaged_phenotype_file_names_itself(tmp_path, data, words):
    (tmp_path / "mine.toml").write_bytes(data)
    path = coupled_with_phenotype_file(tmp_path)
    msg = pytest.raises(InputError, load_scenario, path).value.one_line()
    assert msg.startswith(f"{(tmp_path / 'mine.toml').resolve()}: ") and words in msg


def test_csv_inputs_are_read_safely(tmp_path):
    from drivermodel.io import read_csv_table

    for name, data, words in [
        ("empty.csv", b"", "it is empty"),
        ("latin.csv", b"a,b\n1,\xe9\n", "not UTF-8"),
        ("header.csv", b"a,b\n", "at least one data row"),
        ("bad.csv", b'a,b\n1,"2\n', "CSV"),
    ]:
        (tmp_path / name).write_bytes(data)
        msg = pytest.raises(InputError, read_csv_table, tmp_path / name).value.one_line()
        assert words in msg and "\n" not in msg, msg
    os.mkfifo(tmp_path / "fifo.csv")
    assert (
        "regular"
        in pytest.raises(InputError, read_csv_table, tmp_path / "fifo.csv").value.one_line()
    )
    (tmp_path / "ok.csv").write_text("a,b\n1,2\n")
    assert read_csv_table(tmp_path / "ok.csv").shape == (1, 2)
