"""The single-trial stepper used inside the co-simulation loop.

Euler-Maruyama on dx = (A + external) dt + c dW with a Brownian-bridge boundary-crossing test:
given both ends of a step inside the bounds, the path crossed a bound that moves linearly from
u0 to u1 with probability exp(-2 (u0 - x0)(u1 - x1) / (c^2 dt)) (exact for a Brownian bridge and
a linear boundary; e.g. Gobet 2000, Asmussen, Glynn & Pitman 1995). Without it, crossings between
steps are missed and decision times are biased upward (by 2-4 % at dt = 1 ms).

TTA is assumed to fall at 1 s/s within a step (constant approach speed) to place the bound at
the end of the step. A crossing commits the decision; the response ("go" latches, or "wait")
follows after the non-decision time. After a go the decision variable keeps evolving without
absorption (the coupling reads it); a committed go survives a change of gap. After a wait, the
accumulator restarts from the start point when the gap changes (a new ``gap_id``; with
``gap_id`` None throughout, every step judges the same gap, so a wait is final).

Per-step cost is a few microseconds: plain floats and ``math``; random numbers are drawn from
the generator in blocks.
"""

from __future__ import annotations

import math

import numpy as np

from drivermodel.cognition.evidence import GapEvidence
from drivermodel.cognition.model import DecisionModel

_BLOCK = 4096  # random numbers drawn per refill
_UNSET = object()


class DecisionProcess:
    """One driver's decision process, stepped by the loop.

    Readable after each step: ``x`` (decision variable), ``drift`` [1/s], ``upper``/``lower``
    (bounds), ``decision`` (None, "go" or "wait"), ``go`` (latched), ``t_go`` [s] (response
    time of the go, absolute), ``t_commit`` [s] (bound crossing), ``committed``, ``attending``,
    ``n_rejected`` (gaps rejected), ``n_gaps`` (gaps judged).
    """

    def __init__(self, model: DecisionModel, rng: np.random.Generator, bridge: bool = True) -> None:
        self.model = model
        self._rng = rng
        self._bridge = bridge
        self._rate = model.drift.rate
        self._height = model.bound.height
        self._sigma = model.noise.sigma
        lapse_on, lapse_off = model.drift.lapse_rates()
        self._gated = lapse_on > 0.0
        self._lapse_on = lapse_on  # [1/s]
        self._lapse_off = lapse_off  # [1/s]
        self._lapse_noise = model.drift.lapse_noise_factor()  # [-] on the noise in a lapse
        self._start_lapsed = model.drift.lapse_at_start()  # [-] probability
        self._normals: list[float] = []
        self._uniforms: list[float] = []
        self._ni = self._ui = _BLOCK
        self.reset()

    # random numbers, drawn in blocks (same seed -> same stream)
    def _normal(self) -> float:
        if self._ni >= _BLOCK:
            self._normals = self._rng.standard_normal(_BLOCK).tolist()
            self._ni = 0
        self._ni += 1
        return self._normals[self._ni - 1]

    def _uniform(self) -> float:
        if self._ui >= _BLOCK:
            self._uniforms = self._rng.random(_BLOCK).tolist()
            self._ui = 0
        self._ui += 1
        return self._uniforms[self._ui - 1]

    def reset(self, t: float = 0.0) -> None:
        """Forget everything; the next step starts a new gap at time t [s]."""
        self.t = t
        self.x = 0.0
        self.drift = 0.0
        self.upper = math.inf
        self.lower = -math.inf
        self.decision: str | None = None
        self.committed: str | None = None
        self.go = False
        self.t_go: float | None = None
        self.t_commit: float | None = None
        self.t_response: float | None = None
        # drawn only for a model that can start in a lapse (other models' streams unchanged)
        self.attending = not (self._start_lapsed > 0.0 and self._uniform() < self._start_lapsed)
        self.n_rejected = 0
        self.n_gaps = 0
        self._gap_id = _UNSET
        self._t_gap = t

    def _new_gap(self, t: float, ev: GapEvidence) -> None:
        self._gap_id = ev.gap_id
        self.n_gaps += 1
        if self.committed == "go":  # the go is decided (its response may still be pending)
            return
        self._t_gap = t
        b = self._height(0.0, ev.tta)
        self.x = self.model.start.sample(self._rng, b)
        self.decision = None
        self.committed = None
        self.t_commit = None
        self.t_response = None

    def step(self, t: float, dt: float, evidence: GapEvidence, external_drift: float = 0.0) -> None:
        """Advance from t to t + dt [s] with the evidence perceived at t."""
        ev = evidence
        if ev.gap_id != self._gap_id:
            self._new_gap(t, ev)
        tau = t - self._t_gap  # time since this gap appeared
        if self._gated:  # two-state attention chain, exponential sojourns
            if self.attending:
                if self._uniform() < -math.expm1(-self._lapse_on * dt):
                    self.attending = False
            elif self._uniform() < -math.expm1(-self._lapse_off * dt):
                self.attending = True
        a = (self._rate(tau, ev) if self.attending else 0.0) + external_drift
        c = self._sigma(tau, ev)
        if not self.attending:  # a lapse: no gap evidence, and its noise scaled
            c *= self._lapse_noise
        x0 = self.x
        x1 = x0 + a * dt + c * math.sqrt(dt) * self._normal()
        self.x = x1
        self.drift = a
        self.t = t + dt
        u1 = self._height(tau + dt, ev.tta - dt)
        if self.committed is None:
            u0 = self._height(tau, ev.tta)
            hit = 0
            t_hit = t + dt
            if x1 >= u1:
                hit = 1
                t_hit = t + dt * _fraction(u0 - x0, (x1 - x0) - (u1 - u0))
            elif x1 <= -u1:
                hit = -1
                t_hit = t + dt * _fraction(x0 + u0, (x0 - x1) - (u1 - u0))
            elif self._bridge and c > 0.0:
                k = -2.0 / (c * c * dt)
                p_up = math.exp(k * max(u0 - x0, 0.0) * (u1 - x1))
                p_lo = math.exp(k * max(x0 + u0, 0.0) * (x1 + u1))
                r = self._uniform()
                if r < p_up:
                    hit, t_hit = 1, t + 0.5 * dt
                elif r < p_up + p_lo:
                    hit, t_hit = -1, t + 0.5 * dt
            if hit:
                self.committed = "go" if hit > 0 else "wait"
                self.t_commit = t_hit
                self.t_response = t_hit + self.model.ndt.sample(self._rng)
        if self.committed is not None and self.decision is None and self.t >= self.t_response:
            self.decision = self.committed
            if self.decision == "go":
                self.go = True
                self.t_go = self.t_response
            else:
                self.n_rejected += 1
        self.upper = u1
        self.lower = -u1


def _fraction(num: float, den: float) -> float:
    """Linear-interpolation fraction of the step at which the path met the bound, in [0, 1]."""
    if den <= 0.0:
        return 0.0
    f = num / den
    return 0.0 if f < 0.0 else (1.0 if f > 1.0 else f)
