"""A SUMO configuration that replays a run's floating-car data, for ``sumo-gui``.

A run with ``output.fcd = true`` keeps SUMO's FCD (``sumo/fcd.xml``: every vehicle's position,
heading and speed every traffic step, the ego included). SUMO's fcd-replay device plays such a
file back: each vehicle follows its recorded trajectory. The replay needs the network and the
run's vehicle types, which this writes beside the FCD: ``sumo/replay.vtypes.add.xml`` (from the
run's resolved scenario) and ``sumo/replay.sumocfg``. Then
``sumo-gui -c RUN_DIR/sumo/replay.sumocfg`` (the binary ships in the eclipse-sumo wheel)
shows the run in SUMO's own viewer; ``sumo -c ...`` replays it without a window.
"""

from __future__ import annotations

import re
from pathlib import Path
from xml.sax.saxutils import quoteattr

from drivermodel.errors import InputError
from drivermodel.view.html import write_atomic

CONFIG = "replay.sumocfg"
VTYPES = "replay.vtypes.add.xml"


def _last_time(fcd: Path) -> float:
    """The last ``<timestep time=...>`` of an FCD file [s] (read from its tail)."""
    with fcd.open("rb") as f:
        f.seek(0, 2)
        f.seek(max(0, f.tell() - 200_000))
        tail = f.read().decode("utf-8", "replace")
    times = re.findall(r'<timestep time="([0-9.eE+-]+)"', tail)
    if not times:
        raise InputError(fcd, "timestep", "<none>", "SUMO floating-car data with time steps")
    return float(times[-1])


def write_sumo_replay(run_dir: str | Path) -> Path:
    """Write ``sumo/replay.sumocfg`` (and the vehicle types it loads) for a run folder that
    kept its FCD; returns the configuration. Raises :class:`InputError` without FCD."""
    from drivermodel.scenario import load_scenario
    from drivermodel.sim.build import traffic_config
    from drivermodel.traffic.config import EGO_VTYPE
    from drivermodel.traffic.sumo_setup import all_vtypes, vtype_xml

    run_dir = Path(run_dir)
    fcd = run_dir / "sumo" / "fcd.xml"
    if not fcd.is_file():
        raise InputError(
            run_dir,
            "sumo/fcd.xml",
            "<missing>",
            "a run folder with SUMO's floating-car data: run its scenario with output.fcd = true",
        )
    scenario = load_scenario(run_dir / "scenario.toml")
    cfg = traffic_config(scenario, fcd.parent)  # (nothing is written there by this)
    rows = ["<additional>\n"]
    for vid, v in all_vtypes(cfg).items():
        row = vtype_xml(vid, v, cfg.allway_stop_wait)
        if vid == EGO_VTYPE:
            row = row.replace("/>\n", ' color="red"/>\n')  # the ego stands out
        rows.append(row)
    rows.append("</additional>\n")
    write_atomic(fcd.parent / VTYPES, "".join(rows))
    config = (
        '<?xml version="1.0" encoding="UTF-8"?>\n<configuration>\n'
        f"    <input>\n        <net-file value={quoteattr(str(scenario.net_file))}/>\n"
        f"        <additional-files value={quoteattr(VTYPES)}/>\n    </input>\n"
        f'    <time>\n        <step-length value="{cfg.step_length!r}"/>\n'
        f'        <end value="{_last_time(fcd) + cfg.step_length!r}"/>\n    </time>\n'
        f'    <processing>\n        <time-to-teleport value="-1"/>\n    </processing>\n'
        f'    <fcd-replay>\n        <device.fcd-replay.file value="fcd.xml"/>\n'
        "    </fcd-replay>\n"
        '    <report>\n        <no-step-log value="true"/>\n'
        '        <no-warnings value="true"/>\n    </report>\n</configuration>\n'
    )
    path = fcd.parent / CONFIG
    write_atomic(path, config)
    return path
