"""Benchmark of the body: closed-loop real-time factor, QP time, per-stage costs, OpenSim ratios.

    python benchmarks/body.py --json OUT.json [--quick] [--skip-opensim] [--opensim-python PY]

Measured side by side in one run, on one core:
- ``rtf``: simulated seconds per wall second of the closed loop (default body: one hand +
  wheel + elastic muscles + task-space CMC with the piqp QP at 10 ms, body step 1 ms) during a
  wheel turn, best of 3 runs; ``rtf_median`` and ``rtf_cpu`` (process CPU time) too, since the
  machine may be shared. Also for two hands, the rigid tendon, and with numba disabled
  (``DRIVERMODEL_NO_NUMBA=1``, in a subprocess) to show what the compiled kernels buy.
- ``qp_median_us``: median wall time of one QP solve (piqp dense, update + solve), the same
  mid-turn QP solved repeatedly (hot caches); ``qp_in_loop``: the median, 10th/90th percentile
  and mean piqp iterations of every QP a closed-loop wheel turn poses, each timed where it is
  solved (between body steps, with colder caches: slower than the hot figure).
- ``stages_us``: median per-call cost of each stage of a body step and a control step.
- OpenSim 4.6 on comparable work, in its own environment (``benchmarks/requirements-opensim.txt``,
  default interpreter /work/venv-opensim/bin/python): a 1 s Arm26 forward simulation at
  constant excitation and the CMC tool on the Arm26 tutorial motion (1 s). Ratios are our
  simulated-seconds-per-wall-second over OpenSim's on the same machine in the same run. The work
  is comparable, not identical: OpenSim's arm is 3-D with 6 muscles and no wheel, driven by a
  variable-step integrator; ours is planar, 18 muscles, two arms and a wheel, fixed 1 ms steps.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from drivermodel.body.trajectory import quintic

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared" / "data" / "opensim_arm26"
DT = 1e-3  # [s] body step
N_CTRL = 10  # body steps per control step


def _drive_turn(body: object, sim_time: float, after_control: object = None) -> int:
    """Step ``body`` through a 90 deg wheel turn and back (quintic targets, control every
    N_CTRL body steps), calling ``after_control()`` after each control step; returns the
    number of control steps that used the QP's fallback."""
    fallbacks = 0
    out = quintic(0.1, sim_time / 3, 0.0, math.pi / 2)
    back = quintic(0.1 + sim_time / 2, sim_time / 3, math.pi / 2, 0.0)
    for i in range(int(round(sim_time / DT))):
        if i % N_CTRL == 0:
            t = body.time
            body.set_wheel_target(*(out(t) if t < 0.1 + sim_time / 2 else back(t)))
            body.control(0.0)
            fallbacks += body.qp_fallback
            if after_control is not None:
                after_control()
        body.step(DT, 0.0)
    return fallbacks


def closed_loop_rtf(sim_time: float, repeats: int = 1, **params: object) -> dict:
    """Real-time factor of the closed loop over a 90 deg turn and back.

    With ``repeats`` > 1 the run is repeated (fresh body each time) and the best wall time is
    reported as ``rtf`` (the machine is shared: the best run is the least disturbed), with the
    median as ``rtf_median`` and the CPU-time figure as ``rtf_cpu``.
    """
    from drivermodel.body.body import Body
    from drivermodel.body.params import BodyParams

    walls, cpus, fallbacks = [], [], 0
    for _ in range(repeats):
        body = Body(BodyParams(**params))
        t0, c0 = time.perf_counter(), time.process_time()
        fallbacks = _drive_turn(body, sim_time)
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    return {
        "rtf": sim_time / min(walls),
        "rtf_median": sim_time / float(np.median(walls)),
        "rtf_cpu": sim_time / min(cpus),
        "sim_s": sim_time,
        "repeats": repeats,
        "fallbacks": fallbacks,
    }


def _median_us(func, n: int) -> float:
    samples = np.empty(n)
    for i in range(n):
        t0 = time.perf_counter()
        func()
        samples[i] = time.perf_counter() - t0
    return float(np.median(samples) * 1e6)


def qp_in_loop(sim_time: float, two_hands: bool = False) -> dict:
    """Wall time [us] and piqp iterations of every QP solve of a closed-loop wheel turn."""
    from drivermodel.body.body import Body
    from drivermodel.body.params import BodyParams

    body = Body(BodyParams(two_hands=two_hands))
    solve, clock = body.qp.solve, time.perf_counter
    walls: list[float] = []
    iters: list[int] = []

    def timed(A: np.ndarray, b: np.ndarray) -> np.ndarray:
        t0 = clock()
        x = solve(A, b)
        walls.append(clock() - t0)
        return x

    body.qp.solve = timed
    _drive_turn(body, sim_time, lambda: iters.append(body.qp.iterations))
    us = np.array(walls) * 1e6
    return {
        "median_us": float(np.median(us)),
        "p10_us": float(np.percentile(us, 10)),
        "p90_us": float(np.percentile(us, 90)),
        "iterations_mean": float(np.mean(iters)),
        "solves": len(us),
    }


