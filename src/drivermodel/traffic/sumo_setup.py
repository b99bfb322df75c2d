"""SUMO inputs for a session: the route file (vTypes, Poisson flows) and the command line.

Pure functions (no simulation), so the options every run depends on can be tested directly.
"""

from __future__ import annotations

from pathlib import Path
from xml.sax.saxutils import quoteattr

from drivermodel.traffic.config import EGO_VTYPE, TrafficConfig, VType, exit_edge, read_net

FLOW_HORIZON = 86400.0  # [s] end of a flow without an end when the session has no end_time


def vtype_xml(vid: str, v: VType, allway_stop_wait: float) -> str:
    """One ``<vType>`` (Krauss); speedDev 0 so that ``speed_factor`` is exactly the factor."""
    return (
        f'    <vType id={quoteattr(vid)} accel="{v.accel!r}" decel="{v.decel!r}" '
        f'emergencyDecel="{v.emergency_decel!r}" length="{v.length!r}" width="{v.width!r}" '
        f'minGap="{v.min_gap!r}" maxSpeed="{v.max_speed!r}" sigma="{v.sigma!r}" '
        f'tau="{v.tau!r}" speedFactor="{v.speed_factor!r}" speedDev="0" '
        f'jmAllwayStopWait="{allway_stop_wait!r}"/>\n'
    )


def all_vtypes(cfg: TrafficConfig) -> dict[str, VType]:
    """Every vehicle type of a session by SUMO id: the demand's and the ego's."""
    types = dict(cfg.vtypes)
    types.setdefault(EGO_VTYPE, cfg.ego.vtype)
    return types


def routes_xml(cfg: TrafficConfig, net_file: str | Path) -> str:
    """Route file: every vType (plus the ego's), one route per movement, one flow per Flow.

    Arrivals are Poisson: SUMO ``period="exp(rate)"`` with rate = veh_per_hour / 3600 [1/s].
    Flows enter at the start of their approach edge at the maximum safe speed.
    """
    types = all_vtypes(cfg)
    rows = ['<?xml version="1.0" encoding="UTF-8"?>\n<routes>\n']
    rows += [vtype_xml(vid, v, cfg.allway_stop_wait) for vid, v in types.items()]
    horizon = cfg.end_time if cfg.end_time is not None else FLOW_HORIZON
    routes: dict[str, str] = {}
    flows = []
    for i, f in enumerate(cfg.flows):
        if f.veh_per_hour <= 0.0:
            continue
        to = exit_edge(net_file, f.approach, f.movement)
        rid = f"r_{f.approach}_{to}"
        routes[rid] = f"{f.approach} {to}"
        end = f.end if f.end is not None else horizon
        flows.append(
            (
                f.begin,
                i,
                f'    <flow id="f{i}_{f.approach}_{f.movement}" type={quoteattr(f.vtype)} '
                f'route="{rid}" begin="{f.begin!r}" end="{end!r}" '
                f'period="exp({f.veh_per_hour / 3600.0!r})" departLane="best" '
                f'departSpeed="max" departPos="base"/>\n',
            )
        )
    for i, v in enumerate(cfg.vehicles):
        to = exit_edge(net_file, v.approach, v.movement)
        rid = f"r_{v.approach}_{to}"
        routes[rid] = f"{v.approach} {to}"
        length = read_net(net_file).getEdge(v.approach).getLength()
        pos = length - v.distance
        if pos < 0.0:
            raise ValueError(
                f"scripted vehicle {i}: distance {v.distance} m is longer than its approach "
                f"{v.approach} ({length:.1f} m)"
            )
        flows.append(
            (
                v.depart,
                len(cfg.flows) + i,
                f'    <vehicle id="{v.sumo_id(i)}" type={quoteattr(v.vtype)} route="{rid}" '
                f'depart="{v.depart!r}" departLane="best" departPos="{pos!r}" '
                f'departSpeed="{v.speed!r}"/>\n',
            )
        )
    rows += [f'    <route id="{rid}" edges="{edges}"/>\n' for rid, edges in routes.items()]
    rows += [row for _, _, row in sorted(flows)]  # SUMO wants departures sorted by time
    rows.append("</routes>\n")
    return "".join(rows)


def sumo_command(
    cfg: TrafficConfig, net_file: str | Path, routes: Path, out: Path, ego_id: str
) -> list[str]:
    """The ``sumo`` command line for a session (libsumo ignores the binary name)."""
    cmd = [
        "sumo",
        "--net-file", str(net_file),
        "--route-files", str(routes),
        "--seed", str(int(cfg.seed)),
        "--step-length", repr(float(cfg.step_length)),
        "--collision.check-junctions", "true",
        # a collision is physical contact: SUMO's default also flags a follower closer than
        # its minGap (2.5 m), which a driver standing 2 m behind a queued car is not
        "--collision.mingap-factor", "0",
        # collisions are recorded, not resolved: removing or teleporting the driven ego
        # would end the caller's loop mid-step
        "--collision.action", "warn",
        "--collision-output", str(out / "collisions.xml"),
        "--time-to-teleport", "-1",
        "--no-step-log", "true",
        "--no-warnings", "true",
        "--duration-log.disable", "true",
    ]  # fmt: skip
    if cfg.ssm:
        cmd += [
            "--device.ssm.explicit", ego_id,
            "--device.ssm.measures", "TTC DRAC PET",
            "--device.ssm.file", str(out / "ssm.xml"),
            "--device.ssm.trajectories", "false",
        ]  # fmt: skip
    if cfg.fcd:
        cmd += ["--fcd-output", str(out / "fcd.xml")]
    if cfg.end_time is not None:
        cmd += ["--end", repr(float(cfg.end_time))]
    return cmd
