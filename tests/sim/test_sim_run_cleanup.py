"""What a run leaves behind when it cannot finish: nothing outside its folder (SUMO's route file
lives in the run's own temporary folder), no temporary folder after a full disk, and a full-disk
message naming where it could not write. Ctrl-C on a batch is one line."""

from __future__ import annotations

import errno
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

from _support import REPO, batch_file, cli_env, one_line
from drivermodel.cli import main as cli_main
from drivermodel.scenario import load_scenario
from drivermodel.sim import run_scenario
from drivermodel.sim.run_folder import RunFolder

SCEN = REPO / "scenarios" / "priority.toml"


def test_sumo_temporary_files_live_in_the_run_folder(tmp_path, monkeypatch) -> None:
    made: list[Path] = []
    real = tempfile.mkdtemp

    def recording_mkdtemp(*args, **kwargs):
        path = real(*args, **kwargs)
        made.append(Path(path))
        return path

    monkeypatch.setattr(tempfile, "mkdtemp", recording_mkdtemp)
    result = run_scenario(load_scenario(SCEN, {"run.duration": 2.0}), tmp_path / "out")
    assert result.status in ("ok", "collision"), result.message
    runs = (tmp_path / "out").resolve()
    sumo_tmp = [p for p in made if "drivermodel_sumo" in p.name]
    assert sumo_tmp and all(runs in p.resolve().parents for p in sumo_tmp), made
    # inside the run's temporary folder (a killed run's is cleaned by the batch), gone after
    assert all(".tmp-" in p.relative_to(runs).parts[0] for p in sumo_tmp)
    assert not any(p.exists() for p in sumo_tmp)
    assert not [p for p in runs.rglob(".*") if p.is_dir()]


def _full_disk(*args, **kwargs):
    raise OSError(errno.ENOSPC, "No space left on device")  # no file name, as write() says


@pytest.mark.parametrize("where", ["publish", "scenario"])
def test_a_full_disk_leaves_no_temporary_folder_and_names_the_path(
    tmp_path, monkeypatch, where, capsys
) -> None:
    if where == "publish":
        monkeypatch.setattr(RunFolder, "publish", _full_disk)
    else:  # the run folder's first file
        real = Path.write_text

        def write_text(self, *args, **kwargs):
            if self.name == "scenario.toml":
                _full_disk()
            return real(self, *args, **kwargs)

        monkeypatch.setattr(Path, "write_text", write_text)
    out = tmp_path / "out"
    assert cli_main(["run", str(SCEN), "--out", str(out)]) == 2
    line = one_line(capsys)
    assert "No space left on device" in line and str(out) in line, line
    assert out.is_dir() and not list(out.iterdir())  # no .<run_id>.tmp-<pid> left


@pytest.mark.slow
@pytest.mark.timeout(180)
def test_ctrl_c_on_a_batch_is_one_line(tmp_path) -> None:
    path = batch_file(tmp_path, "seeds = [1, 2, 3, 4, 5, 6]\n", base=SCEN)
    out = tmp_path / "out"
    proc = subprocess.Popen(
        [sys.executable, "-m", "drivermodel.cli", "batch", str(path), "--out", str(out),
         "--no-progress", "--workers", "2"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=cli_env(),
        start_new_session=True,  # its own process group, as a terminal's foreground job
    )  # fmt: skip
    try:
        t_end = time.monotonic() + 120
        while time.monotonic() < t_end:  # until a worker runs (its temporary run folder)
            runs = out / "runs"
            if runs.is_dir() and any(".tmp-" in p.name for p in runs.iterdir()):
                break
            time.sleep(0.2)
        t0 = time.monotonic()
        os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C: to every process of the group
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    lines = [ln for ln in err.splitlines() if ln.strip() and not ln.startswith("compiling")]
    assert proc.returncode == 130 and lines == ["drivermodel: interrupted"], err
    assert "Traceback" not in err and time.monotonic() - t0 < 20
