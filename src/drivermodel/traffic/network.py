"""Junction geometry from the network's lane shapes: the ego's turn path, the foes' movement
paths, and the conflict zones between them (sumolib only, no simulation).

A *movement* is one way through the junction: approach lane -> internal lane(s) -> exit lane.
Its path is the concatenation of those lane shapes; a foe on lane ``L`` at lane position ``p``
sits at path arclength ``lane_offset[L] + lane_ratio[L] * p`` (the ratio maps SUMO's stored
lane length onto the shape's length; it differs from 1 by < 1e-3 here).

Conflict zones are the overlaps of the ego's internal-lane footprint with each foe movement's
internal-lane footprint, both as wide as their lanes: they hold the crossing and merging
areas; movements from the ego's own approach lane are followers, not foes, and are left out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from drivermodel.polyline import Polyline
from drivermodel.traffic import geometry as geo
from drivermodel.traffic.config import TURNS, read_net

APPROACH_LENGTH = 30.0  # [m] of the approach lane kept on the ego's path before the stop line
# Lane-wide footprints of neighbouring lanes touch along their shared border and overlap in
# thin slivers where one of them curves; such a sliver is no conflict. A zone counts only where
# the two centrelines come closer than the sum of the lane half-widths minus this margin [m]:
# with 3.2 m lanes that is 2.2 m, i.e. two 1.8 m wide cars on their lane centres would touch.
MIN_LATERAL_OVERLAP = 1.0  # [m]


class TurnPath(Polyline):
    """Reference path of a movement through the junction, through the junction's internal-lane
    shapes: the ego's from ~30 m before the stop line (``turn_path``'s ``approach_length``),
    a foe movement's from the start of its approach lane, to the end of the exit lane. A
    :class:`~drivermodel.polyline.Polyline` with the lanes it runs on."""

    def __init__(
        self,
        xy: np.ndarray,
        stop_line_s: float,
        junction_exit_s: float,
        exit_edge: str,
        lanes: tuple[str, ...],
        lane_offsets: tuple[float, ...],
        lane_ratios: tuple[float, ...],
    ) -> None:
        super().__init__(xy)
        self.stop_line_s = stop_line_s  # [m] arclength of the stop line (end of the approach)
        self.junction_exit_s = junction_exit_s  # [m] arclength where the exit lane begins
        self.exit_edge = exit_edge  # id of the exit edge
        self.lanes = lanes  # lane ids along the path (approach, internal..., exit)
        self.lane_offsets = lane_offsets  # [m] path arclength where each lane's position 0 lies
        self.lane_ratios = lane_ratios  # [-] path metres per SUMO lane-position metre, per lane


@dataclass(frozen=True)
class Movement:
    """A foe movement through the junction (lane-level)."""

    id: str  # "<approach>-><exit>", e.g. "E2C->C2W"
    approach: str  # approach edge id
    exit: str  # exit edge id
    turn: str  # "left" | "through" | "right"
    lanes: tuple[str, ...]  # approach lane, internal lane(s), exit lane
    lane_offsets: tuple[float, ...]  # [m] path arclength of each lane's start
    lane_ratios: tuple[float, ...]  # [-] path metres per SUMO lane-position metre, per lane
    stop_line_s: float  # [m] path arclength of the stop line
    link_index: int  # junction link index of its approach connection


@dataclass(frozen=True)
class FoePathSpan:
    """Where one foe movement's footprint is inside a conflict zone."""

    movement: str  # Movement.id
    lanes: tuple[str, ...]  # the movement's lanes (approach, internal..., exit)
    s_entry: float  # [m] arclength along the foe path where its footprint enters the zone
    s_exit: float  # [m] ... and leaves it


@dataclass(frozen=True, eq=False)
class ConflictZone:
    """An area shared by the ego's turn footprint and one foe movement's footprint."""

    id: str
    polygon: np.ndarray  # (M, 2) [m] convex hull of the overlap, counter-clockwise
    ego_s_entry: float  # [m] along the ego's TurnPath where the ego footprint enters the zone
    ego_s_exit: float  # [m] ... and leaves it
    foe_paths: tuple[FoePathSpan, ...]
    foe_lanes: tuple[str, ...]  # every lane id of the foe paths (for look-ups)
    foe_edges: tuple[str, ...]  # every edge id of the foe paths


