"""Optional numba acceleration of the per-body-step kernels (body and vehicle).

The kernels are plain Python loops over muscles, written so that numba can compile them.
Profiling showed the muscle path + contraction work per 1 ms body step is ~60 numpy calls
(~80 us) when vectorised with numpy, against ~2 us compiled; so numba is used when it is
installed. Without numba (or with ``DRIVERMODEL_NO_NUMBA=1``) the same code runs as plain
Python: identical results, only slower.
"""

from __future__ import annotations

import functools
import hashlib
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

_PACKAGE = Path(__file__).resolve().parent


@functools.cache
def source_digest() -> str:
    """A hash of every source file of the package (hex): what the caches on disk are keyed by."""
    digest = hashlib.sha256()
    for f in sorted(_PACKAGE.rglob("*.py")):
        digest.update(f.relative_to(_PACKAGE).as_posix().encode())
        digest.update(f.read_bytes())
    return digest.hexdigest()


def _cache_dir() -> Path:
    """Where numba keeps the compiled kernels: one folder per version of the package's source.

    numba's own cache checks only the time stamp of the file that defines a kernel, not of the
    files whose kernels it inlines, so after a change to ``body/muscles.py`` the cached kernels
    of ``body/body.py`` that call into it would be reused, stale (seen after a merge: wrong
    activations by 1e-3). A folder keyed by a hash of every source file of the package makes
    any change recompile everything once.
    """
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    return base / "drivermodel" / "numba" / source_digest()[:16]


if "NUMBA_CACHE_DIR" not in os.environ:  # must be set before numba is imported
    os.environ["NUMBA_CACHE_DIR"] = str(_cache_dir())

try:
    if os.environ.get("DRIVERMODEL_NO_NUMBA", "") == "1":
        raise ImportError("numba disabled by DRIVERMODEL_NO_NUMBA=1")
    from numba import njit as _njit

    HAVE_NUMBA = True
    from numba.core import event as _event

    class _CompileNotice(_event.Listener):
        """Says once per process, on stderr, that numba compiles (not loads) our kernels."""

        said = False

        def on_start(self, event: Any) -> None:
            py_func = getattr(event.data.get("dispatcher"), "py_func", None)
            if not _CompileNotice.said and getattr(py_func, "__module__", "").startswith(
                "drivermodel"
            ):
                _CompileNotice.said = True
                print("compiling the muscle kernels (first run only)...", file=sys.stderr)

        def on_end(self, event: Any) -> None:
            pass

    # numba fires "numba:compile" only after a cache miss, so a cache load says nothing
    _event.register("numba:compile", _CompileNotice())
except ImportError:  # pragma: no cover - depends on the environment
    _njit = None
    HAVE_NUMBA = False


def compiled_here() -> bool:
    """Whether this process compiled (not loaded from the cache) any of the package's kernels."""
    return HAVE_NUMBA and _CompileNotice.said


def jit(func: Callable[..., Any]) -> Callable[..., Any]:
    """Compile ``func`` with numba (cached, no Python fallback) when available."""
    if _njit is None:
        return func
    return _njit(cache=True, fastmath=False)(func)
