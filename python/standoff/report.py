"""The reproduction report: the checklist of :mod:`standoff.checks` and every figure with its
caption (:data:`standoff.facts.CAPTIONS`), written beside the tables.

The report is built once, from the tables, as a :class:`standoff.document.Document` (plain
data: headings, paragraphs, tables, figures, verdicts); :mod:`standoff.document` writes it as
HTML and as Markdown.  The checks run once per report.

Outputs: ``report.html`` (self-contained: images as base64 data URIs, CSS inline, no scripts,
no network), ``report.md`` (references the PNGs beside it) and ``checklist.csv`` (statement,
paper, standoff, verdict, tolerance, detail, id).  The verdicts and their tolerances are
documented in :mod:`standoff.checks`; the figures are read from the PNG files
:mod:`standoff.figures` wrote, so this module needs no matplotlib.

The names of :mod:`standoff.checks` and :mod:`standoff.facts` that earlier versions defined
here (``CHECKS``, ``run_checks``, ``table1_comparison``, ``CAPTIONS``, the tolerances, ...)
are re-exported unchanged.
"""
from __future__ import annotations

import csv
import io
import json
import math
import os
from pathlib import Path
from typing import Any, Mapping, Sequence

# Re-exported: the public names standoff.report has always had.
from .checks import (  # noqa: F401
    APPROXIMATELY, CHECKS, CLOSED_FORM_TOL, CLOSED_FORM_TOL_APPROX, CROSSING_REL_APPROX,
    CROSSING_TOL, ETA_EXCESS_NOTE, ETA_EXCESS_TOL, ETA_TOL, ETA_TOL_APPROX, FLAT_TOL,
    FLAT_TOL_APPROX, INEQ_FRACTION, INEQ_MARGIN, NO_DATA, NOT_COMPUTED, NOT_REPRODUCED,
    REPRODUCED, SETTLING_SLACK_S, SETTLING_WINDOW_APPROX_S, SETTLING_WINDOW_S, SIX_PI,
    TABLE1_DEG, TABLE1_DEG_APPROX, TABLE1_M, TABLE1_REL_APPROX, THRESHOLD_FACTOR_APPROX,
    THRESHOLD_REL, TIE, VERDICTS, Check, MissingDataError, NoData, Outcome, Result, _TABLE1_TOL,
    _g, grade, grade_inequality, run_checks, summary, summary_text, table1_comparison, worst)
from .checks import (FALLS_SHORT, HOLDS, INFO_SCENARIOS, info_dominance_rows,  # noqa: F401
                     run_info_checks)
from .facts import (CAPTIONS, PAPER_TABLE1, PAPER_TITLE, POLICY_TEXT,  # noqa: F401
                    TABLE1_DECIMALS, TABLE1_QUANTITIES)
from .tables import ARTIFACTS, FIGURE_ARTIFACTS, Table, load_all, standoff_versions
from .checks import estimators as attainment
from .document import (Alt, Bold, BulletList, Cell, Code, Details, Document, Figure, Heading,
                       Italic, Line, Verbatim, Paragraph, Table as DocumentTable, Verdict, Why,
                       to_html, to_markdown)

__all__ = [
    "APPROXIMATELY", "CHECKS", "Check", "NOT_COMPUTED", "NO_DATA", "NOT_REPRODUCED", "Outcome",
    "REPRODUCED", "VERDICTS", "CAPTIONS", "run_checks", "summary", "table1_comparison",
    "build_report", "write_checklist", "write_report",
]


CHECKLIST_COLUMNS = ("statement", "paper", "standoff", "verdict", "tolerance", "detail", "why",
                     "id")


def write_checklist(path: str | os.PathLike, outcomes: Sequence[Outcome]) -> Path:
    path = Path(path)
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(CHECKLIST_COLUMNS)
    for o in outcomes:
        writer.writerow([getattr(o, c) for c in CHECKLIST_COLUMNS])
    _write_atomically(path, buffer.getvalue())
    return path


def _write_atomically(path: Path, text: str) -> None:
    temporary = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    temporary.write_text(text, encoding="utf-8")
    os.replace(temporary, path)



# -- report -------------------------------------------------------------------------------------
_CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;
 max-width:1100px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}
