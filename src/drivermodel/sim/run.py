"""One run of a scenario: build the parts, run the loop, write the run folder.

The run folder (``<out>/<run_id>/``) holds ``scenario.toml`` (resolved), ``timeseries.parquet``,
``foes.parquet``, ``geometry.json``, ``summary.json`` and SUMO's own outputs in ``sumo/``. It is
written into a temporary folder beside it and renamed into place at the end, so a run's folder
is either complete or absent. A failure inside the run is recorded in its summary (status
"failed", with the error and ``error.txt``); it is never raised.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import shutil
import time
import traceback
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from drivermodel.scenario import Scenario
from drivermodel.sim.loop import BASE_COLUMNS, FOE_COLUMNS, LoopSettings, simulate
from drivermodel.sim.recorder import LongRecorder, Recorder


@dataclass(frozen=True)
class RunResult:
    status: str  # "ok" | "collision" | "failed"
    message: str
    run_dir: Path
    summary: dict[str, Any]


def traffic_config(scenario: Scenario, output_dir: Path | None) -> Any:
    """The traffic adapter's configuration for a scenario."""
    from drivermodel.traffic.config import (
        EgoSpec,
        FlowSpec,
        TrafficConfig,
        TrialVehicleSpec,
        VehicleSpec,
        VTypeSpec,
    )

    d = scenario.demand
    vtypes = tuple(VTypeSpec(id=name, **vt.model_dump()) for name, vt in d.vtypes.items())
    flows = tuple(
        FlowSpec(
            approach=f.approach,
            movement=f.movement,
            veh_per_hour=f.veh_per_hour * d.scale,
            vtype=f.vtype,
            begin=f.begin,
            end=f.end,
        )
        for f in d.flows
        if f.veh_per_hour * d.scale > 0
    )
    ego = EgoSpec(
        approach=scenario.ego.approach,
        turn=scenario.ego.turn,
        vtype=VTypeSpec(id="ego", **scenario.ego.vtype.model_dump()),
        insert_time=scenario.ego.insert_time,
        approach_distance=scenario.ego.approach_distance,
    )
    tr = d.trial
    trial = (
        TrialVehicleSpec(tr.approach, tr.movement, tr.time, tr.tta, tr.distance, tr.vtype)
        if tr is not None
        else None
    )
    return TrafficConfig(
        net_file=scenario.net_file,
        trial=trial,
        vehicles=tuple(VehicleSpec(**v.model_dump()) for v in d.vehicles),
        flows=flows,
        vtypes=vtypes,
        ego=ego,
        step_length=scenario.rates.traffic_step,
        seed=scenario.run.seed,
        violator_probability=d.violator_probability,
        allway_stop_wait=d.allway_stop_wait,
        output_dir=output_dir,
        fcd=scenario.output.fcd,
        ssm=scenario.output.ssm,
        end_time=scenario.ego.insert_time + scenario.run.duration + 10.0,
    )


def vehicle_params(scenario: Scenario) -> Any:
    """The ego's vehicle parameters, with its footprint taken from the scenario's ego vType."""
    from drivermodel.vehicle.params import VehicleParams

    vp = VehicleParams()
    return dataclasses.replace(vp, length=scenario.ego.vtype.length, width=scenario.ego.vtype.width)


