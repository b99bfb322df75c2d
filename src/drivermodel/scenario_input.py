"""A scenario's raw data before and after the schema: overrides, numbers, paths, TOML.

What ``drivermodel.scenario`` does to the plain data of a file before its models validate it
(dotted-path overrides applied, every float finite and below ``MAX_MAGNITUDE``, a phenotype
file's path taken relative to the scenario file and read safely), where the paths a scenario
names lead (``find_sumo_net``, ``resolve_path``), and the resolved scenario written back as
TOML (``dump_toml``).
"""

from __future__ import annotations

import copy
import datetime
import math
from pathlib import Path
from typing import Any

from drivermodel.errors import InputError
from drivermodel.io import check_regular_file, read_toml

#: every float anywhere in a scenario is finite and of magnitude below this
MAX_MAGNITUDE = 1e9
#: every integer anywhere in a scenario is of magnitude below this (a seed's bound)
MAX_INTEGER = 2**31


def find_sumo_net(start: Path | None) -> Path:
    """The ``sumo_net/`` folder: searched upward from the scenario file, then from the package."""
    candidates: list[Path] = []
    if start is not None:
        candidates += list(Path(start).resolve().parents)
    candidates += list(Path(__file__).resolve().parents)
    candidates.append(Path.cwd())
    for base in candidates:
        if (base / "sumo_net").is_dir():
            return base / "sumo_net"
    raise InputError(start, "network.variant", None, "a sumo_net/ folder beside the scenarios")


def resolve_path(path: Path, source: Path | None) -> Path:
    """``path`` with ``~`` expanded, relative to the folder of the file ``source``."""
    path = Path(path).expanduser()
    if not path.is_absolute() and source is not None:
        path = Path(source).resolve().parent / path
    return path


def apply_overrides(data: dict[str, Any], overrides: dict[str, Any] | None) -> dict[str, Any]:
    """A copy of ``data`` with dotted-path overrides applied, e.g. ``{"run.seed": 3}``."""
    data = copy.deepcopy(data)
    for key, value in (overrides or {}).items():
        node = data
        parts = key.split(".")
        for part in parts[:-1]:
            node = node.setdefault(part, {})
            if not isinstance(node, dict):
                raise InputError(None, key, value, "a dotted path through tables")
        node[parts[-1]] = value
    return data


def is_path(value: str) -> bool:
    """A phenotype given as a file (``x.toml``, ``dir/x``), not a built-in name."""
    return value.endswith(".toml") or "/" in value or "\\" in value


def check_numbers(data: Any, file: str | Path | None, where: str = "") -> None:
    """Every float in ``data`` (nested tables and arrays) finite and below MAX_MAGNITUDE,
    every integer below MAX_INTEGER, and no TOML date or time (no field is one)."""
    if isinstance(data, dict):
        for k, v in data.items():
            check_numbers(v, file, f"{where}.{k}" if where else str(k))
    elif isinstance(data, list | tuple):
        for i, v in enumerate(data):
            check_numbers(v, file, f"{where}[{i}]")
    elif isinstance(data, float) and not (math.isfinite(data) and abs(data) < MAX_MAGNITUDE):
        raise InputError(file, where, data, f"a finite number of magnitude below {MAX_MAGNITUDE:g}")
    elif isinstance(data, int) and not isinstance(data, bool) and abs(data) >= MAX_INTEGER:
        raise InputError(
            file, where, data, f"a whole number of magnitude below 2^31 ({MAX_INTEGER})"
        )
    elif isinstance(data, datetime.date | datetime.time):
        raise InputError(file, where, str(data), "a number, a string or true/false (not a date)")


def resolve_phenotype(data: dict[str, Any], source: Path | None) -> dict[str, Any]:
    """A phenotype file path in ``[driver.params]`` taken relative to the scenario file."""
    params = (
        (data.get("driver") or {}).get("params") if isinstance(data.get("driver"), dict) else None
    )
    if not isinstance(params, dict):
        return data
    phen = params.get("phenotype")
    if not isinstance(phen, str) or not is_path(phen) or "\x00" in phen:
        return data
    path = resolve_path(Path(phen), source)
    try:
        check_regular_file(path, "phenotype file")
    except InputError as err:
        raise InputError(source, "driver.params.phenotype", phen, err.accepted) from None
    # its encoding and TOML checked safely here (an error inside it names the phenotype file)
    read_toml(path, "phenotype file")
    data = copy.deepcopy(data)
    data["driver"]["params"]["phenotype"] = str(path.resolve())
    return data


def _without_none(v: Any) -> Any:
    """``v`` with None values left out of its tables (TOML has no null)."""
    if isinstance(v, dict):
        return {k: _without_none(x) for k, x in v.items() if x is not None}
    if isinstance(v, list | tuple):
        return [_without_none(x) for x in v]
    return v


def dump_toml(data: dict[str, Any]) -> str:
    """The resolved scenario as TOML (tomli-w; None values are left out)."""
    import tomli_w

    return tomli_w.dumps(_without_none(data))
