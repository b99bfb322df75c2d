"""Fitting: data loading with the paper's exclusions, parameter recovery, the fit CLI."""

import argparse
import hashlib
import importlib.util
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from drivermodel.cognition import (
    get_phenotype,
    load_phenotype,
    predict_gap_acceptance,
    simulate_gap_trials,
)
from drivermodel.cognition.fitting import (
    FIT_PARAMETERS,
    TrialData,
    disagreement,
    fit_phenotype,
    load_trials,
)
from drivermodel.errors import InputError

HERE = Path(__file__).parent
DATA = HERE / "data" / "left_turn_trials_7subj.csv"
#: SHA-256 of the published file (the project's data folder's gap_acceptance copy, checked
#: equal to it when copied; see data/README.md): the copy here is that file, byte for byte
SHA256 = "12021eabc787065e487c7f411b9ebdcc596f6aa2af476511e80c3159a5df303b"


def test_data_copy_is_the_published_file():
    assert hashlib.sha256(DATA.read_bytes()).hexdigest() == SHA256


def test_load_trials_applies_the_papers_exclusions():
    d = load_trials(DATA)
    assert len(d) + d.n_excluded == 811
    assert d.n_excluded == 1  # one go trial with RT > 2 s; no RT <= 0
    assert np.all(d.rt > 0) and np.all(d.rt[d.go] <= 2.0)
    assert len(set(d.subject)) == 7
    assert set(zip(d.tta, d.distance, strict=True)) == {
        (t, x) for t in (4.0, 5.0, 6.0) for x in (90.0, 120.0, 150.0)
    }
    one = load_trials(DATA, participant="129")
    assert set(one.subject) == {"129"} and 100 < len(one) < 120
    strict = load_trials(DATA, max_go_rt=1.0)
    assert strict.n_excluded > d.n_excluded


def test_bad_data_files(tmp_path):
    with pytest.raises(InputError, match="subj_id"):
        load_trials(DATA, participant="999")
    bad = tmp_path / "bad.csv"
    bad.write_text("subj_id,RT,tta_condition\n1,0.5,4\n")
    with pytest.raises(InputError, match="d_condition"):
        load_trials(bad)
    bad.write_text("subj_id,RT,tta_condition,d_condition,decision\n1,0.5,4,90,Maybe\n")
    with pytest.raises(InputError, match="decision"):
        load_trials(bad)
    with pytest.raises(InputError, match="cannot read"):
        load_trials(tmp_path / "missing.csv")


def simulated_trials(phenotype, n_per_condition, seed):
    """Trials simulated by Monte Carlo (independent of the grid solver), with the exclusions."""
    tta = np.repeat([4.0, 5.0, 6.0], 3)
    dist = np.tile([90.0, 120.0, 150.0], 3)
    n = n_per_condition
    res = simulate_gap_trials(
        phenotype.model,
        np.repeat(tta, n),
        np.repeat(dist, n),
        9 * n,
        np.random.default_rng(seed),
        dt=0.005,
    )
    go = res.choice == 1
    rt = np.where(go, res.rt, 1.0)  # wait trials: the RT is not a decision time
    keep = ~(go & (rt > 2.0))
    return TrialData(
        tta=res.tta[keep],
        distance=res.distance[keep],
        go=go[keep],
        rt=rt[keep],
        subject=np.full(int(keep.sum()), "sim"),
        source="simulated",
        n_excluded=int((~keep).sum()),
    )


def _check_recovery(fit, true, tolerance):
    tp = true.parameters()
    for name, value in fit.parameters.items():
        target = tp[FIT_PARAMETERS[name][0]]
        assert value == pytest.approx(target, rel=tolerance), name


