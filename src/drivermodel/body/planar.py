"""Compiled planar dynamics of the wheel + arms and their grip constraints (the hot path).

The same multibody as ``multibody.build_model`` (the Pinocchio model, which stays the
description, the diagnostics' workspace and the tests' reference), written out for its one
shape: a wheel (revolute about z at the origin) and one or two planar 2-link arms, each
shoulder on the base. In each arm's own base frame (rotation B, possibly a mirror, and the
shoulder position p), with R(a) the planar rotation and S(x, y) = (-y, x):

    humerus CoM P1 = R(q1) c1, elbow E = R(q1) e, forearm CoM P2 = E + R(q1 + q2) c2,
    grip point G = E + R(q1 + q2) (0, -l_h);
    a point on the humerus has dP/dq = [S P, 0], on the forearm [S P, S (P - E)], and its
    acceleration at zero joint acceleration is -q1'^2 P (humerus), -q1'^2 E - (q1' + q2')^2
    (P - E) (forearm);
    M = sum_i m_i J_i^T J_i + I1 [1 0; 0 0] + I2 [1 1; 1 1]  (I about each CoM, z axis),
    nle = sum_i m_i J_i^T (Jdot_i q') + g(q),   g(q) = -sum_i m_i J_i^T g_B,

(a planar rigid body has no gyroscopic term), g_B the in-plane gravity in the arm's frame. The
wheel has M = I_w and no bias (its mass is on its axis). A held hand's constraint is the
world position of its grip point minus its rim point r (cos(theta + psi), sin(theta + psi)):
phi = B G + p - rim, phi' = J_c q', and the constrained dynamics (Pinocchio's
``constraintDynamics`` with CONTACT_3D in LOCAL_WORLD_ALIGNED, whose out-of-plane row is void)
with Baumgarte stabilisation

    M a = tau - nle + J_c^T lambda,   J_c a = -Jdot_c q' - K_d phi' - K_p phi

are solved exactly through the Delassus matrix J_c M^-1 J_c^T (at most 4 x 4). Pinocchio's
proximal solve (mu = 1e-9, 3 iterations) converges to the same solution; the tests compare
every term and the accelerations with Pinocchio's at random states.
"""

from __future__ import annotations

import math

import numpy as np

from drivermodel._jit import jit
from drivermodel.body.multibody import arm_base_placement
from drivermodel.body.muscle_set import ELBOW_IN_HUMERUS
from drivermodel.body.params import BodyParams

# per-arm geometry row (``arm_geometry``): named offsets shared by the kernels and the caller
(
    G_B00, G_B01, G_B10, G_B11,  # in-plane rotation (or mirror) B of the arm's base frame
    G_PX, G_PY,  # [m] shoulder position in the wheel plane
    G_M1, G_C1, G_I1,  # humerus: mass [kg], CoM y [m], inertia about the CoM [kg m^2]
    G_M2, G_C2, G_I2,  # forearm
    G_EX, G_EY,  # [m] elbow centre in the humerus frame
    G_LH,  # [m] elbow centre to grip point
    G_GX, G_GY,  # [m/s^2] in-plane gravity in the arm's base frame
    N_GEO,
) = range(18)  # fmt: skip

N_WORK = 18  # columns of the per-arm scratch: ``arm_terms``' 15 values, then M^-1 (3)
SOLVE_SCRATCH = (4, 10)  # the Delassus solve's scratch: up to 4 constraint rows

# per-hand grip constraint row: held (1) or free (0), rim angle psi of its rim point on the
# wheel [rad], Baumgarte K_p [1/s^2] and K_d [1/s]
C_HELD, C_PSI, C_KP, C_KD, N_CON = range(5)


def arm_geometry(p: BodyParams, n_arms: int) -> np.ndarray:
    """(n_arms, N_GEO) the geometry rows of the arms (right, then left)."""
    g_world = np.array([0.0, -p.gravity * math.cos(p.wheel_tilt)])  # in-plane (build_model)
    geo = np.zeros((n_arms, N_GEO))
    for k in range(n_arms):
        pl = arm_base_placement(p, 1 if k == 0 else -1)
        b = pl.rotation[:2, :2]
        g_b = b.T @ g_world
        geo[k, [G_B00, G_B01, G_B10, G_B11]] = b.ravel()
        geo[k, [G_PX, G_PY]] = pl.translation[:2]
        geo[k, [G_M1, G_C1, G_I1]] = (p.humerus.mass, p.humerus.com_y, p.humerus.inertia[2])
        geo[k, [G_M2, G_C2, G_I2]] = (p.forearm.mass, p.forearm.com_y, p.forearm.inertia[2])
        geo[k, [G_EX, G_EY]] = ELBOW_IN_HUMERUS
        geo[k, G_LH] = p.hand_length
        geo[k, [G_GX, G_GY]] = g_b
    return geo


