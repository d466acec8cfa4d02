"""The README's Python example runs as written and does what it says."""
import contextlib
import io
import os
import re

from fmu_paths import ROOT


def test_readme_example_runs(fmu):
    text = (ROOT / "README.md").read_text()
    code = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    out = io.StringIO()
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        with contextlib.redirect_stdout(out):
            exec(compile(code, "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
    speed, power = eval(out.getvalue().strip().splitlines()[-1])
    assert abs(speed * 30 / 3.141592653589793 - 90) < 0.5
    assert power > 0
