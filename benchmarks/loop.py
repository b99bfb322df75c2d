"""Benchmark: the full loop (SUMO + baseline driver + vehicle) against SUMO alone.

Runs 60 s of the demo scenario (``scenarios/allway_stop.toml``: 50 ms traffic step, 1 ms
vehicle step) with the baseline driver, and, in the same process, SUMO alone on the same
traffic (same network, flows and seed, no ego, only ``simulationStep``). Two loop cases:

- ``turn``: the demo as it is; the ego waits, turns, and is handed back to SUMO after it has
  left the junction (the run is continued to 60 s);
- ``controlled``: the ego never accepts a gap, so it is under our control (vehicle at 1 ms,
  perception every step) for the whole 60 s: the loop's worst case.

``rtf`` (simulated s per wall s of the time loop: perceive, driver, vehicle, move the ego,
SUMO step, record) is the smaller of the two; ``ratio_vs_sumo`` is the loop's wall time / SUMO
alone's for that case. ``rtf_end_to_end`` also counts the run's start-up (SUMO start, network
geometry), the safety metrics and the writing of the run folder. Each case is the best of
``--repeat`` runs.

    python benchmarks/loop.py --json loop.json
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

from drivermodel.scenario import load_scenario
from drivermodel.sim import run_scenario
from drivermodel.sim.build import traffic_config
from drivermodel.traffic.reference import sumo_alone_wall_time

REPO = Path(__file__).resolve().parents[1]

DURATION = 60.0  # [s] simulated


def _loop(overrides: dict, repeat: int) -> tuple[float, dict]:
    best, best_summary = float("inf"), {}
    for _ in range(repeat):
        scenario = load_scenario(REPO / "scenarios" / "allway_stop.toml", overrides)
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            result = run_scenario(scenario, tmp)
            wall = time.perf_counter() - t0
        if result.status == "failed":
            raise SystemExit(f"benchmark run failed: {result.message}")
        if wall < best:
            best, best_summary = wall, result.summary
    return best, best_summary


def _sumo(overrides: dict, repeat: int) -> float:
    scenario = load_scenario(REPO / "scenarios" / "allway_stop.toml", overrides)
    best = float("inf")
    for _ in range(repeat):
        with tempfile.TemporaryDirectory() as tmp:
            cfg = traffic_config(scenario, Path(tmp))
            best = min(best, sumo_alone_wall_time(cfg, scenario.ego.insert_time + DURATION))
    return best


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", type=Path, default=None, help="write the results here")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)

    base = {"run.duration": DURATION, "run.after_exit": DURATION, "output.ssm": False}
    cases = {
        "turn": base,
        "controlled": {**base, "driver.params.critical_gap": 1e6},
    }
    sumo_wall = _sumo(base, args.repeat)
    sim_time = DURATION + load_scenario(REPO / "scenarios" / "allway_stop.toml").ego.insert_time
    out: dict = {"sim_time_s": DURATION, "sumo_alone_wall_s": sumo_wall}
    print(f"SUMO alone: {sim_time:.0f} s simulated in {sumo_wall:.3f} s wall")
    worst = None
    for name, ov in cases.items():
        wall, summary = _loop(ov, args.repeat)
        loop_wall = summary["loop_wall_time_s"]
        run_wall = summary["wall_time_s"]
        rtf = summary["sim_time_s"] / loop_wall
        ratio = loop_wall / sumo_wall
        out[name] = {
            "wall_s": wall,
            "loop_wall_s": loop_wall,
            "run_wall_s": run_wall,
            "sim_time_s": summary["sim_time_s"],
            "rtf": rtf,
            "rtf_end_to_end": summary["sim_time_s"] / run_wall,
            "ratio_vs_sumo": ratio,
            "timers_s": summary["timers_s"],
            "went": summary["went"],
        }
        stages = ", ".join(f"{k} {v * 1e3:.0f} ms" for k, v in summary["timers_s"].items())
        print(
            f"{name:>10}: rtf {rtf:7.1f}  ratio_vs_sumo {ratio:5.2f}  "
            f"(loop {loop_wall:.3f} s wall; {stages}); whole run incl. start-up and "
            f"metrics {run_wall:.3f} s, rtf {summary['sim_time_s'] / run_wall:.1f}"
        )
        if worst is None or rtf < out[worst]["rtf"]:
            worst = name
    out["rtf"] = out[worst]["rtf"]
    out["ratio_vs_sumo"] = out[worst]["ratio_vs_sumo"]
    out["worst_case"] = worst
    print(f"rtf {out['rtf']:.1f} (target >= 100), ratio_vs_sumo {out['ratio_vs_sumo']:.2f}")
    if args.json:
        args.json.write_text(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
