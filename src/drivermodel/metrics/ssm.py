"""Cross-check of our footprint PET/TTC/DRAC with SUMO's SSM device output of the same run.

SUMO's SSM device (``sumo/ssm.xml``: ``<conflict ego= foe=>`` with ``minTTC``, ``maxDRAC``,
``PET`` children) classifies encounters on its lane graph: crossing conflicts are assumed to
cross at right angles at a conflict point on the lanes' centrelines, vehicles are points on
their lane with a length, and TTC is only logged below its threshold (3 s by default) and PET
below 2 s. Our metrics use the 2-D footprints and the actual (moved) ego path, so the two
differ; the table makes the differences visible per foe rather than hiding them.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd

from drivermodel.io import read_json, read_parquet
from drivermodel.metrics.params import MetricParams
from drivermodel.metrics.run_metrics import conflict_table, foe_conflicts


def _value(elem: ET.Element | None, attr: str = "value") -> float:
    if elem is None:
        return math.nan
    raw = elem.get(attr, "NA")
    try:
        return float(raw)
    except ValueError:  # "NA"
        return math.nan


def read_ssm(path: str | Path) -> pd.DataFrame:
    """One row per ``<conflict>`` of an SSM output file: ego, foe, begin, end [s], min_ttc,
    t_min_ttc [s], max_drac [m/s^2], t_max_drac, pet, t_pet [s] (nan where SUMO wrote NA)."""
    rows = []
    for c in ET.parse(path).getroot().iter("conflict"):
        ttc, drac, pet = c.find("minTTC"), c.find("maxDRAC"), c.find("PET")
        rows.append(
            {
                "ego": c.get("ego"),
                "foe": c.get("foe"),
                "begin": float(c.get("begin", "nan")),
                "end": float(c.get("end", "nan")),
                "min_ttc": _value(ttc),
                "t_min_ttc": _value(ttc, "time"),
                "max_drac": _value(drac),
                "t_max_drac": _value(drac, "time"),
                "pet": _value(pet),
                "t_pet": _value(pet, "time"),
            }
        )
    cols = ["ego", "foe", "begin", "end", "min_ttc", "t_min_ttc", "max_drac", "t_max_drac"]
    return pd.DataFrame(rows, columns=[*cols, "pet", "t_pet"])


def ssm_crosscheck(
    run_dir: str | Path, ego_id: str = "ego", params: MetricParams | None = None
) -> pd.DataFrame:
    """Our per-foe min TTC, PET and max DRAC beside SUMO's, for every foe either one flags.

    Columns: foe, ttc_ours, ttc_sumo, ttc_diff, t_ttc_ours, t_ttc_sumo, pet_ours, pet_sumo,
    pet_diff, drac_ours, drac_sumo, in_ssm. Our values are inf (TTC, PET) / 0 (DRAC) where a
    foe never met the ego; SUMO's are nan where it logged nothing. Several SSM conflicts with
    one foe are reduced to the minimum TTC and PET and the maximum DRAC.
    """
    run_dir = Path(run_dir)
    summary = read_json(run_dir / "summary.json", "run summary")
    ts = read_parquet(run_dir / "timeseries.parquet", "run trace")
    foes = read_parquet(run_dir / "foes.parquet", "run trace")
    geometry = read_json(run_dir / "geometry.json", "run geometry")
    _, _, conflicts = foe_conflicts(
        ts.sort_values("t"), foes, geometry, summary["ego_length"], summary["ego_width"], params
    )
    ours = conflict_table(conflicts)
    if ours.empty:
        ours = pd.DataFrame(columns=["foe", "min_ttc", "t_min_ttc", "max_drac", "min_pet"])
    ours = ours.set_index("foe")

    ssm = read_ssm(run_dir / "sumo" / "ssm.xml")
    # the ego may be the device carrier or the opponent of a foe carrying one
    mine = ssm[(ssm["ego"] == ego_id) | (ssm["foe"] == ego_id)].copy()
    mine["other"] = np.where(mine["ego"] == ego_id, mine["foe"], mine["ego"])
    theirs = mine.groupby("other").agg(
        ttc_sumo=("min_ttc", "min"),
        pet_sumo=("pet", "min"),
        drac_sumo=("max_drac", "max"),
        t_ttc_sumo=("t_min_ttc", "first"),
    )

    flagged = ours[np.isfinite(ours["min_ttc"]) | np.isfinite(ours["min_pet"])].index
    ids = sorted(set(flagged) | set(theirs.index))
    out = pd.DataFrame({"foe": ids})
    out["ttc_ours"] = [float(ours["min_ttc"].get(i, np.inf)) for i in ids]
    out["ttc_sumo"] = [float(theirs["ttc_sumo"].get(i, np.nan)) for i in ids]
    out["t_ttc_ours"] = [float(ours["t_min_ttc"].get(i, np.nan)) for i in ids]
    out["t_ttc_sumo"] = [float(theirs["t_ttc_sumo"].get(i, np.nan)) for i in ids]
    out["pet_ours"] = [float(ours["min_pet"].get(i, np.inf)) for i in ids]
    out["pet_sumo"] = [float(theirs["pet_sumo"].get(i, np.nan)) for i in ids]
    out["drac_ours"] = [float(ours["max_drac"].get(i, 0.0)) for i in ids]
    out["drac_sumo"] = [float(theirs["drac_sumo"].get(i, np.nan)) for i in ids]
    out["ttc_diff"] = out["ttc_ours"] - out["ttc_sumo"]
    out["pet_diff"] = out["pet_ours"] - out["pet_sumo"]
    out["in_ssm"] = out["foe"].isin(theirs.index)
    return out
