"""The arms panel's data: arm geometry, joint angles, muscle activations and grip states.

Geometry is the run's own body (``BodyParams`` resolved from the run's ``scenario.toml`` the
way the coupled driver resolves it): the shoulder frames in the wheel plane, Arm26's elbow
offset in the humerus, the elbow-to-grip length, and every muscle's path points in its arm's
frames (:mod:`drivermodel.body.muscle_set`). The viewer draws the planar skeleton and the
muscle paths from the joint angles with the same forward kinematics as
:mod:`drivermodel.body.paths` (``_point``). Joint angles are the recorded ones; an arm whose
angles the trace does not record (the coupled driver records the right arm's) is placed by
closed-form inverse kinematics from the recorded wheel angle while its hand grips the rim,
which is what the grip constraint enforces (drift < 1e-4 m, body README), and is labelled so.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drivermodel.errors import InputError
from drivermodel.io import read_toml

#: hand tags of the body (right arm first, as the multibody builds them)
SIDES = {"r": ("right", 1), "l": ("left", -1)}


def _q_columns(columns: list[str], tag: str) -> tuple[str, str] | None:
    """The trace's (shoulder, elbow) angle columns of one arm, if recorded."""
    side = SIDES[tag][0]
    for sh, el in (
        (f"q_{tag}_shoulder", f"q_{tag}_elbow"),
        (f"q_shoulder_{tag}", f"q_elbow_{tag}"),
        (f"q_{side}_shoulder", f"q_{side}_elbow"),
        (f"q_shoulder_{side}", f"q_elbow_{side}"),
    ):
        if sh in columns and el in columns:
            return sh, el
    if tag == "r" and "q_shoulder" in columns and "q_elbow" in columns:
        return "q_shoulder", "q_elbow"  # the coupled driver's: Body.q[1:3], the right arm
    return None


def grip_column(columns: list[str], tag: str) -> str | None:
    """The trace's grip-state column of one hand (e.g. ``grip_l``, ``grip_left``), if any."""
    side = SIDES[tag][0]
    token = re.compile(rf"(^|_)({tag}|{side})(_|$)")
    for c in columns:
        if "grip" in c.lower() and token.search(c.lower().replace("grip", "_")):
            return c
    return None


def grip_states(values: pd.Series) -> list[str]:
    """Grip state words: text as recorded; a flag or number: nonzero 'gripped', 0 'moving'."""
    out = []
    for v in values.astype(object):
        if v is None or (isinstance(v, float) and math.isnan(v)):
            out.append("")
        elif isinstance(v, str):
            out.append(v)
        else:
            out.append("gripped" if bool(v) else "moving")
    return out


def run_body_params(run_dir: Path) -> tuple[Any, str]:
    """The run's ``BodyParams`` (from its resolved scenario) and a note on where they came from."""
    from drivermodel.body.params import BodyParams

    try:
        scen = read_toml(run_dir / "scenario.toml", "resolved scenario")
        driver = scen.get("driver", {})
        if driver.get("name") == "coupled":
            from drivermodel.drivers.coupled_params import CoupledParams

            cp = CoupledParams.model_validate(driver.get("params", {}))
            return cp.body_params(float(scen["rates"]["control_step"])), "the run's scenario"
    except (InputError, KeyError, ValueError, TypeError, AttributeError) as err:
        return BodyParams(two_hands=True), f"defaults (scenario.toml unreadable: {err})"
    return BodyParams(two_hands=True), "BodyParams defaults"


def _affine(p: Any, side: int) -> list[float]:
    """[a, b, c, d, tx, ty]: wheel-plane point = [[a, b], [c, d]] @ arm-frame point + t."""
    from drivermodel.body.multibody import arm_base_placement

    m = arm_base_placement(p, side)
    r, t = np.asarray(m.rotation), np.asarray(m.translation)
    return [round(float(v), 6) for v in (r[0, 0], r[0, 1], r[1, 0], r[1, 1], t[0], t[1])]


def _rot(angle: float, x: float, y: float) -> tuple[float, float]:
    c, s = math.cos(angle), math.sin(angle)
    return c * x - s * y, s * x + c * y


def arm_points(
    affine: list[float],
    elbow: tuple[float, float],
    q1: float,
    q2: float,
    points: list[tuple[int, float, float]],
) -> np.ndarray:
    """Body-fixed points ``(body, x, y)`` (0 base, 1 humerus, 2 forearm; arm frames [m]) in the
    wheel plane [m], (P, 2), for joint angles q1 (shoulder), q2 (elbow) [rad].

    As :func:`drivermodel.body.paths._point`: humerus points R(q1) p, forearm points
    e + R(q1 + q2) p with e = R(q1) elbow, in the arm frame; then the arm's placement
    ``affine`` = [a, b, c, d, tx, ty] (wheel-plane point = [[a, b], [c, d]] p + t).
    """
    a, b, c, d, tx, ty = affine
    ex, ey = _rot(q1, *elbow)
    out = []
    for body, x, y in points:
        if body == 0:
            px, py = x, y
        elif body == 1:
            px, py = _rot(q1, x, y)
        else:
            rx, ry = _rot(q1 + q2, x, y)
            px, py = ex + rx, ey + ry
        out.append((a * px + b * py + tx, c * px + d * py + ty))
    return np.asarray(out, float)


