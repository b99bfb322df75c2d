"""Per-step cost of the traffic adapter, side by side with SUMO alone (not a pytest test).

Usage::

    python benchmarks/traffic.py [--variant allway_stop] [--steps 2400]
        [--veh-per-hour 150] [--json OUT.json]

Runs one TrafficSession with light traffic (each approach's through and left movements at
``--veh-per-hour``), the ego waiting at its stop line for the first half and then driving its
left turn at 5 m/s, and times ``move_ego``, ``step``, ``perceive`` (and ``foes``, for the
recorder, reported apart) per traffic step. Then, in
the same process, ``sumo_alone_wall_time`` runs SUMO on the same network, demand and options
(the ego an ordinary SUMO vehicle; no subscription, moving or arbitration) for as long.
Prints mean and median costs [us] and the ratio session / SUMO alone.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from drivermodel.traffic.config import Flow, TrafficConfig
from drivermodel.traffic.reference import sumo_alone_wall_time
from drivermodel.traffic.session import TrafficSession

ROOT = Path(__file__).resolve().parents[1]


def _config(variant: str, vph: float) -> TrafficConfig:
    flows = tuple(
        Flow(approach=a, movement=m, veh_per_hour=vph)
        for a in ("N2C", "E2C", "W2C")
        for m in ("through", "left")
    )
    return TrafficConfig(
        net_file=ROOT / "sumo_net" / variant / "intersection.net.xml", flows=flows, seed=1
    )


def run_session(cfg: TrafficConfig, steps: int) -> dict[str, list[float]]:
    """Per-step wall times [s] of move_ego, step, perceive and foes, and foe counts."""
    t_move, t_step, t_perc, t_foes, n_veh = [], [], [], [], []
    pc = time.perf_counter
    with TrafficSession(cfg, np.random.default_rng(1)) as ts:
        path = ts.ego_path
        s = ts.perceive().ego_s
        for k in range(steps):
            v = 5.0 if k > steps // 2 else 0.0
            s += v * cfg.step_length
            x, y = path.point_at(s, ends="clamp")
            h = path.heading_at(s)
            handed = ts.hand_back()
            t0 = pc()
            if not handed:
                ts.move_ego(x, y, h, v)
            t1 = pc()
            ts.step()
            t2 = pc()
            ts.perceive()
            t3 = pc()
            foes = ts.foes()
            t4 = pc()
            t_move.append(t1 - t0)
            t_step.append(t2 - t1)
            t_perc.append(t3 - t2)
            t_foes.append(t4 - t3)
            n_veh.append(len(foes))
    timings = {"move_ego": t_move, "step": t_step, "perceive": t_perc, "foes": t_foes}
    return {**timings, "vehicles": n_veh}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--variant", default="allway_stop")
    ap.add_argument("--steps", type=int, default=2400)
    ap.add_argument("--veh-per-hour", type=float, default=150.0)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    cfg = _config(args.variant, args.veh_per_hour)
    timings = run_session(cfg, args.steps)
    alone_wall = sumo_alone_wall_time(cfg, args.steps * cfg.step_length)
    us = 1e6
    res = {
        "variant": args.variant,
        "steps": args.steps,
        "step_length_s": cfg.step_length,
        "veh_per_hour_per_movement": args.veh_per_hour,
        "mean_vehicles": statistics.fmean(timings["vehicles"]),
    }
    for key in ("move_ego", "step", "perceive", "foes"):
        res[f"{key}_mean_us"] = statistics.fmean(timings[key]) * us
        res[f"{key}_median_us"] = statistics.median(timings[key]) * us
    total = [
        a + b + c
        for a, b, c in zip(timings["move_ego"], timings["step"], timings["perceive"], strict=True)
    ]
    res["session_total_mean_us"] = statistics.fmean(total) * us
    res["sumo_alone_mean_us"] = alone_wall / args.steps * us
    res["ratio_session_vs_sumo"] = res["session_total_mean_us"] / res["sumo_alone_mean_us"]
    res["traffic_rtf_session"] = cfg.step_length / (res["session_total_mean_us"] / us)
    for k, v in res.items():
        print(f"{k:28s} {v:.2f}" if isinstance(v, float) else f"{k:28s} {v}")
    if args.json is not None:
        args.json.write_text(json.dumps(res, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
