"""The README's Python example runs as written, from outside the clone (it reads no file)."""
from __future__ import annotations

import os
import re
from pathlib import Path

README = Path(__file__).resolve().parents[2] / "README.md"


def test_the_readme_python_example_runs_from_any_folder(tmp_path, capsys):
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)
    assert blocks, "the README has no Python example"
    here = os.getcwd()
    os.chdir(tmp_path)  # not the clone: a relative path to examples/ would fail here
    try:
        for block in blocks:
            exec(compile(block, str(README), "exec"), {"__name__": "readme"})
    finally:
        os.chdir(here)
    printed = capsys.readouterr().out
    eta_hat = float(re.search(r"final eta_hat: ([0-9.eE+-]+)", printed).group(1))
    rho_max = float(re.search(r"final rho_max \[m\]: ([0-9.eE+-]+)", printed).group(1))
    # The Table 1 scenario under mu_gvf: eta_hat_450 just below the ideal team's 1 (Fig. 10) and
    # a position bound of about half a metre (fig10.csv at sigma_hat 0.1, gamma_des 90 deg).
    assert 0.9 < eta_hat < 1.0
    assert 0.3 < rho_max < 0.8
