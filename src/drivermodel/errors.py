"""Errors that reach a user as one line: bad input files, failed runs."""

from __future__ import annotations

from pathlib import Path
from typing import Any

#: an :class:`InputError` value not to be shown (an unknown field's: it may hold a secret)
HIDDEN: Any = type("Hidden", (), {"__repr__": lambda self: "<hidden>"})()


class InputError(Exception):
    """A bad input file (scenario, batch, phenotype, data).

    Its message is one line naming the file, the field, the offending value and what is
    accepted, e.g. ``scenarios/x.toml: rates.body_step = -0.001: expected a number > 0``.
    The CLI prints it and exits with code 2, without a traceback.
    """

    def __init__(self, file: str | Path | None, field: str, value: Any, accepted: str) -> None:
        self.file = str(file) if file is not None else "<input>"
        self.field = field
        self.value = value
        self.accepted = accepted
        super().__init__(self.one_line())

    def one_line(self) -> str:
        """``file: field = value: accepted`` (``file: accepted`` for the file as a whole)."""
        if not self.field:
            line = f"{self.file}: {self.accepted}"
        elif self.value is HIDDEN:
            line = f"{self.file}: {self.field}: {self.accepted}"
        else:
            value = repr(self.value)
            if len(value) > 80:
                value = value[:77] + "..."
            line = f"{self.file}: {self.field} = {value}: {self.accepted}"
        return " ".join(line.split())  # one line whatever the parts hold


def strict_validate(model: Any, data: dict[str, Any]) -> Any:
    """``model`` validated from ``data`` strictly: as JSON in pydantic's strict mode, so a
    string is never read as a number (``"inf"``, ``"7.1"``) nor a boolean as a number or a
    seed (``true``), while arrays still become tuples and strings paths. ``data`` has passed
    ``scenario_input.check_numbers`` (finite numbers, no dates: it is JSON)."""
    import json

    return model.model_validate_json(json.dumps(data, default=str), strict=True)


def did_you_mean(name: str, accepted: Any) -> str:
    """``" (did you mean 'x'?)"`` for the accepted names closest to ``name``, else ``""``."""
    import difflib

    close = difflib.get_close_matches(str(name), [str(a) for a in accepted], n=3, cutoff=0.6)
    if not close:
        return ""
    return " (did you mean " + " or ".join(repr(c) for c in close) + "?)"


def unknown_field(name: str, accepted: Any, where: str = "") -> str:
    """What to say about an unknown field: the closest accepted names, then all of them."""
    names = sorted(str(a) for a in accepted)
    head = f"not a field of {where}" if where else "not a known field"
    return f"{head}{did_you_mean(name, names)}; accepted: {', '.join(names)}"


