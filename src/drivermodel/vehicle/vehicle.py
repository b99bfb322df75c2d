"""The ego car as a stateful stepper: steering-wheel angle + pedal -> pose, at the body rate.

One step (``dt``, inputs held):

1. steering-wheel angle, clipped at lock -> road-wheel angle delta = angle / steering ratio;
2. pedal in [-1, 1] -> commanded acceleration (+ fraction of ``max_accel``, - fraction of
   ``max_decel``), optionally jerk-limited; v_x never goes below 0 (no reversing);
3. lateral velocity v_y and yaw rate r, x = (v_y, r), from the kinematic and the linear
   dynamic bicycle (:mod:`drivermodel.vehicle.models`) blended with the weight lambda(v_x) of
   the dynamic model (Kabzan et al. 2019, AMZ Driverless, J. Field Robotics):
   dx/dt = lambda (A_d x + B_d delta) + (1 - lambda) d x_kin/dt, where x_kin(v_x, delta) are
   the no-slip values (Rajamani 2012 sec. 2.2). At or below ``kinematic_speed`` x = x_kin
   exactly (algebraic), so the 1/v_x of the dynamic model is only evaluated above
   ``kinematic_speed`` > 0 and standstill has no singularity. In the band the kinematic term
   carries the changes of x_kin (through speed and steering) and the dynamic term pulls towards
   the dynamic steady state, which at these speeds is within 1 % of the kinematic one;
4. pose with the new velocities at the mid-step heading.

Integration: semi-implicit Euler. v_x explicitly; the linear (v_y, r) system by backward
Euler, solved exactly as a 2x2 system, which is unconditionally stable (the lateral modes are
stiff at low speed: eigenvalues ~ -(C_f + C_r)/(m v_x) = -200/v_x s^-1; cf. Ge et al. 2021,
"Numerically stable dynamic bicycle model for discrete-time control"), with d x_kin/dt as
the exact increment of x_kin over the step; the pose with the updated velocities at the
mid-step heading and the mean v_x of the step (second order for steady turning, exact for
constant acceleration).

The steps run in one compiled kernel (numba, through :mod:`drivermodel._jit`; plain Python
with the same code when numba is absent): at the 1 ms body rate the step is called 1000 times
per simulated second, and as Python floats it cost ~5 us a call against ~1 us compiled.
"""

from __future__ import annotations

import math

import numpy as np

from drivermodel._jit import jit
from drivermodel.vehicle.params import VehicleParams
from drivermodel.vehicle.state import VehicleState

_TWO_PI = 2.0 * math.pi
_make_state = tuple.__new__  # VehicleState without the NamedTuple __new__ overhead


def navigational_angle(psi: float) -> float:
    """[rad] SUMO's navigational angle from a math heading: 0 = north, clockwise, in [0, 2 pi).

    psi = 0 (east) -> pi/2; psi = pi/2 (north) -> 0. SUMO wants degrees
    (``math.degrees`` of this); the traffic layer converts.
    """
    return (0.5 * math.pi - psi) % _TWO_PI


def heading_from_navigational(angle: float) -> float:
    """[rad] Math heading (0 = east, counter-clockwise) in (-pi, pi] from a navigational
    angle [rad] (0 = north, clockwise). Inverse of :func:`navigational_angle`."""
    psi = (0.5 * math.pi - angle) % _TWO_PI
    return psi - _TWO_PI if psi > math.pi else psi