def test_fit_recovers_known_parameters():
    # 4 free parameters, 4500 simulated trials: each recovered within 8 %
    true = get_phenotype("neutral", alpha=1.4, theta=9.5, b0=0.8, mu=0.33)
    data = simulated_trials(true, 500, seed=123)
    fit = fit_phenotype(data, base="neutral", free=("alpha", "theta", "b0", "mu"), n_starts=1)
    _check_recovery(fit, true, 0.08)
    table = fit.conditions
    assert len(table) == 9 and np.all(np.abs(table.p_go_z) < 3.5)


@pytest.mark.slow
def test_fit_recovers_all_eight_parameters():
    """All 8 free parameters, 9000 simulated trials, 2 starts: the local search from the base
    phenotype recovers each within 10 %. The global stage finds a lower loss than the true
    parameters' (measured 738.52 against 740.08; the plain search 738.57) at b0 = 1.06,
    k = 0.23, tta_crit = 6.5: the bound's start, collapse rate and collapse onset trade off
    along a ridge these data do not pin down, so recovering those three within 10 % is a
    property of the start, not of the data (their intervals would say so)."""
    true = get_phenotype("neutral", alpha=1.4, theta=9.5, b0=0.8, mu=0.33)
    data = simulated_trials(true, 1000, seed=123)
    fit = fit_phenotype(data, n_starts=2, global_stage=False)
    _check_recovery(fit, true, 0.10)
    at_truth = fit_phenotype(data, base=true, n_starts=1, maxiter=0, global_stage=False).loss
    best = fit_phenotype(data, n_starts=2)  # with the global stage
    assert best.loss <= min(fit.loss, at_truth) + 1e-6
    tp = true.parameters()
    for name in ("alpha", "theta", "mu"):  # the parameters off the ridge: still recovered
        target = tp[FIT_PARAMETERS[name][0]]
        assert best.parameters[name] == pytest.approx(target, rel=0.10), name


def test_wls_loss_runs_and_improves_on_its_start():
    d = load_trials(DATA)
    fit = fit_phenotype(d, free=("theta", "b0"), n_starts=1, loss="wls")
    start_loss = fit_phenotype(d, free=("theta", "b0"), n_starts=1, loss="wls", maxiter=0).loss
    assert fit.loss < start_loss


def _run_cli(argv):
    from drivermodel.cli import fit as fit_cli

    parser = argparse.ArgumentParser()
    fit_cli.add_parser(parser.add_subparsers())
    args = parser.parse_args(["fit", *argv])
    return args.func(args)


def test_cli_fit_writes_a_usable_phenotype(tmp_path, capsys):
    out = tmp_path / "p129.toml"
    code = _run_cli(
        [
            str(DATA),
            "--out",
            str(out),
            "--participant",
            "129",
            "--free",
            "alpha,theta,b0",
            "--starts",
            "1",
        ]
    )
    assert code == 0
    text = capsys.readouterr().out
    assert "114 trials" in text and "p_go_obs" in text and str(out) in text
    ph = load_phenotype(out)
    assert ph.name == "p129"
    pred = predict_gap_acceptance(out, 5.0, 120.0)
    assert 0 < float(pred.p_go) < 1


def test_cli_fit_bad_input(tmp_path):
    with pytest.raises(InputError, match="--free"):
        _run_cli([str(DATA), "--out", str(tmp_path / "x.toml"), "--free", "alpha,gamma"])
    with pytest.raises(InputError, match="cannot read"):
        _run_cli([str(tmp_path / "none.csv"), "--out", str(tmp_path / "x.toml")])


def test_cli_exit_code_2_on_bad_input(tmp_path, capsys):
    if not all(
        importlib.util.find_spec(f"drivermodel.cli.{name}")
        for name in __import__("drivermodel.cli", fromlist=["SUBCOMMANDS"]).SUBCOMMANDS
    ):
        pytest.skip("other subcommands not present on this branch")
    from drivermodel.cli import main

    assert main(["fit", str(tmp_path / "none.csv"), "--out", str(tmp_path / "x.toml")]) == 2
    assert "cannot read" in capsys.readouterr().err


