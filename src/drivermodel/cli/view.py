"""``drivermodel view RUN_DIR [--out FILE.html] [--video [FILE]]``: watch a run.

Writes one self-contained HTML file (default ``RUN_DIR/view.html``) that plays the run: the
junction from above with every road user's footprint, the steering wheel and both arms with
their muscle activations, and the decision against its bounds, with play/pause, speed, a time
slider and frame steps. It needs no network access: open it in any browser. ``--video``
also writes the same panels as a video (``.mp4`` with the ffmpeg of the imageio-ffmpeg wheel,
or ``.gif``), one second of video per second of the run. ``--sumo-replay`` writes a SUMO
configuration that replays the run's floating-car data (``output.fcd = true``) in ``sumo-gui``.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "view",
        help="write an animated HTML viewer of one run folder",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("run_dir", type=Path, help="a run folder written by `drivermodel run`")
    p.add_argument("--out", type=Path, default=None, help="HTML file (default: RUN_DIR/view.html)")
    p.add_argument(
        "--fps",
        type=float,
        default=20.0,
        help="display rate [frames/s]: recorded samples at most 1/FPS apart (default 20)",
    )
    p.add_argument(
        "--video",
        nargs="?",
        type=Path,
        const=True,
        default=None,
        metavar="FILE",
        help="also write a video: FILE.mp4 or FILE.gif (default: RUN_DIR/view.mp4)",
    )
    p.add_argument(
        "--video-fps", type=float, default=10.0, help="frames per second of the video (default 10)"
    )
    p.add_argument(
        "--sumo-replay",
        action="store_true",
        help="also write RUN_DIR/sumo/replay.sumocfg, which replays the run's FCD "
        "(output.fcd = true) in sumo-gui",
    )
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    import math

    from drivermodel.errors import InputError
    from drivermodel.io import check_output_file
    from drivermodel.view import check_run_dir, write_view
    from drivermodel.view.data import MAX_FPS
    from drivermodel.view.html import VIEW_NAME
    from drivermodel.view.video import MAX_VIDEO_FPS

    # every option is checked before anything is written
    run_dir = check_run_dir(args.run_dir)
    if not (math.isfinite(args.fps) and 0 < args.fps <= MAX_FPS):
        raise InputError(None, "--fps", args.fps, f"a number in (0, {MAX_FPS:g}] [frames/s]")
    check_output_file(args.out if args.out is not None else run_dir / VIEW_NAME, "--out")
    video = None
    if args.video is not None:
        video = run_dir / "view.mp4" if args.video is True else Path(args.video)
        if video.suffix.lower() not in (".mp4", ".gif"):
            raise InputError(video, "--video", video.suffix or video.name, "a .mp4 or .gif file")
        if not (math.isfinite(args.video_fps) and 0 < args.video_fps <= MAX_VIDEO_FPS):
            accepted = f"a number in (0, {MAX_VIDEO_FPS:g}] [frames/s]"
            raise InputError(None, "--video-fps", args.video_fps, accepted)
        check_output_file(video, "--video")
    if args.sumo_replay and not (run_dir / "sumo" / "fcd.xml").is_file():
        raise InputError(
            run_dir, "sumo/fcd.xml", "<missing>", "for --sumo-replay, a run with output.fcd = true"
        )
    out = write_view(run_dir, args.out, fps=args.fps)
    print(f"wrote {out}")
    if video is not None:
        from drivermodel.view.video import write_video

        print(f"wrote {write_video(run_dir, video, fps=args.video_fps)}")
    if args.sumo_replay:
        from drivermodel.view.sumo_replay import write_sumo_replay

        config = write_sumo_replay(run_dir)
        print(f"wrote {config}; replay it with: sumo-gui -c {config}")
    return 0
