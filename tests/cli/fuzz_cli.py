"""Run the fuzz cases through the real command line and count the outcomes.

    .venv/bin/python tests/cli/fuzz_cli.py [--random 40] [--batch-random 10] [--timeout 60]

Each case runs as ``python -m drivermodel run|batch FILE --out OUT`` in its own process with a
timeout, and is classified as: refused (exit 2, one line on stderr, no traceback, nothing
under OUT), unclean refusal (exit 2 but more lines or files), traceback, hang (timeout),
invalid ran (a bad input that exited 0 or 1) or valid ran (an "any" case that ran).
"""

from __future__ import annotations

import argparse
import collections
import os
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from fuzz_cases import Case, batch_cases, scenario_cases, stage  # noqa: E402


def command(case: Case, path: Path, out: Path) -> list[str]:
    cmd = [sys.executable, "-m", "drivermodel.cli", case.kind, str(path), "--out", str(out)]
    if case.kind == "batch":
        cmd += ["--workers", "1", "--no-progress"]
    return cmd


def classify(case: Case, rc: int | None, stderr: str, out: Path) -> str:
    if rc is None:
        return "hang"
    lines = [ln for ln in stderr.splitlines() if ln.strip()]
    wrote = out.exists() and any(out.iterdir())
    if "Traceback" in stderr or rc not in (0, 1, 2):
        return "traceback"
    if rc == 2:
        return "refused" if len(lines) == 1 and not wrote else "unclean refusal"
    return "invalid ran" if case.expect == "bad" else "valid ran"


def run_case(case: Case, root: Path, timeout: float) -> tuple[str, str]:
    path = stage(case, root)
    out = root / "out" / f"{case.kind}-{case.name}"
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    try:
        p = subprocess.run(
            command(case, path, out), capture_output=True, text=True, timeout=timeout, env=env
        )
        rc, err = p.returncode, p.stderr
    except subprocess.TimeoutExpired as e:
        rc, err = None, (e.stderr or b"").decode(errors="replace") if e.stderr else ""
    verdict = classify(case, rc, err, out)
    last = err.strip().splitlines()[-1] if err.strip() else ""
    return verdict, last[:160]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--random", type=int, default=40)
    ap.add_argument("--batch-random", type=int, default=10)
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--only", default=None, help="run the cases whose name contains this")
    a = ap.parse_args()
    cases = scenario_cases(a.random) + batch_cases(a.batch_random)
    if a.only:
        cases = [c for c in cases if a.only in c.name]
    counts: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
    with tempfile.TemporaryDirectory() as tmp:
        for case in cases:
            verdict, last = run_case(case, Path(tmp), a.timeout)
            counts[case.kind][verdict] += 1
            print(f"{case.kind:5} {case.name:28} {case.expect:3} {verdict:15} {last}", flush=True)
    for kind, c in counts.items():
        print(
            f"{kind}: {sum(c.values())} cases: "
            + ", ".join(f"{k} {v}" for k, v in sorted(c.items()))
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