def stages(n: int, two_hands: bool = False) -> dict:
    """Median per-call cost [us] of each stage, at a mid-turn state."""
    import pinocchio as pin

    from drivermodel.body.body import Body, body_step_kernel
    from drivermodel.body.params import BodyParams
    from drivermodel.body.planar import constrained_acceleration
    from drivermodel.body.step import muscle_torques

    b = Body(BodyParams(two_hands=two_hands))
    f = quintic(0.0, 1.0, 0.0, 1.0)
    for i in range(500):  # get to a moving state
        if i % N_CTRL == 0:
            b.set_wheel_target(*f(b.time))
            b.control(0.0)
        b.step(DT, 0.0)
    q, v = b.q.copy(), b.v.copy()
    c = b.controller
    args = b._step_args
    st = b.bank.state.copy()
    acc = np.zeros_like(v)
    p = b.params
    pin_data = b.model.createData()
    cms = pin.StdVec_RigidConstraintModel()
    cds = pin.StdVec_RigidConstraintData()
    for cm in b.constraints:
        cms.append(cm)
        cds.append(cm.createData())
    pin.initConstraintDynamics(b.model, pin_data, cms, cds)
    prox = pin.ProximalSettings(1e-12, p.constraint_mu, 3)

    def restore() -> None:
        b.q[:], b.v[:], b.bank.state[:] = q, v, st

    res = {
        "muscles_kernel": _median_us(lambda: muscle_torques(*args[:12]), n),
        "constrained_dynamics_compiled": _median_us(
            lambda: constrained_acceleration(
                b.q,
                b.v,
                b.tau,
                b._geo,
                b._con,
                p.wheel_radius,
                p.wheel_inertia,
                *args[14:16],
                acc,
            ),
            n,
        ),
        "constraint_dynamics_pinocchio": _median_us(
            lambda: pin.constraintDynamics(b.model, pin_data, b.q, b.v, b.tau, cms, cds, prox), n
        ),
        "body_step_kernel": _median_us(lambda: body_step_kernel(DT, 0.0, *args), n),
        "body_step_total": _median_us(lambda: b.step(DT, 0.0), n),
    }
    restore()
    res["control_task_space_total"] = _median_us(
        lambda: c.compute(
            q,
            v,
            0.5,
            0.5,
            0.0,
            0.0,
            b.paths.dl_dq,
            b.bank.k_f,
            b.bank.f_p,
            b.n_per_arm,
            b._a_mat,
            b._b_vec,
        ),
        n // 4,
    )
    a_mat, b_vec = b._a_mat.copy(), b._b_vec.copy()
    res["qp"] = _median_us(lambda: b.qp.solve(a_mat, b_vec), n // 4)
    res["control_step_total"] = _median_us(lambda: b.control(0.0), n // 4)
    return res


def no_numba_rtf(sim_time: float) -> float | None:
    """Closed-loop rtf with the kernels as plain Python (subprocess, DRIVERMODEL_NO_NUMBA=1)."""
    src, bench = str(REPO / "src"), str(REPO / "benchmarks")
    code = (
        f"import json,sys; sys.path.insert(0, {src!r}); sys.path.insert(0, {bench!r});"
        f"from body import closed_loop_rtf; print(json.dumps(closed_loop_rtf({sim_time!r})))"
    )
    env = dict(os.environ, DRIVERMODEL_NO_NUMBA="1")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    if out.returncode != 0:
        return None
    return json.loads(out.stdout.strip().splitlines()[-1])["rtf"]


OPENSIM_SCRIPT = r"""
import json, sys, time, shutil, os
import opensim as osim
src, work, do_cmc = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
res = {"version": osim.GetVersion()}
model = osim.Model(os.path.join(src, "arm26.osim"))
ctrl = osim.PrescribedController()
for i in range(model.getMuscles().getSize()):
    m = model.getMuscles().get(i)
    ctrl.addActuator(m)
    ctrl.prescribeControlForActuator(m.getName(), osim.Constant(0.3))
model.addController(ctrl)
state = model.initSystem()
model.equilibrateMuscles(state)
manager = osim.Manager(model)
state.setTime(0.0)
manager.initialize(state)
t0 = time.perf_counter()
manager.integrate(1.0)
res["forward_wall_s"] = time.perf_counter() - t0
res["forward_sim_s"] = 1.0
if do_cmc:
    for name in os.listdir(src):
        shutil.copy(os.path.join(src, name), work)
    cwd = os.getcwd()
    os.chdir(work)
    tool = osim.CMCTool("arm26_Setup_ComputedMuscleControl.xml")
    t0 = time.perf_counter()
    ok = tool.run()
    res["cmc_wall_s"] = time.perf_counter() - t0
    res["cmc_sim_s"] = tool.getFinalTime() - tool.getInitialTime()
    res["cmc_ok"] = bool(ok)
    os.chdir(cwd)
print("RESULT " + json.dumps(res))
"""


def opensim(python: str, do_cmc: bool) -> dict:
    """Run OpenSim 4.6 in its own interpreter; return its timings or why it could not run."""
    if not Path(python).exists():
        return {"error": f"no OpenSim interpreter at {python}"}
    if not (SHARED / "arm26.osim").exists():
        return {"error": f"no Arm26 data at {SHARED}"}
    with tempfile.TemporaryDirectory() as work:
        script = Path(work) / "run_opensim.py"
        script.write_text(OPENSIM_SCRIPT)
        cmc_dir = Path(work) / "cmc"
        cmc_dir.mkdir()
        out = subprocess.run(
            [python, str(script), str(SHARED), str(cmc_dir), "1" if do_cmc else "0"],
            capture_output=True,
            text=True,
        )
    for line in out.stdout.splitlines():
        if line.startswith("RESULT "):
            return json.loads(line[len("RESULT ") :])
    return {"error": f"OpenSim run failed (exit {out.returncode}): {out.stderr[-500:]}"}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", required=True, help="output file")
    ap.add_argument("--quick", action="store_true", help="shorter runs (for a smoke test)")
    ap.add_argument("--skip-opensim", action="store_true")
    ap.add_argument("--skip-cmc", action="store_true", help="OpenSim forward only (CMC ~40 s)")
    ap.add_argument("--opensim-python", default="/work/venv-opensim/bin/python")
    args = ap.parse_args(argv)
    sys.path.insert(0, str(REPO / "src"))

    sim = 2.0 if args.quick else 6.0
    closed_loop_rtf(0.3)  # warm-up: numba compile/cache load, piqp allocation
    result: dict = {"machine": platform.processor() or platform.machine()}
    result["load_average_1min"] = os.getloadavg()[0]
    runs = {
        "one_hand_elastic": closed_loop_rtf(sim, 3),  # the default body
        "two_hands_elastic": closed_loop_rtf(sim, 3, two_hands=True),
        "one_hand_rigid": closed_loop_rtf(sim, 3, tendon_model="rigid"),
    }
    result["runs"] = runs
    result["rtf"] = runs["one_hand_elastic"]["rtf"]
    result["rtf_median"] = runs["one_hand_elastic"]["rtf_median"]
    result["rtf_cpu"] = runs["one_hand_elastic"]["rtf_cpu"]
    result["rtf_two_hands"] = runs["two_hands_elastic"]["rtf"]
    result["rtf_cpu_two_hands"] = runs["two_hands_elastic"]["rtf_cpu"]
    st = stages(500 if args.quick else 3000)
    result["stages_us"] = st
    result["stages_us_two_hands"] = stages(500 if args.quick else 3000, two_hands=True)
    result["qp_median_us"] = st["qp"]
    result["qp_in_loop"] = qp_in_loop(sim)
    result["qp_in_loop_two_hands"] = qp_in_loop(sim, two_hands=True)
    rtf_py = no_numba_rtf(0.2 if args.quick else 0.5)
    result["rtf_without_numba"] = rtf_py
    if rtf_py:
        result["numba_speedup"] = result["rtf"] / rtf_py
    if not args.skip_opensim:
        osr = opensim(args.opensim_python, not args.skip_cmc)
        result["opensim"] = osr
        if "forward_wall_s" in osr:
            osim_rtf = osr["forward_sim_s"] / osr["forward_wall_s"]
            result["opensim_forward_rtf"] = osim_rtf
            result["ratio_rtf_vs_opensim_forward"] = result["rtf"] / osim_rtf
        if "cmc_wall_s" in osr:
            cmc_rtf = osr["cmc_sim_s"] / osr["cmc_wall_s"]
            result["opensim_cmc_rtf"] = cmc_rtf
            result["ratio_rtf_vs_opensim_cmc"] = result["rtf"] / cmc_rtf
    result["load_average_1min_end"] = os.getloadavg()[0]
    Path(args.json).write_text(json.dumps(result, indent=2))
    print(json.dumps({k: v for k, v in result.items() if k not in ("runs", "opensim")}, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
