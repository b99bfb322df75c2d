"""``write_video``: the run viewer's panels as a video (MP4 or GIF), at the run's own pace.

Drawn with matplotlib's animation from the same payload as the HTML viewer
(:func:`drivermodel.view.data.build_payload`): the top view with the road users' footprints,
the ego's trail and the conflict events; the steering wheel with both arms and their muscle
activations; the decision variable against its bounds, and the gap evidence with the go
signal, with a cursor. MP4 is written by the ffmpeg binary of the ``imageio-ffmpeg`` wheel (a
dependency of the project), GIF by Pillow (matplotlib's). One second of video is one second of
the run.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import numpy as np

from drivermodel.errors import InputError
from drivermodel.view.arms import arm_points, forward_kinematics
from drivermodel.view.data import build_payload

FORMATS = (".mp4", ".gif")
ROLE_COLOURS = {"conflicting": "#1f6fb4", "other": "#a3a3a3"}
EGO_COLOUR = "#d62728"


def _corners(cx: float, cy: float, psi: float, length: float, width: float) -> np.ndarray:
    c, s = math.cos(psi), math.sin(psi)
    hl, hw = length / 2, width / 2
    loc = np.array([[hl, hw], [hl, -hw], [-hl, -hw], [-hl, hw]])
    return np.column_stack([cx + loc[:, 0] * c - loc[:, 1] * s, cy + loc[:, 0] * s + loc[:, 1] * c])


def _none_to_nan(values: list[Any]) -> np.ndarray:
    return np.array([np.nan if v is None else v for v in values], float)


def video_frames(times: list[float], fps: float) -> np.ndarray:
    """For each video frame (1/fps apart from the first sample), the payload frame shown."""
    t = np.asarray(times, float)
    n = int(math.floor((t[-1] - t[0]) * fps + 1e-9)) + 1
    clock = t[0] + np.arange(n) / fps
    return np.clip(np.searchsorted(t, clock + 1e-9, side="right") - 1, 0, len(t) - 1)


#: [frames/s] the fastest video written (one frame is drawn per frame of run time)
MAX_VIDEO_FPS = 60.0


def write_video(run_dir: str | Path, out: str | Path, fps: float = 10.0, dpi: int = 80) -> Path:
    """Write the run as a video to ``out`` (``.mp4`` or ``.gif``) at ``fps`` frames per second
    of run time; returns ``out``. Written to a temporary file and renamed, so a failed or
    interrupted write leaves nothing behind."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection, PolyCollection
    from matplotlib.patches import Circle, Polygon

    out = Path(out)
    if out.suffix.lower() not in FORMATS:
        raise InputError(out, "--video", out.suffix or out.name, "a .mp4 or .gif file name")
    if not (math.isfinite(fps) and 0 < fps <= MAX_VIDEO_FPS):
        raise InputError(None, "--video-fps", fps, f"a number in (0, {MAX_VIDEO_FPS:g}]")
    payload = build_payload(run_dir, fps=max(fps, 1.0))
    t = payload["t"]
    frames = video_frames(t, fps)
    ego, geo, series = payload["ego"], payload["geometry"], payload["series"]
    arms = payload["arms"]

    fig = plt.figure(figsize=(12.8, 7.2))
    gs = fig.add_gridspec(3, 2, width_ratios=(1.2, 1), height_ratios=(1.7, 1, 1))
    ax = fig.add_subplot(gs[:, 0])
    axw = fig.add_subplot(gs[0, 1])
    axd = fig.add_subplot(gs[1, 1])
    axg = fig.add_subplot(gs[2, 1], sharex=axd)
    m = payload["meta"]
    fig.suptitle(
        f"{m.get('scenario')}: {m.get('driver')} ({m.get('preset') or m.get('phenotype') or ''}),"
        f" seed {m.get('seed')}, {m.get('status_shown') or m.get('status')}; collision: "
        f"{m.get('collision_text', '-')}"
        + (f"; {m['control_lost_text']}" if m.get("control_lost_text") else ""),
        fontsize=11,
    )

    # --- top view, static parts
    for lid, pts in geo["lanes"].items():
        xy = np.asarray(pts, float)
        internal = lid.startswith(":")
        ax.plot(
            xy[:, 0],
            xy[:, 1],
            color="0.8" if not internal else "0.6",
            lw=9 if not internal else 0.6,
            ls="-" if not internal else ":",
            solid_capstyle="butt",
            zorder=1,
        )
    for z in geo["zones"]:
        ax.add_patch(Polygon(np.asarray(z["polygon"]), fc=(1, 0.55, 0, 0.28), ec="#e07b00", lw=0.6))
    ref = np.asarray(geo["reference_path"], float)
    ax.plot(ref[:, 0], ref[:, 1], "k--", lw=1, zorder=3)
    pts = [np.asarray(z["polygon"], float) for z in geo["zones"]]
    pts += [np.column_stack([_none_to_nan(ego["cx"]), _none_to_nan(ego["cy"])])]
    allp = np.concatenate(pts)
    allp = allp[np.isfinite(allp).all(1)]
    lo, hi = allp.min(0) - 18, allp.max(0) + 18
    c, half = (lo + hi) / 2, max((hi - lo).max() / 2, 35.0)
    ax.set_xlim(c[0] - half, c[0] + half)
    ax.set_ylim(c[1] - half, c[1] + half)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_facecolor("#e9eee4")
    from matplotlib.patches import Patch

    ax.legend(
        handles=[
            Patch(fc=EGO_COLOUR, label="ego"),
            Patch(fc=ROLE_COLOURS["conflicting"], label="conflicting road user"),
            Patch(fc=ROLE_COLOURS["other"], label="other road user"),
            Patch(fc=(1, 0.55, 0, 0.28), ec="#e07b00", label="conflict zone"),
        ],
        loc="upper right",
        fontsize=8,
        framealpha=0.85,
    )
    foes_pc = PolyCollection([], zorder=5, linewidths=0.8)
    ax.add_collection(foes_pc)
    ego_patch = Polygon(np.zeros((4, 2)), fc=EGO_COLOUR, ec="#7f0000", zorder=6)
    ax.add_patch(ego_patch)
    (trail,) = ax.plot([], [], color=EGO_COLOUR, lw=1.8, alpha=0.75, zorder=4)
    event_text = ax.text(
        0.02,
        0.02,
        "",
        transform=ax.transAxes,
        fontsize=10,
        color="#c62828",
        va="bottom",
        bbox={"fc": "white", "alpha": 0.8, "lw": 0},
    )
    event_ring = ax.scatter([], [], s=400, facecolors="none", edgecolors="#c62828", lw=2, zorder=7)
    clock = ax.text(
        0.02,
        0.98,
        "",
        transform=ax.transAxes,
        va="top",
        fontsize=11,
        bbox={"fc": "white", "alpha": 0.85, "lw": 0},
    )
    ex, ey = _none_to_nan(ego["x"]), _none_to_nan(ego["y"])

    # --- wheel and arms
    radius = arms["wheel_radius"] if arms["available"] else 0.19
    axw.add_patch(Circle((0, 0), radius, fill=False, lw=4, ec="#333"))
    (spokes,) = axw.plot([], [], color="#777", lw=3)
    (mark,) = axw.plot([], [], "o", color=EGO_COLOUR, ms=7)
    axw.set_aspect("equal")
    axw.set_xticks([])
    axw.set_yticks([])
    axw.set_title("steering wheel and arms (wheel plane; red dot: top of the wheel)", fontsize=9)
    cmap = plt.get_cmap("YlOrRd")
    muscle_lc = LineCollection([], linewidths=2.5, zorder=3)
    axw.add_collection(muscle_lc)
    bones = [
        axw.plot([], [], "-o", color="#333", lw=4, ms=4, zorder=4)[0] for _ in arms.get("arms", [])
    ]
    hands = [axw.plot([], [], "o", ms=8, zorder=5)[0] for _ in arms.get("arms", [])]
    wheel = _none_to_nan(series.get("wheel_angle", [None] * len(t)))
    box = [radius * np.array([-1.0, 1.0]), radius * np.array([-1.0, 1.0])]
    if arms["available"]:
        for a in arms["arms"]:
            for k in range(0, len(t), 5):
                if a["q1"][k] is not None:
                    p = forward_kinematics(
                        a["affine"], arms["elbow"], arms["hand_length"], a["q1"][k], a["q2"][k]
                    )
                    box[0] = np.array(
                        [min(box[0][0], p[:, 0].min()), max(box[0][1], p[:, 0].max())]
                    )
                    box[1] = np.array(
                        [min(box[1][0], p[:, 1].min()), max(box[1][1], p[:, 1].max())]
                    )
    else:
        axw.text(0, -radius * 1.25, arms["reason"], ha="center", fontsize=8, wrap=True)
    axw.set_xlim(box[0][0] - 0.05, box[0][1] + 0.05)
    axw.set_ylim(box[1][0] - 0.08, box[1][1] + 0.05)
    wheel_text = axw.text(0.01, 0.01, "", transform=axw.transAxes, fontsize=8)

    # --- decision panels (scaled as the viewer: to the decision, up to 1 s after the go)
    tt = np.asarray(t, float)
    t_go = m.get("t_go")
    until = (t_go + 1.0) if isinstance(t_go, int | float) else np.inf
    if "dv" in series:
        for col, style, label in (
            ("dv", "k-", "x"),
            ("bound_upper", "g--", "go bound"),
            ("bound_lower", "r--", "wait bound"),
        ):
            if col in series:
                axd.plot(tt, _none_to_nan(series[col]), style, lw=1.2, label=label)
        vals = np.concatenate(
            [
                _none_to_nan(series[c])[tt <= until]
                for c in ("dv", "bound_upper", "bound_lower")
                if c in series
            ]
        )
        vals = vals[np.isfinite(vals)]
        if len(vals):
            pad = 0.1 * (vals.max() - vals.min() + 1e-9)
            axd.set_ylim(vals.min() - pad, vals.max() + pad)
        axd.legend(fontsize=7, loc="upper left")
        axd.set_ylabel("decision x", fontsize=8)
    else:
        axd.text(
            0.5,
            0.5,
            "no decision model in this run (no dv column)",
            ha="center",
            transform=axd.transAxes,
            fontsize=9,
        )
    if "gap_tta" in series:
        axg.plot(tt, _none_to_nan(series["gap_tta"]), color="#6a1b9a", lw=1.2, label="gap TTA [s]")
    if "go_signal" in series:
        axg2 = axg.twinx()
        axg2.plot(tt, _none_to_nan(series["go_signal"]), color="#2e7d32", lw=1.2)
        axg2.set_ylabel("go signal", fontsize=8, color="#2e7d32")
        axg2.set_ylim(-0.05, 1.05)
    axg.set_ylabel("gap TTA [s]", fontsize=8, color="#6a1b9a")
    axg.set_xlabel("t [s]")
    cursors = [a.axvline(tt[0], color=EGO_COLOUR, lw=1.2) for a in (axd, axg)]
    for a in (axd, axg):
        a.tick_params(labelsize=8)
        if isinstance(t_go, int | float):
            a.axvline(t_go, color="#2e7d32", ls=":", lw=1)
    fig.tight_layout()

    def update(fi: int) -> list[Any]:
        i = int(frames[fi])
        verts, colours = [], []
        for f in payload["foes"]:
            j = i - f["f0"]
            if 0 <= j < f["n"] and f["x"][j] is not None:
                verts.append(_corners(f["x"][j], f["y"][j], f["psi"][j], f["length"], f["width"]))
                colours.append(ROLE_COLOURS[f["role"]])
        foes_pc.set_verts(verts)
        foes_pc.set_facecolors(colours)
        foes_pc.set_edgecolors(["#333"] * len(verts))
        if ego["present"][i]:
            ego_patch.set_xy(
                _corners(ego["cx"][i], ego["cy"][i], ego["psi"][i], ego["length"], ego["width"])
            )
            ego_patch.set_visible(True)
        else:
            ego_patch.set_visible(False)
        trail.set_data(ex[: i + 1], ey[: i + 1])
        now = t[i]
        active = [e for e in payload["events"] if -0.3 <= now - e["t"] <= 2.5]
        event_ring.set_offsets(np.array([[e["x"], e["y"]] for e in active]).reshape(-1, 2))
        event_text.set_text(
            "\n".join(
                f"{e['kind']} {e['value']:.2f} s ({e['foe']})"
                if e["value"] is not None
                else f"{e['kind']} ({e['foe']})"
                for e in active
            )
        )
        k = payload["phase"]["index"][i]
        phase = payload["phase"]["names"][k] if k >= 0 else "-"
        clock.set_text(f"t = {now:6.2f} s   phase: {phase}")
        w = wheel[i] if math.isfinite(wheel[i]) else 0.0
        sp = []
        for s0 in (-math.pi / 2, math.pi / 6 + math.pi, -math.pi / 6):
            sp += [
                (0, 0),
                (0.92 * radius * math.cos(s0 + w), 0.92 * radius * math.sin(s0 + w)),
                (np.nan, np.nan),
            ]
        spokes.set_data(*np.array(sp).T)
        mark.set_data([radius * math.cos(math.pi / 2 + w)], [radius * math.sin(math.pi / 2 + w)])
        wheel_text.set_text(f"wheel {w:.2f} rad ({math.degrees(w):.0f} deg)")
        segs, cols = [], []
        for b, h, a in zip(bones, hands, arms.get("arms", []), strict=True):
            if a["q1"][i] is None:
                b.set_data([], [])
                h.set_data([], [])
                continue
            q1, q2 = a["q1"][i], a["q2"][i]
            p = forward_kinematics(a["affine"], arms["elbow"], arms["hand_length"], q1, q2)
            b.set_data(p[:, 0], p[:, 1])
            h.set_data([p[2, 0]], [p[2, 1]])
            gripped = a["grip"][i] == "gripped"
            h.set_markerfacecolor("#1b5e20" if gripped else "none")
            h.set_markeredgecolor("#1b5e20" if gripped else "#e65100")
            for mu in arms["muscles"]:
                act = a["activations"].get(mu["name"], [None] * len(t))[i]
                segs.append(arm_points(a["affine"], arms["elbow"], q1, q2, mu["points"]))
                cols.append(cmap(0.15 + 0.85 * (act or 0.0)))
        muscle_lc.set_segments(segs)
        muscle_lc.set_colors(cols)
        for cur in cursors:
            cur.set_xdata([now, now])
        return []

    dynamic = [
        foes_pc,
        ego_patch,
        trail,
        event_text,
        event_ring,
        clock,
        spokes,
        mark,
        muscle_lc,
        wheel_text,
        *bones,
        *hands,
        *cursors,
    ]
    tmp = out.parent / f".{out.stem}.tmp-{os.getpid()}{out.suffix}"
    out.parent.mkdir(parents=True, exist_ok=True)
    try:
        _render(fig, dynamic, update, len(frames), tmp, fps, dpi)
        os.replace(tmp, out)
    finally:
        plt.close(fig)
        if tmp.exists():
            tmp.unlink()
    return out


