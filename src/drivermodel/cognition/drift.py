"""Drift components: the rate A(t) [1/s] at which evidence for "go" accumulates.

Contract: ``rate(t, ev) -> float`` for one step, and ``rate_array(t, tta, distance,
right_of_way=False) -> ndarray`` for the grid solver and batched simulator (arrays broadcast;
conditions x time). Both evaluate one formula (``rate`` is ``rate_array`` at one point, or the
same operations on floats, held equal by the tests), so the stepper, the grid solver and the
fits see the same drift. Attention gating is a two-state
Markov chain (attending <-> lapsed) whose switching rates a component exposes through
``lapse_rates()``, and the factor on the noise during a lapse through ``lapse_noise_factor()``;
the stepper and the solvers apply them, so the rate methods return the attending value.
The external additive input (body -> cognition coupling) is an argument of the stepper.
"""

from __future__ import annotations

import math
from typing import Annotated

import numpy as np
from numpy.typing import ArrayLike, NDArray
from pydantic import Field
from pydantic.dataclasses import dataclass

from drivermodel.cognition.evidence import GapEvidence
from drivermodel.cognition.registry import Component, Finite, NonNegative, Positive, UnitInterval


class _AlwaysAttending:
    """The attention chain of a drift without lapses: never lapsed (see the module doc)."""

    def lapse_rates(self) -> tuple[float, float]:
        return 0.0, math.inf

    def lapse_noise_factor(self) -> float:
        return 1.0

    def lapse_at_start(self) -> float:
        return 0.0


@dataclass(frozen=True)
class DriftConstant(_AlwaysAttending, Component, slot="drift", kind="constant"):
    """A(t) = drift, whatever the gap."""

    fittable = {"drift": (-20.0, 20.0)}  # [1/s]

    drift: Finite = 0.0  # [1/s]

    def rate(self, t: float, ev: GapEvidence) -> float:
        return float(self.rate_array(t, ev.tta, ev.distance, ev.right_of_way))

    def rate_array(
        self, t: ArrayLike, tta: ArrayLike, distance: ArrayLike, right_of_way: ArrayLike = False
    ) -> NDArray:
        shape = np.broadcast(t, tta, distance, right_of_way).shape
        return np.broadcast_to(np.float64(self.drift), shape)


@dataclass(frozen=True)
class DriftGap(_AlwaysAttending, Component, slot="drift", kind="gap"):
    """A(t) = alpha (TTA(t) + beta d(t) - theta): Zgonnikov, Abbink & Markkula (2022).

    The generalised gap TTA + beta d saturates at ``gap_cap`` (so "no road user", inf, gives a
    finite drift); at an all-way stop with the right of way, ``row_gap`` seconds are added.
    """

    fittable = {"alpha": (0.1, 5.0), "beta": (0.0, 1.0), "theta": (4.0, 20.0)}  # [1/s^2, s/m, s]

    alpha: Finite = 1.14  # [1/s^2] evidence gain per second of gap
    beta: Finite = 0.042  # [s/m] weight of distance relative to TTA
    theta: Finite = 9.89  # [s] generalised gap at which the evidence is neutral
    #: [s] saturation of TTA + beta d (inf: no conflicting road user), > 0
    gap_cap: Annotated[float, Field(gt=0)] = 20.0
    row_gap: Finite = 2.0  # [s] extra gap credited when the ego has the right of way

    def rate(self, t: float, ev: GapEvidence) -> float:
        # rate_array's formula and float64 operations on one point, without numpy's per-call
        # cost (~15 us, half the coupled driver's decision step); the tests hold them equal
        g = min(ev.tta + self.beta * ev.distance, self.gap_cap)
        return self.alpha * (g + self.row_gap * float(ev.right_of_way) - self.theta)

    def rate_array(
        self, t: ArrayLike, tta: ArrayLike, distance: ArrayLike, right_of_way: ArrayLike = False
    ) -> NDArray:
        """alpha (min(TTA + beta d, gap_cap) + row_gap [right of way] - theta), broadcast."""
        g = np.minimum(np.asarray(tta) + self.beta * np.asarray(distance), self.gap_cap)
        g = g + self.row_gap * np.asarray(right_of_way, dtype=float)
        shape = np.broadcast(t, tta, distance, right_of_way).shape
        return np.broadcast_to(self.alpha * (g - self.theta), shape)


@dataclass(frozen=True)
class DriftAttentionGated(DriftGap, kind="attention_gated"):
    """Gap evidence sampled only while the driver looks at the road.

    Attention lapses start at rate ``lapse_rate`` and last an exponentially distributed time of
    mean ``lapse_duration``. During a lapse the drift is 0 and the noise is multiplied by
    ``lapse_noise`` (the external input, the body's, is not gated):

    - 1 (the default): the noise goes on, as in the gaze-weighted drift of the attentional DDM
      (Krajbich, Armel & Rangel 2010, Nature Neuroscience 13). With the drift gone the decision
      variable random-walks, so lapses make decisions more random and barely slower: they do not
      stall a decision.
    - 0: nothing about the gap is sampled while looking away, so its evidence and that
      evidence's noise both stop: the decision variable holds until the gaze returns, and
      decisions stall by the time spent in lapses. The bounds still follow the gap (a
      collapsing bound can meet the held variable: a decision forced by time pressure).

    A decision starts in a lapse with probability ``start_lapsed`` (default 0: attending).
    Exponential durations make (x, attending) a Markov process, which the grid solver integrates
    exactly in the two states.
    """

    fittable = DriftGap.fittable | {"lapse_rate": (0.0, 5.0), "lapse_duration": (0.05, 10.0)}

    lapse_rate: NonNegative = 0.5  # [1/s] rate at which lapses start while attending
    lapse_duration: Positive = 0.8  # [s] mean duration of a lapse
    #: [-] factor on the noise during a lapse (0: the sampling pauses)
    lapse_noise: UnitInterval = 1.0
    start_lapsed: UnitInterval = 0.0  # [-] probability that a decision starts in a lapse

    def lapse_rates(self) -> tuple[float, float]:
        """(rate attending -> lapsed [1/s], rate lapsed -> attending [1/s])."""
        return self.lapse_rate, 1.0 / self.lapse_duration

    def lapse_noise_factor(self) -> float:
        """[-] the factor on the noise during a lapse (``lapse_noise``)."""
        return self.lapse_noise

    def lapse_at_start(self) -> float:
        """[-] probability that a decision starts in a lapse (``start_lapsed``; the chain's
        stationary value, rate x duration / (1 + rate x duration), if the driver was already
        busy with something else when the decision began)."""
        return self.start_lapsed if self.lapse_rate > 0 else 0.0
