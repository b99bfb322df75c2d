"""Phenotype registry, TOML files, overrides and input errors."""

import dataclasses
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from drivermodel.cognition import (
    BoundCollapsingTTA,
    DecisionModel,
    DriftAttentionGated,
    DriftGap,
    NdtGaussian,
    Phenotype,
    get_phenotype,
    list_phenotypes,
    load_phenotype,
    predict_gap_acceptance,
)
from drivermodel.errors import InputError


def test_registry_has_the_four_phenotypes_with_rationales():
    assert set(list_phenotypes()) >= {"neutral", "conservative", "aggressive", "distracted"}
    for name in list_phenotypes():
        ph = get_phenotype(name)
        assert ph.name == name and ph.rationale and "\n" not in ph.rationale


def test_neutral_is_the_published_group_fit():
    m = get_phenotype("neutral").model
    assert m.drift == DriftGap(alpha=1.14, beta=0.042, theta=9.89)
    assert m.bound == BoundCollapsingTTA(b0=0.90, k=0.29, tta_crit=4.15)
    assert m.ndt == NdtGaussian(mu=0.365, sigma=0.057)
    assert m.noise.c == 1.0 and m.start.x0 == 0.0
    assert m == DecisionModel()  # the defaults are the published fit too


def test_phenotypes_order_as_designed():
    tta, d = np.array([5.0]), np.array([120.0])
    p = {
        n: predict_gap_acceptance(n, tta, d)
        for n in ("neutral", "conservative", "aggressive", "distracted")
    }
    assert p["aggressive"].p_go[0] > p["neutral"].p_go[0] > p["conservative"].p_go[0]
    assert p["aggressive"].rt_mean[0] < p["neutral"].rt_mean[0] < p["conservative"].rt_mean[0]
    assert p["distracted"].rt_mean[0] > p["neutral"].rt_mean[0]  # stalls
    assert isinstance(get_phenotype("distracted").model.drift, DriftAttentionGated)


def test_overrides_field_by_field():
    ph = get_phenotype("aggressive", theta=8.5, **{"bound.b0": 0.6, "ndt.sigma": 0.05})
    assert ph.model.drift.theta == 8.5 and ph.model.bound.b0 == 0.6 and ph.model.ndt.sigma == 0.05
    assert ph.model.start == get_phenotype("aggressive").model.start
    with pytest.raises(InputError, match="unknown field"):
        get_phenotype("neutral", thetaa=1.0)
    with pytest.raises(InputError, match="b0"):
        get_phenotype("neutral", b0=-1.0)
    with pytest.raises(InputError, match="expected a number"):
        get_phenotype("neutral", alpha="fast")


def test_toml_round_trip(tmp_path):
    for name in list_phenotypes():
        ph = get_phenotype(name, alpha=1.234567891234)
        path = tmp_path / f"{name}.toml"
        path.write_text(ph.to_toml("a header"))
        back = load_phenotype(path)
        assert back == ph
        assert get_phenotype(path) == ph
        assert get_phenotype(str(path), beta=0.05).model.drift.beta == 0.05
    assert get_phenotype(ph) is ph
    custom = get_phenotype(DecisionModel(drift=DriftGap(alpha=2.0)))
    assert isinstance(custom, Phenotype) and custom.model.drift.alpha == 2.0


@pytest.mark.parametrize(
    "text,field",
    [
        ('name = "x"\n[drift]\ntype = "nope"\n', "drift.type"),
        ('name = "x"\n[drift]\ntype = "gap"\nalpah = 1.0\n', "drift.alpah"),
        ('name = "x"\n[bound]\ntype = "fixed"\nb = -1.0\n', "bound.b"),
        ('name = "x"\n[ndt]\ntype = "gaussian"\nmu = "slow"\n', "ndt.mu"),
        ('name = "x"\n[drift]\ntype = "attention_gated"\nlapse_noise = 1.5\n', "drift.lapse_noise"),
        ('name = "x"\n[bound]\ntype = "collapsing_linear"\nb0 = 1.0\nb_min = 2.0\n', "bound.b_min"),
        ('name = "x"\n[start]\ntype = "variable"\nbias = 0.95\nwidth = 0.2\n', "start.width"),
        ('[drift]\ntype = "gap"\n', "name"),
        ('name = "x"\ncolour = "red"\n', "colour"),
        ('name = "x"\n[drift\n', "<file>"),
    ],
)
def test_bad_files_raise_one_line_input_errors(tmp_path, text, field):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(InputError) as info:
        load_phenotype(path)
    msg = info.value.one_line()
    assert "\n" not in msg and str(path) in msg
    assert info.value.field == field or (field == "<file>" and info.value.field == "")