def _lane_chain(net, approach_lane, conn) -> list:  # noqa: ANN001
    """Lanes of a movement: approach lane, the via lane(s) in order, the exit lane."""
    lanes = [approach_lane]
    via = conn.getViaLaneID()
    while via:
        lane = net.getLane(via)
        lanes.append(lane)
        nxt = lane.getOutgoing()
        via = nxt[0].getViaLaneID() if nxt else ""
    lanes.append(conn.getToLane())
    return lanes


def _chain_geometry(lanes: list) -> tuple[np.ndarray, list[float], list[float]]:
    """Concatenated shape of ``lanes`` [m], each lane's start arclength along it [m], and
    each lane's shape-length / stored-length ratio.

    SUMO lane positions run over the stored lane length; the shape can be a little longer
    or shorter (by mm here), so a lane position ``p`` maps to path arclength
    ``offset + p * ratio``.
    """
    pts: list[tuple[float, float]] = []
    offsets: list[float] = []
    ratios: list[float] = []
    total = 0.0
    for lane in lanes:
        shape = [(float(x), float(y)) for x, y, *_ in lane.getShape()]
        shape_len = float(geo.arclength(np.asarray(shape))[-1])
        offsets.append(total)
        ratios.append(shape_len / float(lane.getLength()))
        total += shape_len
        if pts and _close(pts[-1], shape[0]):
            shape = shape[1:]
        pts.extend(shape)
    return geo.dedupe(np.asarray(pts, dtype=float)), offsets, ratios


def _close(a: tuple[float, float], b: tuple[float, float]) -> bool:
    return math.hypot(a[0] - b[0], a[1] - b[1]) < 1e-6


def movements(net_file: str | Path, node_id: str = "C") -> list[Movement]:
    """Every movement through junction ``node_id``."""
    net = read_net(net_file)
    node = net.getNode(node_id)
    out = []
    for edge in node.getIncoming():
        if edge.getFunction() == "internal":
            continue
        for to_edge, conns in edge.getOutgoing().items():
            for conn in conns:
                turn = next((t for t, d in TURNS.items() if d == conn.getDirection()), None)
                if turn is None:
                    continue
                lanes = _lane_chain(net, conn.getFromLane(), conn)
                _, offsets, ratios = _chain_geometry(lanes)
                out.append(
                    Movement(
                        id=f"{edge.getID()}->{to_edge.getID()}",
                        approach=edge.getID(),
                        exit=to_edge.getID(),
                        turn=turn,
                        lanes=tuple(lane.getID() for lane in lanes),
                        lane_offsets=tuple(offsets),
                        lane_ratios=tuple(ratios),
                        stop_line_s=offsets[1],
                        link_index=int(conn.getJunctionIndex()),
                    )
                )
    return out


def _movement_lanes(net_file: str | Path, approach: str, exit_: str) -> list:
    net = read_net(net_file)
    conns = net.getEdge(approach).getOutgoing()[net.getEdge(exit_)]
    return _lane_chain(net, conns[0].getFromLane(), conns[0])


def turn_path(
    net_file: str | Path, approach: str, exit_: str, approach_length: float | None = APPROACH_LENGTH
) -> TurnPath:
    """Reference path of the movement ``approach -> exit_``, starting ``approach_length`` [m]
    before the stop line (None: at the start of the approach lane)."""
    lanes = _movement_lanes(net_file, approach, exit_)
    xy, offsets, ratios = _chain_geometry(lanes)
    s = geo.arclength(xy)
    stop_line = float(offsets[1])
    junction_exit = float(offsets[-1])
    start = 0.0 if approach_length is None else max(0.0, stop_line - approach_length)
    keep = s > start
    xy0 = Polyline(xy).point_at(start, ends="clamp")
    xy = np.vstack([xy0, xy[keep]])
    shift = start
    return TurnPath(
        xy=xy,
        stop_line_s=stop_line - shift,
        junction_exit_s=junction_exit - shift,
        exit_edge=exit_,
        lanes=tuple(lane.getID() for lane in lanes),
        lane_offsets=tuple(o - shift for o in offsets),
        lane_ratios=tuple(ratios),
    )


def _internal_xy(lanes: list) -> np.ndarray:
    return _chain_geometry(lanes[1:-1])[0]


