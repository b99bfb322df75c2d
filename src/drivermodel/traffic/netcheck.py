"""Is a file a SUMO network? Checked safely before sumolib or SUMO read it.

A ``net_file`` named in a scenario may be anything: ``/etc/passwd``, an empty or truncated
file, an XML entity bomb, XML nested thousands deep, a route file. sumolib's SAX reader turns
each into a traceback (or worse, expands the entities). :func:`check_network` reads the file
with :mod:`defusedxml` (no DTDs, no entities, no external references), incrementally, and
raises one :class:`~drivermodel.errors.InputError` line saying what is wrong: not XML, not a
SUMO ``<net>``, its version, no edges. The edge checks of a scenario (the ego's approach in it)
follow in :mod:`drivermodel.scenario` with the edge ids returned here.
"""

from __future__ import annotations

import functools
import os
import stat
from dataclasses import dataclass
from pathlib import Path
from xml.etree.ElementTree import ParseError

from defusedxml import DefusedXmlException
from defusedxml.ElementTree import iterparse

from drivermodel.errors import InputError

#: [bytes] the largest network read (the shipped ones are ~60 kB; a city is ~100 MB)
MAX_NET_BYTES = 512 * 2**20
#: deepest element nesting accepted (a SUMO network: net > edge > lane > param, 4)
MAX_NET_DEPTH = 16
#: the oldest network format SUMO 1.28 reads without conversion (netconvert writes 1.20)
MIN_VERSION = (0, 13)
#: characters an id may not hold: the route file writes ids into XML attributes as they are,
#: and SUMO splits id lists on spaces
BAD_ID_CHARS = frozenset("<>&\"' ") | {chr(c) for c in range(32)}


def _bad_id(value: str) -> bool:
    return not value or any(c in BAD_ID_CHARS for c in value)


def _bad_shape(value: str) -> bool:
    """Whether a ``shape`` attribute ("x,y x,y ...") is not a list of finite points."""
    import math

    try:
        points = [tuple(float(v) for v in p.split(",")) for p in value.split()]
    except ValueError:
        return True
    return not points or any(len(p) not in (2, 3) or not all(map(math.isfinite, p)) for p in points)


@dataclass(frozen=True)
class NetSummary:
    version: str  # the <net version="..."> attribute
    edges: frozenset[str]  # ids of the normal (non-internal) edges


def check_network(
    path: str | Path, file: str | Path | None = None, field: str = "network.net_file"
) -> NetSummary:
    """The version and normal edges of the SUMO network ``path``; an :class:`InputError` on
    ``file``'s ``field`` (the scenario that names it) if it is not one."""
    path = Path(path)
    try:
        st = os.stat(path)
    except OSError as err:
        accepted = f"an existing SUMO network ({err.strerror})"
        raise InputError(file, field, str(path), accepted) from None
    if not stat.S_ISREG(st.st_mode):
        accepted = "a SUMO network .net.xml (this is not a regular file)"
        raise InputError(file, field, str(path), accepted)
    return _check(str(path.resolve()), st.st_mtime_ns, st.st_size, str(file), field)


@functools.lru_cache(maxsize=64)
def _check(path: str, mtime_ns: int, size: int, file: str, field: str) -> NetSummary:
    def bad(why: str) -> InputError:
        return InputError(file, field, path, f"a SUMO network .net.xml ({why})")

    if size > MAX_NET_BYTES:
        raise bad(f"{size} B is more than the {MAX_NET_BYTES >> 20} MB accepted")
    if size == 0:
        raise bad("the file is empty")
    version, edges, depth, junctions = None, set(), 0, 0
    try:
        with open(path, "rb") as f:
            for event, elem in iterparse(f, events=("start", "end"), forbid_dtd=True):
                if event == "end":
                    depth -= 1
                    if depth <= 1:
                        elem.clear()  # keep memory flat on large networks
                    continue
                depth += 1
                if depth > MAX_NET_DEPTH:
                    raise bad(f"XML nested more than {MAX_NET_DEPTH} deep")
                if depth == 1:
                    if elem.tag != "net":
                        raise bad(f"its root element is <{elem.tag}>, not <net>")
                    version = elem.get("version")
                elif depth == 2 and elem.tag == "edge":
                    if elem.get("function") != "internal" and elem.get("id"):
                        edges.add(elem.get("id"))
                elif depth == 2 and elem.tag == "junction" and elem.get("type") != "internal":
                    junctions += 1
                if elem.tag in ("edge", "lane", "junction") and _bad_id(elem.get("id", "x")):
                    why = "an id holds a space, a control or an XML-special character"
                    raise bad(f"<{elem.tag} id={elem.get('id')!r}>: {why}")
                if elem.tag in ("lane", "junction") and "shape" in elem.attrib:
                    if _bad_shape(elem.get("shape", "")):
                        shape = elem.get("shape", "")[:40]
                        where = f"<{elem.tag} id={elem.get('id')!r}>"
                        raise bad(f"{where} shape {shape!r} is not finite points")
    except ParseError as err:
        raise bad(f"not well-formed XML: {err}") from None
    except DefusedXmlException as err:
        raise bad(f"refused XML feature: {type(err).__name__}") from None
    except OSError as err:
        raise bad(f"cannot read it: {err.strerror}") from None
    if version is None:
        raise bad("<net> has no version attribute: not written by netconvert")
    try:
        parsed = tuple(int(p) for p in version.split(".")[:2])
    except ValueError:
        raise bad(f"version {version!r} is not a SUMO network version") from None
    if parsed < MIN_VERSION:
        raise bad(f"version {version} is older than {'.'.join(map(str, MIN_VERSION))}")
    if not edges:
        raise bad(f"version {version}, but it has no edges")
    if not junctions:
        raise bad(f"version {version}, but it has no junction")
    return NetSummary(version=version, edges=frozenset(edges))
