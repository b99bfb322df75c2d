"""Benchmark: a coupled 30 s left-turn run (SUMO + DDM + arm + QP + vehicle) vs SUMO alone.

    python benchmarks/coupled.py --json OUT.json [--repeat 2] [--profile] [--rtf-only]

Scenario ``scenarios/coupled_twoway.toml`` (50 ms traffic step, 10 ms decision + QP, 1 ms
muscles, multibody and vehicle), 30 s from the ego's appearance, two cases:

- ``turn``: conservative-strong, seed 1: the ego waits ~11 s at its stop line (the body holds
  the wheel), turns left (~7 s), and is handed back to SUMO once it has left the junction;
- ``controlled``: the same driver with a gap threshold no gap reaches (theta = 100 s): the
  body is stepped for the whole 30 s, the loop's worst case.

- ``tight_left`` (issue 12): ``scenarios/coupled_allway_default_left.toml``, seed 1, the left
  turn at netconvert's default corner radius with hand-over-hand regrips and curvature-preview
  steering, 30 s like the others (simulated on after the exit); its rtf is ``rtf_tight_left``.

In the same process, SUMO alone on the same traffic (network, flows, seed, step) for the same
simulated time. Written: ``rtf`` (simulated s per wall s of the whole run: building it,
SUMO's start, the loop, the metrics and writing the run folder; the smaller of ``turn`` and
``controlled``), ``rtf_loop_only`` (per wall s of the loop alone), ``ratio_vs_sumo`` (run
wall / SUMO-alone wall), ``rtf_cpu`` (by the process's CPU time, less
sensitive to a shared machine's load), the loop's stage timers, and the stage table
(``STAGES``) from a separately instrumented run: wall time of each stage's calls, per call and
per simulated second: the body and vehicle steps between two control steps (the coupled
driver's ``integrate``: one compiled call of muscle kernel, constrained multibody, integration
and vehicle step per body step; in an older tree, the body step and the vehicle step nested
in it), the arm control with its task-space terms, QP (the body's ``qp_solver``) and regrip
step, the decision step, the steering law, the driver's trace, every Pinocchio call
wherever it is made, traffic (SUMO step, perception, moving the ego: the loop's timers) and
the rest (Python glue: the loop, the driver's own code, recording). The instrumented run pays
~0.3 us per wrapped call; its totals are not the rtf. ``DRIVERMODEL_BENCH_SRC=<other>/src``
measures another source tree (e.g. an older checkout) with this same benchmark, so that two
versions can be compared side by side, run after run.
``python_loop_s``: the best of 5 timings of a fixed pure-Python loop in the same process, the
machine's speed at the time (rtf figures of two machines, or two moments of a shared one,
compare only at similar values).
``variants``: the controlled case at cheaper rates (the arm's QP at 20 ms; also the body at
2 ms) and with the muscle paths from the wrap geometry at every body step
(``muscle_paths = "geometry"``, the default until 2026-12-24), with what each changes in one
fixed-seed turn's swing width and time at max intensity.
"""

from __future__ import annotations

import argparse
import cProfile
import json
import math
import os
import pstats
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
#: the source tree measured (default this repository's; another one, e.g. an older checkout's
#: ``src``, to compare two versions side by side with the same benchmark)
SRC = os.environ.get("DRIVERMODEL_BENCH_SRC", str(REPO / "src"))
sys.path.insert(0, SRC)

from drivermodel.errors import InputError  # noqa: E402
from drivermodel.scenario import load_scenario  # noqa: E402
from drivermodel.sim import run_scenario  # noqa: E402
from drivermodel.sim.build import traffic_config  # noqa: E402
from drivermodel.traffic.reference import sumo_alone_wall_time  # noqa: E402

