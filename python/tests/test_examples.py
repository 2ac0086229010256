"""The README's Python example and the scripts in examples/ run as documented."""
import os
import pathlib
import re
import subprocess
import sys

import pytest

import standoff

REPO = pathlib.Path(__file__).resolve().parents[2]


def python_env():
    env = dict(os.environ)
    package_root = str(pathlib.Path(standoff.__file__).resolve().parents[1])
    env["PYTHONPATH"] = package_root + os.pathsep + env.get("PYTHONPATH", "")
    env["MPLBACKEND"] = "Agg"
    return env


def test_readme_python_example_runs(tmp_path):
    readme = (REPO / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", readme, flags=re.S)
    assert blocks, "README has no python example"
    script = tmp_path / "readme_example.py"
    script.write_text(blocks[0])  # as written: it must not need the clone's files
    result = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=python_env(),
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert "final eta_hat" in result.stdout
    assert (tmp_path / "gamma.png").stat().st_size > 1000


def test_sweep_separation_example_runs(tmp_path):
    out = tmp_path / "sweep.png"
    result = subprocess.run([sys.executable, str(REPO / "examples" / "sweep_separation.py"),
                             "--out", str(out), "--points", "3"],
                            env=python_env(), capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # Three separations x two policies reported on stderr.
    assert result.stderr.count("eta_hat_450") == 6


def test_sweep_separation_rejects_bad_points(tmp_path):
    result = subprocess.run([sys.executable, str(REPO / "examples" / "sweep_separation.py"),
                             "--out", str(tmp_path / "x.png"), "--points", "1"],
                            env=python_env(), capture_output=True, text=True, timeout=60)
    assert result.returncode == 2
    assert "--points" in result.stderr


def cli_path() -> pathlib.Path:
    if "STANDOFF_CLI" in os.environ:
        return pathlib.Path(os.environ["STANDOFF_CLI"])
    return pathlib.Path(standoff.__file__).resolve().parents[2] / "standoff"


def test_reproduce_renders_figures_and_report_end_to_end(tmp_path):
    # The README's main job on a subset: C++ tables, then the Python figures and report.
    result = subprocess.run([str(cli_path()), "reproduce", "--out", str(tmp_path), "--only", "fig7,sec4,table1"],
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    for name in ("fig7", "table1"):
        assert (tmp_path / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert (tmp_path / f"{name}.svg").read_text().rstrip().endswith("</svg>")
    html = (tmp_path / "report.html").read_text()
    # Self-contained: images embedded, nothing fetched from the network.
    assert "data:image/png;base64," in html or "<svg" in html
    for attribute in ('src="http', "src='http", 'href="http', "href='http", "url(http"):
        assert attribute not in html
    markdown = (tmp_path / "report.md").read_text()
    assert "Table 1" in markdown
    assert "report:" in result.stderr  # progress names where the report is
