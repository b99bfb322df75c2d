"""Musculotendon paths: lengths l(q), velocities and moment arms R = -(dl/dq)^T (eq 5-6).

A path is a polyline of points fixed on the bodies of one planar arm (base, humerus, forearm),
optionally wrapping one segment over a circle (a planar wrap cylinder). Lengths come from the
geometry; the derivative L = dl/dq is exact: each straight segment contributes
u . (dQ/dq - dP/dq) with u its unit vector, and a wrapped segment contributes the same terms
for its two tangent lines, the tangent points moving with the circle's body (envelope
theorem: the sliding of the tangent points does not change the length to first order).
A wrap is active while the straight segment would cross the circle (unsided) or pass it on
the wrong side (sided), with the perpendicular foot of the centre inside the segment.
The tests check L against finite differences of l(q).
"""

from __future__ import annotations

import hashlib
import math
import os
import zipfile
from dataclasses import dataclass
from io import BytesIO
from pathlib import Path

import numpy as np

from drivermodel._jit import jit, source_digest
from drivermodel.body.muscle_set import ELBOW_IN_HUMERUS, MuscleSpec
from drivermodel.io import atomic_write_bytes

NOT_PULLEY = -(10**6)  # w_turns sentinel of an ordinary (non-pulley) wrap

# rows of ``MusclePaths.kernel_blocks()``: named offsets shared by the fused kernel and caller
PI_PT_BODY, PI_SEG_A, PI_SEG_B, PI_SEG_M, PI_SEG_W, PI_W_BODY, PI_W_SIDE, PI_W_TURNS = range(8)
PF_PT_X, PF_PT_Y, PF_W_CX, PF_W_CY, PF_W_R, PF_ELBOW = range(6)  # PF_ELBOW: (x, y, 0, ...)


@dataclass(frozen=True)
class PackedPaths:
    """The muscle paths of one arm as flat arrays for the kernel."""

    pt_body: np.ndarray  # (P,) int64 body of each point
    pt_xy: np.ndarray  # (P, 2) [m] point in its body frame
    seg_a: np.ndarray  # (S,) int64 first point of each segment
    seg_b: np.ndarray  # (S,) int64 second point
    seg_m: np.ndarray  # (S,) int64 muscle of each segment
    seg_w: np.ndarray  # (S,) int64 wrap index or -1
    w_body: np.ndarray  # (W,) int64
    w_c: np.ndarray  # (W, 2) [m] circle centre in its body frame
    w_r: np.ndarray  # (W,) [m]
    w_side: np.ndarray  # (W,) int64
    w_turns: np.ndarray  # (W,) int64: NOT_PULLEY, else whole turns of the origin angle
    elbow: np.ndarray  # (2,) [m] elbow centre in the humerus frame
    n_muscles: int


def pack_paths(muscles: tuple[MuscleSpec, ...]) -> PackedPaths:
    """Flatten the muscle paths of one arm."""
    pt_body, pt_xy, seg_a, seg_b, seg_m, seg_w = [], [], [], [], [], []
    w_body, w_c, w_r, w_side, w_turns = [], [], [], [], []
    for m_idx, m in enumerate(muscles):
        first = len(pt_body)
        for body, x, y in m.points:
            pt_body.append(body)
            pt_xy.append((x, y))
        for k in range(len(m.points) - 1):
            seg_a.append(first + k)
            seg_b.append(first + k + 1)
            seg_m.append(m_idx)
            if m.wrap is not None and m.wrap.segment == k:
                seg_w.append(len(w_body))
                w_body.append(m.wrap.body)
                w_c.append(m.wrap.centre)
                w_r.append(m.wrap.radius)
                w_side.append(m.wrap.side)
                if m.wrap.pulley:
                    a_body, b_body = m.points[k][0], m.points[k + 1][0]
                    if (a_body, b_body, m.wrap.body, m.wrap.centre) != (0, 1, 0, (0.0, 0.0)):
                        raise ValueError(
                            f"{m.name}: a pulley spans base -> humerus at the shoulder"
                        )
                    if m.wrap.side == 0:
                        raise ValueError(f"{m.name}: a pulley needs a side (+1 or -1)")
                w_turns.append(m.wrap.turns if m.wrap.pulley else NOT_PULLEY)
            else:
                seg_w.append(-1)
    i64 = np.int64
    return PackedPaths(
        np.asarray(pt_body, i64),
        np.asarray(pt_xy, float),
        np.asarray(seg_a, i64),
        np.asarray(seg_b, i64),
        np.asarray(seg_m, i64),
        np.asarray(seg_w, i64),
        np.asarray(w_body, i64),
        np.asarray(w_c, float).reshape(-1, 2),
        np.asarray(w_r, float),
        np.asarray(w_side, i64),
        np.asarray(w_turns, i64),
        np.asarray(ELBOW_IN_HUMERUS, float),
        len(muscles),
    )