def _render(
    fig: Any, dynamic: list[Any], update: Any, n: int, path: Path, fps: float, dpi: int
) -> None:
    """Draw the static figure once, then per frame only the moving artists (matplotlib's
    blitting: ``copy_from_bbox`` / ``restore_region`` / ``draw_artist``), and stream the frames
    to ffmpeg (imageio-ffmpeg's binary, MP4 H.264) or Pillow (GIF)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig.set_dpi(dpi)
    canvas = FigureCanvasAgg(fig)
    for a in dynamic:
        a.set_animated(True)
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    size = canvas.get_width_height()

    def frames():
        for fi in range(n):
            update(fi)
            canvas.restore_region(background)
            for a in dynamic:
                fig.draw_artist(a)
            yield bytes(canvas.buffer_rgba())

    if path.suffix.lower() == ".mp4":
        import imageio_ffmpeg

        writer = imageio_ffmpeg.write_frames(
            str(path),
            size,
            fps=fps,
            pix_fmt_in="rgba",
            codec="libx264",
            quality=7,
            macro_block_size=8,
            ffmpeg_log_level="error",
        )
        writer.send(None)
        try:
            for frame in frames():
                writer.send(frame)
        finally:
            writer.close()
    else:
        from PIL import Image

        images = [
            Image.frombuffer("RGBA", size, f, "raw", "RGBA", 0, 1)
            .convert("RGB")
            .quantize(colors=128)
            for f in frames()
        ]
        images[0].save(
            path, save_all=True, append_images=images[1:], duration=round(1000.0 / fps), loop=0
        )
