"""Scenario files: parsed and validated here, in one place, into typed objects.

A scenario is one run: the network, the traffic demand, the ego, the rates of the loop, the
duration and seed, the driver (chosen by name from a registry) and the output options. It is a
TOML file; every relative path in it is taken relative to the file. Nothing past this module
sees a raw dict. A bad file raises :class:`drivermodel.errors.InputError`, whose message is one
line naming the file, the field, the value and what is accepted.

Every number is finite and, for a float, of magnitude below ``MAX_MAGNITUDE`` wherever it is
(driver parameters included); each field has its physical range besides (a vehicle is at
most 30 m long, a run at most an hour). Together the ranges bound every loop of a run in
step counts: at most ``MAX_TRAFFIC_STEPS`` traffic steps from the start to the end of the run
and ``MAX_SUBSTEPS`` body steps per traffic step. Names are short and of a safe character
set (they become folder names). A file a scenario names (a network, a phenotype file) counts
by its content in the run id: editing it changes the id, so a stale result is never reused.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import re
from pathlib import Path
from typing import Any, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    PrivateAttr,
    StrictBool,
    ValidationError,
    field_validator,
)

from drivermodel.errors import InputError, from_validation_error, register_models
from drivermodel.io import file_digest, read_toml
from drivermodel.rates import substeps, whole_ratio
from drivermodel.traffic.config import MAX_FLOW, MIN_FLOW, Ego, Flow, Trial, Vehicle, VType

NET_FILE_NAME = "intersection.net.xml"

#: every float anywhere in a scenario is finite and of magnitude below this
MAX_MAGNITUDE = 1e9
#: [steps] at most this many traffic steps from t = 0 to the end of a run (insert_time +
#: duration, at the traffic step): 1 h at 2 ms
MAX_TRAFFIC_STEPS = 2_000_000
#: at most this many body steps per traffic step (traffic_step / body_step)
MAX_SUBSTEPS = 10_000
#: names (of scenarios and batches) become folder names: this character set, this length
NAME_RE = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.+-]{0,99}")
NAME_RULE = "1-100 characters of A-Z a-z 0-9 _ . + -, not starting with . _ + or -"


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class NetworkSpec(_Model):
    variant: Literal["allway_stop", "twoway_stop", "priority"] = "allway_stop"
    #: explicit network file; overrides ``variant`` (relative to the scenario file)
    net_file: Path | None = None

    @field_validator("net_file")
    @classmethod
    def _path_ok(cls, v: Path | None) -> Path | None:
        if v is not None and ("\x00" in str(v) or not str(v).strip() or str(v) == "."):
            raise ValueError("a path to a SUMO .net.xml file")
        return v


class Demand(_Model):
    scale: float = Field(1.0, ge=0, le=100)  # [-] multiplies every flow's rate
    violator_probability: float = Field(0.0, ge=0, le=1)  # [-] share of foes that roll the stop
    allway_stop_wait: float = Field(1.0, gt=0, le=60)  # [s] SUMO jmAllwayStopWait
    flows: tuple[Flow, ...] = ()
    vtypes: dict[str, VType] = Field(default_factory=lambda: {"car": VType()})
    trial: Trial | None = None  # one scripted car (the gap-acceptance experiment)
    vehicles: tuple[Vehicle, ...] = ()  # scripted road users (e.g. the Fig 3 situation)


class Rates(_Model):
    traffic_step: float = Field(0.05, ge=0.001, le=1.0)  # [s] SUMO step
    control_step: float = Field(0.01, ge=1e-4, le=1.0)  # [s] decision + controller step
    body_step: float = Field(0.001, ge=1e-5, le=1.0)  # [s] muscles + multibody + vehicle step

    def substeps(self) -> tuple[int, int]:
        """(control steps per traffic step, body steps per control step); ValueError if a
        step does not divide the one above it a whole number of times."""
        return (
            substeps(self.traffic_step, self.control_step, "traffic_step", "control_step"),
            substeps(self.control_step, self.body_step, "control_step", "body_step"),
        )


class Run(_Model):
    duration: float = Field(60.0, gt=0, le=3600)  # [s] of simulated time at most
    seed: int = Field(0, ge=0, lt=2**31)
    #: [s] keep simulating this long after the ego has left the junction
    after_exit: float = Field(2.0, ge=0, le=600)


class DriverSpec(_Model):
    """The driver by name and its ``[driver.params]``: the table as written (``params``, what
    the resolved scenario and the run id hold) and, validated once at load by the driver's
    own parameter model, the typed parameters the driver is built from (``typed_params``)."""

    name: str = "baseline"
    #: driver-specific parameters as written, validated by the driver's own parameter model
    params: dict[str, Any] = Field(default_factory=dict)
    _typed: BaseModel | None = PrivateAttr(default=None)

    def typed_params(self) -> BaseModel:
        """The validated parameters (validated here if this spec did not come from a file)."""
        if self._typed is None:
            from drivermodel.drivers import validate_driver

            self._typed = validate_driver(self.name, self.params)
        return self._typed

    def model_copy(self, *, update: dict[str, Any] | None = None, deep: bool = False) -> Any:
        """A copy; with ``update`` its typed parameters are validated again when asked for."""
        out = super().model_copy(update=update, deep=deep)
        if update:
            out._typed = None
        return out

    def __eq__(self, other: object) -> bool:  # the typed copy is derived: not compared
        if not isinstance(other, DriverSpec):
            return NotImplemented
        return (self.name, self.params) == (other.name, other.params)

    __hash__ = None  # type: ignore[assignment]  (params is a dict)


class Output(_Model):
    record: Literal["traffic", "control"] = "traffic"  # sample the trace every traffic/control step
    fcd: StrictBool = False  # write SUMO's floating-car data
    ssm: StrictBool = True  # run SUMO's SSM device on the ego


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
        if not NAME_RE.fullmatch(v):
            raise ValueError(NAME_RULE)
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

    def referenced_files(self) -> dict[str, Path]:
        """The files this scenario's result depends on, by dotted field (the network, a
        phenotype file)."""
        files = {"network.net_file": self.net_file}
        phen = self.driver.params.get("phenotype")
        if isinstance(phen, str) and _is_path(phen):
            files["driver.params.phenotype"] = Path(phen)
        return files

    def run_id(self) -> str:
        """A short id derived from the resolved scenario, its seed and the contents of the
        files it names (so editing a phenotype file or the network changes the id)."""
        data = self.to_dict()
        # referenced files are identified by their content, not by where the checkout lives
        for dotted, path in self.referenced_files().items():
            node = data
            *head, last = dotted.split(".")
            for part in head:
                node = node[part]
            node[last] = file_digest(path)
        blob = json.dumps(data, sort_keys=True, separators=(",", ":"))
        digest = hashlib.sha256(blob.encode()).hexdigest()[:12]
        return f"{self.name}-s{self.run.seed}-{digest}"


register_models(Scenario)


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


def _is_path(value: str) -> bool:
    """A phenotype given as a file (``x.toml``, ``dir/x``), not a built-in name."""
    return value.endswith(".toml") or "/" in value or "\\" in value


def check_numbers(data: Any, file: str | Path | None, where: str = "") -> None:
    """Every float in ``data`` (nested tables and arrays) finite and below MAX_MAGNITUDE."""
    if isinstance(data, dict):
        for k, v in data.items():
            check_numbers(v, file, f"{where}.{k}" if where else str(k))
    elif isinstance(data, list | tuple):
        for i, v in enumerate(data):
            check_numbers(v, file, f"{where}[{i}]")
    elif isinstance(data, float) and not (math.isfinite(data) and abs(data) < MAX_MAGNITUDE):
        raise InputError(file, where, data, f"a finite number of magnitude below {MAX_MAGNITUDE:g}")


def _resolve_phenotype(data: dict[str, Any], source: Path | None) -> dict[str, Any]:
    """A phenotype file path in ``[driver.params]`` taken relative to the scenario file."""
    params = (
        (data.get("driver") or {}).get("params") if isinstance(data.get("driver"), dict) else None
    )
    if not isinstance(params, dict):
        return data
    phen = params.get("phenotype")
    if not isinstance(phen, str) or not _is_path(phen) or "\x00" in phen:
        return data
    path = _resolve(Path(phen), source)
    try:
        from drivermodel.io import check_regular_file

        check_regular_file(path, "phenotype file")
    except InputError as err:
        raise InputError(source, "driver.params.phenotype", phen, err.accepted) from None
    # its encoding and TOML checked safely here (an error inside it names the phenotype file)
    read_toml(path, "phenotype file")
    data = copy.deepcopy(data)
    data["driver"]["params"]["phenotype"] = str(path.resolve())
    return data


def scenario_from_dict(
    data: dict[str, Any], source: Path | None = None, overrides: dict[str, Any] | None = None
) -> Scenario:
    """Validate plain data (as read from TOML) into a :class:`Scenario`."""
    data = apply_overrides(data, overrides)
    check_numbers(data, source)
    data = _resolve_phenotype(data, source)
    try:
        scenario = Scenario.model_validate({**data, "source": source})
    except ValidationError as err:
        raise from_validation_error(err, source) from None
    _check_semantics(scenario, source)
    return scenario


def load_scenario(path: str | Path, overrides: dict[str, Any] | None = None) -> Scenario:
    """Read and validate a scenario file. Raises :class:`InputError` on any bad input."""
    path = Path(path)
    data = read_toml(path, "scenario file")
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
    n_traffic = (s.ego.insert_time + s.run.duration + s.run.after_exit) / r.traffic_step
    if n_traffic > MAX_TRAFFIC_STEPS:
        raise InputError(
            file,
            "rates.traffic_step",
            r.traffic_step,
            f"at most {MAX_TRAFFIC_STEPS} traffic steps per run (ego.insert_time + run.duration "
            f"+ run.after_exit = {s.ego.insert_time + s.run.duration + s.run.after_exit:g} s "
            f"needs {n_traffic:.0f}): a longer step or a shorter run",
        )
    n_sub = r.traffic_step / r.body_step
    if n_sub > MAX_SUBSTEPS:
        accepted = f"at most {MAX_SUBSTEPS} body steps per traffic step (this gives {n_sub:.0f})"
        raise InputError(file, "rates.body_step", r.body_step, accepted)
    for i, f in enumerate(s.demand.flows):
        rate = f.veh_per_hour * s.demand.scale
        if 0 < rate < MIN_FLOW or rate > MAX_FLOW:
            raise InputError(
                file,
                f"demand.flows[{i}].veh_per_hour",
                f.veh_per_hour,
                f"0 or {MIN_FLOW:g}..{MAX_FLOW:g} veh/h times demand.scale = {s.demand.scale:g} "
                f"(this gives {rate:g} veh/h)",
            )

    # network and edges: a SUMO network (checked safely), then the edges named
    net = s.net_file
    field = "network.net_file" if s.network.net_file is not None else "network.variant"
    if not net.is_file():
        value = str(s.network.net_file) if s.network.net_file is not None else s.network.variant
        raise InputError(file, field, value, f"an existing SUMO network (looked for {net})")
    from drivermodel.traffic.config import exit_edge
    from drivermodel.traffic.netcheck import check_network

    edges = set(check_network(net, file, field).edges)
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

    s.driver._typed = validate_driver(s.driver.name, s.driver.params, file)  # kept: built once


# --------------------------------------------------------------------------------------
def _without_none(v: Any) -> Any:
    """``v`` with None values left out of its tables (TOML has no null)."""
    if isinstance(v, dict):
        return {k: _without_none(x) for k, x in v.items() if x is not None}
    if isinstance(v, list | tuple):
        return [_without_none(x) for x in v]
    return v


def _dump_toml(data: dict[str, Any]) -> str:
    """The resolved scenario as TOML (tomli-w; None values are left out)."""
    import tomli_w

    return tomli_w.dumps(_without_none(data))