@jit
def _point(body, x, y, c0, s0, c01, s01, ex, ey):
    """World (arm-base) position of a body-fixed point."""
    if body == 0:
        return x, y
    if body == 1:
        return c0 * x - s0 * y, s0 * x + c0 * y
    return ex + c01 * x - s01 * y, ey + s01 * x + c01 * y


@jit
def _seg_derivative(px, py, pb, qx, qy, qb, ex, ey, out, row):
    """Add a straight segment P->Q's length and its dl/dq to out[row]; return its length."""
    dx = qx - px
    dy = qy - py
    ln = math.sqrt(dx * dx + dy * dy)
    ux = dx / ln
    uy = dy / ln
    # dX/dq0 = z x (X - shoulder) for points on humerus/forearm; dX/dq1 = z x (X - elbow)
    if qb >= 1:
        out[row, 0] += ux * (-qy) + uy * qx
    if pb >= 1:
        out[row, 0] -= ux * (-py) + uy * px
    if qb == 2:
        out[row, 1] += ux * (-(qy - ey)) + uy * (qx - ex)
    if pb == 2:
        out[row, 1] -= ux * (-(py - ey)) + uy * (px - ex)
    return ln


@jit
def path_kernel(
    q,
    qd,
    pt_body,
    pt_x,
    pt_y,
    seg_a,
    seg_b,
    seg_m,
    seg_w,
    w_body,
    w_cx,
    w_cy,
    w_r,
    w_side,
    w_turns,
    elbow_x,
    elbow_y,
    n_m,
    out_l,
    out_v,
    out_L,
):
    """l(q) [m], dl/dt [m/s] and L = dl/dq [m/rad] for every arm (rows arm-major).

    q, qd: (n_arms, 2) shoulder/elbow angles [rad] and rates [rad/s] in each arm's own frame.
    """
    n_arms = q.shape[0]
    n_p = pt_body.shape[0]
    px = np.empty(n_p)
    py = np.empty(n_p)
    two_pi = 2.0 * math.pi
    for arm in range(n_arms):
        c0 = math.cos(q[arm, 0])
        s0 = math.sin(q[arm, 0])
        c01 = math.cos(q[arm, 0] + q[arm, 1])
        s01 = math.sin(q[arm, 0] + q[arm, 1])
        ex = c0 * elbow_x - s0 * elbow_y
        ey = s0 * elbow_x + c0 * elbow_y
        for i in range(n_p):
            px[i], py[i] = _point(pt_body[i], pt_x[i], pt_y[i], c0, s0, c01, s01, ex, ey)
        base = arm * n_m
        for m in range(n_m):
            out_l[base + m] = 0.0
            out_L[base + m, 0] = 0.0
            out_L[base + m, 1] = 0.0
        for s in range(seg_a.shape[0]):
            ia = seg_a[s]
            ib = seg_b[s]
            row = base + seg_m[s]
            ax, ay, ab = px[ia], py[ia], pt_body[ia]
            bx, by, bb = px[ib], py[ib], pt_body[ib]
            w = seg_w[s]
            wrapped = False
            sigma = 1.0
            cx = cy = rho = da = db = 0.0
            if w >= 0 and w_turns[w] != NOT_PULLEY:
                # shoulder pulley (centre at the joint): with the insertion's angle unwrapped by
                # the joint angle, the wrap angle is sigma (th_B - th_A) - gamma_A - gamma_B
                rho = w_r[w]
                sigma = float(w_side[w])
                da = math.hypot(ax, ay)
                bl_x = pt_x[ib]
                bl_y = pt_y[ib]
                db = math.hypot(bl_x, bl_y)
                th_a = math.atan2(ay, ax) + two_pi * w_turns[w]
                th_b = math.atan2(bl_y, bl_x) + q[arm, 0]
                arc = sigma * (th_b - th_a) - math.acos(rho / da) - math.acos(rho / db)
                if arc > 0.0:
                    out_l[row] += math.sqrt(da * da - rho * rho) + math.sqrt(db * db - rho * rho)
                    out_l[row] += rho * arc
                    out_L[row, 0] += rho * sigma
                else:
                    out_l[row] += _seg_derivative(ax, ay, ab, bx, by, bb, ex, ey, out_L, row)
                continue
            if w >= 0:
                cx, cy = _point(w_body[w], w_cx[w], w_cy[w], c0, s0, c01, s01, ex, ey)
                rho = w_r[w]
                dx = bx - ax
                dy = by - ay
                ln2 = dx * dx + dy * dy
                ln = math.sqrt(ln2)
                dist = (dx * (cy - ay) - dy * (cx - ax)) / ln  # > 0: centre left of A->B
                da = math.sqrt((ax - cx) * (ax - cx) + (ay - cy) * (ay - cy))  # |A - C|
                db = math.sqrt((bx - cx) * (bx - cx) + (by - cy) * (by - cy))
                if da > rho and db > rho:
                    if w_side[w] == 0:
                        t = ((cx - ax) * dx + (cy - ay) * dy) / ln2
                        if abs(dist) < rho and 0.0 < t < 1.0:
                            wrapped = True
                            sigma = 1.0 if dist >= 0.0 else -1.0
                    else:  # sided: wrap while the segment would pass the circle's wrong side
                        sigma = float(w_side[w])
                        t = ((cx - ax) * dx + (cy - ay) * dy) / ln2
                        if sigma * dist < rho and 0.0 < t < 1.0:
                            wrapped = True
            if not wrapped:
                out_l[row] += _seg_derivative(ax, ay, ab, bx, by, bb, ex, ey, out_L, row)
                continue
            # tangent points: the path runs A -> T1, around the circle (CCW if sigma=+1), T2 -> B.
            # T1 = C + rho R(sigma beta_A) (A - C) / |A - C|, cos beta_A = rho / |A - C| (the
            # tangent's right angle at T1); T2 likewise from B with R(-sigma beta_B); the arc is
            # the angle from T1 to T2 about C, counted in the sense sigma, in [0, 2 pi)
            ca, cb = rho / da, rho / db
            sa, sb = sigma * math.sqrt(1.0 - ca * ca), sigma * math.sqrt(1.0 - cb * cb)
            uax, uay = (ax - cx) / da, (ay - cy) / da
            ubx, uby = (bx - cx) / db, (by - cy) / db
            e1x, e1y = uax * ca - uay * sa, uay * ca + uax * sa
            e2x, e2y = ubx * cb + uby * sb, uby * cb - ubx * sb
            arc = sigma * math.atan2(e1x * e2y - e1y * e2x, e1x * e2x + e1y * e2y)
            if arc < 0.0:
                arc += two_pi
            t1x = cx + rho * e1x
            t1y = cy + rho * e1y
            t2x = cx + rho * e2x
            t2y = cy + rho * e2y
            wb = w_body[w]
            out_l[row] += _seg_derivative(ax, ay, ab, t1x, t1y, wb, ex, ey, out_L, row)
            out_l[row] += rho * arc
            out_l[row] += _seg_derivative(t2x, t2y, wb, bx, by, bb, ex, ey, out_L, row)
        for m in range(n_m):
            r = base + m
            out_v[r] = out_L[r, 0] * qd[arm, 0] + out_L[r, 1] * qd[arm, 1]


