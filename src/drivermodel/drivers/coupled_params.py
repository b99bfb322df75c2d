"""Parameters and presets of the coupled driver (light: imports no model at import time).

See :mod:`drivermodel.drivers.coupled` for the driver itself.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from drivermodel.body.params import BodyParams, check_body_params
from drivermodel.drivers.approach import STOP_STYLES, StopStyle
from drivermodel.errors import InputError, register_models, unknown_field
from drivermodel.rates import whole_ratio

#: [1/s per unit of summed activation] body -> cognition coupling strengths (Fig 9-10 "weak",
#: "strong"); the paper gives no values. The left-minus-right activation difference in a turn
#: is 0.05-0.3, so strong adds 0.5-2.5 /s to the drift, comparable with the post-go gap drift
#: at a gap that just passes (1-4 /s), weak a fifth of that (see drivers.coupled, choice 3)
COUPLING = {"none": 0.0, "weak": 2.0, "strong": 10.0}

#: neuromechanical phenotypes: BodyParams overrides (illustrative, not fitted). The task
#: controller's gains stay the same: a phenotype changes how briskly the muscles follow the
#: controller (the excitation gain K_a of eq 29) or how late the arm's feedback arrives.
BODY_PHENOTYPES: dict[str, dict[str, Any]] = {
    "neutral": {},
    "aggressive": {"k_a": 2.0},  # excitations overshoot the target activations more
    "conservative": {"k_a": 0.5},  # gentler excitations
    "distracted": {"delay": 0.08},  # [s] a longer sensorimotor delay (attention elsewhere)
}


class CoupledParams(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    preset: str = "neutral-weak"  # "<phenotype>-<coupling>", e.g. "aggressive-strong"
    #: decision phenotype: a name (neutral, conservative, aggressive, distracted) or a TOML
    #: file written by `drivermodel fit`; default: the preset's
    phenotype: str | None = None
    #: field overrides of the decision model, e.g. {theta = 9.2, "bound.b0" = 0.8}
    cognition: dict[str, float] = Field(default_factory=dict)
    coupling: Literal["none", "weak", "strong"] | None = None  # default: the preset's
    #: [1/s per unit activation]; overrides ``coupling`` (strong is 10: 100x that at most)
    k_couple: float | None = Field(None, ge=-1000, le=1000)
    subtract_rest: bool = True  # subtract the left-right activation difference at rest
    #: neuromechanical phenotype (default: the preset's) and BodyParams overrides
    body_phenotype: str | None = None
    body: dict[str, Any] = Field(default_factory=dict)
    #: how x_on / x_full are measured: "bound" (in units of the driver's own decision bound,
    #: the one at the go, latched; before the go the current bound) or "absolute" (decision
    #: variable units, the paper's literal form)
    go_reference: Literal["bound", "absolute"] = "bound"
    #: the gap evidence fed to the decision process after the go: "accepted" (the gap the
    #: driver committed to, latched at the go) or "live" (the current first conflict)
    evidence_after_go: Literal["accepted", "live"] = "accepted"
    x_on: float = Field(1.0, ge=-1e4, le=1e4)  # [-] go signal starts (units: go_reference)
    x_full: float = Field(55.0, ge=-1e4, le=1e4)  # [-] go signal full (units: go_reference)
    #: [s] period of the arm's task-space controller + QP (a whole multiple of the scenario's
    #: control step, at which the decision runs); default: the control step
    arm_control_period: float | None = Field(None, gt=0, le=1)
    target: Literal["path", "posture"] = "path"
    #: posture form: wheel angle of the low / medium / high postures, as fractions of the
    #: largest wheel angle the turn path needs; chosen by |x| / x_full below 1/3, 2/3, above
    posture_levels: tuple[float, float, float] = (0.0, 0.5, 1.0)
    lookahead: float = Field(5.0, gt=0, le=50)  # [m] pure-pursuit look-ahead
    v_min: float = Field(2.5, gt=0, le=30)  # [m/s] turn speed at g -> 0 after the go
    #: [m/s] turn speed at g = 1 (a_y ~ 4 m/s^2 at R = 12 m)
    v_max: float = Field(7.0, gt=0, le=30)
    exit_speed: float = Field(10.0, gt=0, le=30)  # [m/s] after the junction
    #: how the driver drives up to, stops at and judges the others at its stop line
    #: (``drivers.approach.StopStyle``); each field defaults to the decision phenotype's
    #: ``STOP_STYLES`` entry (the neutral one for a phenotype file)
    min_stop_time: float | None = Field(None, ge=0, le=600)  # [s] stop before the decision
    approach_speed: float | None = Field(None, gt=0, le=60)  # [m/s] desired speed driving up
    stop_speed: float | None = Field(None, ge=0, le=10)  # [m/s] 0: full stop, > 0 rolling
    yield_credit: float | None = Field(None, ge=0, le=600)  # [s] on a yielding road user's gap
    start_caution: float | None = Field(None, ge=0, le=10)  # [-] SDs off a forecast start
    #: when the decision starts: "arrival" (after the full stop) or "first_conflict" (once a
    #: conflicting road user is seen: the gap-acceptance experiment, where the driver waits
    #: for the oncoming car to appear)
    decision_start: Literal["arrival", "first_conflict"] = "arrival"
    #: [s] the gap of a road user farther than the perception horizon counts as this (the
    #: decision model saturates the generalised gap anyway)
    tta_horizon: float = Field(30.0, gt=0, le=600)
    distance_horizon: float = Field(300.0, gt=0, le=10000)  # [m]
    #: issue 12, any junction: "pursuit" (pure pursuit at ``lookahead``, the 12 m corners'
    #: form) or "preview" (the path's own curvature previewed + lateral / heading feedback,
    #: ``drivers/steering_preview.py``: for corners near or below the look-ahead)
    steering: Literal["pursuit", "preview"] = "pursuit"
    preview_time: float = Field(0.8, ge=0, le=10)  # [s] curvature preview (arm and car lag)
    k_lateral: float = Field(0.6, ge=0, le=100)  # [1/m^2] preview law: lateral-offset feedback
    k_heading: float = Field(1.6, ge=0, le=100)  # [1/m] preview law: heading-error feedback
    #: [rad/s] preview form: the turn speed is capped so that the path needs wheel rates
    #: below this (what the arms follow with regrips, ``tests/body/test_body_regrip.py``)
    wheel_rate_max: float = Field(1.2, gt=0, le=50)
    goal_time: float = Field(2.0, gt=0, le=30)  # [s] preview of the regrip goal and speed cap

    @model_validator(mode="after")
    def _check(self) -> CoupledParams:
        phen, _, coup = self.preset.partition("-")
        if phen not in BODY_PHENOTYPES or coup not in COUPLING:
            raise ValueError(
                f"preset {self.preset!r}: expected <phenotype>-<coupling> with phenotype in "
                f"{sorted(BODY_PHENOTYPES)} and coupling in {list(COUPLING)}"
            )
        if self.phenotype is not None and not self.phenotype.strip():
            raise ValueError("phenotype: a phenotype name or a .toml file (not empty)")
        if self.body_phenotype is not None and self.body_phenotype not in BODY_PHENOTYPES:
            raise ValueError(f"body_phenotype: one of {sorted(BODY_PHENOTYPES)}")
        if not all(0.0 <= v <= 1.0 for v in self.posture_levels):
            raise ValueError("posture_levels: three fractions in [0, 1] of the largest wheel angle")
        if self.x_full <= self.x_on:
            raise ValueError("x_full must be > x_on")
        if self.v_max < self.v_min:
            raise ValueError("v_max must be >= v_min")
        return self

    # resolved choices
    @property
    def stop_style(self) -> StopStyle:
        """The stop style: the phenotype's, with the fields set here."""
        base = STOP_STYLES.get(self.phenotype_name, STOP_STYLES["neutral"])
        names = ("min_stop_time", "approach_speed", "stop_speed", "yield_credit", "start_caution")
        kw = {n: getattr(self, n) for n in names if getattr(self, n) is not None}
        return dataclasses.replace(base, **kw)

    @property
    def phenotype_name(self) -> str:
        return self.phenotype or self.preset.partition("-")[0]

    @property
    def coupling_name(self) -> str:
        if self.k_couple is not None:
            return "custom"
        return self.coupling or self.preset.partition("-")[2]

    @property
    def k(self) -> float:
        return self.k_couple if self.k_couple is not None else COUPLING[self.coupling_name]

    def check_components(self, file: str | Path | None) -> None:
        """Resolve the decision phenotype with its overrides, and the body overrides' names, so
        that a bad one is an input error of the scenario file rather than a failed run.

        The body's overrides are checked here too, by name and value (``check_body_params``).
        """
        from drivermodel.cognition import get_phenotype

        try:
            get_phenotype(self.phenotype_name, **self.cognition)
        except InputError as err:
            if not err.file.startswith("<"):  # an error inside a phenotype file: keep it
                raise
            field = "phenotype" if err.field == "phenotype" else f"cognition.{err.field}"
            raise InputError(file, f"driver.params.{field}", err.value, err.accepted) from None
        names = {f.name for f in dataclasses.fields(BodyParams)}
        for key, value in self.body.items():
            if key not in names:
                accepted = unknown_field(key, names, "the body's parameters (body/params.py)")
                raise InputError(file, f"driver.params.body.{key}", value, accepted)
        # the body's values, with its phenotype's (the arm control period is the scenario's)
        check_body_params(self.body_params(BodyParams().control_period), file)

    def check_rates(self, control_step: float, file: str | Path | None) -> None:
        """The arm's control period a whole multiple of the scenario's control step [s]."""
        period = self.arm_control_period or control_step
        if whole_ratio(period, control_step) is None:
            accepted = f"a whole multiple of rates.control_step = {control_step} s"
            raise InputError(file, "driver.params.arm_control_period", period, accepted)

    def body_params(self, control_step: float) -> BodyParams:
        name = self.body_phenotype or self.preset.partition("-")[0]
        # both hands on the wheel: one hand cannot turn it far enough for a left turn (~3.5 rad)
        kw = {
            "two_hands": True,
            **BODY_PHENOTYPES[name],
            **self.body,
            "control_period": control_step,
        }
        return dataclasses.replace(BodyParams(), **kw)


register_models(CoupledParams)  # a bad value's message names its whole range


def preset_names() -> list[str]:
    return [f"{p}-{c}" for p in BODY_PHENOTYPES for c in COUPLING if c != "none"]
