"""Driver phenotypes: named, documented parameter sets of the decision model, in TOML.

The built-in phenotypes are the TOML files in ``phenotypes/`` (package data): neutral (the
published group fit), conservative and aggressive (the ends of the spread of the 7 fitted
participants of the shared left-turn trials), distracted (an illustrative variant of neutral)
and conservative_illustrative / aggressive_illustrative (hand-set variants of neutral after the
source paper's Fig 3 description; the shipped conservative / aggressive before 2026-12-19).
A phenotype file has ``name``, ``rationale`` and one table per component slot (drift, bound,
start, ndt, noise), each with ``type`` (the registry name) and that component's fields; a
missing slot takes the published default. Fields are overridable one by one:
``get_phenotype("aggressive", theta=8.5)`` or ``get_phenotype("neutral", **{"bound.b0": 1.0})``.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from drivermodel.cognition.model import REGISTRIES, DecisionModel, component_kind
from drivermodel.errors import HIDDEN, InputError, from_validation_error
from drivermodel.io import read_toml

_PACKAGE_DIR = "phenotypes"


@dataclass(frozen=True)
class Phenotype:
    """A named decision model with a one-line rationale."""

    name: str
    rationale: str = ""
    model: DecisionModel = field(default_factory=DecisionModel)

    def to_model(self) -> DecisionModel:
        return self.model

    def parameters(self) -> dict[str, float]:
        """All numeric fields as ``{"slot.field": value}``."""
        out = {}
        for slot in REGISTRIES:
            comp = getattr(self.model, slot)
            for f in dataclasses.fields(comp):
                out[f"{slot}.{f.name}"] = getattr(comp, f.name)
        return out

    def with_overrides(self, source: str | Path | None = None, **overrides: Any) -> Phenotype:
        """A copy with fields replaced; keys are ``field`` (if unique) or ``slot.field``."""
        if not overrides:
            return self
        changes: dict[str, dict[str, Any]] = {}
        for key, value in overrides.items():
            slot, name = _locate(self.model, key, source)
            changes.setdefault(slot, {})[name] = _number(value, source, key)
        comps = {}
        for slot, kw in changes.items():
            try:
                comps[slot] = dataclasses.replace(getattr(self.model, slot), **kw)
            except ValidationError as err:
                raise from_validation_error(err, source, f"{slot}.") from None
        model = dataclasses.replace(self.model, **comps)
        check_start(model, source)
        return dataclasses.replace(self, model=model)

    def to_toml(self, header: str = "") -> str:
        """The phenotype as a TOML document (readable by :func:`load_phenotype`), with
        ``header`` as comment lines above it."""
        import tomli_w

        doc: dict[str, Any] = {"name": self.name, "rationale": self.rationale}
        for slot in REGISTRIES:
            comp = getattr(self.model, slot)
            doc[slot] = {"type": component_kind(slot, comp)} | {
                f.name: float(getattr(comp, f.name)) for f in dataclasses.fields(comp)
            }
        comments = "".join(f"# {ln}\n" for ln in header.splitlines())
        return comments + tomli_w.dumps(doc)


def _number(value: Any, source, key) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise InputError(source, key, value, "expected a number")
    return float(value)


def _locate(model: DecisionModel, key: str, source) -> tuple[str, str]:
    """(slot, field) of an override key ``field`` or ``slot.field``."""
    if "." in key:
        slot, name = key.split(".", 1)
        if slot not in REGISTRIES:
            raise InputError(source, key, key, f"expected a slot in {sorted(REGISTRIES)}")
        names = [f.name for f in dataclasses.fields(getattr(model, slot))]
        if name not in names:
            raise InputError(source, key, name, f"expected a field of {slot}: {names}")
        return slot, name
    hits = [
        slot
        for slot in REGISTRIES
        if key in {f.name for f in dataclasses.fields(getattr(model, slot))}
    ]
    if len(hits) != 1:
        known = sorted(Phenotype("x", "", model).parameters())
        why = "ambiguous: use slot.field" if hits else "unknown field"
        raise InputError(source, key, key, f"{why}; expected one of {known}")
    return hits[0], key


def phenotype_from_dict(data: dict[str, Any], source: str | Path | None = None) -> Phenotype:
    """Validate a parsed phenotype document into a Phenotype (InputError on any problem)."""
    allowed = {"name", "rationale", *REGISTRIES}
    for key in data:
        if key not in allowed:  # named, its value not shown (it may be anything, a secret)
            accepted = f"not a field; expected one of {sorted(allowed)}"
            raise InputError(source, key, HIDDEN, accepted)
    name = data.get("name")
    if not isinstance(name, str) or not name:
        raise InputError(source, "name", name, "expected a non-empty string")
    rationale = data.get("rationale", "")
    if not isinstance(rationale, str):
        raise InputError(source, "rationale", rationale, "expected a string")
    defaults = DecisionModel()
    comps = {}
    for slot, registry in REGISTRIES.items():
        table = data.get(slot)
        if table is None:
            comps[slot] = getattr(defaults, slot)
            continue
        if not isinstance(table, dict):
            raise InputError(source, slot, table, "expected a table")
        kind = table.get("type")
        if kind not in registry:
            raise InputError(source, f"{slot}.type", kind, f"expected one of {sorted(registry)}")
        cls = registry[kind]
        names = {f.name for f in dataclasses.fields(cls)}
        kw = {}
        for key, value in table.items():
            if key == "type":
                continue
            if key not in names:
                accepted = f"not a field of {slot}; expected one of {sorted(names)}"
                raise InputError(source, f"{slot}.{key}", HIDDEN, accepted)
            kw[key] = _number(value, source, f"{slot}.{key}")
        try:
            comps[slot] = cls(**kw)
        except ValidationError as err:
            raise from_validation_error(err, source, f"{slot}.") from None
    model = DecisionModel(**comps)
    check_start(model, source)
    return Phenotype(name=name, rationale=rationale, model=model)


def check_start(model: DecisionModel, source: str | Path | None) -> None:
    """An :class:`InputError` unless the start point lies strictly between the bounds at
    their widest (the bound at t = 0 and no road user near): a start on or beyond a bound
    would decide before any evidence."""
    import numpy as np

    b = float(model.bound.height(0.0, math.inf))
    low, high = model.start.relative_range(np.asarray([b]))
    lo, hi = float(np.min(low)), float(np.max(high))
    if not (-1.0 < lo and hi < 1.0):
        shown = {f.name: getattr(model.start, f.name) for f in dataclasses.fields(model.start)}
        accepted = f"a start point strictly between the bounds +-{b:g} (x(0)/b in {lo:g}..{hi:g})"
        raise InputError(source, "start", shown, accepted)


def load_phenotype(path: str | Path) -> Phenotype:
    """Read a phenotype TOML file."""
    path = Path(path)
    data = read_toml(path, "phenotype file")  # regular file, UTF-8, TOML: else one line
    return phenotype_from_dict(data, path)


def list_phenotypes() -> list[str]:
    """Names of the built-in phenotypes."""
    folder = resources.files("drivermodel.cognition") / _PACKAGE_DIR
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".toml"))


@functools.cache
def _builtin(name: str) -> Phenotype:
    res = resources.files("drivermodel.cognition") / _PACKAGE_DIR / f"{name}.toml"
    data = tomllib.loads(res.read_text(encoding="utf-8"))
    return phenotype_from_dict(data, f"<builtin phenotype {name}>")


def get_phenotype(name_or_path_or_obj: str | Path | Phenotype, **overrides: Any) -> Phenotype:
    """A built-in phenotype by name, a phenotype file by path, or a Phenotype; then overrides."""
    obj = name_or_path_or_obj
    source = None
    if isinstance(obj, Phenotype):
        ph = obj
    elif isinstance(obj, DecisionModel):
        ph = Phenotype(name="custom", rationale="", model=obj)
    elif isinstance(obj, str) and obj in list_phenotypes():
        ph = _builtin(obj)
        source = f"<phenotype {obj}>"
    elif isinstance(obj, str | Path) and (Path(obj).suffix == ".toml" or Path(obj).exists()):
        ph = load_phenotype(obj)
        source = obj
    else:
        raise InputError(
            None, "phenotype", obj, f"expected a name in {list_phenotypes()} or a .toml path"
        )
    return ph.with_overrides(source=source, **overrides)


def resolve_model(obj: object) -> DecisionModel:
    """A DecisionModel from a model, a Phenotype, a name or a path."""
    if isinstance(obj, DecisionModel):
        return obj
    return get_phenotype(obj).to_model()  # type: ignore[arg-type]
