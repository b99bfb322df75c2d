"""Long runs in heavy traffic: the session stays consistent (slow; run with -m slow)."""

from __future__ import annotations

import numpy as np
import pytest

from drivermodel.traffic import Ego, Flow, TrafficConfig, TrafficSession


@pytest.mark.slow
@pytest.mark.parametrize(
    ("variant", "approach", "major", "minor"),
    [("allway_stop", "S2C", 250.0, 250.0), ("twoway_stop", "S2C", 150.0, 60.0),
     ("priority", "W2C", 250.0, 60.0)],
)  # fmt: skip
def test_gap_accepting_ego_in_heavy_traffic(net, variant, approach, major, minor) -> None:
    """Every movement loaded; the ego waits for the right of way and a 4 s gap in every
    conflict zone, then turns left: it gets through, is handed back, and nobody collides."""
    flows = tuple(
        Flow(approach=a, movement=m, veh_per_hour=major if a in ("E2C", "W2C") else minor)
        for a in ("N2C", "E2C", "W2C", "S2C")
        for m in ("left", "through", "right")
    )
    cfg = TrafficConfig(
        net_file=net(variant),
        flows=flows,
        ego=Ego(approach=approach, turn="left", insert_time=20.0),
    )
    with TrafficSession(cfg, np.random.default_rng(3)) as ts:
        path = ts.ego_path
        s, v, going, t_go = ts.perceive().ego_s, 0.0, False, None
        while ts.time < 320.0:
            p = ts.perceive()
            if not going and p.ego_has_right_of_way:
                going = all(o.tta > 4.0 or o.yielding for o in p.conflicts)
                t_go = ts.time
            if going:
                v = min(8.0, v + 2.0 * cfg.step_length)  # [m/s] 2 m/s^2 up to 8 m/s
                s += v * cfg.step_length
            if not ts.hand_back():
                x, y = path.point_at(s, ends="clamp")
                ts.move_ego(x, y, path.heading_at(s), v)
            ts.step()
            assert len(ts.foes()) == len(ts.foe_path_states())
        assert going and t_go is not None
        assert ts.hand_back()
        assert ts.collisions() == []
        assert ts.ego_offroad_time == 0.0
