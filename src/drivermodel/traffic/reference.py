"""SUMO alone on a session's traffic: the reference for "how much does the coupling cost".

Same network, demand, seed, step length and command-line options as a ``TrafficSession``
(collision checks, SSM device on the ego), but the ego is an ordinary SUMO vehicle on its
route, nothing is subscribed, moved or arbitrated. Used by benchmarks, which may not import
libsumo themselves.
"""

from __future__ import annotations

import shutil
import tempfile
import time
from pathlib import Path

from drivermodel.traffic import session as _session
from drivermodel.traffic import sumo, sumo_setup
from drivermodel.traffic.config import EGO_VTYPE, TrafficConfig, exit_edge, read_net


def sumo_alone_wall_time(config: TrafficConfig, duration: float) -> float:
    """Wall-clock seconds SUMO needs for ``duration`` [s] of simulated time on this traffic.

    Raises RuntimeError if a TrafficSession is open (one libsumo simulation per process).
    """
    owner = object()
    sumo.claim(owner, "a TrafficSession is open: close it before running SUMO alone")
    try:
        return _run_alone(config, duration)
    finally:
        sumo.release(owner)


def _run_alone(config: TrafficConfig, duration: float) -> float:
    ls = sumo.libsumo()
    sumo.use_wheel_sumo_home()
    net = str(Path(config.net_file).resolve())
    tmp = Path(tempfile.mkdtemp(prefix="drivermodel_sumo_alone_"))
    try:
        routes = tmp / "routes.rou.xml"
        routes.write_text(sumo_setup.routes_xml(config, net))
        ls.start(sumo_setup.sumo_command(config, net, routes, tmp, _session.EGO_ID))
        try:
            ego = config.ego
            ls.route.add("r_ego", [ego.approach, exit_edge(net, ego.approach, ego.turn)])
            length = read_net(net).getEdge(ego.approach).getLength()
            ls.vehicle.add(
                _session.EGO_ID,
                "r_ego",
                typeID=EGO_VTYPE,
                depart=repr(float(ego.insert_time)),
                departPos=repr(float(length) - _session.STOP_LINE_SETBACK),
                departSpeed="0",
            )
            steps = round(duration / config.step_length)
            t0 = time.perf_counter()
            for _ in range(steps):
                ls.simulationStep()
            return time.perf_counter() - t0
        finally:
            ls.close()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
