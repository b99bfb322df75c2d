"""Which folder a report may replace: only one it wrote itself, holding only what it wrote.

A report is built in a temporary folder and renamed into place; the folder it replaces is
deleted. So the report marks every folder it writes with ``.drivermodel-report`` (written
last, listing every file and folder of the report), and replaces an existing ``--out`` only
if it carries that marker and holds nothing the marker does not list. Anything else at
``--out`` (a file, a folder of the user's files, a report folder to which a file was added, a
report folder written before the marker existed, a symbolic link) is refused with one
:class:`~drivermodel.errors.InputError` line (exit 2) and left as it is; an empty folder is
taken.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from drivermodel.errors import InputError
from drivermodel.io import read_text

#: the file marking a report folder, listing what the report wrote into it
MARKER = ".drivermodel-report"
_WRITER = "drivermodel report"
#: what ``--out`` may be, in the words of its refusal
ACCEPTED = "a new folder, an empty one or a report folder drivermodel report wrote"


def _entries(folder: Path) -> list[str]:
    """Every file and folder under ``folder`` (relative, ``/``-separated, folders ending in
    ``/``; a symbolic link is an entry of its own, never followed), sorted."""
    out: list[str] = []
    for root, dirs, files in os.walk(folder):
        rel = Path(root).relative_to(folder)
        for d in list(dirs):
            path = (rel / d).as_posix()
            if (Path(root) / d).is_symlink():
                out.append(path)
                dirs.remove(d)
            else:
                out.append(path + "/")
        out += [(rel / f).as_posix() for f in files]
    return sorted(out)


def mark(work: Path) -> None:
    """Write the marker into a completely written report folder ``work``."""
    text = json.dumps({"written_by": _WRITER, "files": _entries(work)}, indent=1)
    (work / MARKER).write_text(text + "\n", encoding="utf-8")


def _listed(folder: Path) -> set[str] | None:
    """The entries the marker of ``folder`` lists, or None if it has no readable marker."""
    if not (folder / MARKER).is_file() or (folder / MARKER).is_symlink():
        return None
    try:
        data = json.loads(read_text(folder / MARKER, "report folder marker"))
    except (InputError, ValueError):
        return None
    if not isinstance(data, dict) or data.get("written_by") != _WRITER:
        return None
    files = data.get("files")
    if not isinstance(files, list):
        return None
    return {f for f in files if isinstance(f, str)}


def check_out(final: Path, option: str = "--out") -> None:
    """An :class:`InputError` on ``option`` unless the report may be written at ``final``:
    it does not exist, is an empty folder, or is a report folder holding only what its marker
    lists (which the new report then replaces). Reads only; nothing is written or deleted."""

    def refused(why: str) -> InputError:
        return InputError(None, option, str(final), ACCEPTED + why)

    if final.is_symlink():
        raise refused(" (this is a symbolic link)")
    if not final.exists():
        return
    if not final.is_dir():
        raise refused(" (this is a file)")
    try:
        entries = _entries(final)
    except OSError as err:
        raise refused(f" ({err.strerror})") from None
    if not entries:
        return
    listed = _listed(final)
    if listed is None:
        first = entries[0].rstrip("/")
        raise refused(
            f" (it holds {first} and no {MARKER}: give another {option}, or empty or remove "
            "the folder yourself)"
        )
    foreign = [e for e in entries if e != MARKER and e not in listed]
    if foreign:
        first = foreign[0].rstrip("/")
        raise refused(
            f", holding only what it wrote ({first} is not the report's: move it out or give "
            f"another {option})"
        )
