"""The run viewer: one self-contained, animated HTML page per run folder (top view of the
junction and its road users, the steering wheel and both arms with their muscle activations,
the decision against its bounds), and the same as a video (MP4 or GIF).

Reads only a run folder's files (the run-folder contract, docs/outputs.md).
"""

from drivermodel.view.data import build_payload, check_run_dir
from drivermodel.view.html import VIEW_NAME, render_html, write_view

__all__ = ["VIEW_NAME", "build_payload", "check_run_dir", "render_html", "write_view"]
