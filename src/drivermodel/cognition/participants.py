"""Per-participant fits, their spread, and leave-one-participant-out cross-validation.

- :func:`fit_participants`: :func:`fitting.fit_phenotype` for every participant of a trial
  table, each from its own seeded starts; the fitted parameters, their spread, and each
  participant's per-condition fit quality (observed vs predicted p(go) and mean go RT).
- :func:`cross_validate`: for each participant, the model fitted on all *other* participants
  predicts the left-out participant's p(go) per condition; its RMSE over the conditions is set
  against that of the other participants' raw pooled proportions (the model-free prediction
  from the same data). The model earns its place where its RMSE is the lower
  (:func:`cv_summary`: in the mean over the left-out participants, and how many it wins).
  With the 7-participant trials this holds for ``fitting.PARTICIPANT_FREE`` (alpha, theta, b0,
  mu free): 0.154 vs 0.161, better for 6 of 7 (``tests/cognition/test_cognition_participants.py``).
- :func:`write_fits` / :func:`read_fits`: one phenotype TOML per participant plus CSV tables
  in a folder, and back.
- :func:`spread_candidates`: the participants at the ends of the spread (lowest and highest
  overall p(go) of their fitted models) as conservative / aggressive candidates.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drivermodel.cognition.fitting import (
    DEFAULT_FREE,
    FitResult,
    Progress,
    TrialData,
    condition_table,
    fit_phenotype,
)
from drivermodel.cognition.phenotypes import Phenotype, load_phenotype

CONDITION_COLUMNS = ["tta", "distance", "n", "p_go_obs", "p_go_pred", "rt_mean_obs", "rt_mean_pred"]


def subset(data: TrialData, keep: np.ndarray) -> TrialData:
    """The trials where ``keep`` is true (exclusions already applied)."""
    return replace(
        data,
        tta=data.tta[keep],
        distance=data.distance[keep],
        go=data.go[keep],
        rt=data.rt[keep],
        subject=data.subject[keep],
        n_excluded=0,
    )


@dataclass(frozen=True)
class ParticipantFits:
    """Fitted phenotypes per participant and the tables made from them."""

    phenotypes: dict[str, Phenotype]  # subject -> fitted phenotype
    parameters: pd.DataFrame  # one row per subject: n_trials, loss, the free parameters, RMSEs
    conditions: pd.DataFrame  # one row per subject x condition: CONDITION_COLUMNS

    def spread(self) -> pd.DataFrame:
        """Per fitted parameter: min, median, max and standard deviation over participants."""
        cols = [c for c in self.parameters.columns if c in DEFAULT_FREE]
        return self.parameters[cols].agg(["min", "median", "max", "std"]).T


@dataclass(frozen=True)
class FitSettings:
    """How :func:`fit_participants` and :func:`cross_validate` fit each model (their keyword
    arguments; :func:`fitting.fit_phenotype`): the parameters ``free`` of ``base``, from
    ``n_starts`` starts drawn from a Generator seeded by ``seed`` and the participant, by
    ``loss`` ("nll" or "wls") over the decision ``window`` [s]; ``global_stage``: the fit's
    global stage first (off by default here: the plain multi-start, whose leave-one-out
    results the module docstring gives). ``progress`` is told of every evaluation, with
    ``subject`` (the participant's index) added."""

    base: str | Path | Phenotype = "neutral"
    free: tuple[str, ...] = DEFAULT_FREE
    n_starts: int = 4
    seed: int = 0
    loss: str = "nll"
    window: float = 2.5  # [s]
    progress: Progress | None = None
    global_stage: bool = False

    def fit(self, data: TrialData, i: int, stream: int, name: str) -> FitResult:
        """Fit ``data`` for participant ``i``, the starts drawn from Generator([seed, stream])."""
        rng = np.random.default_rng([self.seed, stream])
        return fit_phenotype(
            data, self.base, self.free, self.n_starts, rng, self.loss, self.window, name=name,
            progress=_tagged(self.progress, i), global_stage=self.global_stage,
        )  # fmt: skip


def _rms(pred: pd.Series, obs: pd.Series) -> float:
    """Root mean square of pred - obs (pandas' mean: rows where either is missing are skipped;
    :func:`_rmse` says so explicitly and gives NaN where no row is left)."""
    return float(np.sqrt(np.mean((pred - obs) ** 2)))


def _quality(cond: pd.DataFrame) -> dict[str, float]:
    """RMSE over the conditions of p(go) and of the mean go RT [s] (where observed)."""
    p = _rms(cond["p_go_pred"], cond["p_go_obs"])
    rt = cond.dropna(subset=["rt_mean_obs"])
    r = _rms(rt["rt_mean_pred"], rt["rt_mean_obs"]) if len(rt) else np.nan
    return {"p_go_rmse": p, "rt_mean_rmse": r}


def fit_participants(data: TrialData, **settings: Any) -> ParticipantFits:
    """Fit every participant of ``data`` (``settings``: the fields of :class:`FitSettings`);
    participant i's starts draw from Generator([seed, i])."""
    how = FitSettings(**settings)
    phenotypes, rows, conds = {}, [], []
    for i, subj in enumerate(sorted(set(data.subject))):
        part = subset(data, data.subject == subj)
        res = how.fit(part, i, i, name=f"participant_{subj}")
        phenotypes[subj] = res.phenotype
        cond = res.conditions[CONDITION_COLUMNS].assign(subject=subj)
        conds.append(cond)
        rows.append(
            {"subject": subj, "n_trials": len(part), "n_go": int(part.go.sum()), "loss": res.loss}
            | res.parameters
            | _quality(cond)
            | {"p_go_obs": float(part.go.mean()), "p_go_pred": _mean_p_go(cond)}
        )
    return ParticipantFits(phenotypes, pd.DataFrame(rows), pd.concat(conds, ignore_index=True))


def _tagged(progress: Progress | None, i: int) -> Progress | None:
    """``progress`` with the participant's index added to each report."""
    if progress is None:
        return None
    return lambda state: progress(state | {"subject": i})


def _mean_p_go(cond: pd.DataFrame) -> float:
    """The model's p(go) averaged over the participant's trials (weights: trials per condition)."""
    return float(np.average(cond["p_go_pred"], weights=cond["n"]))


def raw_proportions(data: TrialData) -> pd.DataFrame:
    """Pooled observed p(go) and mean go RT [s] per (tta, distance) condition."""
    df = pd.DataFrame({"tta": data.tta, "distance": data.distance, "go": data.go})
    df["rt_go"] = np.where(data.go, data.rt, np.nan)
    return df.groupby(["tta", "distance"], as_index=False).agg(
        p_go_raw=("go", "mean"), rt_mean_raw=("rt_go", "mean")
    )


def _rmse(pred: pd.Series, obs: pd.Series) -> float:
    """RMSE over the rows where both are observed (NaN: a condition without go responses)."""
    ok = pred.notna() & obs.notna()
    return _rms(pred[ok], obs[ok]) if ok.any() else np.nan


def cv_summary(cv: pd.DataFrame) -> dict[str, float]:
    """The cross-validation's verdict: mean p(go) RMSE over the left-out participants of the
    model and of the raw proportions, how many participants the model predicts better
    (``wins`` of ``n``), ``met`` (the model's mean RMSE is the lower), and the same means for
    the mean go RT [s]."""
    return {
        "rmse_model": float(cv["rmse_model"].mean()),
        "rmse_raw": float(cv["rmse_raw"].mean()),
        "wins": int(cv["model_better"].sum()),
        "n": len(cv),
        "met": bool(cv["rmse_model"].mean() < cv["rmse_raw"].mean()),
        "rt_rmse_model": float(cv["rt_rmse_model"].mean()),
        "rt_rmse_raw": float(cv["rt_rmse_raw"].mean()),
    }


def cv_by_condition(cond: pd.DataFrame) -> pd.DataFrame:
    """Per condition, over the left-out participants: observed vs model vs raw p(go) (means)
    and the RMSEs of p(go) and of the mean go RT [s] of the model and of the raw baseline."""
    rows = []
    for (tta, dist), c in cond.groupby(["tta", "distance"]):
        rows.append(
            {
                "tta": tta,
                "distance": dist,
                "p_go_obs": c["p_go_obs"].mean(),
                "p_go_model": c["p_go_pred"].mean(),
                "p_go_raw": c["p_go_raw"].mean(),
                "rmse_model": _rmse(c["p_go_pred"], c["p_go_obs"]),
                "rmse_raw": _rmse(c["p_go_raw"], c["p_go_obs"]),
                "rt_rmse_model": _rmse(c["rt_mean_pred"], c["rt_mean_obs"]),
                "rt_rmse_raw": _rmse(c["rt_mean_raw"], c["rt_mean_obs"]),
            }
        )
    return pd.DataFrame(rows)


def cross_validate(data: TrialData, **settings: Any) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Leave-one-participant-out: (per left-out participant RMSEs, per condition predictions).
    ``settings``: the fields of :class:`FitSettings`; the model without participant i starts
    from Generator([seed, 1000 + i]).

    Per participant: ``rmse_model`` of the model fitted on the others and ``rmse_raw`` of the
    others' raw pooled proportions, both against the left-out participant's observed p(go)
    over the conditions it has; ``model_better`` where rmse_model < rmse_raw; and the same for
    the mean go RT [s] (``rt_rmse_model``, ``rt_rmse_raw``: the others' pooled mean go RT),
    over the conditions where the left-out participant went at least once.
    """
    how = FitSettings(**settings)
    rows, conds = [], []
    for i, subj in enumerate(sorted(set(data.subject))):
        left_out = subset(data, data.subject == subj)
        others = subset(data, data.subject != subj)
        res = how.fit(others, i, 1000 + i, name=f"without_{subj}")
        cond = condition_table(res.phenotype, left_out, how.window)[CONDITION_COLUMNS]
        cond = cond.merge(raw_proportions(others), on=["tta", "distance"], how="left")
        cond = cond.assign(subject=subj)
        conds.append(cond)
        rmse_model = _rms(cond["p_go_pred"], cond["p_go_obs"])
        rmse_raw = _rms(cond["p_go_raw"], cond["p_go_obs"])
        rows.append(
            {
                "subject": subj,
                "n_trials": len(left_out),
                "rmse_model": rmse_model,
                "rmse_raw": rmse_raw,
                "model_better": rmse_model < rmse_raw,
                "rt_rmse_model": _rmse(cond["rt_mean_pred"], cond["rt_mean_obs"]),
                "rt_rmse_raw": _rmse(cond["rt_mean_raw"], cond["rt_mean_obs"]),
            }
            | {f"fit_{k}": v for k, v in res.parameters.items()}
        )
    return pd.DataFrame(rows), pd.concat(conds, ignore_index=True)


def spread_candidates(fits: ParticipantFits) -> dict[str, str]:
    """Subjects at the ends of the spread: {"conservative": lowest model p(go), "aggressive":
    highest}, ranked by the fitted model's p(go) over the participant's own trials."""
    ranked = fits.parameters.sort_values("p_go_pred")
    return {
        "conservative": str(ranked["subject"].iloc[0]),
        "aggressive": str(ranked["subject"].iloc[-1]),
    }


def write_fits(
    folder: str | Path,
    fits: ParticipantFits,
    header: str = "",
    cv: tuple[pd.DataFrame, pd.DataFrame] | None = None,
) -> list[Path]:
    """Write ``participant_<id>.toml`` per participant, ``participants.csv`` (parameters and fit
    quality), ``conditions.csv``, ``spread.csv``, and with ``cv`` ``cv.csv``,
    ``cv_conditions.csv`` and ``cv_by_condition.csv``; returns the paths written."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for subj, ph in fits.phenotypes.items():
        path = folder / f"participant_{subj}.toml"
        path.write_text(ph.to_toml(f"{header}\nparticipant {subj}".strip()), encoding="utf-8")
        written.append(path)
    tables = {
        "participants.csv": fits.parameters,
        "conditions.csv": fits.conditions,
        "spread.csv": fits.spread().rename_axis("parameter").reset_index(),
    }
    if cv is not None:
        tables["cv.csv"], tables["cv_conditions.csv"] = cv
        tables["cv_by_condition.csv"] = cv_by_condition(cv[1])
    for name, table in tables.items():
        table.to_csv(folder / name, index=False)
        written.append(folder / name)
    return written


def read_fits(folder: str | Path) -> ParticipantFits:
    """Read back what :func:`write_fits` wrote (phenotypes and tables)."""
    folder = Path(folder)
    params = pd.read_csv(folder / "participants.csv", dtype={"subject": str})
    conds = pd.read_csv(folder / "conditions.csv", dtype={"subject": str})
    phenotypes = {s: load_phenotype(folder / f"participant_{s}.toml") for s in params["subject"]}
    return ParticipantFits(phenotypes, params, conds)
