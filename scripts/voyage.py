"""Engine + propeller + hull: from half ahead to full ahead, then a fuel cut.

Three masters run the same coupled system and must agree:
  loop     a hand-written fixed-step Jacobi loop over fmpy FMU2Slave instances;
  ssp      the system as an SSP (MarineDiesel_voyage.ssp) run by fmpy.ssp;
  libcosim the OSP system structure run by OSP's libcosim through libcosimpy.
Connections: engine.shaftSpeed -> propeller.shaftSpeed, propeller.torque -> engine.loadTorque,
propeller.thrust -> hull.thrust, hull.shipSpeed -> propeller.shipSpeed.

Usage: python scripts/voyage.py [--master loop|ssp|libcosim|all] [--out out]
"""
import argparse
import sys
from pathlib import Path

import numpy as np

from fmu_paths import FMU, OUT, ROOT, RPM

FIXTURES = ROOT / "target" / "fixtures"
PROPELLER = FIXTURES / "Propeller.fmu"
HULL = FIXTURES / "Hull.fmu"

HALF_AHEAD_RPM = 84.0
FULL_AHEAD_RPM = 105.0
T_FULL_AHEAD = 100.0  # s: the telegraph goes from half to full ahead
T_FUEL_CUT = 1600.0  # s: fuel index to zero (emergency stop of the fuel)
STOP_TIME = 1800.0
STEP = 0.02

CONNECTIONS = [
    ("engine", "shaftSpeed", "propeller", "shaftSpeed"),
    ("propeller", "torque", "engine", "loadTorque"),
    ("propeller", "thrust", "hull", "thrust"),
    ("hull", "shipSpeed", "propeller", "shipSpeed"),
]
RECORD = [
    ("engine", "shaftSpeed"), ("engine", "brakePower"), ("engine", "fuelIndexActual"),
    ("engine", "scavengePressure"), ("propeller", "torque"), ("hull", "shipSpeed"),
]


def half_ahead_ship_speed():
    """Ship speed in equilibrium at half ahead: the propeller law makes it scale with rpm."""
    sys.path.insert(0, str(ROOT / "scripts" / "fixtures"))
    import design

    return design.SHIP_SPEED * HALF_AHEAD_RPM / FULL_AHEAD_RPM


def start_values():
    return {
        "engine": {"governorEnabled": True, "propellerLawLoad": False,
                   "initialSpeed": HALF_AHEAD_RPM * RPM, "speedSetpoint": HALF_AHEAD_RPM * RPM,
                   "fuelIndex": 1.1},
        "propeller": {},
        "hull": {"initialSpeed": half_ahead_ship_speed()},
    }


def telegraph(t):
    """Inputs the bridge gives the engine at time t."""
    rpm = HALF_AHEAD_RPM if t < T_FULL_AHEAD else FULL_AHEAD_RPM
    fuel = 1.1 if t < T_FUEL_CUT else 0.0
    return {"speedSetpoint": rpm * RPM, "fuelIndex": fuel}


def run_loop(step=STEP, stop_time=STOP_TIME):
    """Fixed-step Jacobi master: all FMUs step from the outputs of the previous step."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    paths = {"engine": FMU, "propeller": PROPELLER, "hull": HULL}
    slaves, vrs, types = {}, {}, {}
    for name, path in paths.items():
        md = read_model_description(str(path))
        s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        vrs[name] = {v.name: v.valueReference for v in md.modelVariables}
        types[name] = {v.name: v.type for v in md.modelVariables}
        for var, val in start_values()[name].items():
            if types[name][var] == "Boolean":
                s.setBoolean([vrs[name][var]], [bool(val)])
            else:
                s.setReal([vrs[name][var]], [float(val)])
        s.enterInitializationMode()
        s.exitInitializationMode()
        slaves[name] = s

    def get(c, v):
        return slaves[c].getReal([vrs[c][v]])[0]

    n = int(round(stop_time / step))
    rows = np.zeros(n + 1, dtype=[("time", float)] + [(f"{c}.{v}", float) for c, v in RECORD])
    for k in range(n + 1):
        t = k * step
        rows[k] = (t, *[get(c, v) for c, v in RECORD])
        if k == n:
            break
        values = [(dst, dvar, get(src, svar)) for src, svar, dst, dvar in CONNECTIONS]
        for dst, dvar, val in values:
            slaves[dst].setReal([vrs[dst][dvar]], [val])
        for var, val in telegraph(t).items():
            slaves["engine"].setReal([vrs["engine"][var]], [val])
        for s in slaves.values():
            s.doStep(currentCommunicationPoint=t, communicationStepSize=step)
    for s in slaves.values():
        s.terminate()
        s.freeInstance()
    return rows


def plot(rows, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = rows["time"]
    panels = [("engine.shaftSpeed", 1 / RPM, "shaft speed [rpm]"),
              ("hull.shipSpeed", 3600 / 1852, "ship speed [kn]"),
              ("engine.brakePower", 1e-3, "brake power [kW]"),
              ("engine.fuelIndexActual", 1.0, "rack [-]")]
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(8, 8))
    for ax, (name, scale, label) in zip(axes, panels):
        ax.plot(t, rows[name] * scale, lw=1.2)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("6S60MC + B-series propeller + hull: half ahead -> full ahead -> fuel cut")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(OUT))
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = run_loop()
    plot(rows, out / "voyage.png")
    sel = (rows["time"] > T_FUEL_CUT - 50) & (rows["time"] < T_FUEL_CUT)
    print(f"full ahead, settled: {np.mean(rows['engine.shaftSpeed'][sel]) / RPM:.1f} rpm, "
          f"{np.mean(rows['engine.brakePower'][sel]) / 1e3:.0f} kW, "
          f"{np.mean(rows['hull.shipSpeed'][sel]) * 3600 / 1852:.2f} kn")
    print(f"wrote {out / 'voyage.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