def _span(path: Polyline, pieces: list[np.ndarray]) -> tuple[float, float]:
    """Arclength range [m] along a path covered by the projections of the pieces' vertices."""
    ss = [path.project(float(p[0]), float(p[1]))[0] for pc in pieces for p in pc]
    return min(ss), max(ss)


def sliver(xy_a: np.ndarray, xy_b: np.ndarray, half_sum: float) -> bool:
    """True if the centrelines never come closer than ``half_sum - MIN_LATERAL_OVERLAP`` [m]."""
    a = geo.resample(xy_a, 0.1)
    b = geo.resample(xy_b, 0.1)
    d2 = ((a[:, None, :] - b[None, :, :]) ** 2).sum(axis=2)
    return float(np.sqrt(d2.min())) >= half_sum - MIN_LATERAL_OVERLAP


def conflict_zones(net_file: str | Path, ego: TurnPath, node_id: str = "C") -> list[ConflictZone]:
    """Conflict zones between the ego's turn and every foe movement through ``node_id``.

    Each foe movement whose internal-lane footprint overlaps the ego's gives one zone per
    connected overlap along the ego's path (overlap pieces whose ego arclength ranges touch).
    """
    net = read_net(net_file)
    ego_lanes = [net.getLane(lid) for lid in ego.lanes]
    ego_int = _internal_xy(ego_lanes)
    ego_half = 0.5 * float(ego_lanes[1].getWidth())
    zones: list[ConflictZone] = []
    for mv in movements(net_file, node_id):
        if mv.lanes[0] == ego.lanes[0]:
            continue  # same approach lane: followers of the ego, not crossing foes
        lanes = [net.getLane(lid) for lid in mv.lanes]
        foe_int = _internal_xy(lanes)
        foe_half = 0.5 * float(lanes[1].getWidth())
        pieces = geo.footprint_overlaps(ego_int, ego_half, foe_int, foe_half)
        if not pieces:
            continue
        if sliver(ego_int, foe_int, ego_half + foe_half):
            continue
        foe_path = Polyline(_chain_geometry(lanes)[0])
        spans = sorted(((_span(ego, [p]), p) for p in pieces), key=lambda sp: sp[0])
        clusters: list[list] = []
        for (lo, hi), piece in spans:
            if clusters and lo <= clusters[-1][1] + 1e-6:
                clusters[-1][1] = max(clusters[-1][1], hi)
                clusters[-1][2].append(piece)
            else:
                clusters.append([lo, hi, [piece]])
        for k, (lo, hi, cl) in enumerate(clusters):
            # internal-lane footprints run from the stop lines to the exit lanes; the corners
            # of a segment rectangle whose end is not square to the lane's end (a curve's first
            # or last segment) can project a little before or past them (~2 cm here)
            f_lo, f_hi = _span(foe_path, cl)
            f_lo = max(f_lo, mv.stop_line_s)
            f_hi = min(f_hi, mv.lane_offsets[-1])
            lo = max(lo, ego.stop_line_s)
            hi = min(hi, ego.junction_exit_s)
            zones.append(
                ConflictZone(
                    id=f"{mv.id}#{k}",
                    polygon=geo.convex_hull(np.vstack(cl)),
                    ego_s_entry=float(lo),
                    ego_s_exit=float(hi),
                    foe_paths=(FoePathSpan(mv.id, mv.lanes, float(f_lo), float(f_hi)),),
                    foe_lanes=mv.lanes,
                    foe_edges=tuple(dict.fromkeys(lid.rsplit("_", 1)[0] for lid in mv.lanes)),
                )
            )
    return sorted(zones, key=lambda z: (z.ego_s_entry, z.id))


def ego_must_yield(net_file: str | Path, ego_link: int, foe_link: int, node_id: str = "C") -> bool:
    """True if the junction's request table makes link ``ego_link`` yield to ``foe_link``
    (netconvert's ``<request response=...>``, read through sumolib's ``Node.forbids``)."""
    node = read_net(net_file).getNode(node_id)
    conns = {
        c.getJunctionIndex(): c
        for edge in node.getIncoming()
        if edge.getFunction() != "internal"
        for group in edge.getOutgoing().values()
        for c in group
    }
    return bool(node.forbids(conns[foe_link], conns[ego_link]))
