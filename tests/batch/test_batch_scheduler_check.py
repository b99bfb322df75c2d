"""``batch --scheduler`` at an address that is not a Dask scheduler: a silent TCP service, one
that speaks another protocol, a malformed address. One line, exit 2, within 20 s, and nothing
written: no output folder, no lock, no plan."""

from __future__ import annotations

import socket
import threading
import time

import pytest

from _support import batch_file, one_line
from drivermodel.cli import main as cli_main


def _server(banner: bytes) -> tuple[socket.socket, int]:
    """A TCP service on localhost that accepts, sends ``banner`` and then says nothing."""
    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(8)
    held: list[socket.socket] = []

    def serve() -> None:
        while True:
            try:
                conn, _ = srv.accept()
            except OSError:  # closed
                return
            held.append(conn)
            if banner:
                conn.sendall(banner)

    threading.Thread(target=serve, daemon=True).start()
    return srv, srv.getsockname()[1]


@pytest.mark.timeout(30)
@pytest.mark.parametrize(
    "banner, words",
    [
        (b"", "no answer within"),
        (b"SSH-2.0-OpenSSH_9.2p1 Debian-2\r\n", "not a Dask scheduler's answer"),
        (b"HTTP/1.1 400 Bad Request\r\n\r\n", "not a Dask scheduler's answer"),
    ],
)
def test_a_service_that_is_not_a_scheduler_is_refused_before_writing(
    tmp_path, banner, words, capsys
) -> None:
    srv, port = _server(banner)
    try:
        path = batch_file(tmp_path, "seeds = [1]\n")
        out = tmp_path / "out"
        t0 = time.perf_counter()
        rc = cli_main(
            ["batch", str(path), "--out", str(out), "--scheduler", f"tcp://127.0.0.1:{port}"]
        )
        assert rc == 2 and time.perf_counter() - t0 < 20
        line = one_line(capsys)
        assert "--scheduler" in line and words in line, line
        assert not out.exists()  # no folder, lock, plan.json or runs/
    finally:
        srv.close()


@pytest.mark.timeout(20)
@pytest.mark.parametrize(
    "address",
    ["tcp://[::1", "tcp://127.0.0.1:99999", "tcp://:8786", "http://127.0.0.1:8786", "tcp://h:x"],
)
def test_a_malformed_scheduler_address_is_one_line(tmp_path, address, capsys) -> None:
    path = batch_file(tmp_path, "seeds = [1]\n")
    out = tmp_path / "out"
    assert cli_main(["batch", str(path), "--out", str(out), "--scheduler", address]) == 2
    line = one_line(capsys)
    assert f"--scheduler = {address!r}: a Dask scheduler address tcp://host:port" in line
    assert not out.exists()
