"""Reading input files safely: regular files only, bounded size, strict UTF-8, TOML depth.

Every input file a user names (a scenario, a base scenario, a batch file, a phenotype file,
fit data, a network) is read through here, so that whatever it holds the outcome is one
:class:`~drivermodel.errors.InputError` line: a FIFO or a device is refused before it is opened
(it would block), a huge file before it is read, a file that is not UTF-8 with the byte offset,
TOML nested so deeply that the parser would recurse without end with its depth.
"""

from __future__ import annotations

import hashlib
import os
import stat
import tomllib
import uuid
from pathlib import Path
from typing import Any

from drivermodel.errors import InputError

#: [bytes] the largest text input file read (a scenario is ~3 kB, the fit data ~50 kB)
MAX_TEXT_BYTES = 64 * 2**20
#: [bytes] the largest table read from a results folder (a 60 s run's densest time series,
#: every control step, is ~5 MB; a batch's summary table of 10,000 runs ~10 MB)
MAX_TABLE_BYTES = 1024 * 2**20
#: deepest nesting of arrays and inline tables accepted in a TOML file (the shipped ones: 3)
MAX_TOML_DEPTH = 64


def check_regular_file(
    path: str | Path, what: str, field: str = "", value: Any = None, limit: int = MAX_TEXT_BYTES
) -> Path:
    """``path`` if it is an existing regular file (a symlink to one is fine) of at most
    ``limit`` bytes, else an :class:`InputError` naming ``what`` it should be. Never opens
    the file."""
    path = Path(path)
    shown = str(path) if value is None else value
    try:
        st = os.stat(path)
    except OSError as err:
        raise InputError(path, field, shown, f"cannot read this {what} ({err.strerror})") from None
    if not stat.S_ISREG(st.st_mode):
        kind = "a folder" if stat.S_ISDIR(st.st_mode) else "not a regular file"
        raise InputError(path, field, shown, f"a regular {what} file (this is {kind})")
    if st.st_size > limit:
        raise InputError(
            path, field, shown, f"a {what} of at most {limit >> 20} MB ({st.st_size} B)"
        )
    return path


def read_bytes(
    path: str | Path, what: str, field: str = "", value: Any = None, limit: int = MAX_TEXT_BYTES
) -> bytes:
    """The bytes of a regular input file of at most ``limit`` bytes (see
    :func:`check_regular_file`)."""
    path = check_regular_file(path, what, field, value, limit)
    try:
        # O_NONBLOCK: were it swapped for a FIFO after the check, open would not block
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        with os.fdopen(fd, "rb") as f:
            data = f.read(limit + 1)
    except OSError as err:
        shown = str(path) if value is None else value
        raise InputError(path, field, shown, f"cannot read this {what} ({err.strerror})") from None
    if len(data) > limit:
        raise InputError(path, field, str(path), f"a {what} of at most {limit >> 20} MB")
    return data


def read_text(path: str | Path, what: str, field: str = "", value: Any = None) -> str:
    """The text of a regular input file, which must be UTF-8 (a BOM is accepted)."""
    data = read_bytes(path, what, field, value)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        raise InputError(
            path,
            field,
            data[err.start : err.start + 1],
            f"a UTF-8 text file (byte {err.start} is not UTF-8; save the file as UTF-8)",
        ) from None


def read_json(path: str | Path, what: str, kind: type | None = dict) -> Any:
    """A JSON file of a results folder (a run's ``summary.json``, ``geometry.json``, a batch's
    ``plan.json``), read safely (:func:`read_text`): an empty, truncated or non-JSON file, or
    (``kind``) one whose top level is not a ``kind`` (default a JSON object), is an
    :class:`InputError` naming the file and what is wrong."""
    import json

    text = read_text(path, what)
    if not text.strip():
        raise InputError(path, "", None, f"a {what} in JSON (the file is empty)")
    try:
        data = json.loads(text)
    except ValueError as err:
        where = f"line {err.lineno} column {err.colno}: " if hasattr(err, "lineno") else ""
        why = getattr(err, "msg", "not JSON")
        raise InputError(path, "", None, f"a {what} in JSON ({where}{why})") from None
    except RecursionError:
        raise InputError(path, "", None, f"a {what} in JSON nested less deeply") from None
    if kind is not None and not isinstance(data, kind):
        words = {dict: "a JSON object", list: "a JSON array"}.get(kind, kind.__name__)
        raise InputError(path, "", None, f"a {what}: {words} (this is a {type(data).__name__})")
    return data


def read_parquet(path: str | Path, what: str, columns: list[str] | None = None) -> Any:
    """A Parquet table of a results folder as a pandas DataFrame, read safely (a regular file
    of at most :data:`MAX_TABLE_BYTES`): an empty, truncated or otherwise unreadable file, or
    one without the ``columns`` asked for, is an :class:`InputError` naming the file."""
    import io as _io

    import pandas as pd

    data = read_bytes(path, what, limit=MAX_TABLE_BYTES)
    if not data:
        raise InputError(path, "", None, f"a readable {what} in Parquet (the file is empty)")
    try:
        return pd.read_parquet(_io.BytesIO(data), columns=columns)
    except Exception as err:  # ArrowInvalid, OSError, KeyError, ...: whatever a damaged file raises
        why = str(err).strip().splitlines()[0][:120] if str(err).strip() else type(err).__name__
        raise InputError(path, "", None, f"a readable {what} in Parquet ({why})") from None