SCENARIO = REPO / "scenarios" / "coupled_twoway.toml"
DURATION = 30.0  # [s] simulated, from the ego's appearance
BASE = {
    "run.duration": DURATION,
    "run.after_exit": DURATION,
    "run.seed": 1,
    "output.ssm": False,
    "driver.params.preset": "conservative-strong",
    # the body's default law (the scenario pins the paper's per-arm law for its findings)
    "driver.params.body.control_law": "constrained",
}
CASES = {"turn": BASE, "controlled": {**BASE, "driver.params.cognition": {"theta": 100.0}}}
#: cheaper rates, reported beside the default (not used for ``rtf``): their speed, and what
#: they change in the Fig 10 measures of one fixed-seed turn (seed 6, the tests' seed)
VARIANTS = {
    "arm_qp_20ms": {"driver.params.arm_control_period": 0.02},
    "arm_qp_20ms_body_2ms": {"driver.params.arm_control_period": 0.02, "rates.body_step": 0.002},
    # the default rates, the muscle paths from the wrap geometry at every body step (the
    # default until 2026-12-24; the default reads them from body/paths.py's ``path_table``)
    "muscle_paths_geometry": {"driver.params.body.muscle_paths": "geometry"},
    # the paper's per-arm control law (coupled_twoway.toml's own), at the default rates
    "control_law_cmc": {"driver.params.body.control_law": "cmc"},
}
ACCURACY_RUN = {
    "run.seed": 6,
    "run.duration": 30.0,
    "output.ssm": False,
    "driver.params.body.control_law": "constrained",
}


TIGHT_LEFT = REPO / "scenarios" / "coupled_allway_default_left.toml"
TIGHT = {"run.duration": DURATION, "run.after_exit": DURATION, "run.seed": 1, "output.ssm": False}


def _run(overrides: dict, scenario: Path = SCENARIO) -> dict:
    s = load_scenario(scenario, overrides)
    with tempfile.TemporaryDirectory() as tmp:
        c0 = time.process_time()
        r = run_scenario(s, tmp)
        cpu = time.process_time() - c0
    if r.status == "failed":
        raise SystemExit(f"benchmark run failed: {r.message}")
    return {**r.summary, "cpu_s": cpu}  # [s] process CPU time of the run (load-robust)


#: the stage table: (stage, owner module, attribute) wrapped for one instrumented run; a stage
#: nested in another is listed under it (``parent``); names that a source tree lacks are skipped
STAGES = (
    ("body + vehicle steps", "drivermodel.drivers.coupled", "CoupledDriver.integrate", None),
    ("body step", "drivermodel.body.body", "Body.step", "body + vehicle steps"),
    ("vehicle step", "drivermodel.vehicle.vehicle", "Vehicle.step", "body + vehicle steps"),
    ("arm control", "drivermodel.body.body", "Body.control", None),
    ("task space", "drivermodel.body.control", "TaskController.compute", "arm control"),
    ("QP", "drivermodel.body.qp", "ActivationQP.solve", "arm control"),
    ("regrip step", "drivermodel.body.hands", "Hands._update_grips", "arm control"),
    ("regrip step", "drivermodel.body.body", "Body._update_grips", "arm control"),
    ("decision step", "drivermodel.cognition.process", "DecisionProcess.step", None),
    ("steering (pursuit)", "drivermodel.drivers.coupled", "pure_pursuit", None),
    (
        "steering (preview)", "drivermodel.drivers.steering_preview",
        "CurvaturePreview.road_wheel", None,
    ),
    ("driver trace", "drivermodel.drivers.coupled", "CoupledDriver.trace", None),
)  # fmt: skip
#: Pinocchio functions timed wherever they are called (the hot path before issue 17 called
#: constraintDynamics every body step and five dynamics algorithms every control step)
PIN_FUNCS = (
    "constraintDynamics", "forwardKinematics", "computeJointJacobians", "crba",
    "nonLinearEffects", "computeGeneralizedGravity", "getFrameJacobian",
    "getFrameClassicalAcceleration", "updateFramePlacement", "framesForwardKinematics",
    "getFrameVelocity",
)  # fmt: skip


