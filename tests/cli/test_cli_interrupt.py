"""Ctrl-C on a running batch (issue 15): one line, no Dask traceback, the lock released."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import pytest

from _support import REPO, cli_env


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_ctrl_c_on_a_batch_prints_one_line(tmp_path):
    batch = tmp_path / "b.toml"
    batch.write_text(
        f'[batch]\nname = "b"\nscenario = "{REPO / "scenarios" / "allway_stop.toml"}"\n'
        "seeds = [1, 2, 3, 4, 5, 6, 7, 8]\n"
    )
    out = tmp_path / "out"
    p = subprocess.Popen(
        [sys.executable, "-m", "drivermodel.cli", "batch", str(batch), "--out", str(out),
         "--workers", "2", "--no-progress"],
        stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True, env=cli_env(),
        start_new_session=True,  # its own process group, as a terminal's Ctrl-C reaches
    )  # fmt: skip
    runs = out / "runs"
    t0 = time.time()
    while time.time() - t0 < 300:  # until the first run has finished: workers are busy
        if runs.is_dir() and any(not d.name.startswith(".") for d in runs.iterdir()):
            break
        time.sleep(0.5)
    os.killpg(p.pid, signal.SIGINT)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 130, err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    assert err.strip().splitlines()[-1] == "drivermodel: interrupted", err
    from drivermodel.batch.store import batch_lock

    batch_lock(out).release()  # the lock went with the process
