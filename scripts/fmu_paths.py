"""Where the project's build puts things, for the Python scripts and tests."""
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FMU = ROOT / "target" / "fmu" / "MarineDiesel.fmu"
FMU3 = ROOT / "target" / "fmu" / "fmi3" / "MarineDiesel.fmu"  # scripts/build-fmu --fmi3
OUT = ROOT / "out"
ENGINES = ROOT / "engines"


def engine_files():
    """The shipped engines' data sheets (engines/X.toml, calibrations beside them)."""
    return sorted(p for p in ENGINES.glob("*.toml") if not p.name.endswith(".calibration.toml"))


def engine_fmu(engine_file):
    """The FMU `scripts/build-fmu --engine engines/X.toml` writes: target/fmu/X.fmu."""
    return ROOT / "target" / "fmu" / f"{Path(engine_file).stem}.fmu"


def engine_fmu3(engine_file):
    """Its FMI 3.0 FMU, `scripts/build-fmu --fmi3 --engine engines/X.toml`:
    target/fmu/fmi3/X.fmu."""
    return ROOT / "target" / "fmu" / "fmi3" / f"{Path(engine_file).stem}.fmu"


RPM = 3.141592653589793 / 30.0  # rad/s per rpm


def shown(path):
    """A path as the scripts print it: relative to the repository when it lies inside it."""
    try:
        return str(Path(path).resolve().relative_to(ROOT))
    except ValueError:
        return str(path)
