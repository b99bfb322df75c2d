"""The junction as the ego meets it: everything static a session needs, read from the network
once (sumolib only, no simulation).

A ``JunctionSite`` holds the ego's turn path and conflict zones, every movement with its full
path, which conflict zone each foe movement shares with the ego and where along its path, the
stop lines, junction speeds, right-of-way relations and all-way-stop tie rules. It depends only
on the network file and the ego's approach, turn and approach distance, so a batch worker that
runs many sessions on the same network builds it once (``junction_site`` is cached).
"""

from __future__ import annotations

import functools
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NamedTuple

from drivermodel.traffic import network as nw
from drivermodel.traffic.arbitration import simultaneous_priority
from drivermodel.traffic.config import exit_edge, read_net
from drivermodel.traffic.network import ConflictZone, FoePathSpan, Movement, TurnPath


class LanePlace(NamedTuple):
    """Where a lane lies along a movement's path."""

    offset: float  # [m] path arclength of the lane's position 0
    ratio: float  # [-] path metres per SUMO lane-position metre


class ZoneSpan(NamedTuple):
    """One conflict zone a foe movement shares with the ego, and where along the foe's path."""

    zone_id: str
    span: FoePathSpan


def junction_node(net: str | Path, approach: str) -> str:
    """Id of the junction the ego's approach edge leads to (any network, not only node "C")."""
    return str(read_net(net).getEdge(approach).getToNode().getID())


def _approach_heading(net: Any, lane_id: str) -> float:
    """[rad] direction of travel at the end of an approach lane (0 = east, CCW+)."""
    shape = net.getLane(lane_id).getShape()
    (ax, ay), (bx, by) = shape[-2][:2], shape[-1][:2]
    return math.atan2(by - ay, bx - ax)


def _stop_controlled(net: Any, mv: Movement) -> bool:
    """Whether road users of ``mv`` must stop at their line (stop sign, all-way stop)."""
    conn = net.getEdge(mv.approach).getOutgoing()[net.getEdge(mv.exit)][0]
    return conn.getState() in ("s", "w")


@dataclass(frozen=True, eq=False)
class JunctionSite:
    """The static junction of one session (see the module docstring); all values SI."""

    net_file: str  # resolved path of the .net.xml
    node_id: str  # the junction's node id
    junction_type: str  # SUMO's junction type ("allway_stop", "priority", ...)
    exit_edge: str  # the ego's exit edge
    ego_movement: str  # the ego's movement id "<approach>-><exit>"
    approach_edge_length: float  # [m] SUMO length of the ego's approach edge
    ego_path: TurnPath  # the ego's reference path (starts before where it is inserted)
    conflict_zones: tuple[ConflictZone, ...]
    movements: dict[str, Movement]  # every movement through the junction by id
    paths: dict[str, TurnPath]  # full-length path of every movement (for foes' poses)
    lanes: dict[str, dict[str, LanePlace]]  # movement -> lane -> its place on the path
    spans: dict[str, tuple[ZoneSpan, ...]]  # foe movement -> the zones it shares with the ego
    stop_line_s: dict[str, float]  # [m] movement -> path arclength of its stop line
    last_exit: dict[str, float]  # [m] movement -> path arclength where its last zone ends
    release_s: dict[str, float]  # [m] movement -> ego rear arclength that clears its zones
    must_stop: dict[str, bool]  # movement -> its road users stop at their line
    ego_must_stop: bool  # the ego's movement is stop-controlled
    yield_to: frozenset[str]  # movements the ego's movement yields to (request table)
    v_junction: dict[str, float]  # [m/s] movement -> lowest speed limit of its internal lanes
    ties: dict[str, bool]  # movement -> it goes first when arriving together with the ego
    ego_lanes: dict[str, LanePlace]  # the ego path's lanes and their places on it
    same_lane: frozenset[str]  # movements that start on the ego's approach lane

    def zone(self, zone_id: str) -> ConflictZone:
        return next(z for z in self.conflict_zones if z.id == zone_id)


