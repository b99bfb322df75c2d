"""Fitting phenotype parameters to gap-acceptance trials (one participant or the group).

Data: one row per trial with the decision, the response time and the gap's TTA and distance
(the format of ``shared/data/gap_acceptance``). The paper's exclusions are applied: trials with
RT <= 0, and go trials with RT > ``max_go_rt`` (2 s).

Loss ``"nll"`` (default): the negative log-likelihood of each retained trial,
    go at RT t:  (1 - eps) f_go(t) + eps / (2 W),      wait:  (1 - eps) (1 - P_go) + eps / 2,
divided by the probability that a trial is retained by the exclusions (the go responses with
RT > max_go_rt were removed, so the model's are too); f_go and P_go come from the
Fokker-Planck solution (:mod:`fokker_planck`), W is the window and eps = ``contamination``, a
uniform-guess mixture that keeps single outlying trials from dominating (as in PyDDM's robust
likelihood). Loss ``"wls"``: the paper's weighted least squares (Ratcliff & Tuerlinckx 2002):
sum over conditions of 4 (P_go - p_go)^2 + p_go sum_q w_q (Q_q - q_q)^2 over the go-RT
quantiles q = 0.1, 0.3, 0.5, 0.7, 0.9 with weights 2, 2, 1, 1, 0.5.

Minimisation, on the unit box of the free parameters' fittable bounds (as the components
declare them, :mod:`registry`), in two stages:

1. Global: differential evolution (Storn & Price 1997, J Global Optim 11:341-359; scipy's
   ``differential_evolution``, strategy best1bin), its population of ``popsize`` x (free
   parameters) members initialised by a Latin hypercube drawn from ``rng``, the base
   phenotype's values one of them, for at most :data:`DE_MAXITER` generations. Why DE: on
   the 7-participant trials L-BFGS-B from random points ends in the local minima where the
   bound's collapse is pinned at its limits (k = 2, tta_crit = 8; loss 541-548 against
   386.3 from the published values), and a grid is too coarse at any affordable size (3
   levels of 8 parameters: 6561 points, 4 times DE's whole stage) and a one-off Latin
   hypercube is not enough (400 points, L-BFGS-B from the best 8: one reached 386.4, seven
   541-548). After DE's 1640 evaluations (40 generations of 40 members; its best loss 406,
   seed 0, no member at the published values) all 8 local searches end within 0.05 of
   386.33.
2. Local: L-BFGS-B from each of the ``n_starts`` best distinct members of the final
   population; the best end is kept. Every start's end (parameters and loss) is reported,
   and :func:`disagreement` says in one line when they differ beyond
   :data:`LOSS_TOLERANCE` or :data:`PARAMETER_TOLERANCE`.

``global_stage=False`` gives the plain multi-start: L-BFGS-B from the base phenotype's values
and ``n_starts - 1`` points drawn uniformly from ``rng``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
from numpy.typing import NDArray
from scipy.optimize import differential_evolution, minimize

from drivermodel.cognition.fokker_planck import solve_fpt
from drivermodel.cognition.gap_acceptance import QUANTILES, go_rt_mass, rt_summary
from drivermodel.cognition.model import DecisionModel
from drivermodel.cognition.phenotypes import Phenotype, get_phenotype
from drivermodel.errors import InputError
from drivermodel.io import read_csv_table

#: fittable parameters of the default (published) model: name -> (slot.field, lower, upper),
#: as its components declare them (``DecisionModel.fittable``; a phenotype with other
#: components offers theirs)
FIT_PARAMETERS: dict[str, tuple[str, float, float]] = DecisionModel().fittable()
DEFAULT_FREE = ("alpha", "beta", "theta", "b0", "k", "tta_crit", "mu", "sigma")
#: the parameters fitted per participant: of the parameterisations tried on the 7-participant
#: trials, the one whose leave-one-participant-out p(go) predictions beat the other
#: participants' raw proportions most clearly (0.154 vs 0.161 mean RMSE, better for 6 of 7;
#: all 8 free: 0.161 vs 0.161, 3 of 7; analysis/phenotype_candidates/README.md)
PARTICIPANT_FREE = ("alpha", "theta", "b0", "mu")
#: a fit's progress report: called after every loss evaluation with stage ("global" or
#: "local"), start (0-based; -1 in the global stage), n_starts, evaluations (so far, both
#: stages), iteration (of this start's optimiser; the generation in the global stage), loss
#: and best
Progress = Callable[[dict[str, float | str]], None]
# the grid solver's refinement for extreme drift, capped lower than for prediction: it only
# matters far from any optimum (random starts), and a fit makes thousands of evaluations
_FIT_MAX_SUBSTEPS = 3
#: the starts disagree when one ends more than this fraction of the best loss above it
LOSS_TOLERANCE = 0.01
#: ... or when two that end within LOSS_TOLERANCE of the best differ in a free parameter by
#: more than this fraction of its fittable range (a ridge: the data do not pin it down)
PARAMETER_TOLERANCE = 0.05
#: the global stage's population per free parameter, its generations at most and its
#: relative tolerance (scipy's ``popsize``, ``maxiter``, ``tol``): 8 free parameters give 40
#: members; on the 7-participant trials the population's losses still differ by more than
#: ``tol`` after 40 generations (1640 evaluations): fewer (12) left one of 8 starts at 452
DE_POPSIZE = 5
DE_MAXITER = 40
DE_TOL = 0.01
#: the local stage's relative tolerance after the global stage (L-BFGS-B's ``ftol``; its
#: default, 2.2e-9, is kept for the plain multi-start)
LOCAL_FTOL = 1e-7
_WLS_Q = (0.1, 0.3, 0.5, 0.7, 0.9)
_WLS_W = np.array([2.0, 2.0, 1.0, 1.0, 0.5])


def fittable_of(model: DecisionModel) -> dict[str, tuple[str, float, float]]:
    """``model.fittable()``, each parameter also under its "slot.field" name."""
    table = model.fittable()
    return table | {key: (key, lo, hi) for key, lo, hi in table.values()}


@dataclass(frozen=True)
class TrialData:
    """Retained trials (after the exclusions)."""

    tta: NDArray  # [s] TTA of the oncoming car when it appeared
    distance: NDArray  # [m] its distance then
    go: NDArray  # [-] bool: the driver turned in front of it
    rt: NDArray  # [s] response time (meaningful on go trials)
    subject: NDArray  # participant id (str)
    source: str = ""
    n_excluded: int = 0  # trials removed by the exclusions
    max_go_rt: float = 2.0  # [s] go trials slower than this were excluded

    def __len__(self) -> int:
        return int(self.tta.size)


#: each trial column's accepted range: (low, low end open, high, in words). RT <= 0 is a
#: trial the paper's exclusions drop, not a bad value; a gap is a trial's design
TRIAL_RANGES = {
    "RT": (-600.0, False, 600.0, "a response time in [-600, 600] s"),
    "tta_condition": (0.0, True, 600.0, "a time to arrival in (0, 600] s"),
    "d_condition": (0.0, False, 10000.0, "a distance in [0, 10000] m"),
}


def load_trials(
    path: str | Path, participant: str | None = None, max_go_rt: float = 2.0
) -> TrialData:
    """Read a trial CSV (columns subj_id, RT, tta_condition, d_condition, and decision
    ("Turn"/"Wait" or "go"/"wait") or is_turn_decision), apply the paper's exclusions."""
    path = Path(path)
    df = read_csv_table(path, "trial CSV")  # regular file, UTF-8, a table: else one line
    for col in ("RT", "tta_condition", "d_condition"):
        if col not in df.columns:
            raise InputError(path, col, None, f"missing column; have {list(df.columns)}")
    if "decision" in df.columns:
        dec = df["decision"].astype(str).str.lower()
        bad = ~dec.isin(["turn", "go", "wait"])
        if bad.any():
            raise InputError(
                path, "decision", df["decision"][bad].iloc[0], "expected Turn/go or Wait"
            )
        go = dec.isin(["turn", "go"]).to_numpy()
    elif "is_turn_decision" in df.columns:
        go = df["is_turn_decision"].astype(str).str.lower().isin(["true", "1"]).to_numpy()
    else:
        raise InputError(path, "decision", None, "missing column (or is_turn_decision)")
    num = {}
    for col in ("RT", "tta_condition", "d_condition"):
        v = pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float)
        if np.isnan(v).any():
            raise InputError(path, col, df[col][np.isnan(v)].iloc[0], "expected numbers")
        num[col] = v
    for col, (lo, lo_open, hi, words) in TRIAL_RANGES.items():
        v = num[col]
        bad = ~(((v > lo) if lo_open else (v >= lo)) & (v <= hi))  # inf and 1e300 too
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise InputError(path, f"{col} (row {i + 1})", float(v[i]), f"expected {words}")
    subj = (
        df["subj_id"].astype(str).to_numpy() if "subj_id" in df.columns else np.full(len(df), "all")
    )
    keep = np.ones(len(df), dtype=bool)
    if participant is not None:
        keep &= subj == str(participant)
        if not keep.any():
            raise InputError(path, "subj_id", participant, f"expected one of {sorted(set(subj))}")
    n_sel = int(keep.sum())
    rt = num["RT"]
    keep &= rt > 0  # the paper's exclusions
    keep &= ~(go & (rt > max_go_rt))
    return TrialData(
        tta=num["tta_condition"][keep],
        distance=num["d_condition"][keep],
        go=go[keep],
        rt=rt[keep],
        subject=subj[keep],
        source=str(path),
        n_excluded=n_sel - int(keep.sum()),
        max_go_rt=max_go_rt,
    )


