"""Non-decision-time components: the delay [s] between the bound crossing and the response.

Contract: ``sample(rng) -> float``, ``sample_array(rng, n)`` and ``kernel(dt, n)``: the
probability of a delay in each time bin [i dt - dt/2, i dt + dt/2), i = 0..n-1, for convolving a
decision-time density on a grid (mass at negative delays is put in bin 0).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from pydantic.dataclasses import dataclass
from scipy.special import ndtr

from drivermodel.cognition.registry import Component, PositiveSeconds, Seconds


@dataclass(frozen=True)
class NdtFixed(Component, slot="ndt", kind="fixed"):
    """A fixed delay."""

    fittable = {"t_nd": (0.05, 1.0)}  # [s]

    t_nd: Seconds = 0.3  # [s]

    def sample(self, rng: np.random.Generator) -> float:
        return self.t_nd

    def sample_array(self, rng: np.random.Generator, n: int) -> NDArray:
        return np.full(n, self.t_nd)

    def kernel(self, dt: float, n: int) -> NDArray:
        # split the point mass linearly between the two neighbouring bins (keeps the mean exact)
        k = np.zeros(n)
        i, f = divmod(self.t_nd / dt, 1.0)
        i = int(i)
        if i < n:
            k[i] = 1.0 - f
        if i + 1 < n:
            k[i + 1] = f
        return k


@dataclass(frozen=True)
class NdtGaussian(Component, slot="ndt", kind="gaussian"):
    """Delay ~ N(mu, sigma^2) (Zgonnikov, Abbink & Markkula 2022)."""

    fittable = {"mu": (0.05, 1.0), "sigma": (0.005, 0.3)}  # [s]

    mu: Seconds = 0.365  # [s] mean
    sigma: PositiveSeconds = 0.057  # [s] standard deviation, > 0

    def sample(self, rng: np.random.Generator) -> float:
        return self.mu + self.sigma * rng.standard_normal()

    def sample_array(self, rng: np.random.Generator, n: int) -> NDArray:
        return self.mu + self.sigma * rng.standard_normal(n)

    def kernel(self, dt: float, n: int) -> NDArray:
        edges = (np.arange(n + 1) - 0.5) * dt
        cdf = ndtr((edges - self.mu) / self.sigma)
        cdf[0] = 0.0  # negative delays count as none
        return np.diff(cdf)
