"""Benchmark: this source tree's body against another's, run after run (a load-robust ratio).

    python benchmarks/body_side_by_side.py --against OTHER/src [--pairs 5]

Each run (a fresh process per tree, alternating, ``--pairs`` times) steps a two-hand body
through a 1.5 s wheel turn three times and takes the median wall time of every ``Body.step``
(1 ms) and ``Body.control`` (every 10 ms) call: a median of thousands of short calls is little
affected by a shared machine's load, unlike a run's total. Printed per pair and as the median
ratio other / this: the body step, the control step, and the body per simulated second
(step + control / 10, in ms).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

PROBE = """
import json, time
import numpy as np
from drivermodel.body import Body, BodyParams
from drivermodel.body.trajectory import quintic
b = Body(BodyParams(two_hands=True))
f = quintic(0.0, 1.0, 0.0, 1.5)
steps, ctrls, clock = [], [], time.perf_counter
for _ in range(3):
    b.reset(0.0)
    for i in range(1500):
        if i % 10 == 0:
            b.set_wheel_target(*f(b.time))
            t0 = clock(); b.control(0.0); ctrls.append(clock() - t0)
        t0 = clock(); b.step(1e-3, -0.5); steps.append(clock() - t0)
s, c = float(np.median(steps)) * 1e6, float(np.median(ctrls)) * 1e6
print(json.dumps({"step_us": s, "control_us": c, "body_ms_per_sim_s": s + c / 10}))
"""


def probe(src: Path) -> dict[str, float]:
    env = dict(os.environ, PYTHONPATH=str(src))
    out = subprocess.run(
        [sys.executable, "-c", PROBE], capture_output=True, text=True, env=env, check=True
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--against", type=Path, required=True, help="the other tree's src folder")
    ap.add_argument("--pairs", type=int, default=5)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    this, other = [], []
    for i in range(args.pairs):
        other.append(probe(args.against))
        this.append(probe(REPO / "src"))
        print(f"pair {i + 1}: other {other[-1]}\n        this  {this[-1]}")
    out = {"this": this, "other": other, "ratio_other_over_this": {}}
    for key in ("step_us", "control_us", "body_ms_per_sim_s"):
        ratio = statistics.median(o[key] / t[key] for o, t in zip(other, this, strict=True))
        out["ratio_other_over_this"][key] = ratio
        print(f"{key:>18}: other / this = {ratio:.2f}")
    if args.json:
        args.json.write_text(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
