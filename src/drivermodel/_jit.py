"""Optional numba acceleration of the per-body-step kernels (body and vehicle).

The kernels are plain Python loops over muscles, written so that numba can compile them.
Profiling showed the muscle path + contraction work per 1 ms body step is ~60 numpy calls
(~80 us) when vectorised with numpy, against ~2 us compiled; so numba is used when it is
installed. Without numba (or with ``DRIVERMODEL_NO_NUMBA=1``) the same code runs as plain
Python: identical results, only slower.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

try:
    if os.environ.get("DRIVERMODEL_NO_NUMBA", "") == "1":
        raise ImportError("numba disabled by DRIVERMODEL_NO_NUMBA=1")
    from numba import njit as _njit

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - depends on the environment
    _njit = None
    HAVE_NUMBA = False


def jit(func: Callable[..., Any]) -> Callable[..., Any]:
    """Compile ``func`` with numba (cached, no Python fallback) when available."""
    if _njit is None:
        return func
    return _njit(cache=True, fastmath=False)(func)
