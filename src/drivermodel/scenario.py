"""Scenario files: parsed and validated here, in one place, into typed objects.

A scenario is one run: the network, the traffic demand, the ego, the rates of the loop, the
duration and seed, the driver (chosen by name from a registry) and the output options. It is a
TOML file; every relative path in it is taken relative to the file. Nothing past this module
sees a raw dict. A bad file raises :class:`drivermodel.errors.InputError`, whose message is one
line naming the file, the field, the value and what is accepted.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import tomllib
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from drivermodel.errors import InputError, from_validation_error
from drivermodel.rates import substeps, whole_ratio
from drivermodel.traffic.config import Ego, Flow, Trial, Vehicle, VType

#: the shipped network variants, each a folder under ``sumo_net/``
NETWORK_VARIANTS = ("allway_stop", "twoway_stop", "priority")
NET_FILE_NAME = "intersection.net.xml"


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class NetworkSpec(_Model):
    variant: Literal["allway_stop", "twoway_stop", "priority"] = "allway_stop"
    #: explicit network file; overrides ``variant`` (relative to the scenario file)
    net_file: Path | None = None


class Demand(_Model):
    scale: float = Field(1.0, ge=0)  # [-] multiplies every flow's rate
    violator_probability: float = Field(0.0, ge=0, le=1)  # [-] share of foes that roll the stop
    allway_stop_wait: float = Field(1.0, gt=0)  # [s] SUMO jmAllwayStopWait
    flows: tuple[Flow, ...] = ()
    vtypes: dict[str, VType] = Field(default_factory=lambda: {"car": VType()})
    trial: Trial | None = None  # one scripted car (the gap-acceptance experiment)
    vehicles: tuple[Vehicle, ...] = ()  # scripted road users (e.g. the Fig 3 situation)


class Rates(_Model):
    traffic_step: float = Field(0.05, gt=0)  # [s] SUMO step
    control_step: float = Field(0.01, gt=0)  # [s] decision + controller step
    body_step: float = Field(0.001, gt=0)  # [s] muscles + multibody + vehicle step

    def substeps(self) -> tuple[int, int]:
        """(control steps per traffic step, body steps per control step); ValueError if a
        step does not divide the one above it a whole number of times."""
        return (
            substeps(self.traffic_step, self.control_step, "traffic_step", "control_step"),
            substeps(self.control_step, self.body_step, "control_step", "body_step"),
        )


class Run(_Model):
    duration: float = Field(60.0, gt=0)  # [s] of simulated time at most
    seed: int = Field(0, ge=0, lt=2**31)
    #: [s] keep simulating this long after the ego has left the junction
    after_exit: float = Field(2.0, ge=0)


class DriverSpec(_Model):
    name: str = "baseline"
    #: driver-specific parameters, validated by the driver's own parameter model
    params: dict[str, Any] = Field(default_factory=dict)


class Output(_Model):
    record: Literal["traffic", "control"] = "traffic"  # sample the trace every traffic/control step
    fcd: bool = False  # write SUMO's floating-car data
    ssm: bool = True  # run SUMO's SSM device on the ego


class Scenario(_Model):
    """One run, fully typed. ``source`` is the file it came from (for messages and paths)."""

    name: str = "scenario"
    description: str = ""
    network: NetworkSpec = NetworkSpec()
    demand: Demand = Demand()
    ego: Ego = Ego()
    rates: Rates = Rates()
    run: Run = Run()
    driver: DriverSpec = DriverSpec()
    output: Output = Output()
    source: Path | None = Field(None, exclude=True)

    @field_validator("name")
    @classmethod
    def _name_ok(cls, v: str) -> str:
        if not v or any(c in v for c in "/\\"):
            raise ValueError("a non-empty name without path separators")
        return v

    # --- derived ------------------------------------------------------------------------
    @property
    def net_file(self) -> Path:
        """The network file, resolved."""
        if self.network.net_file is not None:
            return _resolve(self.network.net_file, self.source)
        return find_sumo_net(self.source) / self.network.variant / NET_FILE_NAME

    def to_dict(self) -> dict[str, Any]:
        """The resolved scenario as plain data (every default filled in, paths absolute)."""
        data = self.model_dump(mode="json", exclude={"source"})
        data["network"]["net_file"] = str(self.net_file)
        return data

    def to_toml(self) -> str:
        """The resolved scenario as canonical TOML (loadable again with :func:`load_scenario`)."""
        return _dump_toml(self.to_dict())

    def run_id(self) -> str:
        """A short id derived from the resolved scenario and its seed."""
        data = self.to_dict()
        # the network is identified by its content, not by where the checkout lives
        data["network"]["net_file"] = hashlib.sha256(self.net_file.read_bytes()).hexdigest()
        blob = json.dumps(data, sort_keys=True, separators=(",", ":"))
        digest = hashlib.sha256(blob.encode()).hexdigest()[:12]
        return f"{self.name}-s{self.run.seed}-{digest}"


# --------------------------------------------------------------------------------------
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


def _resolve(path: Path, source: Path | None) -> Path:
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


def scenario_from_dict(
    data: dict[str, Any], source: Path | None = None, overrides: dict[str, Any] | None = None
) -> Scenario:
    """Validate plain data (as read from TOML) into a :class:`Scenario`."""
    data = apply_overrides(data, overrides)
    try:
        scenario = Scenario.model_validate({**data, "source": source})
    except ValidationError as err:
        raise from_validation_error(err, source) from None
    _check_semantics(scenario, source)
    return scenario


def load_scenario(path: str | Path, overrides: dict[str, Any] | None = None) -> Scenario:
    """Read and validate a scenario file. Raises :class:`InputError` on any bad input."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as err:
        accepted = f"a readable scenario file ({err.strerror})"
        raise InputError(path, "", str(path), accepted) from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise InputError(path, "", "<file>", f"valid TOML ({err})") from None
    return scenario_from_dict(data, source=path, overrides=overrides)