@functools.lru_cache(maxsize=16)
def _site(net: str, mtime: float, approach: str, turn: str, approach_length: float) -> JunctionSite:
    sumo_net = read_net(net)
    exit_ = exit_edge(net, approach, turn)
    ego_path = nw.turn_path(net, approach, exit_, approach_length=approach_length)
    node = junction_node(net, approach)
    zones = tuple(nw.conflict_zones(net, ego_path, node))
    movements = {m.id: m for m in nw.movements(net, node)}
    paths = {
        m.id: nw.turn_path(net, m.approach, m.exit, approach_length=None)
        for m in movements.values()
    }
    lanes = {
        m.id: {
            lane: LanePlace(off, ratio)
            for lane, off, ratio in zip(m.lanes, m.lane_offsets, m.lane_ratios, strict=True)
        }
        for m in movements.values()
    }
    spans: dict[str, list[ZoneSpan]] = {}
    for z in zones:
        for span in z.foe_paths:
            spans.setdefault(span.movement, []).append(ZoneSpan(z.id, span))
    zone_by_id = {z.id: z for z in zones}
    ego_id = f"{approach}->{exit_}"
    ego_mv = movements[ego_id]
    heading = {m.id: _approach_heading(sumo_net, m.lanes[0]) for m in movements.values()}
    return JunctionSite(
        net_file=net,
        node_id=node,
        junction_type=sumo_net.getNode(node).getType(),
        exit_edge=exit_,
        ego_movement=ego_id,
        approach_edge_length=float(sumo_net.getEdge(approach).getLength()),
        ego_path=ego_path,
        conflict_zones=zones,
        movements=movements,
        paths=paths,
        lanes=lanes,
        spans={mv: tuple(s) for mv, s in spans.items()},
        stop_line_s={m.id: m.stop_line_s for m in movements.values()},
        last_exit={mv: max(zs.span.s_exit for zs in s) for mv, s in spans.items()},
        # the ego's rear must pass the end of the last zone it shares with a movement
        release_s={
            mv: max(zone_by_id[zs.zone_id].ego_s_exit for zs in s) for mv, s in spans.items()
        },
        must_stop={mid: _stop_controlled(sumo_net, m) for mid, m in movements.items()},
        ego_must_stop=_stop_controlled(sumo_net, ego_mv),
        yield_to=frozenset(
            m.id
            for m in movements.values()
            if m.id in spans and nw.ego_must_yield(net, ego_mv.link_index, m.link_index, node)
        ),
        # netconvert lowers the speed limit of tight turns' internal lanes
        v_junction={
            m.id: min(sumo_net.getLane(lid).getSpeed() for lid in m.lanes[1:-1] or m.lanes)
            for m in movements.values()
        },
        ties={
            m.id: simultaneous_priority(heading[ego_id], ego_mv.turn, heading[m.id], m.turn)
            for m in movements.values()
        },
        ego_lanes={
            lane: LanePlace(off, ratio)
            for lane, off, ratio in zip(
                ego_path.lanes, ego_path.lane_offsets, ego_path.lane_ratios, strict=True
            )
        },
        same_lane=frozenset(m.id for m in movements.values() if m.lanes[0] == ego_path.lanes[0]),
    )


def junction_site(
    net_file: str | Path, approach: str, turn: str, approach_distance: float
) -> JunctionSite:
    """The junction the ego on ``approach`` turning ``turn`` meets, cached per network file
    (and its modification time) and turn. The ego's path starts before where it is inserted,
    ``approach_distance`` [m] before its stop line, plus 20 m to look back."""
    net = str(Path(net_file).resolve())
    approach_length = max(nw.APPROACH_LENGTH, approach_distance + 20.0)
    return _site(net, os.path.getmtime(net), approach, turn, approach_length)