h1{font-size:1.6em;margin-bottom:.2em}h2{margin-top:1.8em;border-bottom:1px solid #ddd}
table{border-collapse:collapse;margin:.6em 0;font-size:.9em}
th,td{border:1px solid #ccc;padding:.25em .5em;vertical-align:top}
th{background:#f0f0f0;text-align:left}td.num{text-align:right;font-variant-numeric:tabular-nums}
.v{font-weight:600;white-space:nowrap;padding:.05em .4em;border-radius:3px}
.v-reproduced{background:#cde8d6}.v-approximately{background:#f7e5b0}
.v-not-reproduced{background:#f3c6b5}.v-not-computed{background:#e4e4e4}
.v-calibrated{background:#cfe3f3}.v-attained,.v-holds{background:#cde8d6}
.v-nearly-attained{background:#f7e5b0}
.v-not-attained,.v-below-the-bound,.v-falls-short{background:#f3c6b5}.why{color:#222;font-size:.92em;margin-top:.3em}
figure{margin:1.5em 0}figure img{max-width:100%;border:1px solid #eee}
figcaption{font-size:.92em;color:#333}.muted{color:#666;font-size:.9em}
details{font-size:.85em;color:#444}code{font-size:.9em}
"""

_TITLE = f"standoff — reproduction of “{PAPER_TITLE}”"

_FIGURE_OF = {"table1": "table1", "sec4": "(report only)", "fig9_settling": "fig9",
              "estimators": "(report only)"}


def _figure_status(directory: Path, name: str, tables: Mapping[str, Table]) -> tuple[str, Path]:
    png = directory / f"{name}.png"
    sources = [a for a in FIGURE_ARTIFACTS[name] if a in tables]
    if png.is_file():
        newest = max(((directory / f"{a}.csv").stat().st_mtime for a in sources), default=0)
        if newest > png.stat().st_mtime + 1e-6:
            return "stale", png
        return "ok", png
    return ("not rendered" if sources else "missing"), png


def _version_text(tables: Mapping[str, Table]) -> str:
    versions = standoff_versions(tables)
    if not versions:
        return "unknown (no tables)"
    if len(versions) == 1:
        return next(iter(versions))
    return "mixed: " + "; ".join(f"{v} ({', '.join(names)})" for v, names in versions.items())


def _parameters_text(table: Table) -> str:
    params = table.parameters
    return json.dumps(params, sort_keys=True, ensure_ascii=False, default=str) if params else ""


def _text(value: Any) -> Cell:
    return Cell([str(value)])


def _number(value: Any) -> Cell:
    return Cell([str(value)], numeric=True)


def _detail(outcome: Outcome) -> Cell:
    """An outcome's detail, with its reason when it has one."""
    return Cell([outcome.detail] + ([Why(outcome.why)] if outcome.why else []), muted=True)


# -- the sections, each a list of blocks ---------------------------------------------------------
def _front(directory: Path, tables, errors, counts, version, missing) -> list:
    folder = directory.resolve().name or str(directory)
    blocks = [Paragraph(["standoff version: ", Bold(version),
                         Alt(html=[" · tables: ", Code(folder)]),
                         f" · {len(tables)} of {len(ARTIFACTS)} artifacts present"], muted=True)]
    badges: list = []
    for verdict, n in counts.items():
        if n:
            badges += ([" "] if badges else []) + [Verdict(verdict, label=f"{n} {verdict}")]
    blocks.append(Line([Heading(2, "Summary"), Paragraph([Alt(
        html=[f"{sum(counts.values())} quantitative statements of the paper checked against "
              "the tables: "] + badges,
        markdown=summary_text(counts) + ".")])]))
    if missing or errors:
        items = [[Code(f"{n}.csv"), f" missing — {ARTIFACTS[n].title}"] for n in missing]
        items += [[Code(f"{n}.csv"), f" unreadable — {m}"] for n, m in errors.items()]
        blocks.append(Line([Paragraph([Alt(html=Bold("Missing artifacts"),
                                           markdown="Missing artifacts"),
                                       " (their checks say “not computed”):"]),
                            BulletList(items)]))
    return blocks


def _checklist(outcomes: Sequence[Outcome]) -> list:
    intro = Paragraph(["Verdicts are computed from the tables by ", Code("standoff.report"),
                       Verbatim("; each row's tolerance is listed below the table.")], muted=True)
    rows = [[_text(i), _text(o.statement), _text(o.paper), _text(o.standoff),
             Cell([Verdict(o.verdict)]), _detail(o)] for i, o in enumerate(outcomes, start=1)]
    return [Line([Heading(2, "Checklist"), Alt(html=intro)]),
            DocumentTable(("#", "statement", "paper", "standoff", "verdict", "detail"), rows)]


def _table1(tables) -> list:
    blocks: list = [Heading(2, "Table 1 — deviations from the optimal configuration")]
    rows = table1_comparison(tables)
    if not rows:
        return blocks + [Paragraph([Alt(html="Table 1: not computed", markdown="Not computed"),
                                    " (table1.csv and fig3.csv missing)."], muted=True)]
    header = ["policy"]
    for q in TABLE1_QUANTITIES:
        header += [f"{q[4]} [{q[2]}] standoff", "paper"]
    body = []
    for row in rows:
        cells = [_text(POLICY_TEXT.get(row["policy"], row["policy"]))]
        for q in TABLE1_QUANTITIES:
            cells += [Cell([f"{row['standoff'][q[0]]:.2f}"], numeric=True,
                           tint=row["grades"][q[0]]),
                      _number(f"{row['paper'][q[0]]:.{TABLE1_DECIMALS}f}")]
        body.append(cells + [Cell([Verdict(row["verdict"], strong=False)])])
    blocks += [DocumentTable(header + ["verdict"], body),
               Paragraph([Verbatim("standoff's numbers from "),
                          f"{rows[0]['source']}. Tolerance: {_TABLE1_TOL}."], muted=True)]
    notes = [[f"{POLICY_TEXT.get(r['policy'], r['policy'])}: {r['detail']}"] for r in rows
             if r["detail"]]
    if notes:
        blocks.append(Alt(html=BulletList(notes, muted=True)))
    return blocks


def _sec4(tables) -> list:
    blocks: list = [Heading(2, "Sec. IV numbers")]
    if "sec4" not in tables:
        return blocks + [Paragraph(["sec4.csv missing."], muted=True)]
    t = tables["sec4"]
    rows = [[_text(t["quantity"][i]), _number(_g(t["sigma_hat"][i])),
             _number(f"{t['value'][i]:.4f}"), _number(_g(t["paper_value"][i]))]
            for i in range(t.nrows)]
    return blocks + [DocumentTable(("quantity", "σ̂", "standoff", "paper"), rows, compact=True)]


_BOUND_TITLE = "Is the bound attained? (beyond the paper)"
_BOUND_INTRO = ("The Cramér–Rao bound promises what the best unbiased estimator achieves. Here "
                "real estimators run in Monte Carlo on the Table 1 set-up (Fig. 3's initial "
                "states, 450 epochs, P₀ of Eq. 36, σ_θ = 1°, σ_R = r_min σ_θ/σ̂), each on the same "
                "draws: the EKF initialised from the prior draw (the naïve start) and from the "
                "first measurement fixes, and the batch MLE (estimators.csv, computed by the C++ "
                "library; docs/estimation.md). r = RMSE/√CRLB of the position at k = 450; 1 "
                "means the bound is attained.")
_BOUND_HEADER = ("policy", "σ̂", "estimator", "runs", "RMSE/√CRLB position ± s.e.", "velocity",
                 "ANEES [95 % band]", "epochs outside band", "diverged", "r at k = 10 / 50",
                 "verdict")


def _bound_row(row: Mapping[str, Any], outcome: Outcome) -> list[Cell]:
    """One row of the "Is the bound attained?" table (ANEES tinted when outside its band)."""
    ratio = attainment._ratio_text
    anees = (f"{row['anees']:.3g} [{row['anees_lower_95']:.3f}, {row['anees_upper_95']:.3f}]"
             + ("" if row["consistent"] else " (outside)"))
    return [_text(attainment.policy_text(row["policy"])), _number(f"{row['sigma_hat']:g}"),
            _text(row["label"]), _number(f"{int(row['runs'])}"),
            _number(f"{ratio(row['position_ratio'])} ± {row['position_ratio_se']:.3f}"),
            _number(ratio(row["velocity_ratio"])),
            Cell([anees], numeric=True,
                 tint=None if row["consistent"] else attainment.NOT_ATTAINED),
            _number(f"{int(row['epochs_anees_outside_band'])} of {int(row['epochs_scored'])}"),
            _number(f"{int(row['runs_diverged_final'])}"),
            _number(f"{ratio(row['position_ratio_k10'])} / {ratio(row['position_ratio_k50'])}"),
            Cell([Verdict(outcome.verdict)])]


def _bound(tables, outcomes: Sequence[Outcome]) -> list:
    if "estimators" not in tables:
        return [Line([Heading(2, _BOUND_TITLE), Paragraph([
            "estimators.csv missing (standoff reproduce --only estimators computes it)."],
            muted=True)])]
    rows = attainment.attainment_rows(tables["estimators"])
    return [Heading(2, _BOUND_TITLE), Paragraph([_BOUND_INTRO]),
            DocumentTable(_BOUND_HEADER, [_bound_row(r, o) for r, o in zip(rows, outcomes)]),
            Line([Paragraph([Alt(html=Bold("Where and why the estimators fall short"),
                                 markdown="Where and why the estimators fall short"),
                             " (computed from the table):"]),
                  BulletList([[t] for t in attainment.findings(tables)])]),
            Paragraph([f"Verdicts: {attainment.TOLERANCE}.",
                       Alt(html=" ANEES cells tinted red are outside their band at k = 450.")],
                      muted=True)]


def _figures(directory: Path, tables) -> list:
    blocks: list = [Heading(2, "Figures")]
    for name in FIGURE_ARTIFACTS:
        title, caption, look = CAPTIONS[name]
        status, png = _figure_status(directory, name, tables)
        reason = Alt(html="artifact missing" if status == "missing" else
                     "figure not rendered — run python3 -m standoff.render on this folder",
                     markdown="artifact missing" if status == "missing" else "not rendered")
        text = [Bold(f"{title}."), f" {caption} ", Italic("What to look for:"), f" {look}"]
        if status == "stale":
            text += [" ", Italic("(image older than its table — re-render)")]
        params = [(a, _parameters_text(tables[a])) for a in FIGURE_ARTIFACTS[name]
                  if a in tables]
        params = [(a, p) for a, p in params if p]
        details = [Details("parameters", [Paragraph([Code(f"{a}.json"), ": ", Code(p)])
                                          for a, p in params])] if params else []
        blocks.append(Figure(title, png if status in ("ok", "stale") else None,
                             [f"[{title}: ", reason, "]"], text, details))
    return blocks


# -- beyond the paper: the info policy ------------------------------------------------------------
_INFO_INTRO = (
    "μ_info (policy.name = \"info\") plans each aircraft's speed and commanded orbit radius over "
    "a receding horizon to maximise the predicted Fisher information, with r ≥ r_des − 1 m as a "
    "hard constraint. Its bar: η̂_450 at least that of the best paper policy a designer could "
    "pick (μ_gvf or μ_gvf_rad at the best γ_des ∈ {0°, 5°, …, 180°}, chosen per σ̂ after the "
    "fact). Margins are info − best; a negative margin is a shortfall, shown with its size.")

_INFO_TITLES = {"table1": "Table 1 scenario (target 10 m/s)",
                "fast_target": "fast target (15 m/s, aircraft 15–25 m/s)",
                "crosswind": "10 m/s crosswind (target 10 m/s)"}


def _sigma_cell(value: float) -> str:
    return "0" if value == 0 else "inf" if math.isinf(value) else f"{value:.4g}"


def _sensor_row(sensors: Table, i: int) -> list[Cell]:
    """One row of the pure-sensors-and-teams table."""
    closed = sensors["closed_form_separation_deg"][i]
    settled = sensors["info_settled_separation_deg"][i]
    numbers = [str(int(sensors["aircraft"][i])), _sigma_cell(sensors["sigma_hat"][i]),
               f"{sensors['eta_hat_info'][i]:.4f}", f"{sensors['eta_hat_gvf'][i]:.4f}",
               f"{sensors['gvf_separation_deg'][i]:g}°",
               "—" if math.isnan(settled) else f"{settled:.1f}°",
               "—" if math.isnan(closed) else f"{closed:g}°",
               f"{sensors['info_settled_range_m'][i]:.1f}",
               f"{sensors['info_min_range_m'][i]:.2f}"]
    return [_text(sensors["scenario"][i])] + [_number(n) for n in numbers]


def _info(tables) -> list:
    title = Heading(2, "Beyond the paper: the information-seeking policy μ_info")
    present = any(n in tables for n in ("info_dominance", "info_sensors", "info_ranges"))
    outcomes = run_info_checks(tables) if present else []
    if not outcomes:
        return [title, Paragraph(["info_dominance.csv, info_sensors.csv and info_ranges.csv "
                                  "missing (standoff reproduce --only info)."], muted=True)]
    blocks: list = [title, Paragraph([_INFO_INTRO]), DocumentTable(
        ("claim", "standoff", "verdict", "detail"),
        [[_text(o.statement), _text(o.standoff), Cell([Verdict(o.verdict)]), _detail(o)]
         for o in outcomes])]
    rows = info_dominance_rows(tables)
    for scenario in INFO_SCENARIOS:
        part = [r for r in rows if r["scenario"] == scenario]
        if not part:
            continue
        blocks.append(Heading(3, f"Dominance, {_INFO_TITLES.get(scenario, scenario)}"))
        blocks.append(DocumentTable(
            ("σ̂", "η̂_450 info", "best paper policy", "η̂_450 best", "margin", "info min r [m]",
             "verdict"),
            [[_number(_sigma_cell(r["sigma_hat"])), _number(f"{r['eta_info']:.4f}"),
              _text(f"{POLICY_TEXT.get(r['best_policy'], r['best_policy'])} at "
                    f"{r['best_separation_deg']:g}°"),
              _number(f"{r['eta_best']:.4f}"), _number(f"{r['margin']:+.4f}"),
              _number(f"{r['min_range_m']:.2f}"), Cell([Verdict(r["verdict"], strong=False)])]
             for r in part]))
    sensors = tables.get("info_sensors")
    if sensors is not None and sensors.nrows:
        blocks.append(Line([Heading(3, "Pure sensors and larger teams"), DocumentTable(
            ("case", "N", "σ̂", "η̂_450 info", "η̂_450 μ_gvf", "μ_gvf γ_des",
             # unescaped: report.md has always split this header cell at the bars
             Verbatim("info settled |γ|"),
             "closed form", "info settled r [m]", "info min r [m]"),
            [_sensor_row(sensors, i) for i in range(sensors.nrows)])]))
    return blocks


# -- artifacts and tolerances ---------------------------------------------------------------------
def _artifacts(tables, errors) -> list:
    rows = []
    for name, spec in ARTIFACTS.items():
        if name in errors:
            status = f"unreadable: {errors[name]}"
        elif name in tables:
            status = f"present ({tables[name].nrows} rows)"
        else:
            status = "missing"
        figure = _FIGURE_OF.get(name, name) + (", table1" if name == "fig3" else "")
        rows.append([Cell([Code(name)]), _text(spec.title), _text(status), _text(figure)])
    return [Line([Heading(2, "Artifacts"),
                  DocumentTable(("artifact", "content", "status", "figure"), rows)])]


def _tolerances(outcomes: Sequence[Outcome]) -> list:
    return [Line([Heading(2, "Tolerances"), DocumentTable(
        ("check", "rule"), [[Cell([Code(o.id)]), _text(o.tolerance)] for o in outcomes])])]


def build_report(directory: str | os.PathLike, tables: Mapping[str, Table],
                 errors: Mapping[str, str] | None = None) -> dict[str, Any]:
    """The report as a :class:`~standoff.document.Document`, with what it was built from:
    ``document``, ``outcomes`` (the paper's checklist), ``attainment`` (the bound's rows),
    ``summary`` (verdict counts) and ``missing`` (absent artifacts)."""
    directory = Path(directory)
    errors = dict(errors or {})
    outcomes = run_checks(tables)
    bound_rows = attainment.run_attainment_checks(tables)
    counts = summary(outcomes)
    missing = [n for n in ARTIFACTS if n not in tables and n not in errors]
    blocks = (_front(directory, tables, errors, counts, _version_text(tables), missing)
              + _checklist(outcomes) + _table1(tables) + _sec4(tables)
              + _bound(tables, bound_rows) + _figures(directory, tables) + _info(tables)
              + _artifacts(tables, errors) + _tolerances(outcomes))
    return {"document": Document(_TITLE, blocks, style=_CSS), "outcomes": outcomes,
            "attainment": bound_rows, "summary": counts, "missing": missing}


def write_report(directory: str | os.PathLike, tables: Mapping[str, Table] | None = None,
                 errors: Mapping[str, str] | None = None) -> dict[str, Any]:
    """Write ``report.html``, ``report.md`` and ``checklist.csv`` into ``directory``.

    ``tables`` defaults to every artifact present there; ``errors`` (artifact -> message) lists
    tables that could not be read. Returns the paths, the outcomes and the summary counts."""
    directory = Path(directory)
    errors = dict(errors or {})
    if tables is None:
        tables = load_all(directory, errors=errors)
    built = build_report(directory, tables, errors)
    checklist = write_checklist(directory / "checklist.csv",
                                built["outcomes"] + built["attainment"])
    html_path = directory / "report.html"
    md_path = directory / "report.md"
    _write_atomically(html_path, to_html(built["document"]))
    _write_atomically(md_path, to_markdown(built["document"]))
    return {"html": html_path, "markdown": md_path, "checklist": checklist,
            "outcomes": built["outcomes"], "attainment": built["attainment"],
            "summary": built["summary"], "missing": built["missing"], "errors": errors}
