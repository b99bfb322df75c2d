"""``drivermodel fit DATA.csv [--out FITTED.toml]``: fit a phenotype to gap-acceptance trials.

Without ``--out`` the phenotype goes to ``<DATA stem>.fitted.toml`` beside the data (a folder
``<DATA stem>.fitted/`` with ``--participant all``); the path written is printed. A single fit
(group or ``--participant ID``) runs the global stage and then the local search from
``--starts`` starts (``cognition.fitting``), prints every start's end (loss and parameters)
and, when they disagree beyond the stated tolerances, a one-line warning; the ends also go to
``<OUT stem>.starts.csv`` beside the phenotype.
``--participant all [--cv]``: fit every participant (one phenotype TOML each, the parameters'
spread and per-condition fit quality as CSV), and with ``--cv`` the leave-one-participant-out
cross-validation (``drivermodel.cognition.participants``). The fit's progress (start,
iteration, evaluations, best loss) is shown on a tqdm bar on stderr, as the batch shows its
runs; ``--no-progress`` turns it off.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from drivermodel.errors import InputError

#: ``--free``'s help; the names come from the decision model (``_free_help``)
FREE_HELP = (
    "comma-separated parameters to fit, of those the --base phenotype's components declare "
    "fittable (the published model's: {fittable}); default: all of those for the group, "
    "{per_participant} per participant (the parameterisation that passes the "
    "leave-one-participant-out check)"
)


def _free_help(parser: argparse.ArgumentParser) -> None:
    """``--free``'s help with the fittable parameters' names, which only the decision model
    knows: importing it takes seconds, so the help is completed when it is shown
    (``cli.LazyHelpParser``), not whenever any command line is parsed."""
    from drivermodel.cli import plain_text
    from drivermodel.cognition.fitting import FIT_PARAMETERS, PARTICIPANT_FREE

    for action in parser._actions:
        if action.dest == "free":
            action.help = plain_text(
                FREE_HELP.format(
                    fittable=list(FIT_PARAMETERS), per_participant=",".join(PARTICIPANT_FREE)
                )
            )


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "fit",
        help="fit decision-model parameters to gap-acceptance trials, write a phenotype TOML",
        description=(
            "Fit the drift-diffusion gap-acceptance model to trial data (one row per trial: "
            "subj_id, RT, tta_condition, d_condition, decision). Applies the paper's exclusions "
            "(RT <= 0; go trials with RT > --max-go-rt) and writes a phenotype file."
        ),
    )
    p.add_argument("data", type=Path, help="trial CSV")
    p.add_argument(
        "--out",
        type=Path,
        default=None,
        help="phenotype TOML to write (a folder with --participant all); default: "
        "<DATA stem>.fitted.toml (<DATA stem>.fitted/) beside the data",
    )
    p.add_argument(
        "--participant",
        default=None,
        help="fit one participant (subj_id), or 'all': each participant; default: group",
    )
    p.add_argument(
        "--cv",
        action="store_true",
        help="with --participant all: leave-one-participant-out cross-validation too",
    )
    p.add_argument(
        "--base",
        default="neutral",
        help="phenotype (name or TOML) giving fixed values and the first start",
    )
    p.add_argument(
        "--free",
        default=None,
        help="comma-separated parameters to fit",
    )
    p.add_argument(
        "--loss",
        choices=("nll", "wls"),
        default="nll",
        help="negative log-likelihood (default) or the paper's WLS",
    )
    p.add_argument(
        "--starts",
        type=int,
        default=4,
        help="number of local-search starts (default 4): the best distinct members of the "
        "global stage's population (with --no-global: the base phenotype and random points)",
    )
    p.add_argument(
        "--no-global",
        action="store_true",
        help="skip the global stage (differential evolution) of a single fit",
    )
    p.add_argument("--seed", type=int, default=0, help="seed for the global stage and the starts")
    p.add_argument("--window", type=float, default=2.5, help="decision window [s] (default 2.5)")
    p.add_argument(
        "--max-go-rt",
        type=float,
        default=2.0,
        help="exclude go trials slower than this [s] (default 2)",
    )
    p.add_argument(
        "--name", default=None, help="phenotype name to write (default: the output file's stem)"
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=run)
    hooks = getattr(p, "help_hooks", None)
    if hooks is None:  # a plain ArgumentParser: complete the help now
        _free_help(p)
    else:
        hooks.append(_free_help)


class _Bar:
    """The fit's progress on a tqdm bar (as the batch's runs): evaluations, and as postfix the
    participant, the start, the optimiser's iteration and the best loss so far."""

    def __init__(self, desc: str, enabled: bool, n_participants: int = 0) -> None:
        from tqdm import tqdm

        self.bar = tqdm(desc=desc, unit="eval", disable=not enabled, dynamic_ncols=True)
        self.n_participants = n_participants
        self.last = 0
        self.best = float("inf")
        self.subject = -1

    def __call__(self, state: dict) -> None:
        if state.get("subject", -1) != self.subject:  # a new fit: its own best
            self.subject, self.best, self.last = state.get("subject", -1), float("inf"), 0
        self.best = min(self.best, state["best"])
        post = {}
        if self.n_participants:
            post["participant"] = f"{self.subject + 1}/{self.n_participants}"
        global_stage = state.get("stage") == "global"
        post |= {
            "start": "global" if global_stage else f"{state['start'] + 1}/{state['n_starts']}",
            "iter": state["iteration"],
            "best": f"{self.best:.4f}",
        }
        self.bar.set_postfix(post, refresh=False)
        self.bar.update(state["evaluations"] - self.last)
        self.last = state["evaluations"]

    def __enter__(self) -> _Bar:
        return self

    def __exit__(self, *exc: object) -> None:
        self.bar.close()