def test_a_bad_component_value_says_what_is_accepted(tmp_path):
    # the components' ranges are pydantic constraints; the message is the one every input gets
    path = tmp_path / "bad.toml"
    path.write_text('name = "x"\n[bound]\ntype = "collapsing_linear"\nb0 = 1.0\nb_min = 2.0\n')
    msg = pytest.raises(InputError, load_phenotype, path).value.one_line()
    assert msg == f"{path}: bound.b_min = 2.0: a number in (0, b0 = 1.0]"
    with pytest.raises(InputError) as info:
        get_phenotype("neutral", **{"ndt.sigma": 0.0})
    assert (
        info.value.one_line() == "<phenotype neutral>: ndt.sigma = 0.0: a number in [0.0001, 10.0]"
    )
    # a field bounded on both sides names its whole range, whichever bound was broken
    for value in (2.0, -0.5):
        with pytest.raises(InputError) as info:
            get_phenotype("distracted", **{"drift.lapse_noise": value})
        assert info.value.one_line().endswith(f"drift.lapse_noise = {value}: a number in [0, 1]")


def test_unknown_name_and_missing_file():
    with pytest.raises(InputError, match="expected a name"):
        get_phenotype("reckless")
    with pytest.raises(InputError, match="cannot read"):
        get_phenotype("/nonexistent/dir/x.toml")


def test_missing_slots_take_published_defaults(tmp_path):
    path = tmp_path / "min.toml"
    path.write_text('name = "min"\n[bound]\ntype = "fixed"\nb = 0.8\n')
    ph = load_phenotype(path)
    assert ph.model == dataclasses.replace(DecisionModel(), bound=ph.model.bound)


@pytest.mark.parametrize(("name", "subject"), [("conservative", "616"), ("aggressive", "525")])
def test_shipped_phenotypes_are_the_ends_of_the_participant_fits(name, subject):
    """Issue 14: the shipped ``<name>`` holds participant <subject>'s 3-parameter fit (alpha, theta,
    b0), as written by ``drivermodel fit --participant all`` in
    analysis/phenotype_candidates/participants_3free, to the 5 digits the file keeps; the
    other parameters are the published group values."""
    folder = Path(__file__).parents[2] / "analysis" / "phenotype_candidates" / "participants_3free"
    fit = pd.read_csv(folder / "participants.csv", dtype={"subject": str}).set_index("subject")
    ends = fit["p_go_pred"].idxmin(), fit["p_go_pred"].idxmax()
    assert subject == (ends[0] if name == "conservative" else ends[1])
    got = get_phenotype(name).parameters()
    for par, key in (("alpha", "drift.alpha"), ("theta", "drift.theta"), ("b0", "bound.b0")):
        assert got[key] == pytest.approx(fit.loc[subject, par], rel=5e-5), par
    group = get_phenotype("neutral").parameters()
    assert {
        k: v for k, v in got.items() if k not in ("drift.alpha", "drift.theta", "bound.b0")
    } == {k: v for k, v in group.items() if k not in ("drift.alpha", "drift.theta", "bound.b0")}
    assert load_phenotype(folder / f"participant_{subject}.toml").parameters() == pytest.approx(
        got, rel=5e-5
    )


@pytest.mark.parametrize(
    "text",
    [
        'name = "x"\npassword = "hunter2-secret"\n',
        'name = "x"\n[drift]\ntype = "gap"\ntoken = "hunter2-secret"\n',
    ],
)
def test_an_unknown_key_is_named_without_its_value(tmp_path, text):
    path = tmp_path / "leak.toml"
    path.write_text(text)
    msg = pytest.raises(InputError, load_phenotype, path).value.one_line()
    assert ("password" in msg or "drift.token" in msg) and "not a field" in msg
    assert "hunter2" not in msg


@pytest.mark.parametrize(
    "slot, body, field",
    [
        ("drift", 'type = "gap"\nalpha = 1e300', "drift.alpha"),
        ("drift", 'type = "gap"\ntheta = -1e300', "drift.theta"),
        ("bound", 'type = "collapsing_tta"\nb0 = 1e-300', "bound.b0"),
        ("bound", 'type = "collapsing_tta"\nb0 = 1e300', "bound.b0"),
        ("ndt", 'type = "gaussian"\nmu = 1e300', "ndt.mu"),
        ("ndt", 'type = "gaussian"\nsigma = 1e-300', "ndt.sigma"),
        ("noise", 'type = "constant"\nc = 1e-300', "noise.c"),
        ("noise", 'type = "constant"\nc = 1e300', "noise.c"),
        ("start", 'type = "fixed"\nx0 = 0.9', "start"),  # the widest bound is 0.9
        ("start", 'type = "fixed"\nx0 = -2.0', "start"),
        ("start", 'type = "biased"\nbias = 1.5', "start"),
    ],
)
def test_phenotype_values_out_of_range_are_refused_at_load(tmp_path, slot, body, field):
    path = tmp_path / "p.toml"
    path.write_text(f'name = "x"\n[{slot}]\n{body}\n')
    err = pytest.raises(InputError, load_phenotype, path).value
    assert err.field.startswith(field) and str(path) in err.one_line(), err.one_line()
    assert "a number in" in err.one_line() or "between the bounds" in err.one_line()