@pytest.mark.timeout(20)
@pytest.mark.parametrize(
    "args, words",
    [
        (["--window", "inf"], "--window = inf: a number in (0, 60] [s]"),
        (["--window", "1e6"], "--window = 1000000.0: a number in (0, 60] [s]"),
        (["--window", "nan"], "--window = nan"),
        (["--free", ","], "--free = ',': one or more names from"),
        (["--free", " "], "--free = ' ': one or more names from"),
        (["--seed", "-1"], "--seed = -1: an integer in [0, 2147483647]"),
        (["--seed", str(2**63)], "--seed = 9223372036854775808"),
        (["--starts", "0"], "--starts = 0: an integer in [1, 1000]"),
        (["--starts", "1000000000"], "--starts = 1000000000"),
        (["--max-go-rt", "inf"], "--max-go-rt = inf"),
    ],
)
def test_cli_fit_options_out_of_range_are_one_line(tmp_path, args, words, capsys):
    from _support import one_line
    from drivermodel.cli import main

    out = tmp_path / "x.toml"
    assert main(["fit", str(DATA), "--out", str(out), "--no-progress", *args]) == 2
    assert words in one_line(capsys)
    assert not out.exists()


@pytest.mark.parametrize(
    "row, field",
    [
        ("1,inf,4,90,Turn", "RT (row 2)"),
        ("1,1e300,4,90,Turn", "RT (row 2)"),
        ("1,0.5,inf,90,Turn", "tta_condition (row 2)"),
        ("1,0.5,1e300,90,Turn", "tta_condition (row 2)"),
        ("1,0.5,0,90,Turn", "tta_condition (row 2)"),
        ("1,0.5,4,-inf,Wait", "d_condition (row 2)"),
        ("1,0.5,4,1e300,Wait", "d_condition (row 2)"),
    ],
)
def test_trial_values_out_of_range_are_refused(tmp_path, row, field, capsys):
    from _support import one_line
    from drivermodel.cli import main

    data = tmp_path / "d.csv"
    data.write_text(f"subj_id,RT,tta_condition,d_condition,decision\n1,0.5,4,90,Turn\n{row}\n")
    err = pytest.raises(InputError, load_trials, data).value
    assert err.field == field and "expected a" in err.one_line(), err.one_line()
    out = tmp_path / "x.toml"
    assert main(["fit", str(data), "--out", str(out), "--no-progress"]) == 2
    assert field in one_line(capsys) and not out.exists()


def test_a_base_phenotype_out_of_range_is_refused(tmp_path, capsys):
    from _support import one_line
    from drivermodel.cli import main

    base = tmp_path / "base.toml"
    base.write_text('name = "b"\n[drift]\ntype = "gap"\nalpha = 1e300\n')
    out = tmp_path / "x.toml"
    assert main(["fit", str(DATA), "--base", str(base), "--out", str(out), "--no-progress"]) == 2
    line = one_line(capsys)
    assert str(base) in line and "drift.alpha" in line and not out.exists()


def test_disagreement_by_loss_and_by_parameter():
    bounds = {"theta": (4.0, 20.0), "b0": (0.3, 3.0)}
    agree = [({"theta": 10.0, "b0": 1.0}, 386.3), ({"theta": 10.5, "b0": 1.1}, 388.0)]
    assert disagreement(agree, bounds) is None  # 0.44 % apart; 3 % and 3.7 % of the ranges
    by_loss = agree + [({"theta": 12.0, "b0": 2.0}, 391.0)]  # 1.2 % above the best
    msg = disagreement(by_loss, bounds)
    assert msg is not None and "\n" not in msg
    assert "1 of 3 starts end more than 1% above the best loss 386.3000" in msg
    assert "differ" not in msg  # the outlier's parameters are not compared
    ridge = agree + [({"theta": 10.0, "b0": 1.2}, 386.5)]  # b0 0.2 apart: 7.4 % of its range
    msg = disagreement(ridge, bounds)
    assert msg is not None and "above the best" not in msg and "b0 1-1.2" in msg
    assert "theta" not in msg
    assert disagreement(ridge, bounds, parameter_tolerance=0.08) is None


