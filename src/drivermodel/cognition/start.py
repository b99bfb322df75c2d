"""Start-point components: x(0), given the initial bound b(0).

Contract: ``sample(rng, b) -> float`` (one trial), ``sample_array(rng, b)`` (b an array of
initial bounds, one per trial) and ``relative_range(b)``: the (low, high) range of the relative
start y = x(0) / b(0), uniform between them (a point mass when equal), for the grid solver.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from drivermodel.cognition._validate import check
from drivermodel.cognition.registry import Component


@dataclass(frozen=True)
class StartFixed(Component, slot="start", kind="fixed"):
    """x(0) = x0 (absolute, must lie between the bounds)."""

    x0: float = 0.0  # [-]

    def __post_init__(self) -> None:
        check(self, "x0", math.isfinite(self.x0), "expected a finite number")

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

    bias: float = 0.0  # [-] in (-1, 1); > 0 toward "go"

    def __post_init__(self) -> None:
        check(self, "bias", -1 < self.bias < 1, "expected a number in (-1, 1)")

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

    bias: float = 0.0  # [-] centre, as a fraction of b(0)
    width: float = 0.2  # [-] full width, as a fraction of b(0)

    def __post_init__(self) -> None:
        check(self, "width", 0 <= self.width < 2, "expected a number in [0, 2)")
        check(self, "bias", abs(self.bias) + self.width / 2 < 1, "expected |bias| + width/2 < 1")

    def sample(self, rng: np.random.Generator, b: float) -> float:
        return b * (self.bias + self.width * (rng.random() - 0.5))

    def sample_array(self, rng: np.random.Generator, b: NDArray) -> NDArray:
        b = np.asarray(b, dtype=float)
        return b * (self.bias + self.width * (rng.random(b.shape) - 0.5))

    def relative_range(self, b: NDArray) -> tuple[NDArray, NDArray]:
        lo = np.full(np.shape(b), self.bias - self.width / 2)
        return lo, lo + self.width
