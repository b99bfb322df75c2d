"""One run of a scenario: build the parts (``sim.build``), run the loop (``sim.loop``), compute
the metrics and write the run folder (``sim.run_folder``, the one writer).

A failure inside the run is recorded in its summary (status "failed", with the error and
``error.txt``); it is never raised.
"""

from __future__ import annotations

import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from drivermodel.scenario import Scenario
from drivermodel.sim.build import build_run
from drivermodel.sim.loop import BASE_COLUMNS, FOE_COLUMNS, LoopOutcome, simulate
from drivermodel.sim.recorder import LongRecorder, Recorder
from drivermodel.sim.run_folder import RunFolder, base_summary, failure_summary

__all__ = ["RunResult", "run_scenario", "warm_up"]

#: the trace columns a collision's phase is read from (metrics.collision), with the pose
#: columns by which the metrics' cleaning drops samples
_PHASE_COLUMNS = ("t", "phase", "path_s", "x", "y", "psi", "speed")


@dataclass(frozen=True)
class RunResult:
    status: str  # "ok" | "collision" | "failed"
    message: str
    run_dir: Path
    summary: dict[str, Any]


def _geometry(traffic: Any, scenario: Scenario) -> dict[str, Any]:
    """``geometry.json``: the ego's path, its conflict zones and the road (for metrics, views)."""
    from drivermodel.metrics import road_geometry
    from drivermodel.traffic.netinfo import lane_shapes

    path = traffic.ego_path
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
    geometry.update(road_geometry(scenario.net_file, scenario.ego.approach, path.exit_edge))
    return geometry


def _summary(
    scenario: Scenario,
    network: str,
    outcome: LoopOutcome,
    driver: Any,
    ts: Any,
    ego_edge: str | None,
    exit_edge: str,
    vp: Any,
) -> dict[str, Any]:
    """The run's own summary fields (the driver's and the metrics are added by the caller)."""
    t_arrive, t_go = driver.t_arrive, driver.t_go
    gap = driver.accepted_gap
    col = outcome.ego_collision
    return {
        "status": "collision" if col is not None else "ok",
        "message": (
            f"collision with {col.victim if col.collider == 'ego' else col.collider} at "
            f"t={col.time:.2f} s ({col.type})"
            if col is not None
            else f"ended: {outcome.end_reason}"
        ),
        "end_reason": outcome.end_reason,
        "driver": scenario.driver.name,
        "network": network,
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
        "t_collision_sumo": col.time if col is not None else None,  # [s] SUMO's report
        "n_collisions_all": len(outcome.collisions),
        "ego_final_edge": ego_edge,
        "ego_on_exit_edge": ego_edge == exit_edge,
        "max_abs_lateral_offset": float(np.nanmax(np.abs(ts["lateral_offset"])))
        if len(ts)
        else None,
        "ego_length": vp.length,
        "ego_width": vp.width,
        "timers_s": outcome.timers,
    }


def _execute(scenario: Scenario, folder: RunFolder) -> dict[str, Any]:
    """Run the scenario, writing its traces into ``folder``; returns the summary."""
    from drivermodel.metrics.collision import collision_fields
    from drivermodel.metrics.control import control_lost_reason
    from drivermodel.metrics.run_metrics import clean_timeseries, run_metrics_and_conflicts

    wall0 = time.perf_counter()
    parts = build_run(scenario, folder.sumo_dir)
    with parts.traffic as traffic:
        driver = parts.make_driver()
        vehicle = parts.make_vehicle()
        recorder = Recorder(BASE_COLUMNS + tuple(driver.trace_columns))
        foes = LongRecorder(FOE_COLUMNS)
        loop0 = time.perf_counter()
        outcome = simulate(parts.settings, traffic, vehicle, driver, recorder, foes)
        loop_wall = time.perf_counter() - loop0
        geometry = _geometry(traffic, scenario)
        ego_edge = traffic.ego_edge()
    ts = recorder.frame()
    foes_df = foes.frame()
    folder.write_traces(ts, foes_df, geometry)
    vp = parts.vehicle
    metrics, conflicts = run_metrics_and_conflicts(ts, foes_df, geometry, vp.length, vp.width)
    folder.write_conflicts(conflicts)
    exit_edge = traffic.ego_path.exit_edge
    summary = _summary(scenario, parts.network, outcome, driver, ts, ego_edge, exit_edge, vp)
    summary["loop_wall_time_s"] = loop_wall  # [s] the time loop alone (no start-up, metrics)
    summary["wall_time_s"] = time.perf_counter() - wall0
    summary.update(driver.summary())
    # the safety and behaviour metrics (drivermodel.metrics), from the traces just written;
    # where both define a quantity (decision and wait time, accepted gap) they agree
    summary.update(metrics)
    # the first criterion of a run that lost control (metrics.control): "" when it kept it
    summary["control_lost_reason"] = control_lost_reason(metrics)
    # the one collision answer: SUMO's contact or the footprints' overlap (metrics.collision)
    summary.update(
        collision_fields(
            summary["collision_sumo"],
            summary["t_collision_sumo"],
            bool(metrics["collision_footprint"]),
            float(metrics["t_collision_footprint"]),
            # the phase needs only these columns (the metrics cleaned the whole trace already)
            clean_timeseries(ts[[c for c in _PHASE_COLUMNS if c in ts.columns]]),
            geometry,
        )
    )
    return summary


def run_scenario(scenario: Scenario, out_dir: str | Path) -> RunResult:
    """Run one scenario into ``out_dir/<run_id>/``; never raises for a failure inside the run."""
    folder = RunFolder(Path(out_dir), scenario)
    try:
        try:
            summary = {**base_summary(scenario), **_execute(scenario, folder)}
        except Exception as err:  # a failure inside a run is recorded, never raised
            folder.write_error(traceback.format_exc())
            summary = failure_summary(scenario, f"{type(err).__name__}: {err}")
        summary = folder.publish(summary)
    except BaseException as err:  # not even the failure could be written (a full disk), or
        folder.discard()  # Ctrl-C: no temporary folder is left behind
        if isinstance(err, OSError) and not err.filename:  # say where it could not write
            raise OSError(err.errno, err.strerror or str(err), str(folder.final)) from None
        raise
    return RunResult(summary["status"], summary["message"], folder.final, summary)


def warm_up() -> float:
    """Load once per process what every run needs, and return the time it took [s].

    Imports the drivers, the body, the metrics and libsumo, and builds and steps a default body
    so that numba loads its cached kernels (~0.6 s). The first run of a process pays this
    otherwise; a batch's workers call it at start-up. Results do not depend on it.
    """
    t0 = time.perf_counter()
    import drivermodel.drivers.baseline  # noqa: F401
    import drivermodel.drivers.coupled  # noqa: F401  (imports the body and cognition)
    import drivermodel.drivers.fused_steps
    import drivermodel.metrics  # noqa: F401
    from drivermodel.body import Body, BodyParams
    from drivermodel.traffic.sumo import libsumo

    libsumo()

    body = Body(BodyParams())
    body.set_wheel_target(0.0)
    body.control(0.0)
    body.step(1e-3, 0.0)
    drivermodel.drivers.fused_steps.warm_up_fused_steps(body)  # the coupled driver's body steps
    return time.perf_counter() - t0
