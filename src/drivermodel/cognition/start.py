"""Start-point components: x(0), given the initial bound b(0).

Contract: ``sample(rng, b) -> float`` (one trial), ``sample_array(rng, b)`` (b an array of
initial bounds, one per trial) and ``relative_range(b)``: the (low, high) range of the relative
start y = x(0) / b(0), uniform between them (a point mass when equal), for the grid solver.
"""

from __future__ import annotations

from typing import Annotated

import numpy as np
from numpy.typing import NDArray
from pydantic import Field, ValidationInfo, field_validator
from pydantic.dataclasses import dataclass

from drivermodel.cognition.registry import Component, Finite


@dataclass(frozen=True)
class StartFixed(Component, slot="start", kind="fixed"):
    """x(0) = x0 (absolute, must lie between the bounds)."""

    x0: Finite = 0.0  # [-]

    def sample(self, rng: np.random.Generator, b: float) -> float:
        return self.x0

    def sample_array(self, rng: np.random.Generator, b: NDArray) -> NDArray:
        return np.full(np.shape(b), self.x0)

    def relative_range(self, b: NDArray) -> tuple[NDArray, NDArray]:
        """(low, high) of x(0)/b(0); equal for a point mass."""
        y = self.x0 / np.asarray(b, dtype=float)
        return y, y


@dataclass(frozen=True)
class StartBiased(Component, slot="start", kind="biased"):
    """x(0) = bias * b(0): a start point a fixed fraction of the way to the go bound."""

    fittable = {"bias": (-0.9, 0.9)}  # [-]

    bias: Annotated[float, Field(gt=-1, lt=1)] = 0.0  # [-] in (-1, 1); > 0 toward "go"

    def sample(self, rng: np.random.Generator, b: float) -> float:
        return self.bias * b

    def sample_array(self, rng: np.random.Generator, b: NDArray) -> NDArray:
        return self.bias * np.asarray(b, dtype=float)

    def relative_range(self, b: NDArray) -> tuple[NDArray, NDArray]:
        y = np.full(np.shape(b), self.bias)
        return y, y


@dataclass(frozen=True)
class StartVariable(Component, slot="start", kind="variable"):
    """x(0) ~ Uniform(b(0) (bias - width/2), b(0) (bias + width/2)) (Ratcliff's s_z)."""

    bias: Finite = 0.0  # [-] centre, as a fraction of b(0)
    width: Annotated[float, Field(ge=0, lt=2)] = 0.2  # [-] full width, as a fraction of b(0)

    @field_validator("width")
    @classmethod
    def _within_bounds(cls, width: float, info: ValidationInfo) -> float:
        bias = info.data.get("bias")  # absent if bias itself was rejected
        if bias is not None and not abs(bias) + width / 2 < 1:
            raise ValueError(f"a width with |bias| + width/2 < 1 (bias = {bias})")
        return width

    def sample(self, rng: np.random.Generator, b: float) -> float:
        return b * (self.bias + self.width * (rng.random() - 0.5))

    def sample_array(self, rng: np.random.Generator, b: NDArray) -> NDArray:
        b = np.asarray(b, dtype=float)
        return b * (self.bias + self.width * (rng.random(b.shape) - 0.5))

    def relative_range(self, b: NDArray) -> tuple[NDArray, NDArray]:
        lo = np.full(np.shape(b), self.bias - self.width / 2)
        return lo, lo + self.width
