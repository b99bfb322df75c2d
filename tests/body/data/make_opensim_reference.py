"""Regenerate the OpenSim 4.6 reference data of the body tests (OpenSim venv, not pytest).

    /work/venv-opensim/bin/python make_opensim_reference.py paths opensim_arm26_paths.json
    /work/venv-opensim/bin/python make_opensim_reference.py grid opensim_arm26_paths_grid.json
    /work/venv-opensim/bin/python make_opensim_reference.py forward opensim_arm26_forward.json

``paths``: lengths and moment arms of Arm26's six muscles at 16 postures; ``grid``: the same
over the driving range (shoulder 0..2.6 rad, elbow 0.2..2.2 rad); ``forward``: open-loop forward
dynamics of the free arm under three excitation patterns (``FORWARD_CASES``). OpenSim's log is
switched off and the model is loaded from a temporary copy, so nothing is written here but OUT.
"""

import json
import shutil
import sys
import tempfile
from pathlib import Path

import opensim as osim

MODEL = Path(__file__).resolve().parent  # arm26.osim beside this script (see PROVENANCE.md)
NAMES = ["TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"]
GRID_SHOULDER = [0.2 * k for k in range(14)]  # [rad] 0 .. 2.6
GRID_ELBOW = [0.2 + 0.4 * k for k in range(6)]  # [rad] 0.2 .. 2.2
FORWARD_T = 1.0  # [s]
FORWARD_DT = 0.01  # [s] sampling of the stored trajectories
# name -> (initial shoulder, elbow [rad], excitations of the muscles in NAMES order): the free arm
# swings under gravity and stays inside Arm26's ranges (shoulder -90..180 deg, elbow 0..130 deg);
# stronger excitations (e.g. 0.6 on the flexors) throw the elbow past its range in 0.2 s
# (OpenSim has no joint-limit force in Arm26)
FORWARD_CASES = {
    "flexors": (0.3, 0.5, "0.05 0.05 0.05 0.15 0.15 0.15"),
    "extensors": (0.3, 1.6, "0.12 0.12 0.12 0.08 0.08 0.08"),
    "cocontraction": (0.2, 1.0, "0.1 0.1 0.1 0.1 0.1 0.1"),
}


def excitation(spec: str, t: float) -> list[float]:
    """Excitations of the six muscles (NAMES order) at time t [s]: constant in these cases."""
    return [float(w) for w in spec.split()]


def _load(model_path: str, tmp: str) -> osim.Model:
    osim.Logger.setLevelString("Off")
    osim.Logger.removeFileSink()
    copy = Path(tmp) / "arm26.osim"
    shutil.copy(model_path, copy)
    return osim.Model(str(copy))


def _paths(model: osim.Model, postures: list[tuple[float, float]]) -> list[dict]:
    state = model.initSystem()
    coords = model.getCoordinateSet()
    shoulder, elbow = coords.get("r_shoulder_elev"), coords.get("r_elbow_flex")
    rows = []
    for q1, q2 in postures:
        shoulder.setValue(state, q1)
        elbow.setValue(state, q2)
        model.realizePosition(state)
        row = {"q": [q1, q2]}
        for name in NAMES:
            mus = model.getMuscles().get(name)
            row[name] = [
                mus.getLength(state),
                mus.computeMomentArm(state, shoulder),
                mus.computeMomentArm(state, elbow),
            ]
        rows.append(row)
    return rows


def _forward(model: osim.Model) -> dict:
    """Each case: free arm (no other actuators), gravity along Arm26's -y, Thelen activation,
    elastic tendon, integrated by OpenSim's default integrator from static fibre equilibrium."""
    out = {}
    for case, (q1, q2, spec) in FORWARD_CASES.items():
        m = osim.Model(model)
        for i in range(m.getForceSet().getSize() - 1, -1, -1):  # keep only the six muscles
            f = m.getForceSet().get(i)
            if f.getName() not in NAMES:
                m.getForceSet().remove(i)
        ctrl = osim.PrescribedController()
        ctrl.setName("pattern")
        n = int(round(FORWARD_T / 0.001))
        for j, name in enumerate(NAMES):
            ctrl.addActuator(m.getMuscles().get(name))
            fn = osim.PiecewiseConstantFunction()
            for k in range(n + 1):
                fn.addPoint(k * 0.001, excitation(spec, k * 0.001)[j])
            ctrl.prescribeControlForActuator(name, fn)
        m.addController(ctrl)
        for c in list(m.getControllerSet()):
            if c.getName() != "pattern":
                c.set_enabled(False)
        state = m.initSystem()
        coords = m.getCoordinateSet()
        coords.get("r_shoulder_elev").setValue(state, q1)
        coords.get("r_elbow_flex").setValue(state, q2)
        for name in NAMES:
            mus = m.getMuscles().get(name)
            mus.setActivation(state, excitation(spec, 0.0)[NAMES.index(name)])
        m.equilibrateMuscles(state)
        manager = osim.Manager(m)
        manager.setIntegratorAccuracy(1e-7)
        manager.initialize(state)
        rows = []
        for k in range(int(round(FORWARD_T / FORWARD_DT)) + 1):
            t = k * FORWARD_DT
            if k > 0:
                state = manager.integrate(t)
            rows.append(
                [
                    t,
                    coords.get("r_shoulder_elev").getValue(state),
                    coords.get("r_elbow_flex").getValue(state),
                ]
            )
        out[case] = {"q0": [q1, q2], "excitation": spec, "t_q": rows}
    return out


def main(kind: str, out_path: str, model_path: str = str(MODEL / "arm26.osim")) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        model = _load(model_path, tmp)
        if kind == "paths":
            post = [(q1, q2) for q1 in [0.0, 0.4, 0.8, 1.2] for q2 in [0.2, 0.8, 1.5, 2.1]]
            data = _paths(model, post)
        elif kind == "grid":
            data = _paths(model, [(q1, q2) for q1 in GRID_SHOULDER for q2 in GRID_ELBOW])
        elif kind == "forward":
            data = {
                "model": "arm26.osim",
                "opensim": osim.__version__,
                "dt": FORWARD_DT,
                "cases": _forward(model),
            }
        else:
            raise SystemExit(f"unknown kind {kind!r}: paths | grid | forward")
    Path(out_path).write_text(json.dumps(data, indent=1))


if __name__ == "__main__":
    main(*sys.argv[1:])
