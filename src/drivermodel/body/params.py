"""Parameters of the body: arm geometry, wheel, muscles, controller, phenotype knobs.

Frames: the wheel frame has its origin at the wheel centre, x to the driver's right, y up
along the (tilted) wheel plane, z towards the driver. Positive wheel angle = counter-clockwise
as seen by the driver (steering left). The arms work in the wheel plane; the right shoulder
sits at (shoulder_x, shoulder_y), the left one mirrored at (-shoulder_x, shoulder_y).
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from dataclasses import dataclass, field

from drivermodel.body.muscle_set import MuscleSpec, default_muscles
from drivermodel.errors import InputError

# The body's named choices, held here (no kernels imported) so that a scenario's body overrides
# are checked when it is loaded. Where a kernel branches on the choice, its code is the value.
TENDON_MODELS = {"rigid": 0, "elastic": 1}  # muscles.py
ACTIVATION_MODELS = {"paper": 0, "thelen": 1, "zajac": 2}  # muscle_curves.activation_kernel
TASK_SPACES = {"hand": 0, "rim": 1}  # control.py
CONTROL_LAWS = ("cmc", "simplified", "constrained")  # control.py, constrained.py
QP_SOLVERS = ("dual_newton", "piqp")  # qp.ActivationQP(solver=...)
MUSCLE_PATHS = {"geometry": 0, "table": 1}  # step.IC_PATHS
REGRIP_STRATEGIES = ("none", "hand_over_hand", "push_pull")  # regrip.py
#: how the user writes a body parameter (the coupled driver's ``[driver.params.body]``)
FIELD_PREFIX = "driver.params.body."


@dataclass(frozen=True)
class SegmentParams:
    """One rigid arm segment (OpenSim Arm26 values)."""

    mass: float  # [kg]
    com_y: float  # [m] centre of mass on the segment's -y axis (negative)
    inertia: tuple[float, float, float]  # [kg m^2] (Ixx, Iyy, Izz) about the CoM


HUMERUS = SegmentParams(1.864572, -0.180496, (0.01481, 0.004551, 0.013193))  # arm26 r_humerus
FOREARM = SegmentParams(1.534315, -0.181479, (0.019281, 0.001571, 0.020062))  # arm26 r_ulna..


@dataclass(frozen=True)
class BodyParams:
    """Everything that defines one body (arm(s) + steering wheel + controller)."""

    # --- multibody
    two_hands: bool = False  # both hands on the wheel: ~35% slower (benchmark), so not default
    humerus: SegmentParams = HUMERUS
    forearm: SegmentParams = FOREARM
    hand_length: float = (
        0.305  # [m] elbow centre to grip point (Arm26 radius styloid at 0.236 m + half a hand)
    )
    shoulder_x: float = 0.20  # [m] right shoulder, wheel-plane x (left shoulder at -x)
    shoulder_y: float = -0.345  # [m] wheel-plane y; the whole rim is within reach (body README)
    base_rotation: float = 1.05  # [rad] rotation of the Arm26 base frame in the wheel plane
    grip_angle: float = 0.0  # [rad] right hand's rim angle at wheel angle 0 (left: pi - this)
    gravity: float = 9.80665  # [m/s^2]
    wheel_tilt: float = 0.4363  # [rad] wheel plane from vertical (25 deg); in-plane g = g cos(tilt)
    # --- steering wheel (issue 4 values; column stiffness 0: centring comes from the SAT input)
    wheel_radius: float = 0.19  # [m]
    wheel_inertia: float = 0.046  # [kg m^2] wheel + column about the column axis
    wheel_damping: float = 0.361  # [N m s/rad]
    wheel_stiffness: float = 0.0  # [N m/rad]
    baumgarte_omega: float = 60.0  # [rad/s] grip constraint: e'' + 2 w e' + w^2 e = 0
    constraint_mu: float = 1e-9  # proximal regularisation (the planar z row of the grip is void)
    # --- muscles
    muscles: tuple[MuscleSpec, ...] = field(default_factory=default_muscles)  # per arm
    strength_scale: float = 1.0  # multiplies every F_max (ageing: < 1)
    # Arm26's time constants (arm26.osim, every muscle); Thelen2003Muscle's own defaults are
    # 0.015 / 0.050 s
    tau_act: float = 0.01  # [s] activation time constant (arm26.osim)
    tau_deact: float = 0.04  # [s] deactivation time constant (arm26.osim)
    # "paper" (eq 8-9: time constant interpolated in u, tau_deact while deactivating) |
    # "zajac" (Zajac 1989: rate interpolated in u) | "thelen" (OpenSim Thelen2003Muscle)
    activation_model: str = "paper"
    tendon_model: str = "elastic"  # "elastic" (eq 10-14) | "rigid" (eq 30)
    # "table" (default since 2026-12-24: bicubic Hermite table in the arm's joint angles, ~5x
    # faster paths, within 0.023 mm of the geometry's moment arms; paths.path_table; the
    # geometry outside the table's box) | "geometry" (the wrap geometry at every body step)
    muscle_paths: str = "table"
    path_table_step: float = math.radians(1.0)  # [rad] the table's grid step
    min_activation: float = 0.01  # OpenSim Thelen2003Muscle minimum activation
    v_max: float = 10.0  # [l_opt/s] arm26 max contraction velocity
    a_f: float = 0.3  # arm26 force-velocity shape
    f_len: float = 1.8  # arm26 max lengthening force
    k_shape_active: float = 0.5  # arm26
    k_shape_passive: float = 4.0  # arm26
    eps0_muscle: float = 0.6  # arm26 FmaxMuscleStrain
    eps0_tendon: float = 0.033  # arm26 FmaxTendonStrain
    # --- control
    # "cmc" (eq 17-29, per arm, the wheel as an augmented object) | "simplified" (eq 33-34) |
    # "constrained" (default: eq 25 on the closed chain's own dynamics, constrained.py)
    control_law: str = "constrained"
    task_space: str = "hand"  # "hand" (2-D hand position) | "rim" (1-D arc, posture null space)
    k_x: float = 100.0  # [1/s^2] task stiffness (OpenSim CMC kp)
    k_v: float = 20.0  # [1/s] task damping (OpenSim CMC kv = 2 sqrt(kp))
    k_a: float = 1.0  # excitation gain (eq 29)
    #: [rad] largest wheel error the task is given without regrips (with regrips: the
    #: planner's ``error_max``). The hand's target is a rim point, which for an error past pi
    #: aliases to the other way round the rim; with k_x / k_v = 5 /s, 1 rad still allows wheel
    #: rates of ~5 rad/s without a rate feed-forward. A value above pi (e.g. 1e6) gives the
    #: unsaturated task of the fixed-seed reference traces
    task_error_max: float = 1.0
    k_posture: float = 40.0  # [N m/rad] null-space posture stiffness
    d_posture: float = 4.0  # [N m s/rad] null-space posture damping
    simplified_stiffness: float = 3000.0  # [N/m] eq 33 task stiffness
    # [N s/m] damping added to eq 33-34 for stability (not in the paper; 0: its literal form)
    simplified_damping: float = 150.0
    lambda_scale: float = 1.0  # internal model error on Lambda-hat (eq 25-27)
    mu_scale: float = 1.0  # internal model error on mu-hat
    p_scale: float = 1.0  # internal model error on p-hat (gravity, wheel load)
    control_period: float = 0.01  # [s] QP period (the coupled driver's arm control period)
    delay: float = 0.0  # [s] sensorimotor delay of the fed-back state
    volume_weighted: bool = False  # weight a^2 by muscle volume (F_max l_opt)
    # the QP's solver (body/qp.py): "dual_newton" (compiled, exact; hands piqp the steps it
    # cannot certify) | "piqp" (the reference: piqp's interior point for every step)
    qp_solver: str = "dual_newton"
    # --- regrip (issue 12; body/regrip.py)
    regrip: str = "none"  # "none" | "hand_over_hand" | "push_pull" (two hands only)


#: each number's accepted range (lo, hi, unit), ends included unless the low end is open
#: (``OPEN_LOW``): what an arm, a steering wheel and a muscle can physically be, wide enough
#: for every shipped value (the phenotypes' k_a 0.5 / 2, delay 0.08 s; task_error_max 1e6 or
#: 1e9 for the unsaturated reference task) and narrow enough that no value makes a run's
#: memory or step count explode (a 1e8 s delay buffer, a 1e-7 rad path table)
RANGES: dict[str, tuple[float, float, str]] = {
    "hand_length": (0.05, 1.0, "m"),
    "shoulder_x": (-1.0, 1.0, "m"),
    "shoulder_y": (-1.0, 1.0, "m"),
    "base_rotation": (-2 * math.pi, 2 * math.pi, "rad"),
    "grip_angle": (-2 * math.pi, 2 * math.pi, "rad"),
    "gravity": (0.0, 20.0, "m/s^2"),
    "wheel_tilt": (0.0, math.pi / 2, "rad"),
    "wheel_radius": (0.1, 0.5, "m"),
    "wheel_inertia": (0.001, 10.0, "kg m^2"),
    "wheel_damping": (0.0, 100.0, "N m s/rad"),
    "wheel_stiffness": (0.0, 1000.0, "N m/rad"),
    "baumgarte_omega": (1.0, 1000.0, "rad/s"),
    "constraint_mu": (0.0, 1.0, "-"),
    "strength_scale": (0.01, 100.0, "-"),
    "tau_act": (0.001, 1.0, "s"),
    "tau_deact": (0.001, 1.0, "s"),
    "path_table_step": (math.radians(0.25), math.radians(5.0), "rad"),
    "min_activation": (0.0, 0.5, "-"),
    "v_max": (0.1, 50.0, "l_opt/s"),
    "a_f": (0.01, 5.0, "-"),
    "f_len": (1.0, 5.0, "-"),
    "k_shape_active": (0.01, 5.0, "-"),
    "k_shape_passive": (0.01, 20.0, "-"),
    "eps0_muscle": (0.01, 5.0, "-"),
    "eps0_tendon": (0.001, 1.0, "-"),
    "k_x": (0.0, 1e4, "1/s^2"),
    "k_v": (0.0, 1e3, "1/s"),
    "k_a": (0.0, 100.0, "-"),
    "task_error_max": (0.0, 1e9, "rad"),  # a saturation: any large value is none
    "k_posture": (0.0, 1e4, "N m/rad"),
    "d_posture": (0.0, 1e3, "N m s/rad"),
    "simplified_stiffness": (0.0, 1e6, "N/m"),
    "simplified_damping": (0.0, 1e5, "N s/m"),
    "lambda_scale": (0.0, 10.0, "-"),
    "mu_scale": (0.0, 10.0, "-"),
    "p_scale": (0.0, 10.0, "-"),
    "control_period": (0.0, 1.0, "s"),
    "delay": (0.0, 1.0, "s"),
}
#: the numbers whose range excludes its low end (a period, a saturation, a scale of zero)
OPEN_LOW = frozenset({"control_period", "task_error_max"})


def _range_error(p: BodyParams) -> tuple[str, str] | None:
    """The first number outside its :data:`RANGES` entry, with the range in words."""
    for name, (lo, hi, unit) in RANGES.items():
        v = getattr(p, name)
        low_ok = v > lo if name in OPEN_LOW else v >= lo
        if not (low_ok and v <= hi):
            bracket = "(" if name in OPEN_LOW else "["
            return name, f"a number in {bracket}{lo:.4g}, {hi:.4g}] [{unit}]"
    return None


def _one_of(names: object) -> str:
    return "one of " + ", ".join(repr(n) for n in names)


def _type_error(p: BodyParams) -> tuple[str, str] | None:
    """The first field whose value is not of its declared kind (number, bool, name)."""
    for f in dataclasses.fields(p):
        v = getattr(p, f.name)
        if f.type == "float":
            if isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v):
                return f.name, "a finite number"
        elif f.type == "bool" and not isinstance(v, bool):
            return f.name, "true or false"
        elif f.type == "str" and not isinstance(v, str):
            return f.name, "a name (string)"
    return None


def check_body_params(p: BodyParams, file: object = None) -> None:
    """Raise ``InputError`` naming the first bad field as the user writes it
    (``driver.params.body.X``) and what it accepts. ``file``: the scenario file, when known."""
    bad = _type_error(p)
    if bad is None:
        checks = (
            ("tendon_model", p.tendon_model in TENDON_MODELS, _one_of(TENDON_MODELS)),
            (
                "activation_model",
                p.activation_model in ACTIVATION_MODELS,
                _one_of(ACTIVATION_MODELS),
            ),
            ("control_law", p.control_law in CONTROL_LAWS, _one_of(CONTROL_LAWS)),
            *(
                (
                    name,
                    p.control_law != "constrained" or getattr(p, name) == 1.0,
                    "1 with control_law = 'constrained' (an exact internal model)",
                )
                for name in ("lambda_scale", "mu_scale", "p_scale")
            ),
            ("task_space", p.task_space in TASK_SPACES, _one_of(TASK_SPACES)),
            ("qp_solver", p.qp_solver in QP_SOLVERS, _one_of(QP_SOLVERS)),
            ("muscle_paths", p.muscle_paths in MUSCLE_PATHS, _one_of(MUSCLE_PATHS)),
            (
                "path_table_step",
                0.0 < p.path_table_step <= math.radians(5.0),
                "a number in (0, 0.0873] [rad] (at most 5 degrees)",
            ),
            ("control_period", p.control_period > 0.0, "a number > 0 [s]"),
            ("delay", p.delay >= 0.0, "a number >= 0 [s]"),
            ("task_error_max", p.task_error_max > 0.0, "a number > 0 [rad]"),
            ("strength_scale", p.strength_scale > 0.0, "a number > 0"),
            ("tau_act", 0.0 < p.tau_act < p.tau_deact, "0 < tau_act < tau_deact [s]"),
            ("regrip", p.regrip in REGRIP_STRATEGIES, _one_of(REGRIP_STRATEGIES)),
            (
                "regrip",
                p.regrip == "none" or (p.two_hands and p.task_space == "hand"),
                "'none' unless two_hands and task_space = 'hand' (a free hand needs the 2-D task)",
            ),
            (
                "control_law",
                p.control_law != "constrained" or p.task_space == "hand",
                "'cmc' or 'simplified' with task_space = 'rim' ('constrained' has no task space)",
            ),
        )
        bad = next(((name, accepted) for name, ok, accepted in checks if not ok), None)
    if bad is None:
        bad = _range_error(p)
    if bad is not None:
        name, accepted = bad
        raise InputError(file, FIELD_PREFIX + name, getattr(p, name), accepted)