@dataclass(frozen=True)
class FitResult:
    """The best fit, its loss, and how it fits each condition."""

    phenotype: Phenotype
    loss: float  # value of the loss at the optimum
    loss_name: str
    parameters: dict[str, float]  # the free parameters at the optimum
    starts: list[tuple[dict[str, float], float]] = field(default_factory=list)  # per start:
    # its end (the free parameters) and loss, in start order
    conditions: pd.DataFrame | None = None  # per-condition fit quality
    n_trials: int = 0
    n_evaluations: int = 0
    n_global_evaluations: int = 0  # of n_evaluations, those of the global stage
    global_loss: float | None = None  # the global stage's best loss (None: no global stage)
    warning: str | None = None  # one line when the starts disagree (:func:`disagreement`)


class _Objective:
    """Loss of a phenotype on the data; conditions are solved once per evaluation, all at once."""

    def __init__(self, data: TrialData, loss: str, window: float, dt: float, n_cells: int,
                 contamination: float) -> None:  # fmt: skip
        self.data = data
        self.loss = loss
        self.window, self.dt, self.n_cells, self.eps = window, dt, n_cells, contamination
        cond = np.stack([data.tta, data.distance], axis=1)
        self.cond, self.index = np.unique(cond, axis=0, return_inverse=True)
        self.index = self.index.ravel()
        self.n_eval = 0
        if loss == "wls":
            self.obs = []
            for c in range(len(self.cond)):
                sel = self.index == c
                p = data.go[sel].mean()
                q = np.quantile(data.rt[sel & data.go], _WLS_Q) if (sel & data.go).any() else None
                self.obs.append((p, q))

    def predict(self, ph: Phenotype):
        model = ph.model
        sol = solve_fpt(
            model, self.cond[:, 0], self.cond[:, 1], self.window, self.dt, self.n_cells,
            max_substeps=_FIT_MAX_SUBSTEPS,
        )  # fmt: skip
        return go_rt_mass(model, sol.p_up, self.dt)

    def __call__(self, ph: Phenotype) -> float:
        self.n_eval += 1
        try:
            mass = self.predict(ph)
        except (ValueError, FloatingPointError):
            return 1e10
        if self.loss == "wls":
            return self._wls(mass)
        return float(-self._loglik(mass).sum())

    def _loglik(self, mass: NDArray) -> NDArray:
        d, dt, W, eps = self.data, self.dt, self.window, self.eps
        p_go = mass.sum(axis=1)
        centres = (np.arange(mass.shape[1]) + 0.5) * dt
        p_late = (mass * (centres > d.max_go_rt)).sum(axis=1)  # go responses the exclusion removes
        dens = mass / dt
        j = np.clip(np.floor(d.rt / dt - 0.5).astype(int), 0, mass.shape[1] - 2)
        f = np.clip(d.rt / dt - 0.5 - j, 0.0, 1.0)
        f_go = (1 - f) * dens[self.index, j] + f * dens[self.index, j + 1]
        like_go = (1 - eps) * f_go + eps / (2 * W)
        like_wait = (1 - eps) * (1 - p_go[self.index]) + eps / 2
        retained = 1 - ((1 - eps) * p_late + eps / 2 * (W - d.max_go_rt) / W)[self.index]
        like = np.where(d.go, like_go, like_wait) / retained
        return np.log(np.maximum(like, 1e-300))

    def _wls(self, mass: NDArray) -> float:
        p_go, _, q9 = rt_summary(mass, self.dt)
        idx = [QUANTILES.index(q) for q in _WLS_Q]
        total = 0.0
        for c, (p_obs, q_obs) in enumerate(self.obs):
            total += 4 * (p_go[c] - p_obs) ** 2
            if q_obs is not None and p_go[c] > 1e-3:
                total += p_obs * float(_WLS_W @ (q9[c, idx] - q_obs) ** 2)
        return total