def _dotted(loc: tuple[Any, ...]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


def _accepted(err: dict[str, Any]) -> str:
    """What is accepted, in words, for one pydantic error."""
    kind, ctx = err["type"], err.get("ctx") or {}
    if kind == "missing":
        return "this field is required"
    if kind == "greater_than_equal":
        return f"a number >= {ctx['ge']}"
    if kind == "greater_than":
        return f"a number > {ctx['gt']}"
    if kind == "less_than_equal":
        return f"a number <= {ctx['le']}"
    if kind == "less_than":
        return f"a number < {ctx['lt']}"
    if kind in ("float_parsing", "float_type", "finite_number"):
        return "a finite number"
    if kind in ("int_parsing", "int_type", "int_from_float"):
        return "a whole number"
    if kind in ("bool_parsing", "bool_type"):
        return "true or false"
    if kind == "string_type":
        return "a string"
    if kind == "literal_error":
        return f"one of {ctx.get('expected')}"
    if kind in ("dict_type", "model_type", "model_attributes_type"):
        return "a table"
    if kind in ("list_type", "tuple_type"):
        return "an array"
    return str(err["msg"]).replace("Value error, ", "")


def from_validation_error(
    err: Any, file: str | Path | None, prefix: str = "", fields: Any = None
) -> InputError:
    """The one-line :class:`InputError` for the first problem in a pydantic ``ValidationError``.

    ``prefix`` is prepended to the field path; ``fields`` (names) are listed for unknown fields.
    """
    first = err.errors(include_url=False)[0]
    loc = tuple(p for p in first["loc"] if not str(p).startswith("function-"))
    if not loc and first["type"] == "value_error" and fields is not None:
        # a model-level check ("preset 'x': expected ..."): name the field its message starts
        # with, and show that field's value rather than the whole table
        words = str(first["msg"]).replace("Value error, ", "").split()
        head = words[0].strip(":") if words else ""
        if head in fields:
            loc = (head,)
            raw = first.get("input")
            if isinstance(raw, dict):
                first = {**first, "input": raw.get(head)}
    field = (prefix + _dotted(loc)).rstrip(".")
    if first["type"] == "missing":
        return InputError(file, field, "<missing>", _accepted(first))
    if first["type"] == "extra_forbidden":
        if fields is not None:
            accepted = unknown_field(str(loc[-1]), fields)
        else:
            where = prefix + _dotted(loc[:-1]) or "the top level"
            known = _known_fields(err, loc)
            if known:
                accepted = unknown_field(str(loc[-1]), known, where)
            else:
                accepted = f"not a field of {where}"
        return InputError(file, field, first.get("input"), accepted)
    accepted = _accepted(first)
    if first["type"] in _BOUND_ERRORS:
        accepted = _range(err, loc) or accepted
    return InputError(file, field, first.get("input"), accepted)


_BOUND_ERRORS = ("greater_than_equal", "greater_than", "less_than_equal", "less_than")


def _range(err: Any, loc: tuple[Any, ...]) -> str | None:
    """A field's whole accepted interval (``a number in [0, 1]``) when it is bounded on both
    sides, where pydantic's error names only the bound the value broke; else None."""
    info = _fields_of(_model_at(err, loc[:-1])).get(loc[-1]) if loc else None
    if info is None:
        return None
    lo = hi = None
    for m in info.metadata:
        for name, side in (("ge", "["), ("gt", "(")):
            if getattr(m, name, None) is not None:
                lo = (side, getattr(m, name))
        for name, side in (("le", "]"), ("lt", ")")):
            if getattr(m, name, None) is not None:
                hi = (side, getattr(m, name))
    if lo is None or hi is None:
        return None
    return f"a number in {lo[0]}{lo[1]}, {hi[1]}{hi[0]}"


#: pydantic model classes, registered by the modules that validate with them, to list the
#: accepted fields of a table with an unknown field (see :func:`register_models`)
_MODELS: list[Any] = []


def register_models(root: Any) -> None:
    """Let unknown-field messages of ``root`` (a pydantic model) list the accepted fields."""
    _MODELS.append(root)


def _known_fields(err: Any, loc: tuple[Any, ...]) -> list[str] | None:
    """The fields of the table at ``loc[:-1]`` of the model ``err`` was raised for."""
    return list(_fields_of(_model_at(err, loc[:-1]))) or None


def _fields_of(model: Any) -> dict[str, Any]:
    """The field infos of a pydantic model or pydantic dataclass ({} for None)."""
    return getattr(model, "model_fields", None) or getattr(model, "__pydantic_fields__", {})


def _model_at(err: Any, path: tuple[Any, ...]) -> Any:
    """The pydantic model (or dataclass) of the table at ``path`` of the registered model
    ``err`` was raised for, or None."""
    import typing

    model = next((m for m in _MODELS if getattr(m, "__name__", "") == err.title), None)
    skip = False
    for part in path:
        if model is None:
            return None
        if isinstance(part, int):
            continue
        if skip:  # the key of a dict[str, Model] table, e.g. the "car" of demand.vtypes.car
            skip = False
            continue
        info = _fields_of(model).get(part)
        if info is None:
            return None
        ann = info.annotation
        model = _model_of(ann)
        skip = typing.get_origin(ann) is dict
    return model


def _model_of(annotation: Any) -> Any:
    """The pydantic model inside an annotation (``X``, ``X | None``, ``tuple[X, ...]``,
    ``dict[str, X]``), or None."""
    import typing

    if hasattr(annotation, "model_fields") or hasattr(annotation, "__pydantic_fields__"):
        return annotation
    for arg in typing.get_args(annotation):
        m = _model_of(arg)
        if m is not None:
            return m
    return None