def _instrumented(overrides: dict) -> dict:
    """The stage table: wall time per stage, by wrapping its function for one run."""
    import importlib

    import pinocchio as pin

    stats: dict[str, list] = {}
    saved = []
    clock = time.perf_counter

    def wrap(name, fn):
        acc = stats.setdefault(name, [0.0, 0])

        def timed(*a, **kw):
            t0 = clock()
            out = fn(*a, **kw)
            acc[0] += clock() - t0
            acc[1] += 1
            return out

        return timed

    parents = {}
    for name, module, attr, parent in STAGES:
        try:
            mod = importlib.import_module(module)
        except ImportError:
            continue
        owner, _, leaf = attr.rpartition(".")
        obj = getattr(mod, owner) if owner else mod
        if leaf not in vars(obj):
            continue
        saved.append((obj, leaf, vars(obj)[leaf]))
        setattr(obj, leaf, wrap(name, vars(obj)[leaf]))
        parents[name] = parent
    for f in PIN_FUNCS:
        saved.append((pin, f, getattr(pin, f)))
        setattr(pin, f, wrap("Pinocchio calls", getattr(pin, f)))
    parents["Pinocchio calls"] = "(inside the stages above)"
    try:
        summary = _run(overrides)
    finally:
        for obj, leaf, fn in reversed(saved):
            setattr(obj, leaf, fn)
    sim = summary["sim_time_s"]
    timers = summary["timers_s"]
    loop = sum(timers.values())
    rows = {
        k: {
            "calls": n,
            "total_s": tot,
            "us_per_call": 1e6 * tot / n if n else 0.0,
            "ms_per_sim_s": 1e3 * tot / sim,
            "in": parents.get(k),
        }
        for k, (tot, n) in stats.items()
    }
    traffic = timers["perceive"] + timers["sumo"]
    rows["traffic (SUMO step, perception, ego move)"] = {"ms_per_sim_s": 1e3 * traffic / sim}
    top = sum(r["total_s"] for k, r in rows.items() if "total_s" in r and parents.get(k) is None)
    glue = loop - top - traffic
    rows["Python glue (loop, driver, record)"] = {"ms_per_sim_s": 1e3 * glue / sim}
    rows["loop total"] = {"ms_per_sim_s": 1e3 * loop / sim}
    return rows


def _print_stages(rows: dict) -> None:
    print("stage table (controlled case, one instrumented run; ms per simulated s):")
    for k, r in rows.items():
        indent = "    " if r.get("in") else "  "
        calls = f"{r['us_per_call']:7.1f} us x {r['calls']:6d}" if "calls" in r else " " * 19
        where = f"  (in {r['in']})" if r.get("in") else ""
        print(f"{indent}{k:<{44 - len(indent)}} {calls} {r['ms_per_sim_s']:7.2f}{where}")