def condition_table(ph: Phenotype, data: TrialData, window: float = 2.5, dt: float = 0.01,
                    n_cells: int = 50) -> pd.DataFrame:  # fmt: skip
    """Per condition: trials, observed vs predicted p(go) (with a binomial z-score), mean go
    RT and go-RT quantiles 0.1/0.5/0.9 [s], and the log-likelihood per trial."""
    obj = _Objective(data, "nll", window, dt, n_cells, 0.02)
    mass = obj.predict(ph)
    p_go, rt_mean, q9 = rt_summary(mass, dt)
    ll = obj._loglik(mass)
    rows = []
    for c, (tta, dist) in enumerate(obj.cond):
        sel = obj.index == c
        gs = sel & data.go
        n, k = int(sel.sum()), int(gs.sum())
        se = np.sqrt(max(p_go[c] * (1 - p_go[c]), 1e-12) / n)
        obs_q = np.quantile(data.rt[gs], [0.1, 0.5, 0.9]) if k else np.full(3, np.nan)
        rows.append(
            {
                "tta": tta,
                "distance": dist,
                "n": n,
                "p_go_obs": k / n,
                "p_go_pred": p_go[c],
                "p_go_z": (k / n - p_go[c]) / se,
                "rt_mean_obs": data.rt[gs].mean() if k else np.nan,
                "rt_mean_pred": rt_mean[c],
                "rt_q10_obs": obs_q[0],
                "rt_q10_pred": q9[c, 0],
                "rt_q50_obs": obs_q[1],
                "rt_q50_pred": q9[c, 4],
                "rt_q90_obs": obs_q[2],
                "rt_q90_pred": q9[c, 8],
                "loglik_per_trial": ll[sel].mean(),
            }
        )
    return pd.DataFrame(rows)


