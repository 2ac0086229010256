"""Figures, table reading and the command-line entry point."""
from __future__ import annotations

import importlib
import itertools
import math
import os
import subprocess
import sys
import types
from pathlib import Path

import numpy as np
import pytest

import standoff
from standoff import figures, tables
from standoff.facts import FIG9_SETTLING_WINDOW_S
from standoff.tables import ARTIFACTS, MissingArtifactError, Table, TableError

from conftest import TEST_VERSION, synthetic_data, write_all, write_artifact

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
PACKAGE_PARENT = str(Path(standoff.__file__).resolve().parents[1])


# -- the package ----------------------------------------------------------------------------------
def test_package_imports_without_the_compiled_core():
    assert isinstance(standoff.HAVE_CORE, bool)
    if not standoff.HAVE_CORE:
        assert standoff.CORE_IMPORT_ERROR


def test_package_re_exports_the_compiled_core_when_present(monkeypatch):
    fake = types.ModuleType("standoff._core")
    fake.eta_hat_d = lambda r, g, s: 1.0
    fake.__all__ = ["eta_hat_d"]
    try:
        with monkeypatch.context() as patch:
            patch.setitem(sys.modules, "standoff._core", fake)
            module = importlib.reload(standoff)
            assert module.HAVE_CORE and module.CORE_IMPORT_ERROR is None
            assert module.eta_hat_d(0, 0, 1) == 1.0 and "eta_hat_d" in module.__all__
    finally:  # sys.modules is restored: back to the real state (with or without _core)
        importlib.reload(standoff)


# -- reading tables -------------------------------------------------------------------------------
def test_csv_with_nan_inf_and_quoted_text_parses(tmp_path):
    (tmp_path / "fig11.csv").write_text(
        "sigma_hat,policy,separation_deg,eta_hat\n"
        "0.01,gvf,0,nan\n"
        "inf,\"gvf_rad\",90,-inf\n"
        "1e2,rad,90,inf\n"
        "1,\"a, b\",0,\n")
    t = tables.load(tmp_path, "fig11")
    assert t["sigma_hat"].dtype == float and t["policy"].dtype.kind == "U"
    assert math.isnan(t["eta_hat"][0]) and math.isnan(t["eta_hat"][3])
    assert t["eta_hat"][1] == -math.inf and t["eta_hat"][2] == math.inf
    assert t["sigma_hat"][1] == math.inf and t["sigma_hat"][2] == 100.0
    assert list(t["policy"]) == ["gvf", "gvf_rad", "rad", "a, b"]
    assert t.meta == {} and t.version is None


def test_sidecar_is_attached(artifact_dir):
    t = tables.load(artifact_dir, "fig7")
    assert t.version == TEST_VERSION
    assert t.parameters == {"note": "synthetic test data"}
    assert t.nrows == 41 and tuple(t) == ARTIFACTS["fig7"].columns


@pytest.mark.parametrize("text, message", [
    ("sigma_hat,J_r_min\n1,2\n", "missing column(s) J_gamma_min"),
    ("sigma_hat,J_r_min,J_gamma_min\n1,2,x\n", "line 2, column J_gamma_min: 'x' is not a number"),
    ("sigma_hat,J_r_min,J_gamma_min\n1,2\n", "line 2: 2 fields, the header has 3"),
    ("", "empty file"),
])
def test_malformed_csv_names_the_problem(tmp_path, text, message):
    (tmp_path / "fig7.csv").write_text(text)
    with pytest.raises(TableError, match="fig7.csv"):
        tables.load(tmp_path, "fig7")
    with pytest.raises(TableError) as error:
        tables.load(tmp_path, "fig7")
    assert message in str(error.value)


def test_missing_and_unknown_artifacts(tmp_path):
    with pytest.raises(MissingArtifactError):
        tables.load(tmp_path, "fig5")
    with pytest.raises(KeyError, match="unknown artifact 'fig4'"):
        tables.load(tmp_path, "fig4")
    write_artifact(tmp_path, "fig7", synthetic_data()["fig7"])
    assert tables.present_artifacts(tmp_path) == ["fig7"]
    assert "fig7" not in tables.missing_artifacts(tmp_path)
    assert set(tables.load_all(tmp_path)) == {"fig7"}


def test_table_selection_helpers(data):
    t = Table(data["fig10"], name="fig10")
    rows = t.where(sigma_hat=0.01, policy="rad", separation_deg=30)
    assert rows.nrows == 450 and set(rows["policy"]) == {"rad"}
    assert list(t.unique("policy")) == ["gvf", "gvf_rad", "rad"]
    assert list(t.unique("separation_deg")) == [0, 30, 60, 90]
    # a value printed with round-off still matches
    t["sigma_hat"] = np.where(t["sigma_hat"] == 0.01, 0.01 * (1 + 1e-12), t["sigma_hat"])
    assert t.where(sigma_hat=0.01).nrows == 3 * 4 * 450


