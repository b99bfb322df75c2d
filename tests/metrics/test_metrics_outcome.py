"""The one answer every consumer shows (``drivermodel.metrics.outcome``), on summaries as
``summary.json`` holds them (nan as None) and as a batch table's rows (numpy values)."""

from __future__ import annotations

import numpy as np

from drivermodel.metrics.outcome import collided, collision_text, control_lost_text, shown_status

OK = {"status": "ok", "collision_sumo": False, "collision_footprint": False}


def test_the_shown_status_in_order_of_severity() -> None:
    assert shown_status(OK) == "ok"
    assert shown_status({**OK, "status": "collision", "collision_sumo": True}) == "collision"
    # a footprint-only collision is a collision, whatever SUMO's status says
    assert shown_status({**OK, "collision_footprint": True}) == "collision"
    assert shown_status({**OK, "collision": True, "collision_source": "footprint"}) == "collision"
    # a run that lost the car shows that, collision or not
    lost = {**OK, "control_lost": True, "control_lost_time": 41.53}
    assert shown_status(lost) == "control_lost"
    assert shown_status({**lost, "collision": True}) == "control_lost"
    assert shown_status({"status": "failed", "control_lost": True}) == "failed"
    assert shown_status({"status": "missing"}) == "missing"
    # a batch table's row: numpy flags, nan for "no value"
    row = {**OK, "control_lost": np.bool_(False), "collision": np.nan}
    assert shown_status(row) == "ok" and not collided(row)


def test_the_collision_answer_and_its_words() -> None:
    assert collision_text(OK) == "no"
    old = {**OK, "collision_footprint": True}  # a summary from before `collision`
    assert collided(old) and collision_text(old) == "yes (footprint)"
    new = {
        **OK,
        "collision_footprint": True,
        "collision_sumo": True,
        "collision": True,
        "collision_source": "both",
        "collision_phase": "turning",
        "t_collision": 12.345,
    }
    assert collision_text(new) == "yes (SUMO and footprint, turning, t=12.35 s)"
    # `collision` is the answer where it is recorded
    assert not collided({**OK, "collision_sumo": True, "collision": False})


def test_the_control_lost_words() -> None:
    assert control_lost_text(OK) == ""
    s = {**OK, "control_lost": True, "control_lost_time": 16.62, "control_lost_reason": "lane"}
    assert control_lost_text(s) == "control lost at t=16.62 s: out of its lane by more than 1 m"
    # the reason from the criteria's times where the text field is missing
    s = {**OK, "control_lost": True, "control_lost_time": 3.0, "control_lost_time_offroad": 3.0}
    assert control_lost_text(s) == "control lost at t=3.00 s: off the road"
