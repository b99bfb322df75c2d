"""The one check of the nested step rates (traffic > control > body step, and the arm's
control period): each step must fit a whole number of times into the one above it, so that
no loop ever runs a fractional number of sub-steps."""

from __future__ import annotations

RTOL = 1e-9  # [-] relative tolerance on a step ratio (binary fractions such as 0.01 s)


def whole_ratio(outer: float, inner: float) -> int | None:
    """``outer / inner`` as a whole number >= 1, or None if it is not one (within RTOL)."""
    ratio = outer / inner
    n = round(ratio)
    if n < 1 or abs(ratio - n) > RTOL * max(ratio, 1.0):
        return None
    return n


def substeps(outer: float, inner: float, outer_name: str, inner_name: str) -> int:
    """How many ``inner`` steps make one ``outer`` step; ValueError naming both otherwise."""
    n = whole_ratio(outer, inner)
    if n is None:
        raise ValueError(
            f"{inner_name} = {inner}: expected a step that divides {outer_name} = {outer} "
            "a whole number of times"
        )
    return n
