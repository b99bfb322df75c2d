"""Exact first-passage-time densities and CDFs of the constant-drift DDM at each bound.

Densities: Navarro & Fuss (2009), "Fast and accurate calculations for first-passage times in
Wiener diffusion models", J Math Psych 53:222. For unit noise, bound separation a, relative
start w and drift v, the density at the lower bound is
    f(t | v, a, w) = a^-2 exp(-v a w - v^2 t / 2) f(t / a^2 | 0, 1, w)            (NF eq 4)
with the large-time series  pi sum_k k exp(-k^2 pi^2 u / 2) sin(k pi w)           (NF eq 5)
and the small-time series  (2 pi u^3)^-1/2 sum_k (w + 2k) exp(-(w + 2k)^2 / (2u)) (NF eq 6);
the number of terms per point is NF's eq 12-13 for an error ``eps`` on f(u | 0, 1, w), so the
truncation error on the returned density is at most eps * exp(-v a w - v^2 t/2) / a^2 [1/s].

CDFs: the large-time (eigenfunction) series
    F(t) = P_low - (2 pi / a^2) e^{-v a w - v^2 t/2}
                   sum_k k sin(k pi w) e^{-k^2 pi^2 t/(2a^2)} / (v^2 + k^2 pi^2/a^2)
and the small-time method-of-images series, each image y_k = a w + 2 k a contributing
    sgn(y) e^{-v a w} [e^{-|v y|} Phi((|v| t - |y|)/sqrt t) + e^{|v y|} Phi(-(|v| t + |y|)/sqrt t)]
(the inverse-Gaussian CDF after a Girsanov change of measure; evaluated in log space). Terms are
added until a tail bound is below ``eps`` (absolute error on the CDF): for the large-time series
the tail is <= (2/pi) e^{-vaw - v^2t/2} e^{-(K+1)^2 lam} / (1 - e^{-lam}), lam = pi^2 t / (2 a^2);
for the images it is <= 4 e^{-vaw - v^2t/2} e^{-Y^2/(2t)} / (1 - e^{-2aY/t}), Y = (2K+1) a >= |v| t.

The model here: dx = A dt + c dW between -z ("wait", lower) and +z ("go", upper), x(0) = x0.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Literal, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.special import log_ndtr

from drivermodel.cognition.closed_forms import bound_probabilities

Bound = Literal["upper", "lower"]


class _Problem(NamedTuple):
    """A first-passage problem of the model here, at times t, in Navarro & Fuss's lower-bound,
    unit-noise form (t, v, a, w), with what it was mapped from."""

    t: NDArray  # [s] times, broadcast with the parameters
    v: NDArray  # [1/s^(1/2)] drift towards the bound asked for, in noise units
    a: NDArray  # [s^(1/2)] bound separation in noise units
    w: NDArray  # [-] relative start, 0 at the bound asked for
    params: tuple[ArrayLike, ArrayLike, ArrayLike, ArrayLike]  # the (A, z, c, x0) given
    bound: Bound


def _standardise(t, A, z, c, x0, bound: Bound) -> _Problem:
    """Map to Navarro & Fuss's lower-bound, unit-noise form: (t, v, a, w)."""
    params = (A, z, c, x0)
    t, A, z, c, x0 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (t, A, z, c, x0)))
    if bound not in ("upper", "lower"):
        raise ValueError(f"bound must be 'upper' or 'lower', got {bound!r}")
    if np.any(np.abs(x0) >= z) or np.any(c <= 0):
        raise ValueError("need |x0| < z and c > 0")
    a = 2.0 * z / c
    if bound == "lower":
        return _Problem(t, A / c, a, (x0 + z) / (2.0 * z), params, bound)
    return _Problem(t, -A / c, a, (z - x0) / (2.0 * z), params, bound)  # mirror x -> -x


def _first_passage(series: Callable[[_Problem, float], NDArray]):
    """The public function of a series written on the standard form: it takes the model's
    parameters (dx = A dt + c dW between -z and +z from x0, A [1/s], z, c [1/s^(1/2)]), checks
    and maps them (:func:`_standardise`), and gives ``series`` the problem and ``eps``."""

    def public(
        t: ArrayLike,
        A: ArrayLike,
        z: ArrayLike,
        c: ArrayLike,
        x0: ArrayLike = 0.0,
        bound: Bound = "upper",
        eps: float = 1e-12,
    ) -> NDArray:
        return series(_standardise(t, A, z, c, x0, bound), eps)

    public.__name__ = public.__qualname__ = series.__name__.removeprefix("_")
    public.__module__ = series.__module__
    public.__doc__ = f"""{series.__doc__}

    For dx = A dt + c dW between -z ("lower") and +z ("upper") from x0 (A [1/s], z, x0 [-],
    c [1/s^(1/2)]; broadcast with t); ``eps`` bounds the truncation error of the series."""
    return public


