"""One shipped engine's FMU under test, for the per-engine test modules."""
import tomllib

import pytest
from fmpy import extract


def engine_case(sheet_path, fmu_path, builds):
    """(the FMU's path, its data sheet's [engine] table, the FMU unzipped); fails naming the
    command `builds` that makes the FMU where it is missing."""
    if not fmu_path.exists():
        pytest.fail(f"{fmu_path} is missing: {builds} builds it")
    with open(sheet_path, "rb") as f:
        sheet = tomllib.load(f)["engine"]
    return str(fmu_path), sheet, extract(str(fmu_path))
