"""Engine + third-party propeller and hull FMUs under three masters (fmpy loop, fmpy.ssp, libcosim)."""
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

import voyage
from fmu_paths import ROOT, RPM

STEP = 0.05
STOP = 200.0
# The masters hand the first connected values over differently (fmpy.ssp starts every connector
# at zero and passes system inputs on one step late; libcosim's observer reads zeros before the
# first step), so the trajectories may differ for a few steps after each event; being a stable
# system they then re-converge, at the pace of the governor's integral time (3 s): fmpy.ssp's
# zero start is 0.53 % of full scale off in brake power 5 s in, 0.40 % 6 s in. Compared outside
# 6 s after each event:
SETTLE_WINDOW = 6.0
TOLERANCE = {"engine.shaftSpeed": 0.005, "engine.brakePower": 0.005, "hull.shipSpeed": 0.001}


@pytest.fixture(scope="module")
def fixtures():
    subprocess.run([str(ROOT / "scripts" / "build-fixtures")], check=True, capture_output=True)
    return voyage.PROPELLER, voyage.HULL


@pytest.fixture(scope="module")
def runs(fmu, fixtures):
    return {m: f(step=STEP, stop_time=STOP) for m, f in
            [("loop", voyage.run_loop), ("ssp", voyage.run_ssp), ("libcosim", voyage.run_libcosim)]}


def test_counterpart_fmus_validate(fixtures):
    for path in fixtures:
        assert validate_fmu(str(path)) == [], path


def test_propeller_absorbs_mcr_at_design_speed(fixtures):
    inp = np.array([(0.0, 105 * RPM, 15 * 1852 / 3600)],
                   dtype=[("time", float), ("shaftSpeed", float), ("shipSpeed", float)])
    r = simulate_fmu(str(fixtures[0]), stop_time=0.1, output_interval=0.1, input=inp)
    power = r["torque"][-1] * 105 * RPM
    assert abs(power / 12_240e3 - 1) < 0.01, power


@pytest.mark.parametrize("master", ["ssp", "libcosim"])
def test_masters_agree_with_the_loop(runs, master):
    ref, other = runs["loop"], runs[master]
    t = other["time"]
    keep = np.ones(len(t), bool)
    for event in (0.0, voyage.T_FULL_AHEAD):
        keep &= ~((t >= event) & (t < event + SETTLE_WINDOW))
    for name, tol in TOLERANCE.items():
        expected = np.interp(t, ref["time"], ref[name])
        worst = np.max(np.abs(other[name] - expected)[keep]) / np.max(np.abs(ref[name]))
        assert worst < tol, f"{master} {name}: {worst:.2e} of full scale"


def test_full_ahead_holds_the_setpoint_and_the_ship_accelerates(runs):
    r = runs["loop"]
    t = r["time"]
    # The heavy propeller holds the engine at its rack limit until the ship has gathered way.
    late = t > voyage.T_FULL_AHEAD + 60
    assert np.all(np.abs(r["engine.shaftSpeed"][late] / RPM - voyage.FULL_AHEAD_RPM) < 0.5)
    v = r["hull.shipSpeed"]
    assert v[-1] > v[np.searchsorted(t, voyage.T_FULL_AHEAD)] + 0.5
    for name in r.dtype.names:
        assert np.all(np.isfinite(r[name])), name
