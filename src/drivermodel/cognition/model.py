"""The decision model: a drift-diffusion process composed of components (a la PyDDM).

dx = (A(t) + external) dt + c(t) dW between -b(t) ("wait") and +b(t) ("go") (eq 1), x(0) from
the start component; the response follows the crossing after a non-decision time. Each slot
has one small contract (the Protocols below) and variants named <Concept><Variant>, which
register themselves with their slot, name and fittable bounds (:mod:`registry`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from drivermodel.cognition.bound import BoundCollapsingTTA
from drivermodel.cognition.drift import DriftGap
from drivermodel.cognition.evidence import GapEvidence
from drivermodel.cognition.ndt import NdtGaussian
from drivermodel.cognition.noise import NoiseConstant
from drivermodel.cognition.registry import REGISTRIES, SLOTS, component_kind
from drivermodel.cognition.start import StartFixed

__all__ = ["REGISTRIES", "SLOTS", "DecisionModel", "component_kind"]


class Drift(Protocol):
    def rate(self, t: float, ev: GapEvidence) -> float: ...  # [1/s] while attending
    def rate_array(
        self, t: ArrayLike, tta: ArrayLike, distance: ArrayLike, right_of_way: ArrayLike = False
    ) -> NDArray: ...
    def lapse_rates(self) -> tuple[float, float]: ...  # [1/s] attending->lapsed, lapsed->attending
    def lapse_noise_factor(self) -> float: ...  # [-] on the noise during a lapse
    def lapse_at_start(self) -> float: ...  # [-] probability of starting in a lapse


class Bound(Protocol):
    def height(self, t: float, tta: float) -> float: ...  # [-] half-separation b(t) > 0
    def height_array(self, t: ArrayLike, tta: ArrayLike) -> NDArray: ...


class Start(Protocol):
    def sample(self, rng: np.random.Generator, b: float) -> float: ...
    def sample_array(self, rng: np.random.Generator, b: NDArray) -> NDArray: ...
    def relative_range(self, b: NDArray) -> tuple[NDArray, NDArray]: ...


class NonDecision(Protocol):
    def sample(self, rng: np.random.Generator) -> float: ...  # [s]
    def sample_array(self, rng: np.random.Generator, n: int) -> NDArray: ...
    def kernel(self, dt: float, n: int) -> NDArray: ...


class Noise(Protocol):
    def sigma(self, t: float, ev: GapEvidence) -> float: ...  # [1/sqrt(s)]
    def sigma_array(self, t: ArrayLike) -> NDArray: ...


@dataclass(frozen=True)
class DecisionModel:
    """A DDM from components; the defaults are the published group fit (Zgonnikov et al. 2022)."""

    drift: Drift = field(default_factory=DriftGap)
    bound: Bound = field(default_factory=BoundCollapsingTTA)
    start: Start = field(default_factory=StartFixed)
    ndt: NonDecision = field(default_factory=NdtGaussian)
    noise: Noise = field(default_factory=NoiseConstant)

    def __post_init__(self) -> None:
        for slot in REGISTRIES:
            component_kind(slot, getattr(self, slot))  # raises for an unregistered type

    def fittable(self) -> dict[str, tuple[str, float, float]]:
        """The parameters a fit may vary, as its components declare them (``fittable``):
        name -> ("slot.field", lower, upper). The name is the field's where no other slot of
        this model declares the same field, else "slot.field"."""
        found = [
            (slot, name, lo, hi)
            for slot in SLOTS
            for name, (lo, hi) in type(getattr(self, slot)).fittable.items()
        ]
        count: dict[str, int] = {}
        for _, name, _, _ in found:
            count[name] = count.get(name, 0) + 1
        return {
            (name if count[name] == 1 else f"{slot}.{name}"): (f"{slot}.{name}", lo, hi)
            for slot, name, lo, hi in found
        }