def disagreement(
    starts: list[tuple[dict[str, float], float]],
    bounds: dict[str, tuple[float, float]],
    loss_tolerance: float = LOSS_TOLERANCE,
    parameter_tolerance: float = PARAMETER_TOLERANCE,
) -> str | None:
    """One line saying how the starts' ends (``FitResult.starts``) disagree, or None: some
    end more than ``loss_tolerance`` x |best loss| above the best, or, of those within it,
    two differ in a parameter by more than ``parameter_tolerance`` of its range ``bounds``."""
    if not starts:
        return None
    losses = np.array([f for _, f in starts])
    best = float(losses.min())
    near = losses <= best + loss_tolerance * abs(best)
    parts = []
    if not near.all():
        parts.append(
            f"{int((~near).sum())} of {len(starts)} starts end more than "
            f"{loss_tolerance:.0%} above the best loss {best:.4f} (worst {losses.max():.4f})"
        )
    spread = []
    for name, (lo, hi) in bounds.items():
        v = np.array([p[name] for (p, _), ok in zip(starts, near, strict=True) if ok])
        if (v.max() - v.min()) > parameter_tolerance * (hi - lo):
            spread.append(f"{name} {v.min():.4g}-{v.max():.4g}")
    if spread:
        parts.append(
            f"the starts within {loss_tolerance:.0%} of it differ by more than "
            f"{parameter_tolerance:.0%} of the range in " + ", ".join(spread)
        )
    return "the fit's starts disagree: " + "; ".join(parts) if parts else None


