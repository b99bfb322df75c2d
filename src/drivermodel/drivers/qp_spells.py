"""Spells of the arm's activation QP falling back: how long it stayed infeasible, for the trace.

The coupled driver solves its activation QP once per arm control period; a solve that is
infeasible (muscles saturated, ``Body.qp_fallback``) gives the least-squares fallback. A run
has lost control when that lasts without a break for longer than 0.1 s
(:mod:`drivermodel.metrics.control`), which a trace sampled every traffic step (50 ms) cannot
see from the flag of its samples alone. :class:`FallbackSpells` counts the consecutive
fallback solves at the QP's own rate and hands each trace sample the longest spell since the
previous sample (``qp_fallback_spell`` [s]) and when that spell began
(``qp_fallback_spell_start`` [s], nan: none).
"""

from __future__ import annotations

import math

#: the trace columns, in order
COLUMNS = ("qp_fallback_spell", "qp_fallback_spell_start")


class FallbackSpells:
    """Consecutive QP fallback solves, one arm control period ``period`` [s] each."""

    def __init__(self, period: float) -> None:
        self.period = period  # [s] the arm's control period: one solve's activations hold this
        self._n = 0  # consecutive fallback solves of the current spell
        self._start = math.nan  # [s] the current spell's first solve
        self._peak_n = 0  # the longest spell since the last sample, in solves
        self._peak_start = math.nan

    def solved(self, t: float, fallback: bool) -> None:
        """One QP solve at time ``t`` [s]; ``fallback``: it was infeasible."""
        if not fallback:
            self._n = 0
            return
        if self._n == 0:
            self._start = t
        self._n += 1
        if self._n > self._peak_n:
            self._peak_n, self._peak_start = self._n, self._start

    def sample(self) -> tuple[float, float]:
        """(longest spell [s], its start [s]) since the previous sample; the spell still
        running carries over into the next sample's."""
        out = (self._peak_n * self.period, self._peak_start if self._peak_n else math.nan)
        self._peak_n = self._n
        self._peak_start = self._start if self._n else math.nan
        return out