def _depth(text: str) -> int:
    """The deepest nesting of ``text`` as TOML, outside strings and comments: arrays and
    inline tables, plus one level per dot of a dotted key or table header (``a.b.c = 1`` and
    ``[a.b.c]`` nest three tables deep). An upper bound on the nesting of the parsed data."""
    depth = best = 0
    stack: list[str] = []  # "[" an array, "{" an inline table, "H" a table header
    key = True  # reading a key (or a table header): at a line's start, after { or ,
    dots = 0
    quote = ""
    i, n = 0, len(text)
    while i < n:
        ch = text[i]
        if quote:
            if ch == "\\" and quote == '"':
                i += 2
                continue
            if text.startswith(quote, i):
                i += len(quote)
                quote = ""
                continue
        elif ch == "#":
            j = text.find("\n", i)
            i = n if j < 0 else j
            continue
        elif text.startswith('"""', i) or text.startswith("'''", i):
            quote = text[i : i + 3]
            i += 3
            continue
        elif ch in "\"'":
            quote = ch
        elif ch == "\n":
            if not stack or stack[-1] == "H":
                key, dots = True, 0
        elif ch == "=":
            key, dots = False, 0
        elif ch == "." and key:
            dots += 1
            best = max(best, len(stack) + dots + 1)
        elif ch == "{":
            stack.append("{")
            key, dots = True, 0
        elif ch == "," and stack and stack[-1] == "{":
            key, dots = True, 0
        elif ch == "[":
            stack.append("H" if key and (not stack or stack[-1] == "H") else "[")
            key = key and stack[-1] == "H"
        elif ch in "]}":
            if stack:
                stack.pop()
            key = False
        depth = len(stack)
        best = max(best, depth)
        i += 1
    return best


def parse_toml(text: str, path: str | Path | None, what: str) -> dict[str, Any]:
    """Parse TOML text; any problem is one :class:`InputError` line."""
    depth = _depth(text)
    if depth > MAX_TOML_DEPTH:
        raise InputError(
            path, "", f"nested {depth} deep", f"a {what} nested at most {MAX_TOML_DEPTH} deep"
        )
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise InputError(path, "", None, f"a {what} in valid TOML ({err})") from None
    except RecursionError:
        raise InputError(path, "", None, f"a {what} nested less deeply") from None


def read_toml(path: str | Path, what: str, field: str = "", value: Any = None) -> dict[str, Any]:
    """Read and parse a TOML input file (regular, UTF-8, not nested absurdly deep)."""
    return parse_toml(read_text(path, what, field, value), path, what)


def read_csv_table(path: str | Path, what: str = "CSV table") -> Any:
    """A CSV input file as a pandas DataFrame (regular, UTF-8, not empty); every problem one
    :class:`InputError` line (for ``drivermodel fit`` data: ``cognition.fitting.load_trials``
    should call this instead of ``pd.read_csv(path)``)."""
    import io as _io

    import pandas as pd

    text = read_text(path, what)
    try:
        df = pd.read_csv(_io.StringIO(text))
    except pd.errors.EmptyDataError:
        raise InputError(
            path,
            "",
            None,
            f"cannot read a table from this {what}: it is empty (expected a header row and data)",
        ) from None
    except (pd.errors.ParserError, ValueError) as err:
        why = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        raise InputError(path, "", None, f"cannot read this {what} as a table ({why})") from None
    if df.empty:
        raise InputError(path, "", None, f"a {what} with at least one data row")
    return df


def file_digest(path: str | Path) -> str:
    """The SHA-256 of a file's content (for run ids: a result depends on contents, not names)."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def atomic_write_bytes(path: str | Path, data: bytes) -> None:
    """Write ``path`` completely or not at all: into a temporary file beside it, then renamed
    over it (a reader, or a crash, sees the old file or the new one, never half of one)."""
    path = Path(path)
    tmp = path.parent / f".{path.name}.tmp-{os.getpid()}-{uuid.uuid4().hex[:8]}"
    try:
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def atomic_write_text(path: str | Path, text: str) -> None:
    """:func:`atomic_write_bytes` of UTF-8 text."""
    atomic_write_bytes(path, text.encode("utf-8"))


def writable_folder(path: str | Path, option: str = "--out") -> Path:
    """``path`` as an output folder (created if missing), or an :class:`InputError` on
    ``option`` saying why it cannot be one (a file, not writable, a read-only file system)."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise InputError(None, option, str(path), "a folder (this is a file)")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise InputError(
            None, option, str(path), f"a folder that can be made ({err.strerror})"
        ) from None
    if not os.access(path, os.W_OK | os.X_OK):
        raise InputError(None, option, str(path), "a writable folder")
    probe = path / f".write-probe-{os.getpid()}-{uuid.uuid4().hex[:8]}"
    try:
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as err:
        raise InputError(None, option, str(path), f"a writable folder ({err.strerror})") from None
    return path


def check_output_file(path: str | Path, option: str) -> Path:
    """``path`` as a file a command may write (a check, nothing is left behind): not a
    folder, and its nearest existing parent folder writable (a probe file is created there
    and removed at once), else an :class:`InputError` on ``option``. Called before a command
    writes anything, so a refused output leaves no other output behind."""
    path = Path(path)
    if path.is_dir():
        raise InputError(None, option, str(path), "a file name (this is a folder)")
    parent = path.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise InputError(None, option, str(path), f"a file in a folder ({parent} is a file)")
    probe = parent / f".write-probe-{os.getpid()}-{uuid.uuid4().hex[:8]}"
    try:
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as err:
        why = err.strerror or type(err).__name__
        raise InputError(None, option, str(path), f"a file in a writable folder ({why})") from None
    return path