def _fpt_density(p: _Problem, eps: float) -> NDArray:
    """Defective first-passage density [1/s] at ``bound`` at times t [s] (0 for t <= 0)."""
    t, v, a, w = p.t, p.v, p.a, p.w
    out = np.zeros(t.shape)
    pos = t > 0
    u = np.where(pos, t / a**2, 1.0)
    # NF eq 12: large-time term count; eq 13: small-time term count
    with np.errstate(divide="ignore", invalid="ignore"):
        kl = np.where(
            np.pi * u * eps < 1,
            np.maximum(
                np.sqrt(-2 * np.log(np.pi * u * eps) / (np.pi**2 * u)), 1 / (np.pi * np.sqrt(u))
            ),
            1 / (np.pi * np.sqrt(u)),
        )
        arg = 2 * np.sqrt(2 * np.pi * u) * eps
        ks = np.where(
            arg < 1,
            np.maximum(2 + np.sqrt(-2 * u * np.log(arg)), np.sqrt(u) + 1),
            2.0,
        )
    small = pos & (ks < kl)
    large = pos & ~small
    f0 = np.zeros(t.shape)
    if np.any(small):
        us, ws = u[small], w[small]
        K = int(np.ceil((ks[small].max() - 1) / 2))
        k = np.arange(-K, K + 1)[:, None]
        y = ws + 2 * k
        f0[small] = (y * np.exp(-(y**2) / (2 * us))).sum(axis=0) / np.sqrt(2 * np.pi * us**3)
    if np.any(large):
        ul, wl = u[large], w[large]
        K = int(np.ceil(kl[large].max()))
        k = np.arange(1, K + 1)[:, None]
        f0[large] = np.pi * (k * np.exp(-(k**2) * np.pi**2 * ul / 2) * np.sin(k * np.pi * wl)).sum(
            axis=0
        )
    with np.errstate(over="ignore"):
        out[pos] = (np.exp(-v * a * w - v**2 * t / 2) / a**2 * f0)[pos]  # NF eq 4
    return np.maximum(out, 0.0)


fpt_density = _first_passage(_fpt_density)


def _fpt_cdf(p: _Problem, eps: float) -> NDArray:
    """Defective first-passage CDF P(T <= t, this bound) at times t [s]; tends to P(bound)."""
    t, v, a, w = p.t, p.v, p.a, p.w
    A_, z_, c_, x0_ = np.broadcast_arrays(*(np.asarray(q, dtype=float) for q in p.params))
    p_up, p_low = bound_probabilities(A_, z_, c_, x0_)
    p_total = np.broadcast_to(p_low if p.bound == "lower" else p_up, t.shape)
    out = np.zeros(t.shape)
    pos = t > 0
    tt = np.where(pos, t, 1.0)
    log_pref = -v * a * w - v**2 * tt / 2
    lam = np.pi**2 * tt / (2 * a**2)
    # terms needed by each series for the absolute error eps (tail bounds in the module doc)
    with np.errstate(divide="ignore", over="ignore"):
        Kl = np.sqrt(
            np.maximum(log_pref + np.log(2 / (np.pi * eps)) - np.log(-np.expm1(-lam)), 1.0) / lam
        )
        Kl = np.maximum(np.ceil(Kl) - 1, 1)
        Y = np.sqrt(
            2 * tt * np.maximum(log_pref + np.log(4 / eps) - np.log(-np.expm1(-2 * a * a / tt)), 0)
        )
        Y = np.maximum(Y, np.abs(v) * tt)
        Ks = np.maximum(np.ceil((Y / a - 1) / 2), 1)
    small = pos & (Ks * 2 + 1 < Kl)
    large = pos & ~small
    if np.any(large):
        tl, vl, al, wl = tt[large], v[large], a[large], w[large]
        K = int(Kl[large].max())
        k = np.arange(1, K + 1)[:, None]
        terms = (
            k
            * np.sin(k * np.pi * wl)
            * np.exp(-(k**2) * np.pi**2 * tl / (2 * al**2))
            / (vl**2 + k**2 * np.pi**2 / al**2)
        )
        out[large] = p_total[large] - 2 * np.pi / al**2 * np.exp(log_pref[large]) * terms.sum(
            axis=0
        )
    if np.any(small):
        ts, vs, as_, ws = tt[small], v[small], a[small], w[small]
        K = int(Ks[small].max())
        k = np.arange(-K, K + 1)[:, None]
        y = ws * as_ + 2 * k * as_
        ay, av, st = np.abs(y), np.abs(vs), np.sqrt(ts)
        base = -vs * as_ * ws
        term = np.sign(y) * (
            np.exp(base - av * ay + log_ndtr((av * ts - ay) / st))
            + np.exp(base + av * ay + log_ndtr(-(av * ts + ay) / st))
        )
        out[small] = term.sum(axis=0)
    return np.clip(out, 0.0, p_total)


fpt_cdf = _first_passage(_fpt_cdf)