def path_args(p: PackedPaths) -> tuple:
    """The kernel's geometry arguments (contiguous copies)."""
    c = np.ascontiguousarray
    return (
        p.pt_body,
        c(p.pt_xy[:, 0]),
        c(p.pt_xy[:, 1]),
        p.seg_a,
        p.seg_b,
        p.seg_m,
        p.seg_w,
        p.w_body,
        c(p.w_c[:, 0]),
        c(p.w_c[:, 1]),
        p.w_r,
        p.w_side,
        p.w_turns,
        float(p.elbow[0]),
        float(p.elbow[1]),
        p.n_muscles,
    )


class MusclePaths:
    """The path geometry of ``n_arms`` identical (mirrored) arms; preallocated outputs."""

    def __init__(
        self,
        muscles: tuple[MuscleSpec, ...],
        n_arms: int,
        length: np.ndarray | None = None,
        velocity: np.ndarray | None = None,
    ) -> None:
        self.packed = pack_paths(muscles)
        n = n_arms * len(muscles)
        self.length = np.zeros(n) if length is None else length  # [m]
        self.velocity = np.zeros(n) if velocity is None else velocity  # [m/s]
        self.dl_dq = np.zeros((n, 2))  # [m/rad] rows arm-major, columns (shoulder, elbow)
        p = self.packed
        self._args = path_args(p)

    def update(self, q_arms: np.ndarray, qd_arms: np.ndarray) -> None:
        """Recompute lengths, velocities and dl/dq at (n_arms, 2) joint angles and rates."""
        path_kernel(q_arms, qd_arms, *self._args, self.length, self.velocity, self.dl_dq)

    def kernel_blocks(self) -> tuple[np.ndarray, np.ndarray]:
        """The geometry packed as one int and one float block for a fused kernel.

        ints (8, K), rows ``PI_*``: pt_body, seg_a, seg_b, seg_m, seg_w, w_body, w_side,
        w_turns; floats (6, K), rows ``PF_*``: pt_x, pt_y, w_cx, w_cy, w_r, (elbow_x, elbow_y,
        0...).
        """
        p = self.packed
        k = max(len(p.pt_body), len(p.seg_a), len(p.w_body), 2)
        ints = np.zeros((8, k), np.int64)
        floats = np.zeros((6, k))
        for row, arr in (
            (PI_PT_BODY, p.pt_body),
            (PI_SEG_A, p.seg_a),
            (PI_SEG_B, p.seg_b),
            (PI_SEG_M, p.seg_m),
            (PI_SEG_W, p.seg_w),
            (PI_W_BODY, p.w_body),
            (PI_W_SIDE, p.w_side),
            (PI_W_TURNS, p.w_turns),
        ):
            ints[row, : len(arr)] = arr
        for row, arr in (
            (PF_PT_X, p.pt_xy[:, 0]),
            (PF_PT_Y, p.pt_xy[:, 1]),
            (PF_W_CX, p.w_c[:, 0]),
            (PF_W_CY, p.w_c[:, 1]),
            (PF_W_R, p.w_r),
        ):
            floats[row, : len(arr)] = arr
        floats[PF_ELBOW, :2] = p.elbow
        return ints, floats


