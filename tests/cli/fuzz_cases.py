"""Seeded mutations of the shipped scenario and batch files, for the robustness fuzz tests.

Each case is a file (bytes) to give to ``drivermodel run`` or ``drivermodel batch`` with what
is expected of it: ``"bad"`` (an input error: exit 2, exactly one line on stderr, no
traceback, nothing under ``--out``) or ``"any"`` (either that refusal or a valid run, exit 0
or 1 with its status recorded). Used by ``test_fuzz_inputs.py`` and by ``fuzz_cli.py`` (the
before/after counts of issue 15).
"""

from __future__ import annotations

import random
import re
import shutil
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SCENARIOS = REPO / "scenarios"


@dataclass(frozen=True)
class Case:
    name: str
    data: bytes  # the file's content (written beside the shipped files so paths resolve)
    expect: str  # "bad" | "any"
    kind: str = "run"  # "run" | "batch"
    extra: dict[str, bytes] | None = None  # other files to write beside it (name -> bytes)


# values that no physical field accepts, and values that some fields accept
BAD_NUMBERS = ["nan", "inf", "-inf", "1e300", "-1e300"]
ODD_NUMBERS = ["0", "-1", "1e9", "1e-100", "1e-9", "3", "0.5"]

#: a minimal but valid SUMO network would be long; these are not networks at all
NOT_NETS: dict[str, bytes] = {
    "empty": b"",
    "passwd": b"root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1::/usr/sbin:/usr/sbin/nologin\n",
    "nested": b"<net>" + b"<a>" * 5000 + b"</a>" * 5000 + b"</net>",
    "bomb": (
        b'<?xml version="1.0"?>\n<!DOCTYPE lolz [<!ENTITY lol "lol">'
        b'<!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">'
        b'<!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">]>'
        b"<net><edge id='&lol3;'/></net>"
    ),
    "other_xml": b'<?xml version="1.0"?><routes><vType id="a"/></routes>',
    "no_edges": b'<?xml version="1.0"?><net version="1.20"></net>',
}


def _numeric_lines(text: str) -> list[int]:
    return [
        i
        for i, line in enumerate(text.splitlines())
        if re.match(r"^\s*[A-Za-z_\"][\w.\"]*\s*=\s*-?[0-9][0-9.e+-]*\s*(#.*)?$", line)
    ]


def _set_value(text: str, line_no: int, value: str) -> str:
    lines = text.splitlines()
    key = lines[line_no].split("=", 1)[0]
    lines[line_no] = f"{key}= {value}"
    return "\n".join(lines) + "\n"


