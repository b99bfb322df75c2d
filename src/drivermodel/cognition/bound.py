"""Bound components: the half-separation b(t) > 0; the bounds are +b ("go") and -b ("wait").

Contract: ``height(t, tta) -> float`` (one step, plain floats) and ``height_array(t, tta)``
(broadcast arrays, conditions x time). ``t`` [s] is time since the gap appeared.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray
from pydantic import ValidationInfo, field_validator
from pydantic.dataclasses import dataclass

from drivermodel.cognition.registry import Component, Finite, NonNegative, Positive


@dataclass(frozen=True)
class BoundFixed(Component, slot="bound", kind="fixed"):
    """b(t) = b."""

    fittable = {"b": (0.1, 3.0)}  # [-]

    b: Positive = 1.0  # [-]

    def height(self, t: float, tta: float) -> float:
        return self.b

    def height_array(self, t: ArrayLike, tta: ArrayLike) -> NDArray:
        return np.broadcast_to(np.float64(self.b), np.broadcast(t, tta).shape)


@dataclass(frozen=True)
class BoundCollapsingTTA(Component, slot="bound", kind="collapsing_tta"):
    """b(t) = b0 / (1 + exp(-k (TTA(t) - tta_crit))): Zgonnikov, Abbink & Markkula (2022).

    With k = 0 this is the fixed bound b0/2.
    """

    fittable = {"b0": (0.3, 3.0), "k": (0.0, 2.0), "tta_crit": (2.0, 8.0)}  # [-, 1/s, s]

    b0: Positive = 0.90  # [-] bound at large TTA
    k: NonNegative = 0.29  # [1/s] steepness of the collapse
    tta_crit: Finite = 4.15  # [s] TTA at which the bound is b0/2

    def height(self, t: float, tta: float) -> float:
        if self.k == 0.0:  # also for tta = inf (0 * inf)
            return 0.5 * self.b0
        e = -self.k * (tta - self.tta_crit)
        if e > 700.0:  # the bound has collapsed to 0 (to double precision)
            return self.b0 * math.exp(-e)
        return self.b0 / (1.0 + math.exp(e))

    def height_array(self, t: ArrayLike, tta: ArrayLike) -> NDArray:
        tta = np.asarray(tta, dtype=float)
        e = np.zeros(tta.shape) if self.k == 0.0 else -self.k * (tta - self.tta_crit)
        b = self.b0 / (1.0 + np.exp(np.minimum(e, 700.0)))  # capped: no overflow, b ~ 0 there
        return np.broadcast_to(b, np.broadcast(t, tta).shape)


@dataclass(frozen=True)
class BoundCollapsingLinear(Component, slot="bound", kind="collapsing_linear"):
    """b(t) = max(b0 - rate t, b_min)."""

    fittable = {"b0": (0.3, 3.0), "rate": (0.0, 2.0)}  # [-, 1/s]

    b0: Positive = 1.0  # [-] bound at t = 0
    rate: NonNegative = 0.2  # [1/s] collapse rate
    b_min: Positive = 0.05  # [-] floor, in (0, b0]

    @field_validator("b_min")
    @classmethod
    def _floor_below_start(cls, b_min: float, info: ValidationInfo) -> float:
        b0 = info.data.get("b0")  # absent if b0 itself was rejected
        if b0 is not None and b_min > b0:
            raise ValueError(f"a number in (0, b0 = {b0}]")
        return b_min

    def height(self, t: float, tta: float) -> float:
        b = self.b0 - self.rate * t
        return self.b_min if b < self.b_min else b

    def height_array(self, t: ArrayLike, tta: ArrayLike) -> NDArray:
        b = np.maximum(self.b0 - self.rate * np.asarray(t, dtype=float), self.b_min)
        return np.broadcast_to(b, np.broadcast(t, tta).shape)