# ---------------------------------------------------------------------------- path tables
# ``muscle_paths = "table"`` (issue 17): l(q) from a table in each arm's (shoulder, elbow)
# angles instead of the wrap geometry at every body step, as multidimensional-spline MTU
# kinematics do (Sartori, Reggiani, van den Bogert & Lloyd 2012, J Biomech 45(3):595-601) and
# OpenSim 4.5's FunctionBasedPath. Bicubic Hermite interpolation on a uniform grid of step h,
# from the exact l and dl/dq of ``path_kernel`` at each node and the cross derivative
# d2l/dq0 dq1 by central differences of the exact dl/dq. The moment arms are the interpolant's
# own derivative (l and R = -dl/dq stay consistent). Error O(h^4) where l is smooth, O(h) in
# the moment arm across a wrap's onset (l is C1 there); against the geometry at 1 degree:
# lengths within 0.07 um and moment arms within 0.023 mm of the largest, 61 mm, over the whole
# box, where l(q) has no jump (``analysis/path_tables.py``).

#: the table's box [rad]: shoulder 40-160 deg, elbow 5-155 deg (both arms of the benchmark's
#: coupled turns stay within 58-143 and 18-141 deg); outside it the body uses the geometry
TABLE_BOX = (math.radians(40.0), math.radians(160.0), math.radians(5.0), math.radians(155.0))
# the table's header (floats): box [rad] and grid step [rad]
TH_LO0, TH_HI0, TH_LO1, TH_HI1, TH_STEP, N_TH = range(6)