# --------------------------------------------------------------------------------------
def _check_semantics(s: Scenario, file: Path | None) -> None:
    """Checks that need more than one field: rates, the network's edges, the driver."""
    # rates: traffic step > control step > body step, each an integer multiple of the next
    r = s.rates
    for big, small, name_big, name_small in (
        (r.traffic_step, r.control_step, "traffic_step", "control_step"),
        (r.control_step, r.body_step, "control_step", "body_step"),
    ):
        if whole_ratio(big, small) is None:
            raise InputError(
                file,
                f"rates.{name_small}",
                small,
                f"a step that divides rates.{name_big} = {big} a whole number of times",
            )
    if s.run.duration < r.traffic_step:
        accepted = f">= rates.traffic_step = {r.traffic_step}"
        raise InputError(file, "run.duration", s.run.duration, accepted)

    # network and edges
    net = s.net_file
    if not net.is_file():
        field = "network.net_file" if s.network.net_file is not None else "network.variant"
        value = str(s.network.net_file) if s.network.net_file is not None else s.network.variant
        raise InputError(file, field, value, f"an existing SUMO network (looked for {net})")
    from drivermodel.traffic.config import exit_edge, net_edges

    edges = net_edges(net)
    accepted = ", ".join(sorted(e for e in edges if not e.startswith(":")))
    if s.ego.approach not in edges:
        raise InputError(file, "ego.approach", s.ego.approach, f"an edge of {net.name}: {accepted}")
    try:
        exit_edge(net, s.ego.approach, s.ego.turn)
    except ValueError:
        raise InputError(
            file, "ego.turn", s.ego.turn, f"a movement that exists from {s.ego.approach}"
        ) from None
    from drivermodel.traffic.config import read_net

    def approach_length(edge: str) -> float:
        return float(read_net(net).getEdge(edge).getLength())

    vt_ego = s.ego.vtype
    room = approach_length(s.ego.approach) - vt_ego.length
    if s.ego.approach_distance > room:
        raise InputError(
            file,
            "ego.approach_distance",
            s.ego.approach_distance,
            f"at most {room:.1f} m (the approach {s.ego.approach} less the ego's length)",
        )
    users = [("flows", i, f) for i, f in enumerate(s.demand.flows)]
    users += [("vehicles", i, v) for i, v in enumerate(s.demand.vehicles)]
    for table, i, flow in users:
        where = f"demand.{table}[{i}]"
        if flow.approach not in edges:
            raise InputError(
                file, f"{where}.approach", flow.approach, f"an edge of {net.name}: {accepted}"
            )
        try:
            exit_edge(net, flow.approach, flow.movement)
        except ValueError:
            raise InputError(
                file,
                f"{where}.movement",
                flow.movement,
                f"a movement that exists from {flow.approach}",
            ) from None
        if flow.vtype not in s.demand.vtypes:
            raise InputError(
                file,
                f"{where}.vtype",
                flow.vtype,
                f"one of demand.vtypes: {', '.join(sorted(s.demand.vtypes))}",
            )
        if table == "flows" and flow.end is not None and flow.end <= flow.begin:
            raise InputError(file, f"{where}.end", flow.end, f"> begin = {flow.begin}")
        if table == "vehicles" and flow.distance > approach_length(flow.approach):
            raise InputError(
                file,
                f"{where}.distance",
                flow.distance,
                f"at most the length of {flow.approach} ({approach_length(flow.approach):.1f} m)",
            )

    trial = s.demand.trial
    if trial is not None:
        if trial.approach not in edges:
            raise InputError(
                file, "demand.trial.approach", trial.approach, f"an edge of {net.name}: {accepted}"
            )
        if trial.vtype not in s.demand.vtypes:
            raise InputError(
                file,
                "demand.trial.vtype",
                trial.vtype,
                f"one of demand.vtypes: {', '.join(sorted(s.demand.vtypes))}",
            )
        vt = s.demand.vtypes[trial.vtype]
        speed = trial.distance / trial.tta
        if speed > min(vt.max_speed, vt.speed_factor * 13.9 * 1.0001):
            raise InputError(
                file,
                "demand.trial.tta",
                trial.tta,
                f"a speed distance/tta = {speed:.1f} m/s within vtype {trial.vtype!r}'s "
                "max_speed and speed_factor x the lane's 13.9 m/s",
            )

    # driver: a registered name, with parameters its own model accepts
    from drivermodel.drivers import validate_driver

    validate_driver(s.driver.name, s.driver.params, file)


# --------------------------------------------------------------------------------------
def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        if math.isnan(v):
            return "nan"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list | tuple):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_toml_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")


def _key(k: str) -> str:
    return k if k.replace("_", "").replace("-", "").isalnum() else json.dumps(k)


def _dump_toml(data: dict[str, Any], prefix: str = "") -> str:
    """Minimal TOML writer for the resolved scenario (None values are left out)."""
    scalars, tables, arrays = [], [], []
    for k, v in data.items():
        if v is None:
            continue
        if isinstance(v, dict):
            tables.append((k, v))
        elif isinstance(v, list | tuple) and v and all(isinstance(x, dict) for x in v):
            arrays.append((k, v))
        else:
            scalars.append(f"{_key(k)} = {_toml_value(v)}")
    out = "\n".join(scalars)
    for k, v in tables:
        name = f"{prefix}{_key(k)}"
        body = _dump_toml(v, prefix=name + ".")
        out += f"\n\n[{name}]\n{body}" if body.strip() else f"\n\n[{name}]"
    for k, items in arrays:
        name = f"{prefix}{_key(k)}"
        for item in items:
            out += f"\n\n[[{name}]]\n" + _dump_toml(item, prefix=name + ".")
    return out.strip() + "\n" if not prefix else out.strip()