def test_as_table_accepts_folders_tables_and_dicts(artifact_dir, data):
    from_dir = tables.as_table(artifact_dir, "fig7")
    from_columns = tables.as_table(data["fig7"], "fig7")
    from_mapping = tables.as_table(data, "fig7")
    for t in (from_dir, from_columns, from_mapping):
        np.testing.assert_allclose(t["J_r_min"], data["fig7"]["J_r_min"])
    with pytest.raises(MissingArtifactError):
        tables.as_table({"fig5": data["fig5"]}, "fig7")


# -- figures ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", list(figures.FIGURES))
def test_every_figure_is_written_as_png_and_svg(rendered_dir, name):
    png, svg = rendered_dir / f"{name}.png", rendered_dir / f"{name}.svg"
    assert png.read_bytes()[:8] == PNG_SIGNATURE and png.stat().st_size > 10_000
    text = svg.read_text()
    assert "<svg" in text[:2000] and text.rstrip().endswith("</svg>")
    assert not list(rendered_dir.glob(".*.tmp-*")), "temporary files left behind"


def test_figure_functions_accept_loaded_arrays(data, tmp_path):
    fig = figures.fig6(data["fig6"])  # a dict of column -> array
    paths = figures.save_figure(fig, tmp_path, "fig6")
    assert [p.name for p in paths] == ["fig6.png", "fig6.svg"]
    assert paths[0].read_bytes()[:8] == PNG_SIGNATURE
    fig = figures.fig9({"fig9": data["fig9"], "fig9_settling": data["fig9_settling"]})
    assert len([ax for ax in fig.axes if ax.get_label() != "<colorbar>"]) >= 2
    fig = figures.table1({"table1": data["table1"]})
    assert fig.axes


def _texts(fig):
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    found = []
    for ax in fig.axes:
        if ax.name == "3d":
            continue
        candidates = [ax.title, ax._left_title, ax._right_title, ax.xaxis.label, ax.yaxis.label]
        candidates += list(ax.texts)
        for axis in (ax.xaxis, ax.yaxis) if ax.axison else ():  # only tick labels drawn
            low, high = sorted(axis.get_view_interval())
            span = (high - low) * 1e-9
            for location, label in zip(axis.get_majorticklocs(), axis.get_majorticklabels()):
                if low - span <= location <= high + span:
                    candidates.append(label)
        legend = ax.get_legend()
        if legend is not None:
            candidates += [legend.get_title()] + legend.get_texts()
        for text in candidates:
            if text.get_visible() and text.get_text().strip():
                found.append((id(ax), text, text.get_window_extent(renderer)))
    return found


def _layout_problems(fig):
    texts = _texts(fig)
    width, height = fig.canvas.get_width_height()
    problems = []
    for _ax, text, box in texts:
        if box.x0 < -1 or box.y0 < -1 or box.x1 > width + 1 or box.y1 > height + 1:
            problems.append(f"outside: {text.get_text()!r}")
    for (_a, t1, b1), (_b, t2, b2) in itertools.combinations(texts, 2):
        if b1.expanded(0.98, 0.9).overlaps(b2.expanded(0.98, 0.9)):
            problems.append(f"{t1.get_text()!r} overlaps {t2.get_text()!r}")
    return problems


@pytest.mark.parametrize("name", [n for n in figures.FIGURES if n not in ("fig5", "table1")])
def test_no_labels_overlap(rendered_dir, name):
    """Titles, axis labels, tick labels, legend entries and annotations never overlap, and
    stay inside the figure."""
    problems = _layout_problems(figures.FIGURES[name][0](rendered_dir))
    assert not problems, problems[:5]


@pytest.mark.filterwarnings("ignore:constrained_layout not applied")
def test_the_overlap_detector_detects(data):
    fig = figures.fig7(data["fig7"])
    ax = fig.axes[0]
    ax.set_title("a long left title " * 3, loc="left")
    ax.set_title("a long right title " * 3, loc="right")
    assert any("overlaps" in p for p in _layout_problems(fig))
    ax.annotate("far away", (5.0, 0.5), xycoords="axes fraction")
    assert any(p.startswith("outside") for p in _layout_problems(fig))


def test_fig9_draws_the_panel_it_has(data, tmp_path):
    write_artifact(tmp_path, "fig9", data["fig9"])
    fig = figures.fig9(tmp_path)
    notes = [t.get_text() for ax in fig.axes for t in ax.texts]
    assert "fig9_settling.csv missing" in notes
    with pytest.raises(MissingArtifactError):
        figures.fig9(tmp_path / "nowhere")


def _titles(fig):
    return [ax.get_title(loc="left") for ax in fig.axes]


def _notes(fig):
    return [t.get_text() for ax in fig.axes for t in ax.texts]


