"""The viewer in a real headless Chromium (Debian's ``chromium``, driven by Playwright): it
loads without console errors, draws, moves the ego along the recorded trace when the slider
moves, and plays. Screenshots are kept in tests/artifacts/view/."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from drivermodel.view import write_view

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
VIEWPORT = {"width": 1400, "height": 1000}


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    assert Path(CHROMIUM).is_file(), "Debian's chromium is needed (.ci/run installs it)"
    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield b
        b.close()


def open_view(browser, html: Path):
    """A page showing the viewer, with every console message and page error collected."""
    page = browser.new_page(viewport=VIEWPORT)
    messages: list[tuple[str, str]] = []
    page.on("console", lambda m: messages.append((m.type, m.text)))
    page.on("pageerror", lambda e: messages.append(("pageerror", str(e))))
    failed: list[str] = []
    page.on("requestfailed", lambda r: failed.append(r.url))
    page.goto(html.as_uri())
    page.wait_for_function("window.drivermodelViewer && window.drivermodelViewer.state.draws > 0")
    return page, messages, failed


def canvas_stats(page, canvas_id: str) -> dict:
    """Distinct colours and the share of pixels unlike the corner pixel of a canvas."""
    return page.evaluate(
        """(id) => {
          const c = document.getElementById(id), ctx = c.getContext('2d');
          const d = ctx.getImageData(0, 0, c.width, c.height).data;
          const bg = [d[0], d[1], d[2]], colours = new Set();
          let differ = 0;
          for (let i = 0; i < d.length; i += 16) {
            colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
            const dist = Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1])
              + Math.abs(d[i + 2] - bg[2]);
            if (dist > 30) differ++;
          }
          return {colours: colours.size, share: differ / (d.length / 16)};
        }""",
        canvas_id,
    )


def pixel_at(page, canvas_id: str, u: float, v: float) -> list[int]:
    """RGB of a canvas at CSS pixel (u, v)."""
    return page.evaluate(
        """([id, u, v]) => {
          const c = document.getElementById(id), r = window.devicePixelRatio || 1;
          const px = c.getContext('2d').getImageData(Math.round(u * r), Math.round(v * r), 1, 1);
          return Array.from(px.data).slice(0, 3);
        }""",
        [canvas_id, u, v],
    )


@pytest.fixture(scope="module")
def coupled_html(coupled_60s_run: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_view(coupled_60s_run, tmp_path_factory.mktemp("html") / "view.html")


def test_viewer_loads_without_console_errors_and_draws(browser, coupled_html, artifacts) -> None:
    page, messages, failed = open_view(browser, coupled_html)
    state = page.evaluate("window.drivermodelViewer.state")
    # the middle of the turn (the frames of the trace's "turning" phase)
    phase = page.evaluate("window.drivermodelViewer.data.phase")
    turning = [i for i, k in enumerate(phase["index"]) if k >= 0 and phase["names"][k] == "turning"]
    mid = turning[len(turning) // 2]
    page.evaluate(f"window.drivermodelViewer.seek({mid})")
    page.screenshot(path=str(artifacts / "coupled_turning.png"), full_page=True)
    errors = [m for m in messages if m[0] in ("error", "pageerror", "warning")]
    assert errors == [], errors
    assert failed == []  # nothing was fetched (and failed)
    assert state["frame"] == 0 and state["drawn"]["ego"] is not None
    for cid in ("top-canvas", "arm-canvas", "dec-canvas"):
        stats = canvas_stats(page, cid)
        assert stats["colours"] > 20, (cid, stats)
        assert stats["share"] > 0.05, (cid, stats)
    # both hands drawn where the grip holds them on the rim: at each hand's rim angle turned by
    # the recorded wheel angle (the page's own forward kinematics of the joint angles)
    hands = page.evaluate("window.drivermodelViewer.state.drawn.hands")
    data = page.evaluate("window.drivermodelViewer.data.arms")
    wheel = page.evaluate(f"window.drivermodelViewer.data.series.wheel_angle[{mid}]")
    assert abs(wheel) > 0.3  # [rad] mid-turn
    assert [h["grip"] for h in hands] == ["gripped", "gripped"]
    for h, a in zip(hands, data["arms"], strict=True):
        angle = a["rim_angle"] + wheel
        r = data["wheel_radius"]
        assert h["x"] == pytest.approx(r * math.cos(angle), abs=1e-3)
        assert h["y"] == pytest.approx(r * math.sin(angle), abs=1e-3)
    page.close()


def test_slider_moves_the_drawn_ego_along_the_recorded_trace(
    browser, coupled_html, coupled_60s_run, artifacts
) -> None:
    ts = pd.read_parquet(coupled_60s_run / "timeseries.parquet")
    page, messages, _ = open_view(browser, coupled_html)
    t = np.asarray(page.evaluate("window.drivermodelViewer.data.t"))
    # three time points during the turn, reached by clicking the slider where they are
    turning = ts.loc[ts["phase"] == "turning", "t"].to_numpy()
    targets = [np.quantile(turning, q) for q in (0.2, 0.5, 0.8)]
    box = page.locator("#slider").bounding_box()
    drawn, recorded = [], []
    for k, tk in enumerate(targets):
        # the range input's thumb travels the track less one thumb width (~16 px)
        frac = (np.searchsorted(t, tk) / (len(t) - 1)) if len(t) > 1 else 0.0
        page.mouse.click(box["x"] + 8 + frac * (box["width"] - 16), box["y"] + box["height"] / 2)
        state = page.evaluate("window.drivermodelViewer.state")
        ego = state["drawn"]["ego"]
        assert ego is not None
        ti = t[state["frame"]]
        assert abs(ti - tk) < 1.0  # the click landed near the intended time
        row = ts.iloc[int(np.argmin(np.abs(ts["t"].to_numpy() - ti)))]
        length = 0.5 * float(
            pd.read_json(coupled_60s_run / "summary.json", typ="series")["ego_length"]
        )
        recorded.append(
            (
                row["front_x"] - length * math.cos(row["psi"]),
                row["front_y"] - length * math.sin(row["psi"]),
            )
        )
        drawn.append((ego["u"], ego["v"]))
        # the ego is really painted there: the canvas pixel at its centre is ego red
        r, g, b = pixel_at(page, "top-canvas", ego["u"], ego["v"])
        assert r > 150 and g < 90 and b < 90, (r, g, b)
        page.screenshot(path=str(artifacts / f"coupled_slider_{k}.png"))
    drawn, recorded = np.asarray(drawn), np.asarray(recorded)
    d_px = np.diff(drawn, axis=0) * [1.0, -1.0]  # canvas y points down
    d_world = np.diff(recorded, axis=0)
    for a, b in zip(d_px, d_world, strict=True):
        assert np.linalg.norm(b) > 2.0  # [m] the ego did move between the points
        cos = a @ b / (np.linalg.norm(a) * np.linalg.norm(b))
        assert cos > 0.99, (a, b)
    # one scale for both steps (pixels per metre)
    scale = np.linalg.norm(d_px, axis=1) / np.linalg.norm(d_world, axis=1)
    assert scale[0] == pytest.approx(scale[1], rel=0.02)
    assert [m for m in messages if m[0] in ("error", "pageerror")] == []
    page.close()


def test_play_advances_time_at_the_chosen_speed(browser, coupled_html) -> None:
    page, messages, _ = open_view(browser, coupled_html)
    t0 = page.evaluate("window.drivermodelViewer.state.t")
    page.click("#play")
    page.wait_for_timeout(1000)
    page.click("#play")  # pause
    s1 = page.evaluate("window.drivermodelViewer.state")
    assert not s1["playing"]
    assert 0.5 < s1["t"] - t0 < 1.6  # ~1 s of run time per second at 1x
    assert s1["frame"] > 5
    page.wait_for_timeout(300)
    assert page.evaluate("window.drivermodelViewer.state.t") == s1["t"]  # paused stays put
    page.select_option("#speed", "4")
    page.keyboard.press("Space")
    page.wait_for_timeout(1000)
    page.keyboard.press("Space")
    s2 = page.evaluate("window.drivermodelViewer.state")
    assert 2.5 < s2["t"] - s1["t"] < 5.5  # ~4 s of run time per second at 4x
    # frame steps from the keyboard: one frame, and one second with Shift
    f = s2["frame"]
    page.keyboard.press("ArrowRight")
    assert page.evaluate("window.drivermodelViewer.state.frame") == f + 1
    page.keyboard.press("Shift+ArrowRight")
    assert page.evaluate("window.drivermodelViewer.state.frame") == f + 21
    page.keyboard.press("Home")
    assert page.evaluate("window.drivermodelViewer.state.frame") == 0
    assert [m for m in messages if m[0] in ("error", "pageerror")] == []
    page.close()


def test_baseline_collision_run_viewer(browser, collision_run, tmp_path, artifacts) -> None:
    # no arms and no decision model: the panels say so; the collision is marked
    page, messages, _ = open_view(browser, write_view(collision_run, tmp_path / "v.html"))
    assert [m for m in messages if m[0] in ("error", "pageerror", "warning")] == []
    assert "no arm in this run" in page.inner_text("#notes")
    events = page.evaluate("window.drivermodelViewer.data.events")
    coll = next(e for e in events if e["kind"] == "collision")
    page.click("#events tr.event.severe >> nth=-1")  # jump to the last severe event
    page.evaluate(f"window.drivermodelViewer.seek(window.drivermodelViewer.frameAt({coll['t']}))")
    state = page.evaluate("window.drivermodelViewer.state")
    assert "collision" in state["drawn"]["events"]
    page.screenshot(path=str(artifacts / "baseline_collision.png"), full_page=True)
    assert canvas_stats(page, "arm-canvas")["colours"] > 5  # the wheel is still drawn
    page.close()


def test_a_run_that_lost_the_car_says_so(browser, weak_arm_run, tmp_path, artifacts) -> None:
    page, messages, _ = open_view(browser, write_view(weak_arm_run, tmp_path / "v.html"))
    assert [m for m in messages if m[0] in ("error", "pageerror")] == []
    facts = page.inner_text("#facts")
    assert "status: control_lost" in facts and "control lost at t=" in facts
    colour = page.evaluate("getComputedStyle(document.querySelector('.status-control_lost')).color")
    assert colour == "rgb(198, 40, 40)"  # red, as a collision
    # the longer facts line wraps: no horizontal scrolling at the test's viewport
    width = page.evaluate("document.documentElement.scrollWidth")
    assert width <= VIEWPORT["width"], width
    rows = page.inner_text("#events")
    assert "control lost" in rows and "qp_infeasible" in rows
    page.click("#events tr.event.severe >> nth=0")  # jump to it
    state = page.evaluate("window.drivermodelViewer.state")
    assert "control lost" in state["drawn"]["events"]
    page.screenshot(path=str(artifacts / "weak_arm_control_lost.png"), full_page=True)
    page.close()
