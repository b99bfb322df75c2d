"""Noise components: the diffusion coefficient c in dx = A dt + c dW.

Contract: ``sigma(t, ev) -> float`` (one step) and ``sigma_array(t)``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray
from pydantic.dataclasses import dataclass

from drivermodel.cognition.evidence import GapEvidence
from drivermodel.cognition.registry import Component, Positive


@dataclass(frozen=True)
class NoiseConstant(Component, slot="noise", kind="constant"):
    """c(t) = c. Not fittable by default: c sets the scale of the decision variable (fixed at 1
    in the published fit); declare it in ``fittable`` of a subclass to fit it."""

    c: Positive = 1.0  # [1/sqrt(s)]

    def sigma(self, t: float, ev: GapEvidence) -> float:
        return self.c

    def sigma_array(self, t: ArrayLike) -> NDArray:
        return np.broadcast_to(np.float64(self.c), np.shape(t))