def test_fig9_draws_the_sweeps_and_the_grid(data):
    fig = figures.fig9({"fig9": data["fig9"], "fig9_settling": data["fig9_settling"]})
    titles = _titles(fig)
    assert any(t.startswith("b)") for t in titles)
    assert any(t.startswith("c)") and "beyond the paper" in t for t in titles)
    ax_b = next(ax for ax in fig.axes if ax.get_title(loc="left").startswith("b)"))
    labels = ax_b.get_legend_handles_labels()[1]
    low, high = FIG9_SETTLING_WINDOW_S
    assert f"paper: {low:g}–{high:g} s" in labels and len(ax_b.get_lines()) == 2
    # the sweep lines hold the sweep rows only (6 points each), not the 36 grid points
    assert [len(line.get_xdata()) for line in ax_b.get_lines()] == [6, 6]
    ax_c = next(ax for ax in fig.axes if ax.get_title(loc="left").startswith("c)"))
    assert ax_c.collections and ax_c.collections[0].get_array().size == 36


def test_fig9_reads_a_settling_table_without_the_sweep_column(data, tmp_path):
    t = data["fig9_settling"]
    grid = t["sweep"] == "grid"
    write_artifact(tmp_path, "fig9_settling", {c: v[grid] for c, v in t.items() if c != "sweep"})
    fig = figures.fig9(tmp_path)
    assert "fig9.csv missing" in _notes(fig)
    ax_b = next(ax for ax in fig.axes if ax.get_title(loc="left").startswith("b)"))
    assert ax_b.get_legend().get_title().get_text() == "from the grid's axes"
    assert [len(line.get_xdata()) for line in ax_b.get_lines()] == [6, 6]
    # sweep rows only: panel c says there is no grid
    only_sweeps = {c: v[~grid] for c, v in t.items()}
    fig = figures.fig9({"fig9_settling": only_sweeps})
    assert "fig9_settling.csv has no grid rows" in _notes(fig)


def test_figures_survive_nan_and_inf(data, tmp_path):
    fig11 = data["fig11"]
    fig11["eta_hat"][::7] = np.nan
    fig11["eta_hat"][3] = np.inf
    fig11["eta_hat"][5] = 1.0  # 1 − η̂ = 0 cannot be drawn on a log axis
    fig = figures.fig11(fig11)
    # The omitted points are stated under panel b (where no curve is covered), with what a
    # curve plunging towards 0 means.
    ax_b = next(ax for ax in fig.axes if ax.get_title(loc="left").startswith("b)"))
    assert "omitted" in ax_b.get_xlabel() and "crossing 1" in ax_b.get_xlabel()
    data["fig9"]["rho_max_m"][:3] = np.inf
    data["fig9_settling"]["settled"][[0, 8, -1]] = 0  # r̂ sweep, γ̂ sweep, grid
    data["fig9_settling"]["settling_time_s"][[0, 8, -1]] = np.nan
    fig = figures.fig9({"fig9": data["fig9"], "fig9_settling": data["fig9_settling"]})
    for name, fig in (("fig11", figures.fig11(fig11)), ("fig9", fig)):
        paths = figures.save_figure(fig, tmp_path, name)
        assert all(p.stat().st_size > 0 for p in paths)


def test_pi_labels():
    assert figures._pi_text(0) == "0"
    assert figures._pi_text(math.pi / 8) == r"$\pi/8$"
    assert figures._pi_text(3 * math.pi / 8) == r"$3\pi/8$"
    assert figures._pi_text(6 * math.pi) == r"$6\pi$"
    assert figures._pi_text(1.234) == "1.23"


# -- the command line -------------------------------------------------------------------------------
def _run(*args, cwd=None):
    env = dict(os.environ, PYTHONPATH=PACKAGE_PARENT, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, "-m", "standoff.render", *map(str, args)],
                          capture_output=True, text=True, env=env, cwd=cwd, timeout=300)


def test_cli_renders_only_what_is_asked(tmp_path, data):
    write_all(tmp_path, data, names=["fig6", "fig7", "fig9_settling"])
    result = _run(tmp_path, "--only", "fig7,fig9_settling,fig5")
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "fig7.png").is_file() and (tmp_path / "fig9.png").is_file()
    assert not (tmp_path / "fig6.png").exists()
    assert "fig5: skipped" in result.stderr
    assert (tmp_path / "report.html").is_file() and (tmp_path / "checklist.csv").is_file()
    assert "missing artifacts:" in result.stderr and "fig11" in result.stderr


@pytest.mark.parametrize("args, message", [
    (["{missing}"], "does not exist"),
    (["{dir}", "--only", "fig5,fig99"], "unknown artifact 'fig99'"),
    (["{dir}", "--only", ","], "--only needs at least one name"),
    ([], "error:"),
])
def test_cli_usage_errors_exit_2_with_one_line(tmp_path, args, message):
    args = [a.format(missing=tmp_path / "nope", dir=tmp_path) for a in args]
    result = _run(*args)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0], result.stderr


def test_cli_keeps_going_past_a_bad_table(tmp_path, data):
    write_all(tmp_path, data, names=["fig7"])
    (tmp_path / "fig6.csv").write_text("sigma_hat,x,J_r,J_gamma\n1,2,3,oops\n")
    result = _run(tmp_path)
    assert result.returncode == 1
    assert "cannot read fig6.csv" in result.stderr and "'oops' is not a number" in result.stderr
    assert (tmp_path / "fig7.png").is_file()
    report = (tmp_path / "report.md").read_text()
    assert "`fig6.csv` unreadable" in report