def forward_kinematics(
    affine: list[float], elbow: tuple[float, float], hand_length: float, q1: float, q2: float
) -> np.ndarray:
    """Shoulder, elbow and grip point [m] in the wheel plane, (3, 2), for joint angles [rad]."""
    pts = [(0, 0.0, 0.0), (2, 0.0, 0.0), (2, 0.0, -hand_length)]
    return arm_points(affine, elbow, q1, q2, pts)


def arm_payload(run_dir: Path, sel: pd.DataFrame, have: np.ndarray) -> dict[str, Any]:
    """The arms panel's payload on the frame grid (``sel``: one trace row per frame, ``have``:
    whether the frame has an ego sample). ``available`` False with a ``reason`` if the run has
    no arm (e.g. the baseline driver)."""
    from drivermodel.body.multibody import arm_ik, hand_grip_angles
    from drivermodel.body.muscle_set import ELBOW_IN_HUMERUS

    columns = list(sel.columns)
    tags = [
        t
        for t in SIDES
        if _q_columns(columns, t) or any(c.startswith(f"act_{t}_") for c in columns)
    ]
    if not tags:
        return {
            "available": False,
            "reason": "no arm in this run: the trace has no joint-angle (q_shoulder, q_elbow) "
            "or muscle-activation (act_*) columns",
        }
    p, source = run_body_params(run_dir)
    grips = hand_grip_angles(p)
    wheel = pd.to_numeric(
        sel.get("wheel_angle", pd.Series(np.nan, index=sel.index)), errors="coerce"
    ).to_numpy(float)
    arms = []
    for i, tag in enumerate(tags):
        side_name, side = SIDES[tag]
        gcol = grip_column(columns, tag)
        grip = grip_states(sel[gcol]) if gcol else ["gripped"] * len(sel)
        qcols = _q_columns(columns, tag)
        if qcols is not None:
            q1 = pd.to_numeric(sel[qcols[0]], errors="coerce").to_numpy(float)
            q2 = pd.to_numeric(sel[qcols[1]], errors="coerce").to_numpy(float)
            q_source = f"recorded ({qcols[0]}, {qcols[1]})"
        else:
            # not recorded: inverse kinematics from the wheel angle while the hand grips
            q1 = np.full(len(sel), np.nan)
            q2 = np.full(len(sel), np.nan)
            rim = grips[i] if i < len(grips) else math.pi - p.grip_angle
            for k, (w, g) in enumerate(zip(wheel, grip, strict=True)):
                if have[k] and math.isfinite(w) and g == "gripped":
                    ang = rim + w
                    target = p.wheel_radius * np.array([math.cos(ang), math.sin(ang)])
                    try:
                        q1[k], q2[k] = arm_ik(p, side, target)
                    except ValueError:
                        pass
            q_source = "not recorded: inverse kinematics from the recorded wheel angle (gripped)"
        acts = {}
        for m in p.muscles:
            col = f"act_{tag}_{m.name}"
            if col in columns:
                a = np.round(pd.to_numeric(sel[col], errors="coerce").to_numpy(float), 3)
                acts[m.name] = [
                    None if not (h and math.isfinite(v)) else float(v)
                    for v, h in zip(a, have, strict=True)
                ]
        arms.append(
            {
                "tag": tag,
                "side": side_name,
                "affine": _affine(p, side),
                "q_source": q_source,
                "q1": [
                    None if not (h and math.isfinite(v)) else round(float(v), 4)
                    for v, h in zip(q1, have, strict=True)
                ],
                "q2": [
                    None if not (h and math.isfinite(v)) else round(float(v), 4)
                    for v, h in zip(q2, have, strict=True)
                ],
                "grip": [g if h else "" for g, h in zip(grip, have, strict=True)],
                "grip_source": f"recorded ({gcol})"
                if gcol
                else "no grip column: the hands of this model version never let go of the rim",
                "activations": acts,
                "rim_angle": round(
                    float(grips[i] if i < len(grips) else math.pi - p.grip_angle), 6
                ),
            }
        )
    return {
        "available": True,
        "params_source": source,
        "wheel_radius": p.wheel_radius,
        "elbow": list(ELBOW_IN_HUMERUS),
        "hand_length": p.hand_length,
        "muscles": [{"name": m.name, "points": [list(pt) for pt in m.points]} for m in p.muscles],
        "arms": arms,
    }
