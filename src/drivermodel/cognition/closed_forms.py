"""Closed forms for the constant-drift DDM between fixed bounds (eq 1-3, corrected).

dx = A dt + c dW, x(0) = x0, absorbing bounds at +z ("go") and -z ("wait").

The paper's eq 2 (DT) and eq 3 (ER) carry ``exp(+2 x0 A / c^2)``; the correct factor is
``exp(-2 x0 A / c^2)`` with x0 measured toward the go bound. Corrected, with E = exp(2 z A / c^2)
and X = 1 - exp(-2 x0 A / c^2):

    ER = P(hit -z) = 1 / (1 + E) - X / (E - 1/E)                                  (eq 3)
    DT = (z / A) tanh(z A / c^2) + (2 z / A) X / (E - 1/E) - x0 / A               (eq 2)

the first-passage probability and mean time of Brownian motion with drift between two absorbing
barriers (Cox & Miller 1965, The Theory of Stochastic Processes, sec. 5.7; in this notation,
Bogacz, Brown, Moehlis, Holmes & Cohen 2006, Psychological Review 113(4), appendix, the pure
DDM's ER and DT with a starting point). The sign is checked against simulation and the
Fokker-Planck solution in ``tests/cognition/test_cognition_closed_forms.py``. The forms used here
are algebraically equal to the corrected eq 2-3 but are written so that no exponential can
overflow (only ``exp(-|.|)`` and ``expm1`` of non-positive arguments appear), and so that the
A -> 0 limit is exact: ER = (z - x0)/(2z), DT = (z^2 - x0^2)/c^2 at A = 0, and a convergent
series (relative error < 1e-13) is used for |4 z A / c^2| < 0.5, where the direct form would cancel.

All functions broadcast over numpy arrays. Units: A [1/s], z, x0, c [-] (decision-variable
units; c per sqrt(s)), times [s].
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

_SERIES_LIMIT = 0.5  # |2 s L| below which the mean decision time uses the series
_SERIES_TERMS = 18  # truncation error < 0.5**17 / 19! relative


def _prep(A: ArrayLike, z: ArrayLike, c: ArrayLike, x0: ArrayLike):
    A, z, c, x0 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (A, z, c, x0)))
    if np.any(z <= 0) or np.any(c <= 0):
        raise ValueError("z and c must be > 0")
    if np.any(np.abs(x0) >= z):
        raise ValueError("the start point must lie strictly between the bounds: |x0| < z")
    return A, z, c, x0


def _p_minority(s: NDArray, y: NDArray, L: NDArray) -> NDArray:
    """P(hit 0) for drift s*c^2 >= 0 on [0, L] started at y: exp(-2sy)(1-e^{-2s(L-y)})/(1-e^{-2sL}).

    Exact limit (L - y)/L at s = 0. Only non-positive exponents appear.
    """
    with np.errstate(invalid="ignore", divide="ignore"):
        p = np.exp(-2.0 * s * y) * np.expm1(-2.0 * s * (L - y)) / np.expm1(-2.0 * s * L)
    return np.where(s == 0.0, (L - y) / L, p)


def bound_probabilities(
    A: ArrayLike, z: ArrayLike, c: ArrayLike, x0: ArrayLike = 0.0
) -> tuple[NDArray, NDArray]:
    """(P(hit +z), P(hit -z)) for constant drift; the two sum to 1."""
    A, z, c, x0 = _prep(A, z, c, x0)
    s = A / c**2
    L = 2.0 * z
    pos = s >= 0
    # the bound the drift points away from is computed directly (it can be tiny); the other = 1 - it
    p_low_pos = _p_minority(np.where(pos, s, 0.0), z + x0, L)  # drift toward +z: P(-z) small
    p_up_neg = _p_minority(np.where(pos, 0.0, -s), z - x0, L)  # mirror: drift toward -z
    p_low = np.where(pos, p_low_pos, 1.0 - p_up_neg)
    p_up = np.where(pos, 1.0 - p_low_pos, p_up_neg)
    return p_up, p_low


def error_rate(A: ArrayLike, z: ArrayLike, c: ArrayLike, x0: ArrayLike = 0.0) -> NDArray:
    """Probability of reaching the "wait" bound -z first: ER, the paper's eq 3 (corrected).

    ER = 1/(1+e^{2zA/c^2}) - (1 - e^{-2 x0 A/c^2}) / (e^{2zA/c^2} - e^{-2zA/c^2}).
    """
    return bound_probabilities(A, z, c, x0)[1]


def mean_decision_time(A: ArrayLike, z: ArrayLike, c: ArrayLike, x0: ArrayLike = 0.0) -> NDArray:
    """Mean first-passage time to either bound [s]: DT, the paper's eq 2 (corrected).

    DT = (z/A) tanh(zA/c^2) + (2z/A)(1 - e^{-2x0A/c^2})/(e^{2zA/c^2} - e^{-2zA/c^2}) - x0/A,
    evaluated as (z (P_up - P_low) - x0)/A, and by the series below for small |zA/c^2|.
    """
    A, z, c, x0 = _prep(A, z, c, x0)
    p_up, p_low = bound_probabilities(A, z, c, x0)
    s = A / c**2
    with np.errstate(invalid="ignore", divide="ignore"):
        direct = (z * (p_up - p_low) - x0) / A
    # series: with y = z + x0, L = 2z, eps = 2s, h(w) = (1 - e^{-w})/w,
    # DT c^2 = (2y/eps) (h(eps y) - h(eps L)) / h(eps L)
    #        = 2 y (y - L) sum_{n>=1} (-1)^n eps^{n-1} S_n / (n+1)! / h(eps L),
    # with S_n = sum_{k=0}^{n-1} y^k L^{n-1-k} (no cancellation as A -> 0)
    y, L = z + x0, 2.0 * z
    eps = np.where(np.abs(2.0 * s * L) < _SERIES_LIMIT, 2.0 * s, 0.0)
    num = np.zeros_like(y)
    h_L = np.zeros_like(y)
    S = np.ones_like(y)  # S_1
    y_pow = np.ones_like(y)
    fact = 1.0
    eps_pow = np.ones_like(y)
    for n in range(1, _SERIES_TERMS + 1):
        fact *= n + 1  # (n+1)!
        num += (-1) ** n * eps_pow * S / fact
        # h(eps L) = sum_{m>=0} (-eps L)^m / (m+1)!  (term m = n-1 uses fact/(n+1) = n!)
        h_L += (-eps * L) ** (n - 1) / (fact / (n + 1))
        y_pow = y_pow * y
        S = S * L + y_pow  # S_{n+1} = L S_n + y^n
        eps_pow = eps_pow * eps
    series = 2.0 * y * (y - L) * num / h_L / c**2
    use_series = np.abs(2.0 * s * L) < _SERIES_LIMIT
    return np.where(use_series, series, direct)