def scenario_cases(n_random: int = 40, seed: int = 0) -> list[Case]:
    """Fixed cases (every class of bad input of issue 15) and ``n_random`` random mutations of
    the shipped scenarios' numeric fields."""
    base = (SCENARIOS / "allway_stop.toml").read_text()
    coupled = (SCENARIOS / "coupled_allway.toml").read_text()
    c: list[Case] = []
    # encodings and structure
    c.append(Case("latin1_comment", base.replace("# Demo", "# D\xe9mo").encode("latin-1"), "bad"))
    c.append(Case("utf16", base.encode("utf-16"), "bad"))
    c.append(Case("random_bytes", random.Random(seed).randbytes(600), "bad"))
    c.append(Case("deep_nesting", (base + "x = " + "[" * 600 + "]" * 600 + "\n").encode(), "bad"))
    c.append(Case("deep_tables", (base + "y = " + "{a=" * 600 + "1" + "}" * 600).encode(), "bad"))
    c.append(Case("not_toml", b"this is = = not toml", "bad"))
    c.append(Case("unknown_field", base.replace("[run]", "[run]\ndurration = 3").encode(), "bad"))
    # non-finite and absurd values
    for field, value in [
        ("length = 4.6", "length = inf"),
        ("duration = 60.0", "duration = inf"),
        ("scale = 1.0", "scale = inf"),
        ("veh_per_hour = 240", "veh_per_hour = inf"),
        ("veh_per_hour = 240", "veh_per_hour = 1e-100"),
        ("veh_per_hour = 240", "veh_per_hour = 1e9"),
        ("insert_time = 5.0", "insert_time = 1e9"),
        ("body_step = 0.001", "body_step = 1e-9"),
        ("traffic_step = 0.05", "traffic_step = inf"),
        ("length = 4.6", "length = 1e6"),
        ("duration = 60.0", "duration = nan"),
        ("seed = 1", "seed = -1"),
    ]:
        c.append(
            Case(f"value_{value.replace(' ', '')}", base.replace(field, value).encode(), "bad")
        )
    for extra in ["x_on = nan", "x_full = inf", "k_couple = nan", "body = { k_a = nan }"]:
        text = coupled.replace("[driver.params]", "[driver.params]\n" + extra)
        c.append(Case(f"coupled_{extra.split()[0]}", text.encode(), "bad"))
    # names
    c.append(Case("name_nul", base.replace('"allway_stop"\n', '"a\\u0000b"\n', 1).encode(), "bad"))
    c.append(
        Case("name_long", base.replace('"allway_stop"\n', f'"{"a" * 240}"\n', 1).encode(), "bad")
    )
    c.append(Case("name_tmp", base.replace('"allway_stop"\n', '".a.tmp-b"\n', 1).encode(), "bad"))
    # strict booleans
    c.append(Case("ssm_yes", base.replace("ssm = true", 'ssm = "yes"').encode(), "bad"))
    c.append(Case("fcd_1", base.replace("fcd = false", "fcd = 1").encode(), "bad"))
    # networks that are not SUMO networks
    for net_name, content in NOT_NETS.items():
        text = base.replace('variant = "allway_stop"', f'net_file = "fuzz_net_{net_name}.net.xml"')
        c.append(
            Case(
                f"net_{net_name}",
                text.encode(),
                "bad",
                extra={f"fuzz_net_{net_name}.net.xml": content},
            )
        )
    net = (REPO / "sumo_net" / "allway_stop" / "intersection.net.xml").read_bytes()
    text = base.replace('variant = "allway_stop"', 'net_file = "fuzz_net_trunc.net.xml"')
    c.append(
        Case(
            "net_truncated",
            text.encode(),
            "bad",
            extra={"fuzz_net_trunc.net.xml": net[: len(net) // 2]},
        )
    )
    c.append(
        Case(
            "net_etc_passwd",
            base.replace('variant = "allway_stop"', 'net_file = "/etc/passwd"').encode(),
            "bad",
        )
    )
    # random numeric mutations of the shipped scenarios
    rng = random.Random(seed)
    sources = [base, coupled, (SCENARIOS / "gap_acceptance.toml").read_text()]
    for i in range(n_random):
        text = rng.choice(sources)
        lines = _numeric_lines(text)
        line = rng.choice(lines)
        if rng.random() < 0.5:
            value, expect = rng.choice(BAD_NUMBERS), "bad"
        else:
            value, expect = rng.choice(ODD_NUMBERS), "any"
        c.append(Case(f"random{i}", _set_value(text, line, value).encode(), expect))
    return c


def batch_cases(n_random: int = 10, seed: int = 0) -> list[Case]:
    """Bad batch files (each class of issue 15) and random value mutations of baseline.toml."""
    base = (SCENARIOS / "batches" / "baseline.toml").read_text()
    c = [
        Case("grid_scalar", (base + '\n[grid]\n"demand.scale" = 1.0\n').encode(), "bad", "batch"),
        Case(
            "levels_status",
            base.replace("[levels.phenotype]", "[levels.status]").encode(),
            "bad",
            "batch",
        ),
        Case(
            "levels_run_id",
            base.replace("[levels.phenotype]", "[levels.run_id]").encode(),
            "bad",
            "batch",
        ),
        Case(
            "huge_seeds",
            base.replace("seeds = [1, 2, 3, 4]", "n_seeds = 1000000000000").encode(),
            "bad",
            "batch",
        ),
        Case(
            "huge_grid",
            (
                base
                + '\n[grid]\n"run.after_exit" = ['
                + ", ".join(str(i) for i in range(3000))
                + "]\n"
            ).encode(),
            "bad",
            "batch",
        ),
        Case(
            "preset_typo",
            base.replace(
                '"driver.params.critical_gap" = 8.0', '"driver.params.critcal_gap" = 8.0'
            ).encode(),
            "bad",
            "batch",
        ),
        Case("latin1", base.replace("# The", "# Th\xe9").encode("latin-1"), "bad", "batch"),
        Case("utf16", base.encode("utf-16"), "bad", "batch"),
        Case(
            "first_seed_only",
            base.replace("seeds = [1, 2, 3, 4]", "first_seed = 3").encode(),
            "bad",
            "batch",
        ),
        Case(
            "name_tmp",
            base.replace('name = "baseline"', 'name = ".a.tmp-b"').encode(),
            "bad",
            "batch",
        ),
        Case("set_nan", base.replace("= 40.0", "= nan").encode(), "bad", "batch"),
        Case(
            "base_missing",
            base.replace("../allway_stop.toml", "../nope.toml").encode(),
            "bad",
            "batch",
        ),
    ]
    rng = random.Random(seed)
    paths = ["demand.scale", "run.after_exit", "ego.insert_time", "rates.body_step",
             "ego.approach_distance", "demand.violator_probability", "run.duration",
             "driver.params.critical_gap", "demand.vtypes.car.length"]  # fmt: skip
    bad_seeds = ["[1, 1]", "[-1]", "[]", "[1.5]", '"x"', "[2147483648]", "[true]"]
    for i in range(n_random):
        kind = rng.randrange(4)
        value = rng.choice(BAD_NUMBERS)
        if kind == 0:
            text = base.replace("= 40.0", f"= {value}")
        elif kind == 1:
            text = base.replace(rng.choice(["= 8.0 }", "= 4.5 }"]), f"= {value} }}")
        elif kind == 2:
            text = base.replace("seeds = [1, 2, 3, 4]", f"seeds = {rng.choice(bad_seeds)}")
        else:
            text = base + f'\n[grid]\n"{rng.choice(paths)}" = [1.0, {value}]\n'
        c.append(Case(f"random{i}", text.encode(), "bad", "batch"))
    return c


def stage(case: Case, root: Path) -> Path:
    """Write the case into a copy of ``scenarios/`` so its relative paths resolve."""
    if not (root / "allway_stop.toml").exists():
        shutil.copytree(SCENARIOS, root, dirs_exist_ok=True)
    folder = root / "batches" if case.kind == "batch" else root
    path = folder / f"fuzz_{case.name}.toml"
    path.write_bytes(case.data)
    for name, content in (case.extra or {}).items():
        (folder / name).write_bytes(content)
    return path
