"""Components declare their slot, name and fittable bounds themselves (issue 16, PyDDM's way)."""

import dataclasses
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from drivermodel.cognition import (
    BoundCollapsingLinear,
    DecisionModel,
    DecisionProcess,
    GapEvidence,
    Phenotype,
)
from drivermodel.cognition.fitting import FIT_PARAMETERS, fit_phenotype, load_trials
from drivermodel.cognition.participants import subset
from drivermodel.cognition.phenotypes import phenotype_from_dict
from drivermodel.cognition.registry import REGISTRIES, SLOTS, Component, component_kind
from drivermodel.errors import InputError

DATA = Path(__file__).parent / "data" / "left_turn_trials_7subj.csv"
ALL = [(slot, kind, cls) for slot in SLOTS for kind, cls in REGISTRIES[slot].items()]


def test_the_published_models_fittable_table_is_declared_by_its_components():
    # the values of the former hand-written table (fitting.FIT_PARAMETERS)
    assert FIT_PARAMETERS == {
        "alpha": ("drift.alpha", 0.1, 5.0),
        "beta": ("drift.beta", 0.0, 1.0),
        "theta": ("drift.theta", 4.0, 20.0),
        "b0": ("bound.b0", 0.3, 3.0),
        "k": ("bound.k", 0.0, 2.0),
        "tta_crit": ("bound.tta_crit", 2.0, 8.0),
        "mu": ("ndt.mu", 0.05, 1.0),
        "sigma": ("ndt.sigma", 0.005, 0.3),
    }
    assert {k: set(v) for k, v in REGISTRIES.items()} == {
        "drift": {"constant", "gap", "attention_gated"},
        "bound": {"fixed", "collapsing_tta", "collapsing_linear"},
        "start": {"fixed", "biased", "variable"},
        "ndt": {"fixed", "gaussian"},
        "noise": {"constant"},
    }


@pytest.mark.parametrize(("slot", "kind", "cls"), ALL, ids=[f"{s}.{k}" for s, k, _ in ALL])
def test_every_registered_component(slot, kind, cls):
    comp = cls()
    assert component_kind(slot, comp) == kind and cls.slot == slot
    fields = {f.name: getattr(comp, f.name) for f in dataclasses.fields(cls)}
    for name, (lo, hi) in cls.fittable.items():  # declared bounds are fields, defaults inside
        assert name in fields, name
        assert lo <= fields[name] <= hi, (name, fields[name], lo, hi)
    # a phenotype file names it by its kind, and it reads back equal
    model = dataclasses.replace(DecisionModel(), **{slot: comp})
    ph = Phenotype("x", "", model)
    assert phenotype_from_dict(tomllib.loads(ph.to_toml())).model == model
    # a bad value is rejected with the user's path
    if fields:
        name = next(iter(fields))
        with pytest.raises(InputError, match=f"{slot}.{name}"):
            ph.with_overrides(**{f"{slot}.{name}": float("nan")})


def test_a_model_with_a_linear_collapsing_bound_is_fitted_without_a_table():
    base = Phenotype("linear", "", DecisionModel(bound=BoundCollapsingLinear(b0=1.0, rate=0.2)))
    table = base.model.fittable()
    assert table["rate"] == ("bound.rate", 0.0, 2.0) and table["b0"][0] == "bound.b0"
    assert "k" not in table  # the collapsing-TTA bound's fields are not offered
    d = load_trials(DATA)
    data = subset(d, d.subject == "618")
    res = fit_phenotype(data, base, free=("theta", "rate"), n_starts=1)
    assert isinstance(res.phenotype.model.bound, BoundCollapsingLinear)
    assert set(res.parameters) == {"theta", "rate"}
    assert res.parameters["rate"] != 0.2 and 0.0 <= res.parameters["rate"] <= 2.0
    assert res.starts[0][1] >= res.loss  # it improved on the start
    # "slot.field" names the same parameter
    again = fit_phenotype(data, base, free=("drift.theta", "bound.rate"), n_starts=1)
    assert again.parameters == {
        "drift.theta": res.parameters["theta"],
        "bound.rate": res.parameters["rate"],
    }
    with pytest.raises(ValueError, match="unknown parameters"):
        fit_phenotype(data, base, free=("k",), n_starts=1)


def test_a_new_component_registers_itself_and_duplicates_are_refused():
    @dataclass(frozen=True)
    class NoiseTest(Component, slot="noise", kind="_test_noise"):
        fittable = {"c": (0.1, 3.0)}
        c: float = 1.0

        def sigma(self, t, ev):  # noqa: ANN001, ANN201
            return self.c

        def sigma_array(self, t):  # noqa: ANN001, ANN201
            return np.broadcast_to(np.float64(self.c), np.shape(t))

    try:
        assert REGISTRIES["noise"]["_test_noise"] is NoiseTest
        assert DecisionModel(noise=NoiseTest()).fittable()["c"] == ("noise.c", 0.1, 3.0)
        with pytest.raises(TypeError, match="already"):

            class Other(Component, slot="noise", kind="_test_noise"):
                pass

        with pytest.raises(TypeError, match="slot"):

            class NoSlot(Component, slot="brain", kind="x"):
                pass

    finally:
        del REGISTRIES["noise"]["_test_noise"]


def _trajectory(model: DecisionModel, seed: int) -> list[tuple[float, float, bool]]:
    """A decision process stepped 3 s at 10 ms on a closing gap: (x, drift, go) per step."""
    ddm = DecisionProcess(model, np.random.default_rng(seed))
    ddm.reset(0.0)
    out = []
    for i in range(300):
        t = 0.01 * i
        tta = max(6.0 - t, 0.1)  # [s] the road user comes closer
        ddm.step(t, 0.01, GapEvidence(tta, 12.0 * tta, False, "car"))
        out.append((ddm.x, ddm.drift, ddm.go))
    return out


@pytest.mark.parametrize(("slot", "kind", "cls"), ALL, ids=[f"{s}.{k}" for s, k, _ in ALL])
def test_every_registered_component_same_seed_same_run(slot, kind, cls):
    model = dataclasses.replace(DecisionModel(), **{slot: cls()})
    a, b = _trajectory(model, 7), _trajectory(model, 7)
    assert a == b  # exactly: every draw comes from the seeded generator
    assert a != _trajectory(model, 8)  # and the seed reaches it (the noise)