#: the tables of this process by geometry, step and box: ((nodes, valid), header)
_TABLES: dict[tuple, tuple[tuple[np.ndarray, np.ndarray], np.ndarray]] = {}


#: a cell is left to the geometry where the table, at its centre or an edge's midpoint, is off
#: the geometry by more than these: the jumps of l(q) where a path point enters a wrap circle
#: (the triceps at ~146.5 deg of elbow flexion) would otherwise be smoothed over
CELL_TOL_LENGTH = 1e-6  # [m]
CELL_TOL_MOMENT_ARM = 1e-4  # [m]


def path_table(
    paths: MusclePaths, step: float, box: tuple[float, float, float, float] = TABLE_BOX
) -> tuple[tuple[np.ndarray, np.ndarray], np.ndarray]:
    """The path table of one arm's muscles, ((nodes, valid), header): nodes (n0, n1, M, 4)
    [m, m/rad, m/rad, m/rad^2] (l, dl/dq0, dl/dq1, d2l/dq0 dq1 on the grid of ``step`` [rad]
    over ``box`` [rad]), valid (n0 - 1, n1 - 1) uint8 (1: the cell is interpolated; 0: within
    ``CELL_TOL_*`` of the geometry it is not, so the geometry is used there) and the header
    (``TH_*``). Built once for each geometry, step and box (``_build_table``, ~0.2 s) and
    kept on disk beside the compiled kernels, so that later processes load it (~1 ms)."""
    p = paths.packed
    geometry = tuple(
        (a.dtype.str, a.shape, a.tobytes()) if isinstance(a, np.ndarray) else a
        for a in path_args(p)
    )
    key = (geometry, float(step), tuple(float(b) for b in box))
    if key in _TABLES:
        return _TABLES[key]
    lo0, hi0, lo1, hi1 = box
    n0 = int(math.ceil((hi0 - lo0) / step - 1e-9)) + 1
    n1 = int(math.ceil((hi1 - lo1) / step - 1e-9)) + 1
    g0, g1 = lo0 + step * np.arange(n0), lo1 + step * np.arange(n1)
    header = np.array([lo0, g0[-1], lo1, g1[-1], step])
    file = _table_file(key)
    table = _load_table(file, (n0, n1, p.n_muscles), header) if file is not None else None
    if table is None:
        table = _build_table(p, g0, g1, header)
        if file is not None:
            _save_table(file, *table, header)
    _TABLES[key] = (table, header)
    return _TABLES[key]