@jit
def cholesky_solve(a, n, rhs, out):
    """Solve A out = rhs for the symmetric positive definite n x n block A = a[:n, :n] (its
    lower triangle read) by Cholesky, the factor overwriting that triangle; out may be rhs
    (solved in place). Returns False if a pivot is not positive (A not numerically positive
    definite; out is then not a solution). Shared by the grips' Delassus solve and the QP."""
    ok = True
    for j in range(n):
        s = a[j, j]
        for m in range(j):
            s -= a[j, m] * a[j, m]
        ok = ok and s > 0.0
        a[j, j] = math.sqrt(s) if s > 0.0 else math.nan
        for i in range(j + 1, n):
            s = a[i, j]
            for m in range(j):
                s -= a[i, m] * a[j, m]
            a[i, j] = s / a[j, j]
    for i in range(n):
        s = rhs[i]
        for m in range(i):
            s -= a[i, m] * out[m]
        out[i] = s / a[i, i]
    for i in range(n - 1, -1, -1):
        s = out[i]
        for m in range(i + 1, n):
            s -= a[m, i] * out[m]
        out[i] = s / a[i, i]
    return ok


@jit
def arm_ik_kernel(tx, ty, base, trans, arm, ex, ey, lh, out, row):
    """Closed-form IK of one arm (elbow-flexion-positive branch) into out[row].

    Returns False if the target is out of reach.
    """
    dx = tx - trans[arm, 0]
    dy = ty - trans[arm, 1]
    px = base[arm, 0, 0] * dx + base[arm, 1, 0] * dy  # base^T (target - shoulder)
    py = base[arm, 0, 1] * dx + base[arm, 1, 1] * dy
    a_c = -ey * lh  # e . R(q2) h = a_c cos q2 + b_s sin q2, h = (0, -lh)
    b_s = ex * lh
    k = 0.5 * (px * px + py * py - ex * ex - ey * ey - lh * lh)
    amp = math.hypot(a_c, b_s)
    if abs(k) > amp:
        return False
    q2 = math.atan2(b_s, a_c) + math.acos(k / amp)
    wx = ex + lh * math.sin(q2)
    wy = ey - lh * math.cos(q2)
    q1 = math.atan2(py, px) - math.atan2(wy, wx)
    out[row, 0] = math.atan2(math.sin(q1), math.cos(q1))
    out[row, 1] = q2
    return True


@jit
def arm_terms(q1, q2, v1, v2, geo, k, out):
    """One arm's terms in its base frame into out[0:17]:

    M (m11, m12, m22), nle (2), g (2), grip point G (2), its Jacobian (j11, j12, j21, j22:
    rows x, y; columns q1, q2) and its acceleration at zero joint acceleration (2).
    """
    c1, s1 = math.cos(q1), math.sin(q1)
    c12, s12 = math.cos(q1 + q2), math.sin(q1 + q2)
    m1, cy1, m2, cy2 = geo[k, G_M1], geo[k, G_C1], geo[k, G_M2], geo[k, G_C2]
    ex, ey, lh = geo[k, G_EX], geo[k, G_EY], geo[k, G_LH]
    gx, gy = geo[k, G_GX], geo[k, G_GY]
    w1 = v1
    w2 = v1 + v2
    # humerus CoM P1 = R(q1) (0, cy1); dP1/dq1 = S P1
    p1x, p1y = -s1 * cy1, c1 * cy1
    a11, a21 = -p1y, p1x
    # elbow E = R(q1) e; forearm CoM P2 = E + R(q1 + q2) (0, cy2)
    elx, ely = c1 * ex - s1 * ey, s1 * ex + c1 * ey
    d2x, d2y = -s12 * cy2, c12 * cy2
    p2x, p2y = elx + d2x, ely + d2y
    b11, b21 = -p2y, p2x  # dP2/dq1 = S P2
    b12, b22 = -d2y, d2x  # dP2/dq2 = S (P2 - E)
    i1, i2 = geo[k, G_I1], geo[k, G_I2]
    out[0] = m1 * (a11 * a11 + a21 * a21) + m2 * (b11 * b11 + b21 * b21) + i1 + i2
    out[1] = m2 * (b11 * b12 + b21 * b22) + i2
    out[2] = m2 * (b12 * b12 + b22 * b22) + i2
    # accelerations at zero joint acceleration (Coriolis and centrifugal)
    h1x, h1y = -w1 * w1 * p1x, -w1 * w1 * p1y
    h2x = -w1 * w1 * elx - w2 * w2 * d2x
    h2y = -w1 * w1 * ely - w2 * w2 * d2y
    g1 = -(m1 * (a11 * gx + a21 * gy) + m2 * (b11 * gx + b21 * gy))
    g2 = -m2 * (b12 * gx + b22 * gy)
    out[3] = m1 * (a11 * h1x + a21 * h1y) + m2 * (b11 * h2x + b21 * h2y) + g1
    out[4] = m2 * (b12 * h2x + b22 * h2y) + g2
    out[5] = g1
    out[6] = g2
    # grip point G = E + R(q1 + q2) (0, -lh)
    dgx, dgy = s12 * lh, -c12 * lh
    out[7] = elx + dgx
    out[8] = ely + dgy
    out[9] = -out[8]  # dG/dq1 = S G
    out[10] = -dgy  # dG/dq2 = S (G - E)
    out[11] = out[7]
    out[12] = dgx
    out[13] = -w1 * w1 * elx - w2 * w2 * dgx
    out[14] = -w1 * w1 * ely - w2 * w2 * dgy


