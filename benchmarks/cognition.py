"""Benchmark of the decision model: stepping, batched MC, deterministic prediction, fitting.

    python benchmarks/cognition.py --json OUT.json [--quick]

Measures, side by side in one run and on one core (BLAS threads pinned to 1):
- steps_per_s_single: DecisionProcess.step of the neutral phenotype at dt = 1 ms;
- trials_per_s_batched: simulate_gap_trials, 9 conditions, dt = 1 ms;
- predict_s_per_condition: predict_gap_acceptance (Fokker-Planck, default grid) per condition,
  and pyddm_s_per_condition: pyddm solving the same model (the published drift and collapsing
  bounds with a Gaussian non-decision time, as in Zgonnikov et al.'s pyddm code) at its default
  grid (dx = dt = 0.005), and at a finer grid whose accuracy matches ours; the accuracy of each
  (max error of the go-response CDF against a fine reference solution) is reported with it;
- fit_s: `fit_phenotype` of all 8 parameters (4 starts) to the shared group data.
Targets: fit_s < 60; predict at least 10x faster than pyddm.
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

from drivermodel.cognition import (  # noqa: E402
    DecisionProcess,
    GapEvidence,
    get_phenotype,
    predict_gap_acceptance,
    simulate_gap_trials,
)
from drivermodel.cognition.fitting import fit_phenotype, load_trials  # noqa: E402

TTA = np.repeat([4.0, 5.0, 6.0], 3)
DIST = np.tile([90.0, 120.0, 150.0], 3)
DATA = ROOT.parent / "shared" / "data" / "gap_acceptance" / "left_turn_trials_7subj.csv"
if not DATA.exists():
    DATA = ROOT / "tests" / "cognition" / "data" / "left_turn_trials_7subj.csv"


def best_of(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def bench_steps(n: int) -> float:
    proc = DecisionProcess(get_phenotype("neutral").model, np.random.default_rng(0))
    evs = [GapEvidence(6.0 - i * 1e-3, 150.0 - 25.0 * i * 1e-3, gap_id="car") for i in range(2500)]

    def run():
        proc.reset()
        for i in range(n):
            proc.step(i * 1e-3, 1e-3, evs[i % 2500])

    return n / best_of(run, 3)


def bench_batch(n: int) -> float:
    model = get_phenotype("neutral").model
    rng = np.random.default_rng(0)
    tta, dist = np.resize(TTA, n), np.resize(DIST, n)
    return n / best_of(lambda: simulate_gap_trials(model, tta, dist, n, rng, dt=1e-3), 2)


def _pyddm_model(dx: float):
    import pyddm
    from scipy import stats

    sys.path.insert(0, str(ROOT / "tests"))  # the pyddm reference model is test-only code
    from _pyddm_reference import zgonnikov_components

    DriftZ, BoundZ = zgonnikov_components()

    class OverlayGaussianNdt(pyddm.Overlay):
        name = "Gaussian non-decision time (convolution)"
        required_parameters = ["mu", "sigma"]

        def apply(self, solution):
            up, lo = solution.choice_upper, solution.choice_lower
            dt = solution.model.dt
            n = len(up)
            w = stats.norm(loc=self.mu, scale=self.sigma).pdf(np.arange(-n, n) * dt)
            w /= w.sum()
            new_up = np.convolve(w, up, mode="full")[n : 2 * n]
            new_lo = np.convolve(w, lo, mode="full")[n : 2 * n]
            return pyddm.Solution(
                new_up, new_lo, solution.model, solution.conditions, solution.undec
            )

    return pyddm.Model(
        drift=DriftZ(alpha=1.14, beta=0.042, theta=9.89),
        bound=BoundZ(b0=0.9, k=0.29, tc=4.15),
        noise=pyddm.NoiseConstant(noise=1.0),
        IC=pyddm.ICPointSourceCenter(),
        overlay=OverlayGaussianNdt(mu=0.365, sigma=0.057),
        dx=dx,
        dt=dx,
        T_dur=2.5,
    )


def _cdf_error(t_edges, cdf, ref_edges, ref_cdf) -> float:
    return float(np.max(np.abs(cdf - np.interp(t_edges, ref_edges, ref_cdf))))


def bench_predict(repeats: int) -> dict:
    # reference: our solver on a 10x finer grid (converged to ~1e-4)
    ref = predict_gap_acceptance("neutral", TTA, DIST, dt=0.001, n_cells=400)
    ref_edges = np.arange(ref.rt_mass.shape[-1] + 1) * ref.dt
    ref_cdf = np.concatenate([np.zeros((9, 1)), np.cumsum(ref.rt_mass, axis=-1)], axis=-1)
    ours = predict_gap_acceptance("neutral", TTA, DIST)
    edges = np.arange(ours.rt_mass.shape[-1] + 1) * ours.dt
    cdf = np.concatenate([np.zeros((9, 1)), np.cumsum(ours.rt_mass, axis=-1)], axis=-1)
    err_ours = max(_cdf_error(edges, cdf[i], ref_edges, ref_cdf[i]) for i in range(9))
    t_ours = best_of(lambda: predict_gap_acceptance("neutral", TTA, DIST), repeats) / 9
    out = {"predict_s_per_condition": t_ours, "predict_cdf_max_error": err_ours, "pyddm_grids": []}
    try:
        import pyddm  # noqa: F401
    except ImportError:
        out["pyddm_s_per_condition"] = None
        return out
    for dx in (0.005, 0.002, 0.001):
        m = _pyddm_model(dx)

        def solve_all(m=m):
            return [m.solve(conditions={"tta": a, "d": b}) for a, b in zip(TTA, DIST, strict=True)]

        sols = solve_all()
        err = 0.0
        for i, s in enumerate(sols):
            pdf = s.pdf("correct")
            # pyddm's pdf[j] is the density at t = j dx: cumulative by the trapezoid rule
            c = np.concatenate([[0.0], np.cumsum((pdf[1:] + pdf[:-1]) / 2) * dx])
            err = max(err, _cdf_error(np.arange(len(pdf)) * dx, c, ref_edges, ref_cdf[i]))
        if dx == 0.005:  # the headline pair: time ours and pyddm's default interleaved
            t_ours_i, t = [], []
            for _ in range(repeats):
                t_ours_i.append(best_of(lambda: predict_gap_acceptance("neutral", TTA, DIST), 1))
                t.append(best_of(solve_all, 1))
            t = min(t) / 9
            out["predict_s_per_condition"] = min(t_ours, min(t_ours_i) / 9)
        else:
            t = best_of(solve_all, 1 if dx < 0.002 else repeats) / 9
        out["pyddm_grids"].append({"dx": dx, "dt": dx, "s_per_condition": t, "cdf_max_error": err})
    default = out["pyddm_grids"][0]
    out["pyddm_s_per_condition"] = default["s_per_condition"]
    out["pyddm_cdf_max_error"] = default["cdf_max_error"]
    # and the other way round: our coarsest grid that is still as accurate as pyddm's default
    out["ours_at_pyddm_default_accuracy"] = None
    for dt, cells in ((0.025, 30), (0.02, 30), (0.02, 40), (0.01, 50)):
        p = predict_gap_acceptance("neutral", TTA, DIST, dt=dt, n_cells=cells)
        e = np.arange(p.rt_mass.shape[-1] + 1) * dt
        c = np.concatenate([np.zeros((9, 1)), np.cumsum(p.rt_mass, axis=-1)], axis=-1)
        err = max(_cdf_error(e, c[i], ref_edges, ref_cdf[i]) for i in range(9))
        if err <= default["cdf_max_error"]:
            t = best_of(lambda dt=dt, cells=cells: predict_gap_acceptance(
                "neutral", TTA, DIST, dt=dt, n_cells=cells), repeats) / 9  # fmt: skip
            out["ours_at_pyddm_default_accuracy"] = {
                "dt": dt,
                "n_cells": cells,
                "s_per_condition": t,
                "cdf_max_error": err,
            }
            break
    # pyddm's coarsest grid at least as accurate as our default (or its finest tested grid)
    matched = [g for g in out["pyddm_grids"] if g["cdf_max_error"] <= err_ours]
    out["pyddm_reaches_our_accuracy"] = bool(matched)
    out["pyddm_matched_accuracy"] = matched[0] if matched else out["pyddm_grids"][-1]
    return out


def bench_fit(n_starts: int) -> dict:
    data = load_trials(DATA)
    t0, c0 = time.perf_counter(), time.process_time()
    res = fit_phenotype(data, n_starts=n_starts, rng=np.random.default_rng(0))
    return {
        "fit_s": time.perf_counter() - t0,
        "fit_cpu_s": time.process_time() - c0,  # the machine may be shared: CPU time too
        "fit_starts": n_starts,
        "fit_evaluations": res.n_evaluations,
        "fit_loss_nll": res.loss,
        "fit_parameters": res.parameters,
        "fit_trials": len(data),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--json", type=Path, required=True, help="write the results here")
    parser.add_argument("--quick", action="store_true", help="smaller sizes (smoke run)")
    args = parser.parse_args(argv)
    warnings.filterwarnings("ignore")
    q = args.quick
    res: dict = {}
    res["steps_per_s_single"] = bench_steps(20_000 if q else 200_000)
    print(f"single-trial stepping:  {res['steps_per_s_single']:.3g} steps/s "
          f"({1e6 / res['steps_per_s_single']:.2f} us/step)")  # fmt: skip
    res["trials_per_s_batched"] = bench_batch(10_000 if q else 100_000)
    print(
        f"batched Monte Carlo:    {res['trials_per_s_batched']:.3g} trials/s "
        "(dt = 1 ms, 2.5 s window)"
    )
    res.update(bench_predict(2 if q else 5))
    print(f"predict (ours):         {res['predict_s_per_condition'] * 1e3:.3f} ms/condition, "
          f"go-RT CDF error {res['predict_cdf_max_error']:.1e}")  # fmt: skip
    for g in res.get("pyddm_grids", []):
        ratio = g["s_per_condition"] / res["predict_s_per_condition"]
        print(f"pyddm dx=dt={g['dx']:<6}     {g['s_per_condition'] * 1e3:.3f} ms/condition, "
              f"go-RT CDF error {g['cdf_max_error']:.1e}  "
              f"-> ours is {ratio:.1f}x faster")  # fmt: skip
    o = res.get("ours_at_pyddm_default_accuracy")
    if o:
        ratio = res["pyddm_s_per_condition"] / o["s_per_condition"]
        print(f"ours dt={o['dt']}, {o['n_cells']} cells: "
              f"{o['s_per_condition'] * 1e3:.3f} ms/condition, "
              f"go-RT CDF error {o['cdf_max_error']:.1e}  "
              f"-> {ratio:.1f}x faster than pyddm's default "
              "at no worse accuracy")  # fmt: skip
    if res.get("pyddm_s_per_condition"):
        res["predict_speedup_vs_pyddm_default"] = (
            res["pyddm_s_per_condition"] / res["predict_s_per_condition"]
        )
        m = res["pyddm_matched_accuracy"]
        # (a lower bound when pyddm's finest tested grid is still less accurate than ours)
        res["predict_speedup_vs_pyddm_matched_accuracy"] = (
            m["s_per_condition"] / res["predict_s_per_condition"]
        )
        if o:
            res["speedup_at_pyddm_default_accuracy"] = (
                res["pyddm_s_per_condition"] / o["s_per_condition"]
            )
    res.update(bench_fit(1 if q else 4))
    print(f"group fit:              {res['fit_s']:.1f} s wall, {res['fit_cpu_s']:.1f} s CPU "
          f"({res['fit_starts']} starts, "
          f"{res['fit_evaluations']} evaluations, {res['fit_trials']} trials; "
          "target < 60 s)")  # fmt: skip
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(res, indent=2))
    print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