def _build_table(
    p: PackedPaths, g0: np.ndarray, g1: np.ndarray, header: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """(nodes, valid) of ``path_table`` on the grid g0 x g1 [rad] from the geometry (~0.2 s)."""
    m, step = p.n_muscles, header[TH_STEP]
    length, dl = path_geometry(p, np.stack(np.meshgrid(g0, g1, indexing="ij"), -1))
    f0, f1 = dl[..., 0], dl[..., 1]
    f01 = 0.5 * (np.gradient(f0, step, axis=1) + np.gradient(f1, step, axis=0))
    nodes = np.ascontiguousarray(np.stack([length, f0, f1, f01], -1))
    valid = np.ones((len(g0) - 1, len(g1) - 1), np.uint8)
    # check each cell at its centre and its edges' midpoints against the geometry
    c0, c1 = 0.5 * (g0[:-1] + g0[1:]), 0.5 * (g1[:-1] + g1[1:])
    bad = np.zeros(valid.shape, bool)
    for a, b in ((c0, c1), (g0[:-1], c1), (g0[1:], c1), (c0, g1[:-1]), (c0, g1[1:])):
        q = np.stack(np.meshgrid(a, b, indexing="ij"), -1)
        lg, dg = path_geometry(p, q)
        flat = np.ascontiguousarray(q.reshape(-1, 2))
        k = len(flat)
        lt, vt, dt = np.zeros(k * m), np.zeros(k * m), np.zeros((k * m, 2))
        table_path_kernel(flat, np.zeros_like(flat), nodes, valid, header, lt, vt, dt)
        bad |= (np.abs(lt.reshape(lg.shape) - lg) > CELL_TOL_LENGTH).any(-1)
        bad |= (np.abs(dt.reshape(dg.shape) - dg) > CELL_TOL_MOMENT_ARM).any((-1, -2))
    valid[bad] = 0
    return nodes, valid


def _table_file(key: tuple) -> Path | None:
    """Where the table of ``key`` is kept on disk: beside the compiled kernels
    (``NUMBA_CACHE_DIR``, ``drivermodel._jit``), named by a hash of the key and of the
    package's source (a change of either is a new file); None without a cache folder."""
    root = os.environ.get("NUMBA_CACHE_DIR", "")
    if not root:
        return None
    digest = hashlib.sha256(source_digest().encode())
    digest.update(repr(key).encode())
    return Path(root) / "path_tables" / f"{digest.hexdigest()[:32]}.npz"


def _load_table(
    file: Path, shape: tuple[int, int, int], header: np.ndarray
) -> tuple[np.ndarray, np.ndarray] | None:
    """(nodes, valid) from ``file`` if it holds a table of this grid (``shape`` = nodes per
    angle and muscles, the same ``header``), else None (missing, damaged or foreign: rebuilt)."""
    n0, n1, m = shape
    try:
        with np.load(file, allow_pickle=False) as f:
            nodes, valid, h = f["nodes"], f["valid"], f["header"]
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile):
        return None
    if (
        nodes.dtype != np.float64
        or nodes.shape != (n0, n1, m, 4)
        or valid.dtype != np.uint8
        or valid.shape != (n0 - 1, n1 - 1)
        or not np.array_equal(h, header)
    ):
        return None
    return np.ascontiguousarray(nodes), np.ascontiguousarray(valid)


def _save_table(file: Path, nodes: np.ndarray, valid: np.ndarray, header: np.ndarray) -> None:
    """Write the table to ``file`` whole or not at all (``io.atomic_write_bytes``: processes
    that build the same table at once each replace it with the same bytes), readable by the
    other users of a shared cache. A folder that cannot be written is no error: the next
    process builds the table again."""
    buf = BytesIO()
    np.savez(buf, nodes=nodes, valid=valid, header=header)
    try:
        file.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(file, buf.getvalue())
        os.chmod(file, 0o644)
    except OSError:
        pass