def _python_loop_s() -> float:
    """[s] Best of 5 of a fixed pure-Python loop: how fast this machine runs Python now.

    The machines this runs on differ (this benchmark's turn gave rtf ~60 on one 2-core machine
    on 2026-12-19 and 18-36 on another on 2026-12-23, where this loop took 0.16 s), and a
    shared one's speed varies from minute to minute, so an rtf is only comparable to another
    one measured with a similar figure here."""
    best = math.inf
    for _ in range(5):
        t0 = time.perf_counter()
        s = 0
        for i in range(1_000_000):
            s += i * i
        best = min(best, time.perf_counter() - t0)
    return best


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--repeat", type=int, default=2, help="best of this many runs per case")
    ap.add_argument("--profile", action="store_true", help="print a cProfile of the turn case")
    ap.add_argument(
        "--rtf-only", action="store_true", help="only the cases' rtf (no breakdown, no variants)"
    )
    args = ap.parse_args(argv)

    out: dict = {"duration_s": DURATION, "load_average_1min": os.getloadavg()[0]}
    out["python_loop_s"] = _python_loop_s()
    print(
        f"machine: a fixed pure-Python loop (10^6 iterations) in {out['python_loop_s']:.3f} s, "
        "best of 5 (compare rtf between machines or moments by it)"
    )
    _run({**BASE, "run.duration": 2.0})  # warm-up: imports, compiled-kernel cache, network
    scenario = load_scenario(SCENARIO, BASE)
    with tempfile.TemporaryDirectory() as tmp:
        cfg = traffic_config(scenario, Path(tmp))
        sumo = min(
            sumo_alone_wall_time(cfg, scenario.ego.insert_time + DURATION)
            for _ in range(args.repeat)
        )
    out["sumo_alone_wall_s"] = sumo
    print(f"SUMO alone: {scenario.ego.insert_time + DURATION:.0f} s simulated in {sumo:.3f} s")
    worst = None
    for name, ov in CASES.items():
        best = min((_run(ov) for _ in range(args.repeat)), key=lambda s: s["wall_time_s"])
        loop = sum(best["timers_s"].values())
        rtf = best["sim_time_s"] / best["wall_time_s"]
        out[name] = {
            "sim_time_s": best["sim_time_s"],
            "run_wall_s": best["wall_time_s"],
            "loop_wall_s": loop,
            "rtf": rtf,
            "rtf_loop_only": best["sim_time_s"] / loop,
            "rtf_cpu": best["sim_time_s"] / best["cpu_s"],
            "ratio_vs_sumo": best["wall_time_s"] / sumo,
            "timers_s": best["timers_s"],
            "went": best["went"],
        }
        stages = ", ".join(f"{k} {v:.2f} s" for k, v in best["timers_s"].items())
        print(
            f"{name:>10}: rtf {rtf:5.2f}  ratio_vs_sumo {out[name]['ratio_vs_sumo']:6.1f}"
            f"  (rtf by CPU time {out[name]['rtf_cpu']:5.2f})"
        )
        print(
            f"{'':>12}({best['wall_time_s']:.2f} s wall for {best['sim_time_s']:.1f} s; {stages})"
        )
        if worst is None or rtf < out[worst]["rtf"]:
            worst = name
    out["rtf"] = out[worst]["rtf"]
    out["ratio_vs_sumo"] = out[worst]["ratio_vs_sumo"]
    out["worst_case"] = worst
    tight = min(
        (_run(TIGHT, TIGHT_LEFT) for _ in range(args.repeat)), key=lambda s: s["wall_time_s"]
    )
    out["tight_left"] = {
        "sim_time_s": tight["sim_time_s"],
        "run_wall_s": tight["wall_time_s"],
        "rtf": tight["sim_time_s"] / tight["wall_time_s"],
        "rtf_loop_only": tight["sim_time_s"] / sum(tight["timers_s"].values()),
        "n_regrips": tight["n_regrips"],
        "max_abs_lateral_offset": tight["max_abs_lateral_offset"],
        "timers_s": tight["timers_s"],
    }
    out["rtf_tight_left"] = out["tight_left"]["rtf"]
    print(
        f"tight_left: rtf {out['rtf_tight_left']:5.2f} ({tight['wall_time_s']:.2f} s wall for "
        f"{tight['sim_time_s']:.1f} s, {tight['n_regrips']} regrips; loop alone "
        f"{out['tight_left']['rtf_loop_only']:.1f})"
    )
    if args.rtf_only:
        print(f"rtf {out['rtf']:.2f}, rtf_tight_left {out['rtf_tight_left']:.2f} (target >= 60)")
        if args.json:
            args.json.write_text(json.dumps(out, indent=2))
        return 0
    out["stages"] = rows = _instrumented(CASES["controlled"])
    _print_stages(rows)
    body = rows.get("body + vehicle steps", {}).get("ms_per_sim_s", 0.0)
    arm = rows.get("arm control", {}).get("ms_per_sim_s", 0.0)
    out["body_us_per_body_step"] = body + arm  # [us] per 1 ms body step = [ms] per sim s
    print(
        f"body + vehicle (steps + the arm control's share) per 1 ms body step: {body + arm:.1f} us"
    )
    out["variants"] = {}
    for name, ov in {"default": {}, **VARIANTS}.items():
        try:  # an older source tree (DRIVERMODEL_BENCH_SRC) may not have a variant's field
            load_scenario(SCENARIO, {**CASES["controlled"], **ov})
        except InputError as err:
            print(f"variant {name:>22}: not in this source tree ({err.one_line()})")
            continue
        best = min(
            (_run({**CASES["controlled"], **ov}) for _ in range(args.repeat)),
            key=lambda s: s["wall_time_s"],
        )
        turn = {}
        for preset in ("aggressive-strong", "conservative-weak"):
            acc = _run({**ACCURACY_RUN, **ov, "driver.params.preset": preset})
            turn[preset] = {k: acc[k] for k in ("swing_out", "time_at_max_intensity", "t_go")}
        rtf = best["sim_time_s"] / best["wall_time_s"]
        out["variants"][name] = {"overrides": ov, "rtf": rtf, "turn_seed6": turn}
        desc = "; ".join(
            f"{p} swing {m['swing_out']:.3f} m, at max {m['time_at_max_intensity']:.2f} s"
            for p, m in turn.items()
        )
        print(f"variant {name:>22}: rtf {rtf:5.2f} ({desc})")
    print(
        f"rtf {out['rtf']:.2f}, rtf_tight_left {out['rtf_tight_left']:.2f} (issue 17: rtf >= 60), "
        f"ratio_vs_sumo {out['ratio_vs_sumo']:.1f}"
    )
    if args.profile:
        pr = cProfile.Profile()
        pr.enable()
        _run(CASES["turn"])
        pr.disable()
        pstats.Stats(pr).sort_stats("tottime").print_stats(15)
    if args.json:
        args.json.write_text(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