class Vehicle:
    """The ego car. See the module docstring for the model and the integrator.

    Read-only outputs after each :meth:`step` / :meth:`advance` (properties, [units]):
    ``road_wheel_angle`` [rad], ``steering_wheel_angle`` [rad] (after clipping at lock),
    ``longitudinal_acceleration`` [m/s^2] (dv_x/dt as realised, 0 when braking at rest),
    ``lateral_acceleration`` [m/s^2] (a_y = v_y' + v_x r, body frame, left positive),
    ``front_lateral_force`` [N] and ``self_aligning_torque`` [N m].

    ``self_aligning_torque`` is the tyres' aligning moment about the steering axis, felt at the
    steering wheel: T = -(t_p + t_m) F_yf (1 - assist) / steering_ratio, with t_p the
    pneumatic and t_m the mechanical trail (Pacejka 2012 sec. 3.2: M_z = -t F_y). Sign:
    positive in the same sense as a positive (left, counter-clockwise) steering-wheel angle,
    so in a left turn (F_yf > 0) it is negative: it pulls the wheel back towards straight ahead.
    F_yf is the front-axle lateral force consistent with the simulated motion,
    F_yf = (l_r m a_y + I_z r') / L (from m a_y = F_yf + F_yr, I_z r' = l_f F_yf - l_r F_yr);
    in the dynamic regime it equals C_f alpha_f. At standstill it is 0: the static
    (scrub) steering torque of a car at rest is not modelled.
    """

    __slots__ = ("params", "_s", "_o", "_k", "_dt", "_state")

    def __init__(self, params: VehicleParams, state: VehicleState) -> None:
        values = [float(v) for v in state]
        if len(values) != 6 or not all(math.isfinite(v) for v in values):
            raise ValueError(f"Vehicle state must be 6 finite numbers, got {state!r}")
        if values[3] < 0.0:
            raise ValueError(f"Vehicle state vx = {values[3]!r}: expected >= 0 (no reversing)")
        self.params = params
        x, y, psi, vx, vy, r = values
        # [1/m] tan(delta) / L of the previous step; initially the curvature the state implies
        kin = r / vx if vx > 0.0 else 0.0
        # state: x, y [m], psi [rad], v_x, v_y [m/s], r [rad/s], a_cmd [m/s^2], kin [1/m]
        self._s = np.array([x, y, psi, vx, vy, r, 0.0, kin])
        # outputs of the last step, see the properties below
        self._o = np.zeros(_N_OUT)
        self._dt = math.nan  # [s] the step last validated
        self._state: VehicleState | None = None  # built lazily, dropped by each step
        p = params
        cf, cr, lf, lr, m, iz = (
            p.cornering_stiffness_front,
            p.cornering_stiffness_rear,
            p.lf,
            p.lr,
            p.mass,
            p.yaw_inertia,
        )
        # Coefficients of Rajamani's linear bicycle (sec. 2.3), without the 1/v_x factor.
        self._k = np.array(
            [
                lf + lr,  # 0 L
                lr,  # 1
                m,  # 2
                iz,  # 3
                (cf + cr) / m,  # 4 c_yy
                (cf * lf - cr * lr) / m,  # 5 c_yr
                (cf * lf - cr * lr) / iz,  # 6 c_ry
                (cf * lf * lf + cr * lr * lr) / iz,  # 7 c_rr
                cf / m,  # 8 b_y
                cf * lf / iz,  # 9 b_r
                p.steering_ratio,  # 10
                p.max_steering_wheel_angle,  # 11
                p.max_accel,  # 12
                p.max_decel,  # 13
                p.max_jerk,  # 14
                p.kinematic_speed,  # 15
                p.dynamic_speed,  # 16
                1.0 / (p.dynamic_speed - p.kinematic_speed),  # 17
                # 18: SAT per newton of front lateral force, at the steering wheel (see class doc)
                -(p.pneumatic_trail + p.mechanical_trail)
                * (1.0 - p.power_assist_fraction)
                / p.steering_ratio,
            ]
        )

    # -- construction and pose -------------------------------------------------------
    @classmethod
    def from_front_bumper(
        cls, params: VehicleParams, x_front: float, y_front: float, heading: float, speed: float
    ) -> Vehicle:
        """A car whose front-bumper centre is at (``x_front``, ``y_front``) [m] with math
        heading ``heading`` [rad] (0 = east, counter-clockwise), driving straight at ``speed``
        [m/s] (v_y = r = 0)."""
        d = params.cg_to_front_bumper
        x = x_front - d * math.cos(heading)
        y = y_front - d * math.sin(heading)
        return cls(params, VehicleState(x, y, heading, speed, 0.0, 0.0))

    @property
    def state(self) -> VehicleState:
        """The current state. ``psi`` is continuous (not wrapped to (-pi, pi])."""
        st = self._state
        if st is None:
            st = self._state = _make_state(VehicleState, self._s[:6].tolist())
        return st

    @property
    def yaw_rate(self) -> float:
        """[rad/s] r."""
        return float(self._s[5])

    @property
    def speed(self) -> float:
        """[m/s] speed of the CG, hypot(v_x, v_y)."""
        return math.hypot(self._s[3], self._s[4])

    def front_bumper(self) -> tuple[float, float]:
        """[m] World position of the front-bumper centre (SUMO's vehicle position)."""
        d = self.params.cg_to_front_bumper
        x, y, psi = self._s[:3].tolist()
        return x + d * math.cos(psi), y + d * math.sin(psi)

    # -- outputs of the last step ------------------------------------------------------
    @property
    def road_wheel_angle(self) -> float:
        """[rad] delta."""
        return float(self._o[0])

    @property
    def steering_wheel_angle(self) -> float:
        """[rad] after clipping at lock."""
        return float(self._o[1])

    @property
    def longitudinal_acceleration(self) -> float:
        """[m/s^2] dv_x/dt as realised (0 when braking at rest)."""
        return float(self._o[2])

    @property
    def lateral_acceleration(self) -> float:
        """[m/s^2] a_y = v_y' + v_x r, body frame, left positive."""
        return float(self._o[3])

    @property
    def front_lateral_force(self) -> float:
        """[N] F_yf."""
        return float(self._o[4])

    @property
    def self_aligning_torque(self) -> float:
        """[N m] at the steering wheel (see the class docstring)."""
        return float(self._o[5])

    # -- stepping --------------------------------------------------------------------
    def step(self, steering_wheel_angle: float, pedal: float, dt: float) -> float:
        """Advance by one step of ``dt`` [s]: steering-wheel angle [rad] (left positive),
        pedal in [-1, 1] (clipped; + throttle, - brake). Returns the step's
        ``self_aligning_torque`` [N m] (for the body's next step)."""
        return self._run(steering_wheel_angle, pedal, dt, 1)

    def advance(self, steering_wheel_angle: float, pedal: float, dt: float, n: int) -> None:
        """``n`` steps of ``dt`` [s] with the inputs held (same result as ``n`` calls of
        :meth:`step`, faster)."""
        if n > 0:
            self._run(steering_wheel_angle, pedal, dt, n)

    def kernel_arrays(self, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(constants, state, outputs): the arrays ``run_kernel`` advances in place, for a
        caller that runs the vehicle's steps of ``dt`` [s] inside its own compiled loop (the
        coupled driver fuses them with the body's). Checks dt and drops the cached state, as
        every :meth:`step` does; the caller checks the inputs (``check_inputs``)."""
        if dt != self._dt:
            if not (dt > 0.0 and math.isfinite(dt)):
                raise ValueError(f"Vehicle step: dt = {dt!r}: expected a finite number > 0")
            self._dt = dt
        self._state = None
        return self._k, self._s, self._o

    def _run(self, sw: float, pedal: float, dt: float, n: int) -> float:
        check_inputs(sw, pedal)
        k, s, o = self.kernel_arrays(dt)
        return run_kernel(k, s, o, float(sw), float(pedal), float(dt), int(n))


def check_inputs(sw: float, pedal: float) -> None:
    """Raise ValueError unless the steering-wheel angle and the pedal are numbers (not NaN)."""
    if sw != sw or pedal != pedal:
        raise ValueError(f"Vehicle step: steering {sw!r}, pedal {pedal!r}: expected numbers")


_N_OUT = 6  # road-wheel angle, steering-wheel angle, a_x, a_y, F_yf, aligning torque


@jit
def run_kernel(k, s, o, sw, pedal, dt, n):
    """n steps of dt [s] with the inputs held; state s and outputs o (Vehicle._s, _o) in place.

    Returns the self-aligning torque [N m] (o[5]).

    k = Vehicle._k (the model's constants); see the module docstring for the scheme.
    """
    L, lr, m, iz = k[0], k[1], k[2], k[3]
    dt_yy, dt_yr, dt_ry, dt_rr = dt * k[4], dt * k[5], dt * k[6], dt * k[7]
    b_y, b_r, ratio, sw_max, a_max, d_max = k[8], k[9], k[10], k[11], k[12], k[13]
    jerk_step = dt * k[14]
    v_kin, v_dyn, inv_band, sat_gain = k[15], k[16], k[17], k[18]
    if sw > sw_max:
        sw = sw_max
    elif sw < -sw_max:
        sw = -sw_max
    delta = sw / ratio
    if pedal > 1.0:
        pedal = 1.0
    elif pedal < -1.0:
        pedal = -1.0
    a_target = pedal * a_max if pedal >= 0.0 else pedal * d_max
    kin = math.tan(delta) / L  # no-slip yaw rate per unit v_x (Rajamani sec. 2.2)
    dt_bd_y = dt * b_y * delta
    dt_bd_r = dt * b_r * delta
    limited = jerk_step < math.inf
    x, y, psi, vx, vy, r, a_cmd = s[0], s[1], s[2], s[3], s[4], s[5], s[6]
    vx0 = vy0 = r0 = 0.0
    kin0 = s[7]  # tan(delta) / L at the start of the first step (previous input)
    for _ in range(n):
        # 1. longitudinal: explicit Euler on v_x, clipped at 0 (no reversing)
        if limited:
            da = a_target - a_cmd
            if da > jerk_step:
                da = jerk_step
            elif da < -jerk_step:
                da = -jerk_step
            a_cmd += da
        else:
            a_cmd = a_target
        vx0, vy0, r0 = vx, vy, r
        vx = vx0 + a_cmd * dt
        if vx < 0.0:
            vx = 0.0
        # 2. lateral (v_y, r); x_kin = (l_r, 1) v_x tan(delta) / L
        if vx >= v_dyn:  # dynamic bicycle: backward Euler on A_d x + B_d delta
            iv = 1.0 / vx
            m11 = 1.0 + dt_yy * iv  # I - dt A_d, Rajamani sec. 2.3 state matrix
            m12 = dt * vx + dt_yr * iv
            m21 = dt_ry * iv
            m22 = 1.0 + dt_rr * iv
            rhs1 = vy0 + dt_bd_y
            rhs2 = r0 + dt_bd_r
            det = m11 * m22 - m12 * m21
            vy = (rhs1 * m22 - m12 * rhs2) / det
            r = (m11 * rhs2 - m21 * rhs1) / det
        elif vx <= v_kin:  # kinematic bicycle: no-slip velocities, algebraic
            r = vx * kin
            vy = lr * r
        else:  # blend: backward Euler on lambda (A_d x + B_d delta) + (1 - lambda) x_kin'
            lam = (vx - v_kin) * inv_band
            dr_k = (1.0 - lam) * (vx * kin - vx0 * kin0)  # (1 - lambda) x_kin increment
            li = lam / vx
            m11 = 1.0 + dt_yy * li
            m12 = lam * dt * vx + dt_yr * li
            m21 = dt_ry * li
            m22 = 1.0 + dt_rr * li
            rhs1 = vy0 + lam * dt_bd_y + lr * dr_k
            rhs2 = r0 + lam * dt_bd_r + dr_k
            det = m11 * m22 - m12 * m21
            vy = (rhs1 * m22 - m12 * rhs2) / det
            r = (m11 * rhs2 - m21 * rhs1) / det
        kin0 = kin
        # 3. pose: new velocities, mid-step heading; trapezoidal v_x (exact for const a_x)
        pm = psi + 0.5 * r * dt
        psi += r * dt
        c = math.cos(pm)
        sn = math.sin(pm)
        vxm = 0.5 * (vx0 + vx)
        x += (vxm * c - vy * sn) * dt
        y += (vxm * sn + vy * c) * dt
    s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7] = x, y, psi, vx, vy, r, a_cmd, kin
    ay = (vy - vy0) / dt + vx * r  # body-frame lateral acceleration of the CG
    fyf = (lr * m * ay + iz * (r - r0) / dt) / L  # front axle force behind the motion
    o[0] = delta
    o[1] = sw
    o[2] = (vx - vx0) / dt
    o[3] = ay
    o[4] = fyf
    o[5] = sat_gain * fyf
    return o[5]
