"""``SUMO_HOME`` = the eclipse-sumo wheel's folder, set when :mod:`drivermodel.traffic` is
imported, before sumolib or libsumo is: that SUMO's XML schemata match this libsumo, whatever
``SUMO_HOME`` was, and a missing or stale ``SUMO_HOME`` makes SUMO warn "Environment variable
SUMO_HOME is not set properly, disabling XML validation". The wheel is found, not imported.
"""

import os
from importlib.util import find_spec
from pathlib import Path

_spec = find_spec("sumo")  # the eclipse-sumo wheel (a dependency)
if _spec is not None and _spec.origin:
    os.environ["SUMO_HOME"] = str(Path(_spec.origin).parent)
