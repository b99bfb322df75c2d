"""The driver registry: a driver is chosen in a scenario by name (``[driver] name = ...``).

Each entry pairs a parameter model (pydantic, validating ``[driver.params]``) with the driver
class built from it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from drivermodel.errors import InputError, from_validation_error, strict_validate


@dataclass(frozen=True)
class DriverEntry:
    params: type[BaseModel]
    factory: Any  # callable(params, DriverContext) -> Driver
    summary: str  # one line for --help and error messages


def _registry() -> dict[str, DriverEntry]:
    from drivermodel.drivers.baseline import BaselineDriver, BaselineParams
    from drivermodel.drivers.coupled_params import CoupledParams

    return {
        "baseline": DriverEntry(
            BaselineParams, BaselineDriver, "critical-gap decision + pure-pursuit steering"
        ),
        "coupled": DriverEntry(
            CoupledParams, _coupled, "drift-diffusion decision + muscle arm, coupled"
        ),
    }


def _coupled(params: Any, ctx: Any) -> Any:
    # imported on use: Pinocchio and the compiled muscle kernels are slow to load, and a
    # scenario can be validated without them
    from drivermodel.drivers.coupled import CoupledDriver

    return CoupledDriver(params, ctx)


def driver_names() -> list[str]:
    return sorted(_registry())


def validate_driver(name: str, params: dict[str, Any], file: Path | None = None) -> BaseModel:
    """Check a driver name and its parameters; returns the typed parameters."""
    reg = _registry()
    if name not in reg:
        raise InputError(file, "driver.name", name, f"one of {', '.join(sorted(reg))}")
    try:
        typed = strict_validate(reg[name].params, params)
    except ValidationError as err:
        fields = list(reg[name].params.model_fields)
        raise from_validation_error(err, file, "driver.params.", fields) from None
    check = getattr(typed, "check_components", None)  # a driver's deeper parameter checks
    if check is not None:
        check(file)
    return typed


def make_driver(name: str, params: BaseModel, ctx: Any) -> Any:
    """Build the named driver for one run from its validated parameters
    (``scenario.DriverSpec.typed_params``)."""
    return _registry()[name].factory(params, ctx)
