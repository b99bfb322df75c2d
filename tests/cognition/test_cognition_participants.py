"""Per-participant fits, their read-back, and leave-one-participant-out cross-validation."""

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from drivermodel.cognition.fitting import PARTICIPANT_FREE, fit_phenotype, load_trials
from drivermodel.cognition.participants import (
    cross_validate,
    cv_by_condition,
    cv_summary,
    fit_participants,
    raw_proportions,
    read_fits,
    spread_candidates,
    subset,
    write_fits,
)
from drivermodel.cognition.phenotypes import load_phenotype
from drivermodel.errors import InputError

DATA = Path(__file__).parent / "data" / "left_turn_trials_7subj.csv"
FREE = ("theta", "b0")  # a small fit: fast, and still a real optimisation per participant


def _three() -> object:
    d = load_trials(DATA)
    return subset(d, np.isin(d.subject, ["129", "389", "525"]))


def test_raw_proportions_are_the_pooled_observed_shares() -> None:
    d = load_trials(DATA)
    raw = raw_proportions(d)
    assert len(raw) == 9
    sel = (d.tta == 4.0) & (d.distance == 150.0)
    row = raw[(raw.tta == 4.0) & (raw.distance == 150.0)]
    assert float(row.p_go_raw.iloc[0]) == pytest.approx(d.go[sel].mean(), rel=1e-12)


def test_every_participant_is_fitted_written_and_read_back(tmp_path: Path) -> None:
    data = _three()
    fits = fit_participants(data, free=FREE, n_starts=1, seed=3)
    assert list(fits.parameters["subject"]) == ["129", "389", "525"]
    assert fits.parameters["n_trials"].sum() == len(data)
    assert len(fits.conditions) == 27  # 9 conditions each
    # each participant's fit moved its parameters off the shared start (neutral theta 9.89)
    assert (np.abs(fits.parameters["theta"] - 9.89) > 1e-3).all()
    spread = fits.spread()
    assert list(spread.index) == list(FREE)
    assert (spread["min"] <= spread["median"]).all() and (spread["median"] <= spread["max"]).all()
    ends = spread_candidates(fits)
    ranked = fits.parameters.set_index("subject")["p_go_pred"]
    assert ranked[ends["conservative"]] == ranked.min()
    assert ranked[ends["aggressive"]] == ranked.max()
    write_fits(tmp_path, fits, "test")
    back = read_fits(tmp_path)
    pd.testing.assert_frame_equal(back.parameters, fits.parameters, check_exact=False, rtol=1e-9)
    pd.testing.assert_frame_equal(back.conditions, fits.conditions, check_exact=False, rtol=1e-9)
    for subj, ph in fits.phenotypes.items():
        got, want = back.phenotypes[subj].parameters(), ph.parameters()
        assert got == pytest.approx(want, rel=1e-12)
        assert got["drift.theta"] == pytest.approx(
            float(fits.parameters.set_index("subject").loc[subj, "theta"]), rel=1e-12
        )


def test_each_participant_is_its_own_fit_from_its_own_seeded_starts() -> None:
    """fit_participants fits participant i alone from Generator([seed, i]) (FitSettings):
    the same as fit_phenotype on that participant's trials (the plain multi-start by default,
    the global stage first when asked); a misspelt setting is refused."""
    data = _three()
    part = subset(data, data.subject == "389")
    for how in ({}, {"global_stage": True}):
        fits = fit_participants(data, free=("theta",), n_starts=1, seed=5, window=2.0, **how)
        alone = fit_phenotype(part, "neutral", ("theta",), 1, np.random.default_rng([5, 1]),
                              window=2.0, global_stage=bool(how))  # fmt: skip
        row = fits.parameters.set_index("subject").loc["389"]
        assert row["theta"] == alone.parameters["theta"] and row["loss"] == alone.loss
    with pytest.raises(TypeError, match="n_start"):
        fit_participants(data, n_start=1)
    with pytest.raises(TypeError, match="fre"):
        cross_validate(data, fre=("theta",))


def test_leave_one_out_predicts_from_the_others_only() -> None:
    data = _three()
    summary, cond = cross_validate(data, free=("theta",), n_starts=1, seed=0)
    assert list(summary["subject"]) == ["129", "389", "525"]
    for subj in summary["subject"]:
        others = subset(data, data.subject != subj)
        left = subset(data, data.subject == subj)
        c = cond[cond.subject == subj]
        # the raw baseline is the others' pooled shares, scored against the left-out's shares
        raw = raw_proportions(others).merge(c, on=["tta", "distance"])
        assert np.allclose(raw["p_go_raw_x"], raw["p_go_raw_y"])
        obs = c["p_go_obs"].to_numpy()
        n = c["n"].to_numpy()
        assert n.sum() == len(left)
        want = np.sqrt(np.mean((c["p_go_raw"].to_numpy() - obs) ** 2))
        row = summary[summary.subject == subj].iloc[0]
        assert row["rmse_raw"] == pytest.approx(want, rel=1e-12)
        assert row["model_better"] == (row["rmse_model"] < row["rmse_raw"])


def _cli(argv: list[str]) -> int:
    from drivermodel.cli import fit as fit_cli

    parser = argparse.ArgumentParser()
    fit_cli.add_parser(parser.add_subparsers())
    args = parser.parse_args(["fit", *argv])
    return args.func(args)


