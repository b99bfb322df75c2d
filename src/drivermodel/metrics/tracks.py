"""Footprint tracks: a road user's centre, heading and size over time, with interpolation."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from drivermodel.metrics.footprint import CORNER_SIGNS_TUPLES, Array, rect_corners


@dataclass(frozen=True)
class Track:
    """One road user's footprint over time. Headings are unwrapped so they interpolate."""

    id: str
    t: Array  # [s] sample times, increasing
    cx: Array  # [m] footprint centre x
    cy: Array  # [m] footprint centre y
    psi: Array  # [rad] heading, math convention, unwrapped
    speed: Array  # [m/s] along the heading
    length: float  # [m]
    width: float  # [m]
    accel: Array | None = None  # [m/s^2] longitudinal acceleration, if recorded

    def pose(self, t: Array) -> tuple[Array, Array, Array, Array]:
        """Centre x, centre y, heading and speed linearly interpolated at times ``t``."""
        return (
            np.interp(t, self.t, self.cx),
            np.interp(t, self.t, self.cy),
            np.interp(t, self.t, self.psi),
            np.interp(t, self.t, self.speed),
        )

    def corners(self, t: Array | None = None) -> Array:
        """Footprint corners (T, 4, 2) at the samples, or interpolated at ``t``."""
        if t is None:
            cx, cy, psi = self.cx, self.cy, self.psi
        else:
            cx, cy, psi, _ = self.pose(t)
        return rect_corners(cx, cy, psi, self.length, self.width)

    def corners_at(self, t: float) -> Array:
        """``corners(np.array([t]))`` (1, 4, 2) at one time [s], without the broadcasting:
        the same interpolation and the same float operations in the same order as
        ``rect_corners``, so the same corners to the bit (a zone entry's bisection calls it
        ~30 times per entry)."""
        tt = np.array([t])
        cx = float(np.interp(tt, self.t, self.cx)[0])
        cy = float(np.interp(tt, self.t, self.cy)[0])
        psi = np.interp(tt, self.t, self.psi)
        c, s = float(np.cos(psi)[0]), float(np.sin(psi)[0])
        out = np.empty((1, 4, 2))
        for k, (sx, sy) in enumerate(CORNER_SIGNS_TUPLES):
            lx = sx * self.length  # [m] along the heading
            ly = sy * self.width  # [m] to the left
            out[0, k, 0] = cx + c * lx - s * ly
            out[0, k, 1] = cy + s * lx + c * ly
        return out


def ego_track(ts: pd.DataFrame, length: float, width: float) -> Track:
    """The ego's footprint track from the run's time series.

    The footprint centre is half a length behind the front-bumper centre (``front_x``,
    ``front_y``) along the heading, because ``x``, ``y`` are the centre of gravity, which is
    not the middle of the body. Without front columns the CG is used as the centre.
    """
    psi = np.unwrap(ts["psi"].to_numpy(float))
    if {"front_x", "front_y"} <= set(ts.columns):
        cx = ts["front_x"].to_numpy(float) - 0.5 * length * np.cos(psi)
        cy = ts["front_y"].to_numpy(float) - 0.5 * length * np.sin(psi)
    else:
        cx, cy = ts["x"].to_numpy(float), ts["y"].to_numpy(float)
    return Track(
        id="ego",
        t=ts["t"].to_numpy(float),
        cx=cx,
        cy=cy,
        psi=psi,
        speed=ts["speed"].to_numpy(float),
        length=float(length),
        width=float(width),
    )


def foe_tracks(foes: pd.DataFrame) -> list[Track]:
    """One track per foe id from the long-format foes table, sorted by time."""
    tracks = []
    if foes.empty:
        return tracks
    for fid, g in foes.sort_values(["id", "t"]).groupby("id", sort=True):
        tracks.append(
            Track(
                id=str(fid),
                t=g["t"].to_numpy(float),
                cx=g["x"].to_numpy(float),
                cy=g["y"].to_numpy(float),
                psi=np.unwrap(g["psi"].to_numpy(float)),
                speed=g["speed"].to_numpy(float),
                length=float(g["length"].iloc[0]),
                width=float(g["width"].iloc[0]),
                accel=g["accel"].to_numpy(float) if "accel" in g else None,
            )
        )
    return tracks
