"""The one place libsumo is imported, and the one-simulation-per-process rule.

libsumo runs one simulation per process: ``claim`` takes it for an owner (a session, or
SUMO run alone for a benchmark) and refuses a second one; ``release`` gives it back.
"""

from __future__ import annotations

import contextlib
import io
import os
import sys
from importlib.util import find_spec
from pathlib import Path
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
    """The eclipse-sumo wheel's folder (found, not imported): the SUMO_HOME whose XML schemata
    match this libsumo."""
    spec = find_spec("sumo")  # the eclipse-sumo wheel (a dependency)
    if spec is None or not spec.origin:
        raise RuntimeError("the eclipse-sumo package is not installed (pip install eclipse-sumo)")
    return str(Path(spec.origin).parent)


def use_wheel_sumo_home() -> None:
    """Set ``SUMO_HOME`` to the wheel's folder, whatever it was: a missing or stale one makes
    SUMO warn "Environment variable SUMO_HOME is not set properly, disabling XML validation".
    Called when :mod:`drivermodel.traffic` is imported, before sumolib or libsumo is."""
    os.environ["SUMO_HOME"] = sumo_home()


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