#: [s] the longest decision window (the grid solver's time grid grows with it; a trial's
#: decision takes seconds)
MAX_WINDOW = 60.0
#: the most optimiser starts
MAX_STARTS = 1000
#: the largest seed (as a scenario's ``run.seed``)
MAX_SEED = 2**31 - 1


def check_options(args: argparse.Namespace) -> None:
    """An :class:`InputError` for the first numeric option out of its range."""
    import math

    if not 1 <= args.starts <= MAX_STARTS:
        raise InputError(None, "--starts", args.starts, f"an integer in [1, {MAX_STARTS}]")
    if not 0 <= args.seed <= MAX_SEED:
        raise InputError(None, "--seed", args.seed, f"an integer in [0, {MAX_SEED}]")
    if not (math.isfinite(args.window) and 0 < args.window <= MAX_WINDOW):
        raise InputError(None, "--window", args.window, f"a number in (0, {MAX_WINDOW:g}] [s]")
    if not (math.isfinite(args.max_go_rt) and 0 < args.max_go_rt < args.window):
        raise InputError(None, "--max-go-rt", args.max_go_rt, "expected 0 < max-go-rt < window")


def _default_out(data: Path, folder: bool) -> Path:
    """``<DATA stem>.fitted.toml`` (or the folder ``<DATA stem>.fitted``) beside the data."""
    return data.with_name(data.stem + (".fitted" if folder else ".fitted.toml"))


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from drivermodel.cognition.fitting import (
        PARTICIPANT_FREE,
        fit_phenotype,
        fittable_of,
        load_trials,
        starts_table,
    )
    from drivermodel.cognition.phenotypes import get_phenotype

    check_options(args)
    base = get_phenotype(args.base).model
    table, known = fittable_of(base), list(base.fittable())
    if args.free is None:  # all the base declares for the group, PARTICIPANT_FREE per participant
        per = args.participant is not None and all(p in table for p in PARTICIPANT_FREE)
        args.free = ",".join(PARTICIPANT_FREE if per else known)
    if args.out is None:
        args.out = _default_out(args.data, args.participant == "all")
    free = tuple(s.strip() for s in args.free.split(",") if s.strip())
    if not free:
        raise InputError(None, "--free", args.free, f"one or more names from {known}")
    for name in free:
        if name not in table:
            raise InputError(None, "--free", name, f"expected names from {known}")
    if args.cv and args.participant != "all":
        raise InputError(None, "--cv", True, "needs --participant all")
    if args.participant == "all":
        return _run_all(args, free)
    data = load_trials(args.data, participant=args.participant, max_go_rt=args.max_go_rt)
    if len(data) == 0:
        raise InputError(args.data, "", str(args.data), "no trials left after the exclusions")
    who = f"participant {args.participant}" if args.participant else "group"
    print(
        f"{args.data}: {len(data)} trials ({who}), {data.n_excluded} excluded "
        f"(RT <= 0, go RT > {args.max_go_rt:g} s), {int(data.go.sum())} go"
    )
    print(f"fitting {', '.join(free)} ({args.loss}, {args.starts} starts)")
    t0 = time.perf_counter()
    with _Bar("fit", not args.no_progress) as bar:
        res = fit_phenotype(
            data,
            base=args.base,
            free=free,
            n_starts=args.starts,
            rng=np.random.default_rng(args.seed),
            loss=args.loss,
            window=args.window,
            name=args.name or args.out.stem,
            progress=bar,
            global_stage=not args.no_global,
        )
    elapsed = time.perf_counter() - t0
    stage = (
        f"global stage {res.n_global_evaluations} evaluations, best {res.global_loss:.4f}; "
        if res.global_loss is not None
        else ""
    )
    print(
        f"fit ({args.loss}, {stage}{args.starts} starts, {res.n_evaluations} evaluations): "
        f"{elapsed:.1f} s"
    )
    for i, (end, f) in enumerate(res.starts):
        print(f"  start {i}: loss {f:.4f}: " + ", ".join(f"{k} = {v:.4g}" for k, v in end.items()))
    if res.warning:
        print(f"warning: {res.warning}")
    print("parameters: " + ", ".join(f"{k} = {v:.4g}" for k, v in res.parameters.items()))
    print(f"loss: {res.loss:.4f}")
    cols = ["tta", "distance", "n", "p_go_obs", "p_go_pred", "p_go_z", "rt_mean_obs",
            "rt_mean_pred", "rt_q10_obs", "rt_q10_pred", "rt_q90_obs", "rt_q90_pred"]  # fmt: skip
    print(res.conditions[cols].to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    starts_path = args.out.with_name(args.out.stem + ".starts.csv")
    header = (
        f"Written by drivermodel fit from {args.data} ({who}, {len(data)} trials, free "
        f"{','.join(free)}, loss {args.loss} = {res.loss:.4f}, {args.starts} starts, seed "
        f"{args.seed}{', no global stage' if args.no_global else ''}); every start's end "
        f"in {starts_path.name}."
    )
    if res.warning:
        header += f"\nWarning: {res.warning}."
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(res.phenotype.to_toml(header), encoding="utf-8")
    print(f"wrote {args.out}")
    starts_table(res).to_csv(starts_path, index=False)
    print(f"wrote {starts_path}")
    return 0


def _run_all(args: argparse.Namespace, free: tuple[str, ...]) -> int:
    from drivermodel.cognition.fitting import load_trials
    from drivermodel.cognition.participants import (
        cross_validate,
        cv_by_condition,
        cv_summary,
        fit_participants,
        spread_candidates,
        write_fits,
    )

    data = load_trials(args.data, max_go_rt=args.max_go_rt)
    if len(data) == 0:
        raise InputError(args.data, "", str(args.data), "no trials left after the exclusions")
    subjects = sorted(set(data.subject))
    print(f"{args.data}: {len(data)} trials of {len(subjects)} participants, {data.n_excluded} "
          f"excluded (RT <= 0, go RT > {args.max_go_rt:g} s)")  # fmt: skip
    kw = dict(base=args.base, free=free, n_starts=args.starts, seed=args.seed, loss=args.loss,
              window=args.window)  # fmt: skip
    print(f"fitting {', '.join(free)} per participant ({args.loss}, {args.starts} starts)")
    t0 = time.perf_counter()
    with _Bar("fit participants", not args.no_progress, len(subjects)) as bar:
        fits = fit_participants(data, **kw, progress=bar)
    print(f"fitted {len(subjects)} participants ({args.loss}, {args.starts} starts each): "
          f"{time.perf_counter() - t0:.1f} s")  # fmt: skip
    fmt = {"float_format": lambda v: f"{v:.3f}"}
    print(fits.parameters.to_string(index=False, **fmt))
    print("spread of the fitted parameters:")
    print(fits.spread().to_string(**fmt))
    ends = spread_candidates(fits)
    print(f"ends of the spread (model p(go)): conservative {ends['conservative']}, "
          f"aggressive {ends['aggressive']}")  # fmt: skip
    cv = None
    if args.cv:
        t0 = time.perf_counter()
        with _Bar("cross-validation", not args.no_progress, len(subjects)) as bar:
            cv = cross_validate(data, **kw, progress=bar)
        print(f"leave-one-participant-out ({time.perf_counter() - t0:.1f} s): RMSE over the "
              "conditions of the left-out participant's p(go) and mean go RT [s], the model "
              "fitted on the others vs the others' raw proportions and mean RTs")  # fmt: skip
        cols = ["subject", "n_trials", "rmse_model", "rmse_raw", "model_better",
                "rt_rmse_model", "rt_rmse_raw"]  # fmt: skip
        print(cv[0][cols].to_string(index=False, **fmt))
        print("per condition, over the left-out participants:")
        print(cv_by_condition(cv[1]).to_string(index=False, **fmt))
        v = cv_summary(cv[0])
        print(f"mean p(go) RMSE: model {v['rmse_model']:.3f}, raw {v['rmse_raw']:.3f} "
              f"(model better for {v['wins']} of {v['n']}); mean go RT RMSE: model "
              f"{v['rt_rmse_model']:.3f} s, raw {v['rt_rmse_raw']:.3f} s")  # fmt: skip
        print("criterion (the model predicts the left-out participants' p(go) better than the "
              f"others' raw proportions): {'met' if v['met'] else 'NOT met'}")  # fmt: skip
    header = (
        f"Written by drivermodel fit --participant all from {args.data} (free {','.join(free)}, "
        f"loss {args.loss}, {args.starts} starts, seed {args.seed})."
    )
    for path in write_fits(args.out, fits, header, cv):
        print(f"wrote {path}")
    return 0