def _one_participant():
    return load_trials(DATA, participant="129")


def test_fit_is_deterministic_for_a_seed_and_reports_every_start():
    d = _one_participant()
    kw = dict(free=("theta", "b0"), n_starts=3)
    a = fit_phenotype(d, **kw, rng=np.random.default_rng(7))
    b = fit_phenotype(d, **kw, rng=np.random.default_rng(7))
    assert a.starts == b.starts and a.loss == b.loss and a.n_evaluations == b.n_evaluations
    assert len(a.starts) == 3 and a.loss == min(f for _, f in a.starts)
    assert 0 < a.n_global_evaluations < a.n_evaluations
    assert a.global_loss is not None and a.loss <= a.global_loss
    # distinct members of the global stage's population: the starts' ends are not one point
    assert len({tuple(end.values()) for end, _ in a.starts}) == 3
    plain = fit_phenotype(d, **kw, rng=np.random.default_rng(7), global_stage=False)
    assert plain.n_global_evaluations == 0 and plain.global_loss is None


def test_cli_fit_prints_and_writes_every_start(tmp_path, capsys):
    out = tmp_path / "p129.toml"
    argv = [str(DATA), "--out", str(out), "--participant", "129", "--free", "theta,b0"]
    assert _run_cli([*argv, "--starts", "3", "--no-progress"]) == 0
    text = capsys.readouterr().out
    lines = [ln for ln in text.splitlines() if ln.startswith("  start ")]
    assert len(lines) == 3 and all("theta = " in ln and "b0 = " in ln for ln in lines)
    assert "global stage" in text
    table = pd.read_csv(tmp_path / "p129.starts.csv")
    assert list(table.columns) == ["start", "loss", "best", "within_tolerance", "theta", "b0"]
    assert len(table) == 3 and table["best"].sum() == 1
    printed = [float(ln.split("loss ")[1].split(":")[0]) for ln in lines]
    assert table["loss"].to_numpy() == pytest.approx(printed, abs=1e-4)
    # the warning line is there exactly when the written ends disagree (to 4 decimals printed)
    ends = [({"theta": r.theta, "b0": r.b0}, r.loss) for r in table.itertuples()]
    expected = disagreement(ends, {p: FIT_PARAMETERS[p][1:] for p in ("theta", "b0")})
    warned = [ln for ln in text.splitlines() if ln.startswith("warning: ")]
    assert warned == ([f"warning: {expected}"] if expected else [])
    assert "p129.starts.csv" in out.read_text()
    # --no-global: the plain multi-start, said in the file
    assert _run_cli([*argv, "--starts", "2", "--no-progress", "--no-global"]) == 0
    assert "global stage" not in capsys.readouterr().out
    assert "no global stage" in out.read_text()


@pytest.mark.slow
def test_fit_from_random_starts_reaches_the_published_starts_optimum():
    # 8 starts, none at the published parameters (without the global stage they end at
    # 541-548 while the published start reaches 386.3): every start ends within 1 % of the
    # best, or the fit says they disagree; the best is within 0.5 of the published start's
    d = load_trials(DATA)
    published = fit_phenotype(d, n_starts=1, global_stage=False)
    fit = fit_phenotype(d, n_starts=8, rng=np.random.default_rng(0), from_base=False)
    losses = np.array([f for _, f in fit.starts])
    assert len(losses) == 8 and fit.loss == losses.min()
    if np.any(losses > fit.loss * 1.01):
        assert fit.warning is not None and "above the best loss" in fit.warning
    else:
        assert fit.warning is None or "above the best loss" not in fit.warning
    assert abs(fit.loss - published.loss) <= 0.5, (fit.loss, published.loss)
