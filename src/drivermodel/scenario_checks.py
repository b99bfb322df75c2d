"""The checks of a scenario that need more than one field: the rates, the run's step counts, the
flows' rates after ``demand.scale``, the network and the edges and movements it names, the
driver's parameters.

``check_scenario`` runs them on a :class:`drivermodel.scenario.Scenario` whose fields each
passed their own ranges, in a fixed order (the first problem is the one reported), and raises
:class:`drivermodel.errors.InputError` (one line: file, field, value, what is accepted).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from drivermodel.errors import InputError
from drivermodel.rates import whole_ratio
from drivermodel.traffic.config import MAX_FLOW, MIN_FLOW

if TYPE_CHECKING:
    from drivermodel.scenario import Scenario

#: [steps] at most this many traffic steps from t = 0 to the end of a run (insert_time +
#: duration, at the traffic step): 1 h at 2 ms
MAX_TRAFFIC_STEPS = 2_000_000
#: at most this many body steps per traffic step (traffic_step / body_step)
MAX_SUBSTEPS = 10_000


def check_scenario(s: Scenario, file: Path | None) -> None:
    """Checks that need more than one field: rates, the network's edges, the driver."""
    _check_rates(s, file)
    _check_flow_rates(s, file)
    _check_network(s, file)
    # driver: a registered name, with parameters its own model accepts
    from drivermodel.drivers import validate_driver

    s.driver._typed = validate_driver(s.driver.name, s.driver.params, file)  # kept: built once
    check_rates = getattr(s.driver._typed, "check_rates", None)  # a driver's rates vs ours
    if check_rates is not None:
        check_rates(s.rates.control_step, file)


def _check_rates(s: Scenario, file: Path | None) -> None:
    """Traffic step > control step > body step, each a whole multiple of the next; the run's
    step counts within ``MAX_TRAFFIC_STEPS`` and ``MAX_SUBSTEPS``."""
    r = s.rates
    for big, small, name_big, name_small in (
        (r.traffic_step, r.control_step, "traffic_step", "control_step"),
        (r.control_step, r.body_step, "control_step", "body_step"),
    ):
        if whole_ratio(big, small) is None:
            raise InputError(
                file,
                f"rates.{name_small}",
                small,
                f"a step that divides rates.{name_big} = {big} a whole number of times",
            )
    if s.run.duration < r.traffic_step:
        accepted = f">= rates.traffic_step = {r.traffic_step}"
        raise InputError(file, "run.duration", s.run.duration, accepted)
    n_traffic = (s.ego.insert_time + s.run.duration + s.run.after_exit) / r.traffic_step
    if n_traffic > MAX_TRAFFIC_STEPS:
        raise InputError(
            file,
            "rates.traffic_step",
            r.traffic_step,
            f"at most {MAX_TRAFFIC_STEPS} traffic steps per run (ego.insert_time + run.duration "
            f"+ run.after_exit = {s.ego.insert_time + s.run.duration + s.run.after_exit:g} s "
            f"needs {n_traffic:.0f}): a longer step or a shorter run",
        )
    n_sub = r.traffic_step / r.body_step
    if n_sub > MAX_SUBSTEPS:
        accepted = f"at most {MAX_SUBSTEPS} body steps per traffic step (this gives {n_sub:.0f})"
        raise InputError(file, "rates.body_step", r.body_step, accepted)


def _check_flow_rates(s: Scenario, file: Path | None) -> None:
    """Every flow's rate times ``demand.scale`` 0 or within MIN_FLOW..MAX_FLOW."""
    for i, f in enumerate(s.demand.flows):
        rate = f.veh_per_hour * s.demand.scale
        if 0 < rate < MIN_FLOW or rate > MAX_FLOW:
            raise InputError(
                file,
                f"demand.flows[{i}].veh_per_hour",
                f.veh_per_hour,
                f"0 or {MIN_FLOW:g}..{MAX_FLOW:g} veh/h times demand.scale = {s.demand.scale:g} "
                f"(this gives {rate:g} veh/h)",
            )


def _check_network(s: Scenario, file: Path | None) -> None:
    """A SUMO network (checked safely), then the edges, movements and vtypes named."""
    net = s.net_file
    field = "network.net_file" if s.network.net_file is not None else "network.variant"
    if not net.is_file():
        value = str(s.network.net_file) if s.network.net_file is not None else s.network.variant
        raise InputError(file, field, value, f"an existing SUMO network (looked for {net})")
    from drivermodel.traffic.config import exit_edge, read_net
    from drivermodel.traffic.netcheck import check_network

    edges = set(check_network(net, file, field).edges)
    accepted = ", ".join(sorted(e for e in edges if not e.startswith(":")))
    if s.ego.approach not in edges:
        raise InputError(file, "ego.approach", s.ego.approach, f"an edge of {net.name}: {accepted}")
    try:
        exit_edge(net, s.ego.approach, s.ego.turn)
    except ValueError:
        raise InputError(
            file, "ego.turn", s.ego.turn, f"a movement that exists from {s.ego.approach}"
        ) from None

    def approach_length(edge: str) -> float:
        return float(read_net(net).getEdge(edge).getLength())

    vt_ego = s.ego.vtype
    room = approach_length(s.ego.approach) - vt_ego.length
    if s.ego.approach_distance > room:
        raise InputError(
            file,
            "ego.approach_distance",
            s.ego.approach_distance,
            f"at most {room:.1f} m (the approach {s.ego.approach} less the ego's length)",
        )
    users: list[tuple[str, int, Any]] = [("flows", i, f) for i, f in enumerate(s.demand.flows)]
    users += [("vehicles", i, v) for i, v in enumerate(s.demand.vehicles)]
    for table, i, flow in users:
        where = f"demand.{table}[{i}]"
        if flow.approach not in edges:
            raise InputError(
                file, f"{where}.approach", flow.approach, f"an edge of {net.name}: {accepted}"
            )
        try:
            exit_edge(net, flow.approach, flow.movement)
        except ValueError:
            raise InputError(
                file,
                f"{where}.movement",
                flow.movement,
                f"a movement that exists from {flow.approach}",
            ) from None
        _check_vtype(s, file, f"{where}.vtype", flow.vtype)
        if table == "flows" and flow.end is not None and flow.end <= flow.begin:
            raise InputError(file, f"{where}.end", flow.end, f"> begin = {flow.begin}")
        if table == "vehicles" and flow.distance > approach_length(flow.approach):
            raise InputError(
                file,
                f"{where}.distance",
                flow.distance,
                f"at most the length of {flow.approach} ({approach_length(flow.approach):.1f} m)",
            )

    trial = s.demand.trial
    if trial is not None:
        if trial.approach not in edges:
            raise InputError(
                file, "demand.trial.approach", trial.approach, f"an edge of {net.name}: {accepted}"
            )
        _check_vtype(s, file, "demand.trial.vtype", trial.vtype)
        vt = s.demand.vtypes[trial.vtype]
        speed = trial.distance / trial.tta
        if speed > min(vt.max_speed, vt.speed_factor * 13.9 * 1.0001):
            raise InputError(
                file,
                "demand.trial.tta",
                trial.tta,
                f"a speed distance/tta = {speed:.1f} m/s within vtype {trial.vtype!r}'s "
                "max_speed and speed_factor x the lane's 13.9 m/s",
            )


def _check_vtype(s: Scenario, file: Path | None, field: str, vtype: str) -> None:
    """``vtype`` names one of ``demand.vtypes``."""
    if vtype not in s.demand.vtypes:
        raise InputError(
            file, field, vtype, f"one of demand.vtypes: {', '.join(sorted(s.demand.vtypes))}"
        )
