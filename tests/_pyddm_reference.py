"""The published model of Zgonnikov, Abbink & Markkula (2022) written for pyddm: the
independent reference our solvers are checked (``tests/cognition``) and timed
(``benchmarks/cognition.py``) against. Test-only: not part of the package.

pyddm is a test/benchmark-only dependency (the ``test`` extra), so it is imported when
:func:`zgonnikov_components` is first called, never at import of this module.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import numpy as np


@lru_cache(maxsize=1)
def zgonnikov_components() -> tuple[Any, Any]:
    """pyddm ``(Drift, Bound)`` classes of the gap model, for conditions ``tta`` [s], ``d`` [m]:
    A(t) = alpha (TTA(t) + beta d(t) - theta) with the car approaching at constant speed
    d/TTA, and b(t) = b0 / (1 + exp(-k (TTA(t) - tta_crit))) (parameter ``tc``)."""
    import pyddm

    class DriftZ(pyddm.models.Drift):
        name = "alpha (TTA(t) + beta d(t) - theta)"
        required_parameters = ["alpha", "beta", "theta"]
        required_conditions = ["tta", "d"]

        def get_drift(self, t, conditions, **kwargs):  # noqa: ANN001, ANN201
            tta, d = conditions["tta"], conditions["d"]
            return self.alpha * (tta - t + self.beta * (d - t * d / tta) - self.theta)

    class BoundZ(pyddm.models.Bound):
        name = "b0 / (1 + exp(-k (TTA(t) - tta_crit)))"
        required_parameters = ["b0", "k", "tc"]
        required_conditions = ["tta", "d"]

        def get_bound(self, t, conditions, **kwargs):  # noqa: ANN001, ANN201
            return self.b0 / (1 + np.exp(-self.k * (conditions["tta"] - t - self.tc)))

    return DriftZ, BoundZ
