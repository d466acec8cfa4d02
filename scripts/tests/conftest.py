import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from fmu_paths import FMU  # noqa: E402


@pytest.fixture(scope="session")
def fmu():
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing: scripts/build-fmu builds it (scripts/test runs that first)")
    return str(FMU)
