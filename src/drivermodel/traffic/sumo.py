"""The one place libsumo is imported, and the one-simulation-per-process rule.

libsumo runs one simulation per process: ``claim`` takes it for an owner (a session, or
SUMO run alone for a benchmark) and refuses a second one; ``release`` gives it back.
"""

from __future__ import annotations

import contextlib
import io
import sys
from typing import Any

_owner: object | None = None  # what holds this process's libsumo simulation, if anything


def libsumo() -> Any:
    """The libsumo module, imported on first use (importing drivermodel.traffic needs no SUMO).

    libsumo 1.28 prints a warning on import when the installed pyarrow differs from the
    libarrow it was built against. It ships its own copy of libarrow under a hashed name, and
    pyarrow's Parquet I/O works in the same process (checked), so the print is swallowed
    rather than shown to every user of the CLI.
    """
    if "libsumo" not in sys.modules:
        with contextlib.redirect_stdout(io.StringIO()):
            import libsumo
    import libsumo

    return libsumo


def sumo_home() -> str:
    """SUMO_HOME of the eclipse-sumo wheel: its XML schemata match this libsumo."""
    import sumo  # the eclipse-sumo wheel

    return str(sumo.SUMO_HOME)


def active() -> object | None:
    """The owner of this process's simulation, or None."""
    return _owner


def claim(owner: object, message: str) -> None:
    """Take this process's simulation for ``owner``; RuntimeError(``message``) if taken."""
    global _owner
    if _owner is not None:
        raise RuntimeError(message)
    _owner = owner


def release(owner: object) -> None:
    """Give the simulation back (only its owner can)."""
    global _owner
    if _owner is owner:
        _owner = None