def _jsonable(v: Any) -> Any:
    if isinstance(v, float | np.floating):
        v = float(v)
        return None if math.isnan(v) else v  # inf stays (JSON "Infinity": never happened)
    if isinstance(v, np.integer):
        return int(v)
    if isinstance(v, np.bool_):
        return bool(v)
    if isinstance(v, dict):
        return {k: _jsonable(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [_jsonable(x) for x in v]
    return v


def _execute(scenario: Scenario, work: Path) -> dict[str, Any]:
    """Run the scenario, writing traces into ``work``; returns the summary."""
    from drivermodel.drivers import make_driver
    from drivermodel.drivers.base import DriverContext
    from drivermodel.metrics import compute_run_metrics, road_geometry
    from drivermodel.traffic import TrafficSession
    from drivermodel.traffic.netinfo import lane_shapes
    from drivermodel.vehicle.vehicle import Vehicle

    wall0 = time.perf_counter()
    seeds = np.random.SeedSequence(scenario.run.seed).spawn(2)
    traffic_rng, driver_rng = (np.random.default_rng(s) for s in seeds)
    r = scenario.rates
    settings = LoopSettings(
        traffic_step=r.traffic_step,
        control_step=r.control_step,
        body_step=r.body_step,
        duration=scenario.run.duration,
        after_exit=scenario.run.after_exit,
        record_every_control_step=scenario.output.record == "control",
    )
    vp = vehicle_params(scenario)
    sumo_dir = work / "sumo"
    sumo_dir.mkdir(parents=True, exist_ok=True)
    with TrafficSession(traffic_config(scenario, sumo_dir), traffic_rng) as traffic:
        path = traffic.ego_path
        ctx = DriverContext(
            path_xy=path.xy,
            path_s=path.s,
            stop_line_s=path.stop_line_s,
            junction_exit_s=path.junction_exit_s,
            vehicle=vp,
            traffic_step=r.traffic_step,
            control_step=r.control_step,
            body_step=r.body_step,
            rng=driver_rng,
            network=scenario.network.variant
            if scenario.network.net_file is None
            else scenario.net_file.stem,
        )
        driver = make_driver(scenario.driver.name, scenario.driver.params, ctx)
        xf, yf, heading = traffic.ego_initial_pose()
        vehicle = Vehicle.from_front_bumper(vp, xf, yf, heading, traffic.ego_initial_speed)
        recorder = Recorder(BASE_COLUMNS + tuple(driver.trace_columns))
        foes = LongRecorder(FOE_COLUMNS)
        loop0 = time.perf_counter()
        outcome = simulate(settings, traffic, vehicle, driver, recorder, foes)
        loop_wall = time.perf_counter() - loop0
        geometry = {
            "reference_path": path.xy.tolist(),
            "path_s": path.s.tolist(),
            "stop_line_s": path.stop_line_s,
            "junction_exit_s": path.junction_exit_s,
            "exit_edge": path.exit_edge,
            "conflict_zones": [
                {
                    "id": z.id,
                    "polygon": np.asarray(z.polygon).tolist(),
                    "ego_s_entry": z.ego_s_entry,
                    "ego_s_exit": z.ego_s_exit,
                }
                for z in traffic.conflict_zones
            ],
            "lanes": {k: v.tolist() for k, v in lane_shapes(scenario.net_file).items()},
        }
        ego_edge = traffic.ego_edge()
    geometry.update(road_geometry(scenario.net_file, scenario.ego.approach, path.exit_edge))
    ts = recorder.frame()
    foes_df = foes.frame()
    ts.to_parquet(work / "timeseries.parquet", index=False)
    foes_df.to_parquet(work / "foes.parquet", index=False)
    (work / "geometry.json").write_text(json.dumps(geometry))
    metrics = compute_run_metrics(ts, foes_df, geometry, vp.length, vp.width)

    t_arrive, t_go = driver.t_arrive, driver.t_go
    gap = driver.accepted_gap
    col = outcome.ego_collision
    summary: dict[str, Any] = {
        "status": "collision" if col is not None else "ok",
        "message": (
            f"collision with {col.victim if col.collider == 'ego' else col.collider} at "
            f"t={col.time:.2f} s ({col.type})"
            if col is not None
            else f"ended: {outcome.end_reason}"
        ),
        "end_reason": outcome.end_reason,
        "driver": scenario.driver.name,
        "network": ctx.network,
        "sim_time_s": outcome.sim_time,
        "n_traffic_steps": outcome.n_traffic_steps,
        "went": t_go is not None,
        "t_arrive": t_arrive,
        "t_go": t_go,
        "wait_time": (t_go - t_arrive) if t_go is not None and t_arrive is not None else None,
        "decision_time": (
            (t_go - driver.t_gap_start)
            if t_go is not None and driver.t_gap_start is not None
            else None
        ),
        "accepted_gap_tta": gap[0] if gap else None,
        "accepted_gap_distance": gap[1] if gap else None,
        "n_rejected_gaps": driver.n_rejected,
        "collision_sumo": col is not None,
        "n_collisions_all": len(outcome.collisions),
        "ego_final_edge": ego_edge,
        "ego_on_exit_edge": ego_edge == path.exit_edge,
        "max_abs_lateral_offset": float(np.nanmax(np.abs(ts["lateral_offset"])))
        if len(ts)
        else None,
        "ego_length": vp.length,
        "ego_width": vp.width,
        "timers_s": outcome.timers,
        "loop_wall_time_s": loop_wall,  # [s] the time loop alone (no start-up, no metrics)
        "wall_time_s": time.perf_counter() - wall0,
    }
    summary.update(driver.summary())
    # the safety and behaviour metrics (drivermodel.metrics), from the traces just written;
    # where both define a quantity (decision and wait time, accepted gap) they agree
    summary.update(metrics)
    return summary


def run_scenario(scenario: Scenario, out_dir: str | Path) -> RunResult:
    """Run one scenario into ``out_dir/<run_id>/``; never raises for a failure inside the run."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    run_id = scenario.run_id()
    final = out_dir / run_id
    work = out_dir / f".{run_id}.tmp-{os.getpid()}"
    if work.exists():
        shutil.rmtree(work)
    work.mkdir()
    (work / "scenario.toml").write_text(scenario.to_toml())
    base = {
        "run_id": run_id,
        "scenario": scenario.name,
        "seed": scenario.run.seed,
        "driver": scenario.driver.name,
    }
    try:
        summary = {**base, **_execute(scenario, work)}
    except Exception as err:  # a failure inside a run is recorded, never raised
        (work / "error.txt").write_text(traceback.format_exc())
        summary = {
            **base,
            "status": "failed",
            "message": f"{type(err).__name__}: {err}".splitlines()[0][:500],
        }
    summary = _jsonable(summary)
    (work / "summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True))
    publish_run_folder(work, final)
    return RunResult(summary["status"], summary["message"], final, summary)


def publish_run_folder(work: Path, final: Path) -> None:
    """Move a completely written run folder ``work`` into place at ``final`` (same parent).

    Renames are atomic within a file system, so a reader sees the old folder or the new one,
    never a half-written one; an existing ``final`` is set aside first and then removed.
    """
    if final.exists():
        trash = final.parent / f".{final.name}.old-{uuid.uuid4().hex[:8]}"
        os.replace(final, trash)
        os.replace(work, final)
        shutil.rmtree(trash, ignore_errors=True)
    else:
        os.replace(work, final)


def warm_up() -> float:
    """Load once per process what every run needs, and return the time it took [s].

    Imports the drivers, the body, the metrics and libsumo, and builds and steps a default body
    so that numba loads its cached kernels (~0.6 s). The first run of a process pays this
    otherwise; a batch's workers call it at start-up. Results do not depend on it.
    """
    t0 = time.perf_counter()
    import drivermodel.drivers.baseline  # noqa: F401
    import drivermodel.drivers.coupled  # noqa: F401  (imports the body and cognition)
    import drivermodel.metrics  # noqa: F401
    from drivermodel.body import Body, BodyParams
    from drivermodel.traffic.sumo import libsumo

    libsumo()

    body = Body(BodyParams())
    body.set_wheel_target(0.0)
    body.control(0.0)
    body.step(1e-3, 0.0)
    return time.perf_counter() - t0