def test_cli_participant_all_writes_a_folder(tmp_path: Path, capsys) -> None:
    small = tmp_path / "three.csv"
    df = pd.read_csv(DATA)
    df[df.subj_id.isin([129, 389])].to_csv(small, index=False)
    out = tmp_path / "fits"
    code = _cli([str(small), "--participant", "all", "--free", "theta", "--starts", "1",
                 "--cv", "--out", str(out)])  # fmt: skip
    assert code == 0
    text = capsys.readouterr().out
    assert "spread of the fitted parameters" in text and "leave-one-participant-out" in text
    for name in ("participant_129.toml", "participant_389.toml", "participants.csv",
                 "conditions.csv", "spread.csv", "cv.csv", "cv_conditions.csv"):  # fmt: skip
        assert (out / name).exists(), name
    assert len(read_fits(out).phenotypes) == 2


def test_cli_cv_needs_all(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="--cv"):
        _cli([str(DATA), "--participant", "129", "--cv", "--out", str(tmp_path / "x.toml")])


def test_cli_fit_defaults_its_output_beside_the_data(tmp_path: Path, capsys) -> None:
    """Issue 17: without --out the phenotype goes to <DATA stem>.fitted.toml beside the data,
    and the path is printed; the fit's progress is shown on stderr meanwhile."""
    small = tmp_path / "trials.csv"
    df = pd.read_csv(DATA)
    df[df.subj_id == 129].to_csv(small, index=False)
    code = _cli([str(small), "--free", "theta", "--starts", "2"])
    assert code == 0
    out = tmp_path / "trials.fitted.toml"
    captured = capsys.readouterr()
    assert f"wrote {out}" in captured.out
    ph = load_phenotype(out)
    assert ph.name == "trials.fitted" and ph.model.drift.theta != 9.89
    # the progress bar: evaluations with the start, the iteration and the best loss
    assert "fit" in captured.err and "start=2/2" in captured.err and "best=" in captured.err
    # --participant all: a folder <DATA stem>.fitted beside the data
    assert _cli([str(small), "--participant", "all", "--free", "theta", "--starts", "1",
                 "--no-progress"]) == 0  # fmt: skip
    assert (tmp_path / "trials.fitted" / "participant_129.toml").exists()
    assert "best=" not in capsys.readouterr().err  # --no-progress: no bar


def test_fit_progress_reports_every_evaluation() -> None:
    d = _three()
    part = subset(d, d.subject == "389")
    seen: list[dict] = []
    res = fit_phenotype(part, free=("theta", "b0"), n_starts=2, progress=seen.append)
    assert len(seen) == res.n_evaluations
    assert [s["evaluations"] for s in seen] == list(range(1, res.n_evaluations + 1))
    # the global stage first (start -1), then the local search from each start in turn
    stages = [(s["stage"], s["start"]) for s in seen]
    n_global = res.n_global_evaluations
    assert 0 < n_global < len(seen) and set(stages[:n_global]) == {("global", -1)}
    assert {st for _, st in stages[n_global:]} == {0, 1} and all(s["n_starts"] == 2 for s in seen)
    assert all(s == "local" for s, _ in stages[n_global:])
    best = [s["best"] for s in seen]
    # the best so far never rises
    assert all(b1 <= b0 for b0, b1 in zip(best, best[1:], strict=False))
    assert best[-1] == pytest.approx(min(s["loss"] for s in seen), rel=0, abs=0)
    assert best[-1] <= res.loss
    assert max(s["iteration"] for s in seen) >= 1


def test_cli_bad_fit_csv_is_one_line_exit_2(tmp_path: Path, capsys) -> None:
    from drivermodel.cli import main

    empty = tmp_path / "empty.csv"
    empty.write_text("")
    bad = tmp_path / "bad.csv"
    bad.write_text("subj_id,RT,tta_condition,d_condition,decision\n1,0.5,5,fast,Turn\n")
    for path, field in ((empty, "cannot read"), (bad, "d_condition")):
        assert main(["fit", str(path), "--no-progress"]) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and str(path) in err and field in err, err
        assert not path.with_name(path.stem + ".fitted.toml").exists()  # nothing written


@pytest.mark.slow
def test_leave_one_participant_out_beats_the_raw_proportions() -> None:
    """Issue 14: fitted on the other 6 participants, the model (PARTICIPANT_FREE: alpha, theta,
    b0, mu) predicts the left-out participant's p(go) per condition with a lower RMSE than the
    other participants' raw pooled proportions, on average over the 7 (measured 0.154 vs
    0.161), and for 6 of the 7 (not participant 525: 0.225 vs 0.216)."""
    data = load_trials(DATA)
    cv, cond = cross_validate(data, free=PARTICIPANT_FREE, n_starts=2, seed=0)
    v = cv_summary(cv)
    assert v["met"] and v["rmse_model"] < v["rmse_raw"] - 0.005, v
    assert v["wins"] >= 6, cv
    # the RT side: out of sample the model's mean go RT is closer to the left-out participants'
    # than the others' pooled mean go RT (measured 0.138 vs 0.153 s RMSE)
    assert v["rt_rmse_model"] < v["rt_rmse_raw"], v
    by_cond = cv_by_condition(cond)
    assert len(by_cond) == 9 and by_cond["rmse_model"].notna().all()
