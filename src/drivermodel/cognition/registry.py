"""Component registration, PyDDM's way: a component declares itself.

A component class names its slot and its registry name in its class statement and lists the
bounds of the fields a fit may vary::

    @dataclass(frozen=True)  # pydantic.dataclasses.dataclass
    class BoundCollapsingLinear(Component, slot="bound", kind="collapsing_linear"):
        fittable = {"b0": (0.3, 3.0), "rate": (0.0, 2.0)}
        b0: Positive = 1.0
        ...

Defining the class registers it (``REGISTRIES[slot][kind]``): phenotype files name it by
``type = "<kind>"``, and :meth:`DecisionModel.fittable` offers its declared fields to
``drivermodel fit`` without a hand-written table. A subclass inherits its parent's slot and
fittable bounds (extend them with ``fittable = Parent.fittable | {...}``); it is registered
only under a ``kind`` of its own.

A component is a pydantic dataclass: each field's accepted range is declared on its type
(``Finite``, ``Positive``, ``NonNegative``, ``UnitInterval`` or a ``Field`` of its own; NaN
never passes), a check across fields is a ``field_validator`` on the later field, and a bad
value raises pydantic's ``ValidationError``, which a phenotype file's reader turns into the
one-line input error (``errors.from_validation_error``) as for every other input.
"""

from __future__ import annotations

from typing import Annotated, Any, ClassVar

from pydantic import Field

from drivermodel.errors import register_models

#: the largest magnitude of a component's number, and the smallest of a positive one: the
#: published fits' values are within 0.005-20 (an alpha of 1e300 or a noise of 1e-300
#: overflows or stalls the closed forms and the grid solver)
MAX_VALUE = 1e6
MIN_POSITIVE = 1e-6
#: [s] the longest non-decision time (the published fit's is 0.365 s)
MAX_SECONDS = 10.0

#: the accepted ranges of component fields (pydantic constraints)
Finite = Annotated[float, Field(ge=-MAX_VALUE, le=MAX_VALUE, allow_inf_nan=False)]
Positive = Annotated[float, Field(ge=MIN_POSITIVE, le=MAX_VALUE, allow_inf_nan=False)]
NonNegative = Annotated[float, Field(ge=0, le=MAX_VALUE, allow_inf_nan=False)]
UnitInterval = Annotated[float, Field(ge=0, le=1)]
#: a non-decision time or its spread [s]
Seconds = Annotated[float, Field(ge=0, le=MAX_SECONDS, allow_inf_nan=False)]
PositiveSeconds = Annotated[float, Field(ge=1e-4, le=MAX_SECONDS, allow_inf_nan=False)]

#: the model's component slots, in phenotype-file order
SLOTS = ("drift", "bound", "start", "ndt", "noise")
#: slot -> registry name -> component class (filled by the component classes themselves)
REGISTRIES: dict[str, dict[str, type]] = {slot: {} for slot in SLOTS}


class Component:
    """Base of the decision model's components (see the module docstring)."""

    slot: ClassVar[str] = ""
    kind: ClassVar[str] = ""
    #: field -> (lower, upper) bound of a fit [the field's unit]
    fittable: ClassVar[dict[str, tuple[float, float]]] = {}

    def __init_subclass__(cls, slot: str | None = None, kind: str | None = None, **kw: Any):
        super().__init_subclass__(**kw)
        if slot is not None:
            if slot not in REGISTRIES:
                raise TypeError(f"{cls.__name__}: slot {slot!r} is not one of {SLOTS}")
            cls.slot = slot
        cls.kind = ""
        if kind is not None:
            if not cls.slot:
                raise TypeError(f"{cls.__name__}: a registered component needs a slot")
            known = REGISTRIES[cls.slot].get(kind)
            if known is not None and known.__qualname__ != cls.__qualname__:
                raise TypeError(f"{cls.slot} component {kind!r} is already {known.__name__}")
            cls.kind = kind
            REGISTRIES[cls.slot][kind] = cls
            register_models(cls)  # a bad value's message gives the field's whole range
        for name, (lo, hi) in cls.fittable.items():
            if not lo < hi:
                raise TypeError(f"{cls.__name__}.fittable[{name!r}]: need lower < upper")


def component_kind(slot: str, component: object) -> str:
    """The registry name of a component (e.g. ``"gap"`` for a DriftGap in slot drift)."""
    cls = type(component)
    kind = getattr(cls, "kind", "")
    if not kind or getattr(cls, "slot", "") != slot or REGISTRIES[slot].get(kind) is not cls:
        raise TypeError(f"{cls.__name__} is not a registered {slot} component")
    return kind