@jit
def world_terms(q, v, geo, inertia, work, m_full, nle, g, jac, acc, pos):
    """Pinocchio's quantities of the whole body at (q, v), in the wheel plane.

    inertia: the wheel's [kg m^2]; m_full, nle, g: the joint-space mass matrix (both
    triangles), bias and gravity [SI]; per arm k: jac[k] the grip point's (2, nv) Jacobian
    (world x, y rows, LOCAL_WORLD_ALIGNED), acc[k] its classical acceleration at zero joint
    acceleration, pos[k] its position [m].
    ``work`` is (n_arms, N_WORK) scratch.
    """
    n_arms = geo.shape[0]
    nv = q.shape[0]
    for i in range(nv):
        nle[i] = 0.0
        g[i] = 0.0
        for j in range(nv):
            m_full[i, j] = 0.0
    for k in range(n_arms):
        for j in range(nv):
            jac[k, 0, j] = 0.0
            jac[k, 1, j] = 0.0
    m_full[0, 0] = inertia
    for k in range(n_arms):
        c = 1 + 2 * k
        w = work[k]
        arm_terms(q[c], q[c + 1], v[c], v[c + 1], geo, k, w)
        m_full[c, c] = w[0]
        m_full[c, c + 1] = w[1]
        m_full[c + 1, c] = w[1]
        m_full[c + 1, c + 1] = w[2]
        nle[c], nle[c + 1] = w[3], w[4]
        g[c], g[c + 1] = w[5], w[6]
        b00, b01, b10, b11 = geo[k, G_B00], geo[k, G_B01], geo[k, G_B10], geo[k, G_B11]
        pos[k, 0] = b00 * w[7] + b01 * w[8] + geo[k, G_PX]
        pos[k, 1] = b10 * w[7] + b11 * w[8] + geo[k, G_PY]
        jac[k, 0, c] = b00 * w[9] + b01 * w[11]
        jac[k, 0, c + 1] = b00 * w[10] + b01 * w[12]
        jac[k, 1, c] = b10 * w[9] + b11 * w[11]
        jac[k, 1, c + 1] = b10 * w[10] + b11 * w[12]
        acc[k, 0] = b00 * w[13] + b01 * w[14]
        acc[k, 1] = b10 * w[13] + b11 * w[14]