def path_geometry(p: PackedPaths, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``path_kernel``'s l (..., M) [m] and dl/dq (..., M, 2) [m/rad] at any number of joint
    angles q (..., 2) [rad] of one arm (the table's nodes and checks; the analysis)."""
    shape, m = q.shape[:-1], p.n_muscles
    flat = np.ascontiguousarray(q.reshape(-1, 2))
    k = len(flat)
    length, vel, dl = np.zeros(k * m), np.zeros(k * m), np.zeros((k * m, 2))
    path_kernel(flat, np.zeros_like(flat), *path_args(p), length, vel, dl)
    return length.reshape(*shape, m), dl.reshape(*shape, m, 2)


@jit
def _hermite(t):
    """Cubic Hermite basis on [0, 1] (h00, h10, h01, h11) and its derivatives."""
    t2 = t * t
    t3 = t2 * t
    return (
        2.0 * t3 - 3.0 * t2 + 1.0, t3 - 2.0 * t2 + t, -2.0 * t3 + 3.0 * t2, t3 - t2,
        6.0 * t2 - 6.0 * t, 3.0 * t2 - 4.0 * t + 1.0, -6.0 * t2 + 6.0 * t, 3.0 * t2 - 2.0 * t,
    )  # fmt: skip


@jit
def table_path_kernel(q, qd, nodes, valid, th, out_l, out_v, out_L):
    """``path_kernel``'s outputs from the table (``path_table``): l [m], dl/dt [m/s] and
    L = dl/dq [m/rad] for every arm (rows arm-major), if every arm's (shoulder, elbow) is in
    a valid cell of the table's box; returns whether it was (if not, it wrote nothing)."""
    n_arms = q.shape[0]
    n0, n1, n_m = nodes.shape[0], nodes.shape[1], nodes.shape[2]
    h = th[TH_STEP]
    for arm in range(n_arms):
        a0, a1 = q[arm, 0], q[arm, 1]
        if not (th[TH_LO0] <= a0 <= th[TH_HI0] and th[TH_LO1] <= a1 <= th[TH_HI1]):
            return False
        i = min(int((a0 - th[TH_LO0]) / h), n0 - 2)
        j = min(int((a1 - th[TH_LO1]) / h), n1 - 2)
        if valid[i, j] == 0:
            return False
    for arm in range(n_arms):
        x = (q[arm, 0] - th[TH_LO0]) / h
        y = (q[arm, 1] - th[TH_LO1]) / h
        i = min(int(x), n0 - 2)
        j = min(int(y), n1 - 2)
        hx = _hermite(x - i)  # weights of the corners i (0, 1: value, slope) and i + 1 (2, 3)
        hy = _hermite(y - j)
        base = arm * n_m
        for m in range(n_m):
            val = 0.0
            dx = 0.0
            dy = 0.0
            for c in range(4):  # corners (i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)
                ci = c % 2
                cj = c // 2
                f = nodes[i + ci, j + cj, m]
                ax, bx, dax, dbx = hx[2 * ci], hx[2 * ci + 1], hx[4 + 2 * ci], hx[5 + 2 * ci]
                ay, by, day, dby = hy[2 * cj], hy[2 * cj + 1], hy[4 + 2 * cj], hy[5 + 2 * cj]
                f0 = h * f[1]
                f1 = h * f[2]
                f01 = h * h * f[3]
                val += f[0] * ax * ay + f0 * bx * ay + f1 * ax * by + f01 * bx * by
                dx += f[0] * dax * ay + f0 * dbx * ay + f1 * dax * by + f01 * dbx * by
                dy += f[0] * ax * day + f0 * bx * day + f1 * ax * dby + f01 * bx * dby
            r = base + m
            out_l[r] = val
            out_L[r, 0] = dx / h
            out_L[r, 1] = dy / h
            out_v[r] = out_L[r, 0] * qd[arm, 0] + out_L[r, 1] * qd[arm, 1]
    return True
