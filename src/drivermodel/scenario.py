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

This module holds the schema (one model per table) and the two entry points,
:func:`load_scenario` and :func:`scenario_from_dict`; the raw data's handling before the
schema (overrides, numbers, paths, TOML) is :mod:`drivermodel.scenario_input`, the checks that
need more than one field :mod:`drivermodel.scenario_checks`. Their public names are importable
from here.
"""

from __future__ import annotations

import hashlib
import json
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

from drivermodel.errors import (
    InputError,
    from_validation_error,
    register_models,
    strict_validate,
    unknown_field,
)
from drivermodel.io import file_digest, read_toml
from drivermodel.rates import substeps
from drivermodel.scenario_checks import MAX_SUBSTEPS, MAX_TRAFFIC_STEPS, check_scenario
from drivermodel.scenario_input import (
    MAX_MAGNITUDE,
    apply_overrides,
    check_numbers,
    dump_toml,
    find_sumo_net,
    is_path,
    resolve_path,
    resolve_phenotype,
)
from drivermodel.traffic.config import Ego, Flow, Trial, Vehicle, VType

__all__ = [
    "MAX_MAGNITUDE",
    "MAX_SUBSTEPS",
    "MAX_TRAFFIC_STEPS",
    "NAME_RE",
    "NAME_RULE",
    "NET_FILE_NAME",
    "Demand",
    "DriverSpec",
    "InputError",
    "NetworkSpec",
    "Output",
    "Rates",
    "Run",
    "Scenario",
    "apply_overrides",
    "check_numbers",
    "find_sumo_net",
    "load_scenario",
    "scenario_from_dict",
]

NET_FILE_NAME = "intersection.net.xml"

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

    @field_validator("vtypes")
    @classmethod
    def _vtype_names_ok(cls, v: dict[str, VType]) -> dict[str, VType]:
        # a vtype's name is its SUMO id, written into the route file; "ego" is the ego's own
        for name in v:
            if name == "ego" or not NAME_RE.fullmatch(name):
                raise ValueError(f"vtype {name!r}: a name other than 'ego' of {NAME_RULE}")
        return v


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
            return resolve_path(self.network.net_file, self.source)
        return find_sumo_net(self.source) / self.network.variant / NET_FILE_NAME

    def to_dict(self) -> dict[str, Any]:
        """The resolved scenario as plain data (every default filled in, paths absolute)."""
        data = self.model_dump(mode="json", exclude={"source"})
        data["network"]["net_file"] = str(self.net_file)
        return data

    def to_toml(self) -> str:
        """The resolved scenario as canonical TOML (loadable again with :func:`load_scenario`)."""
        return dump_toml(self.to_dict())

    def referenced_files(self) -> dict[str, Path]:
        """The files this scenario's result depends on, by dotted field (the network, a
        phenotype file)."""
        files = {"network.net_file": self.net_file}
        phen = self.driver.params.get("phenotype")
        if isinstance(phen, str) and is_path(phen):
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
def scenario_from_dict(
    data: dict[str, Any], source: Path | None = None, overrides: dict[str, Any] | None = None
) -> Scenario:
    """Validate plain data (as read from TOML) into a :class:`Scenario`."""
    if "source" in data:  # the file a scenario came from is not one of its fields
        fields = [f for f in Scenario.model_fields if f != "source"]
        raise InputError(source, "source", data["source"], unknown_field("source", fields))
    data = apply_overrides(data, overrides)
    check_numbers(data, source)
    data = resolve_phenotype(data, source)
    try:
        scenario = strict_validate(Scenario, {**data, "source": source})
    except ValidationError as err:
        raise from_validation_error(err, source) from None
    check_scenario(scenario, source)
    return scenario


def load_scenario(path: str | Path, overrides: dict[str, Any] | None = None) -> Scenario:
    """Read and validate a scenario file. Raises :class:`InputError` on any bad input."""
    path = Path(path)
    data = read_toml(path, "scenario file")
    if not data:  # empty, a BOM, comments only: not the default scenario by accident
        accepted = "a scenario with at least one table or field (this file has none)"
        raise InputError(path, "", None, accepted)
    return scenario_from_dict(data, source=path, overrides=overrides)