@jit
def constrained_acceleration(q, v, tau, geo, con, radius, inertia, work, sol, out):
    """Joint accelerations out [rad/s^2] of the constrained dynamics (module docstring).

    con: (n_arms, N_CON) grip rows; inertia: the wheel's [kg m^2]; work (n_arms, N_WORK) and
    sol ``SOLVE_SCRATCH`` scratch (preallocated: nothing is allocated per step).
    """
    n_arms = geo.shape[0]
    theta, theta_dot = q[0], v[0]
    # unconstrained accelerations a0 = M^-1 (tau - nle), per block; keep each arm's M^-1
    out[0] = tau[0] / inertia
    minv = work[:, 15:18]
    for k in range(n_arms):
        c = 1 + 2 * k
        w = work[k]
        arm_terms(q[c], q[c + 1], v[c], v[c + 1], geo, k, w)
        det = w[0] * w[2] - w[1] * w[1]
        i11, i12, i22 = w[2] / det, -w[1] / det, w[0] / det
        minv[k, 0], minv[k, 1], minv[k, 2] = i11, i12, i22
        r1, r2 = tau[c] - w[3], tau[c + 1] - w[4]
        out[c] = i11 * r1 + i12 * r2
        out[c + 1] = i12 * r1 + i22 * r2
    # constraint rows of the held hands: J_c = [-S rim | B dG/dq], rhs = -gamma - K_d phi' - K_p phi
    n_c = 0
    rows_k = sol[:, 0]  # the hand of each row
    jw = sol[:, 1]  # wheel column
    ja = sol[:, 2:4]  # the hand's arm columns
    rhs = sol[:, 4]
    lam = sol[:, 5]
    for k in range(n_arms):
        if con[k, C_HELD] == 0.0:
            continue
        c = 1 + 2 * k
        w = work[k]
        b00, b01, b10, b11 = geo[k, G_B00], geo[k, G_B01], geo[k, G_B10], geo[k, G_B11]
        ang = theta + con[k, C_PSI]
        rx, ry = radius * math.cos(ang), radius * math.sin(ang)
        gx = b00 * w[7] + b01 * w[8] + geo[k, G_PX]
        gy = b10 * w[7] + b11 * w[8] + geo[k, G_PY]
        jx1, jx2 = b00 * w[9] + b01 * w[11], b00 * w[10] + b01 * w[12]
        jy1, jy2 = b10 * w[9] + b11 * w[11], b10 * w[10] + b11 * w[12]
        ax = b00 * w[13] + b01 * w[14] + theta_dot * theta_dot * rx  # gamma = Jdot_c q'
        ay = b10 * w[13] + b11 * w[14] + theta_dot * theta_dot * ry
        kp, kd = con[k, C_KP], con[k, C_KD]
        for d in range(2):
            if d == 0:
                jwh, j1, j2, e, gam = ry, jx1, jx2, gx - rx, ax
            else:
                jwh, j1, j2, e, gam = -rx, jy1, jy2, gy - ry, ay
            e_dot = jwh * theta_dot + j1 * v[c] + j2 * v[c + 1]
            rows_k[n_c] = k
            jw[n_c] = jwh
            ja[n_c, 0], ja[n_c, 1] = j1, j2
            # J_c a0 subtracted: the rhs of the Delassus system
            rhs[n_c] = -gam - kd * e_dot - kp * e - (jwh * out[0] + j1 * out[c] + j2 * out[c + 1])
            n_c += 1
    if n_c == 0:
        return
    # Delassus D = J_c M^-1 J_c^T (wheel block 1/I_w; arm blocks M^-1)
    dmat = sol[:, 6:10]
    for i in range(n_c):
        ki = int(rows_k[i])
        for j in range(n_c):
            kj = int(rows_k[j])
            val = jw[i] * jw[j] / inertia
            if ki == kj:
                i11, i12, i22 = minv[ki, 0], minv[ki, 1], minv[ki, 2]
                a1 = i11 * ja[j, 0] + i12 * ja[j, 1]
                a2 = i12 * ja[j, 0] + i22 * ja[j, 1]
                val += ja[i, 0] * a1 + ja[i, 1] * a2
            dmat[i, j] = val
    cholesky_solve(dmat, n_c, rhs, lam)  # D lambda = rhs (D symmetric positive definite)
    # a = a0 + M^-1 J_c^T lambda
    fw = 0.0
    for i in range(n_c):
        fw += jw[i] * lam[i]
        k = int(rows_k[i])
        c = 1 + 2 * k
        f1, f2 = ja[i, 0] * lam[i], ja[i, 1] * lam[i]
        out[c] += minv[k, 0] * f1 + minv[k, 1] * f2
        out[c + 1] += minv[k, 1] * f1 + minv[k, 2] * f2
    out[0] += fw / inertia


@jit
def hand_positions(q, geo, out):
    """(n_arms, 2) world positions [m] of the grip points at configuration q."""
    for k in range(geo.shape[0]):
        c = 1 + 2 * k
        q1, q12 = q[c], q[c] + q[c + 1]
        c1, s1 = math.cos(q1), math.sin(q1)
        ex, ey, lh = geo[k, G_EX], geo[k, G_EY], geo[k, G_LH]
        gx = c1 * ex - s1 * ey + math.sin(q12) * lh  # G = R(q1) e + R(q1 + q2) (0, -lh)
        gy = s1 * ex + c1 * ey - math.cos(q12) * lh
        out[k, 0] = geo[k, G_B00] * gx + geo[k, G_B01] * gy + geo[k, G_PX]
        out[k, 1] = geo[k, G_B10] * gx + geo[k, G_B11] * gy + geo[k, G_PY]