def fit_phenotype(
    data: TrialData,
    base: str | Path | Phenotype = "neutral",
    free: tuple[str, ...] = DEFAULT_FREE,
    n_starts: int = 4,
    rng: np.random.Generator | None = None,
    loss: str = "nll",
    window: float = 2.5,
    dt: float = 0.01,
    n_cells: int = 50,
    contamination: float = 0.02,
    name: str = "fitted",
    maxiter: int = 200,
    progress: Progress | None = None,
    global_stage: bool = True,
    from_base: bool = True,
) -> FitResult:
    """Fit the ``free`` parameters of ``base`` to ``data`` (names or "slot.field" of those its
    components declare fittable, ``base.model.fittable()``): the global stage (unless
    ``global_stage`` is false) and then L-BFGS-B from ``n_starts`` starts (see the module
    docstring); the base phenotype's values are a start (a member of the global stage's
    population) unless ``from_base`` is false. Every random draw comes from ``rng``.
    ``progress`` (if given) is told of every evaluation (see :data:`Progress`; ``stage`` is
    "global" or "local", ``start`` -1 in the global stage)."""
    if loss not in ("nll", "wls"):
        raise ValueError(f"loss must be 'nll' or 'wls', got {loss!r}")
    base_ph = get_phenotype(base)
    table = fittable_of(base_ph.model)
    unknown = [p for p in free if p not in table]
    if unknown:
        raise ValueError(
            f"unknown parameters {unknown}; fittable: {list(base_ph.model.fittable())}"
        )
    if len(data) == 0:
        raise ValueError("no trials to fit")
    rng = np.random.default_rng(0) if rng is None else rng
    keys = [table[p][0] for p in free]
    lo = np.array([table[p][1] for p in free])
    hi = np.array([table[p][2] for p in free])
    values = base_ph.parameters()
    obj = _Objective(data, loss, window, dt, n_cells, contamination)

    def phen(u: NDArray) -> Phenotype:
        x = lo + np.clip(u, 0, 1) * (hi - lo)
        return base_ph.with_overrides(**{k: float(v) for k, v in zip(keys, x, strict=True)})

    u0 = np.clip((np.array([values[k] for k in keys]) - lo) / (hi - lo), 0.0, 1.0)
    n_starts = max(n_starts, 1)
    state = {"stage": "global", "start": -1, "n_starts": n_starts, "iteration": 0, "best": np.inf}

    def loss_of(v: NDArray) -> float:
        f = obj(phen(v))
        state["best"] = min(state["best"], f)
        if progress is not None:
            progress(state | {"evaluations": obj.n_eval, "loss": f})
        return f

    def next_iteration(*_: object) -> None:
        state["iteration"] += 1

    global_loss, n_global = None, 0
    if global_stage:
        de = differential_evolution(
            loss_of,
            [(0.0, 1.0)] * len(free),
            popsize=DE_POPSIZE,
            maxiter=DE_MAXITER,
            tol=DE_TOL,
            init="latinhypercube",
            x0=u0 if from_base else None,
            polish=False,
            rng=rng,
            callback=next_iteration,
        )
        order = np.argsort(de.population_energies, kind="stable")
        starts = _distinct([de.population[j] for j in order], n_starts)
        global_loss, n_global = float(de.fun), obj.n_eval
    else:
        first = [u0] if from_base else []
        starts = first + [
            rng.uniform(0.05, 0.95, size=len(free)) for _ in range(n_starts - len(first))
        ]
    ftol = LOCAL_FTOL if global_stage else 2.220446049250313e-09
    results = []
    for i, u in enumerate(starts):
        state["stage"], state["start"], state["iteration"] = "local", i, 0
        res = minimize(
            loss_of,
            u,
            method="L-BFGS-B",
            bounds=[(0.0, 1.0)] * len(free),
            options={"maxiter": maxiter, "eps": 1e-6, "ftol": ftol},
            callback=next_iteration,
        )
        results.append((res.x, float(res.fun)))
    best_u, best = min(results, key=lambda r: r[1])
    ph = phen(best_u)
    ph = Phenotype(
        name=name,
        rationale=f"Fitted ({loss}) to {len(data)} trials of {Path(data.source).name}",
        model=ph.model,
    )
    pars = ph.parameters()
    ends = [
        ({p: float(lo[i] + u[i] * (hi[i] - lo[i])) for i, p in enumerate(free)}, f)
        for u, f in results
    ]
    return FitResult(
        phenotype=ph,
        loss=best,
        loss_name=loss,
        parameters={p: pars[k] for p, k in zip(free, keys, strict=True)},
        starts=ends,
        conditions=condition_table(ph, data, window, dt, n_cells),
        n_trials=len(data),
        n_evaluations=obj.n_eval,
        n_global_evaluations=n_global,
        global_loss=global_loss,
        warning=disagreement(ends, {p: (lo[i], hi[i]) for i, p in enumerate(free)}),
    )


def starts_table(fit: FitResult) -> pd.DataFrame:
    """One row per start of ``fit``: ``start`` (0-based), ``loss`` at its end, ``best`` (the
    start the fit kept), ``within_tolerance`` (its loss within :data:`LOSS_TOLERANCE` of the
    best) and the free parameters at its end."""
    losses = [f for _, f in fit.starts]
    best, kept = min(losses), losses.index(min(losses))
    rows = [
        {"start": i, "loss": f, "best": i == kept,
         "within_tolerance": f <= best + LOSS_TOLERANCE * abs(best)} | end
        for i, (end, f) in enumerate(fit.starts)
    ]  # fmt: skip
    return pd.DataFrame(rows)


def _distinct(points: list[NDArray], n: int) -> list[NDArray]:
    """The first ``n`` of ``points`` (best first) that differ from those kept before; where
    fewer differ (a converged population), the best point fills the rest."""
    kept: list[NDArray] = []
    for u in points:
        if not any(np.array_equal(u, k) for k in kept):
            kept.append(u)
        if len(kept) == n:
            break
    return kept + [kept[0]] * (n - len(kept))
