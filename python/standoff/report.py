"""The reproduction report: the checklist of :mod:`standoff.checks` and every figure with its
caption (:data:`standoff.facts.CAPTIONS`), written beside the tables.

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

import base64
import csv
import html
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
from . import attainment

__all__ = [
    "APPROXIMATELY", "CHECKS", "Check", "NOT_COMPUTED", "NO_DATA", "NOT_REPRODUCED", "Outcome",
    "REPRODUCED", "VERDICTS", "CAPTIONS", "run_checks", "summary", "table1_comparison",
    "write_checklist", "write_report",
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


def _verdict_class(verdict: str) -> str:
    if verdict.startswith("not computed"):
        return "v-not-computed"
    return "v-" + verdict.replace(" ", "-")


def _e(text: Any) -> str:
    return html.escape(str(text), quote=True)


def _md(text: Any) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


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


def write_report(directory: str | os.PathLike, tables: Mapping[str, Table] | None = None,
                 errors: Mapping[str, str] | None = None) -> dict[str, Any]:
    """Write ``report.html``, ``report.md`` and ``checklist.csv`` into ``directory``.

    ``tables`` defaults to every artifact present there; ``errors`` (artifact -> message) lists
    tables that could not be read. Returns the paths, the outcomes and the summary counts."""
    directory = Path(directory)
    errors = dict(errors or {})
    if tables is None:
        tables = load_all(directory, errors=errors)
    outcomes = run_checks(tables)
    bound_rows = attainment.run_attainment_checks(tables)
    bound_text = attainment.findings(tables)
    counts = summary(outcomes)
    version = _version_text(tables)
    missing = [n for n in ARTIFACTS if n not in tables and n not in errors]
    checklist = write_checklist(directory / "checklist.csv", outcomes + bound_rows)
    html_path = directory / "report.html"
    md_path = directory / "report.md"
    bound = (bound_rows, bound_text)
    _write_atomically(html_path, _html(directory, tables, errors, outcomes, counts, version,
                                       missing, bound))
    _write_atomically(md_path, _markdown(directory, tables, errors, outcomes, counts, version,
                                         missing, bound))
    return {"html": html_path, "markdown": md_path, "checklist": checklist,
            "outcomes": outcomes, "attainment": bound_rows, "summary": counts,
            "missing": missing, "errors": errors}


_TITLE = f"standoff — reproduction of “{PAPER_TITLE}”"


_FIGURE_OF = {"table1": "table1", "sec4": "(report only)", "fig9_settling": "fig9",
              "estimators": "(report only)"}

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


def _bound_cells(row, outcome) -> list[str]:
    """The cells of one row of the "Is the bound attained?" table, as plain text."""
    ratio = attainment._ratio_text
    return [attainment.policy_text(row["policy"]), f"{row['sigma_hat']:g}", row["label"],
            f"{int(row['runs'])}",
            f"{ratio(row['position_ratio'])} ± {row['position_ratio_se']:.3f}",
            ratio(row["velocity_ratio"]),
            f"{row['anees']:.3g} [{row['anees_lower_95']:.3f}, {row['anees_upper_95']:.3f}]"
            + ("" if row["consistent"] else " (outside)"),
            f"{int(row['epochs_anees_outside_band'])} of {int(row['epochs_scored'])}",
            f"{int(row['runs_diverged_final'])}",
            f"{ratio(row['position_ratio_k10'])} / {ratio(row['position_ratio_k50'])}",
            outcome.verdict]


def _bound_html(tables, bound) -> str:
    outcomes, text = bound
    parts = [f"<h2>{_e(_BOUND_TITLE)}</h2>"]
    if "estimators" not in tables:
        return parts[0] + ("<p class='muted'>estimators.csv missing (standoff reproduce "
                           "--only estimators computes it).</p>")
    parts.append(f"<p>{_e(_BOUND_INTRO)}</p>")
    parts.append("<table><tr>" + "".join(f"<th>{_e(h)}</th>" for h in _BOUND_HEADER)
                 + "</tr>")
    rows = attainment.attainment_rows(tables["estimators"])
    for row, o in zip(rows, outcomes):
        cells = _bound_cells(row, o)
        tint = "" if row["consistent"] else " v-not-attained"
        parts.append("<tr>" + "".join(
            f"<td>{_e(c)}</td>" if i in (0, 2) else f"<td class='num{tint if i == 6 else ''}'>"
            f"{_e(c)}</td>" for i, c in enumerate(cells[:-1]))
            + f"<td><span class='v {_verdict_class(o.verdict)}'>{_e(o.verdict)}</span></td>"
            "</tr>")
    parts.append("</table>")
    parts.append("<p><b>Where and why the estimators fall short</b> (computed from the table):"
                 "</p><ul>" + "".join(f"<li>{_e(t)}</li>" for t in text) + "</ul>")
    parts.append(f"<p class='muted'>Verdicts: {_e(attainment.TOLERANCE)}. ANEES cells tinted "
                 "red are outside their band at k = 450.</p>")
    return "\n".join(parts)


def _bound_markdown(tables, bound) -> list[str]:
    outcomes, text = bound
    lines = ["", f"## {_BOUND_TITLE}", ""]
    if "estimators" not in tables:
        return lines + ["estimators.csv missing (standoff reproduce --only estimators computes "
                        "it)."]
    lines += [_BOUND_INTRO, "", "| " + " | ".join(_BOUND_HEADER) + " |",
              "|" + "---|" * len(_BOUND_HEADER)]
    rows = attainment.attainment_rows(tables["estimators"])
    for row, o in zip(rows, outcomes):
        cells = _bound_cells(row, o)
        cells[-1] = f"**{cells[-1]}**"
        lines.append("| " + " | ".join(_md(c) for c in cells) + " |")
    lines += ["", "Where and why the estimators fall short (computed from the table):", ""]
    lines += [f"- {_md(t)}" for t in text]
    lines += ["", f"Verdicts: {_md(attainment.TOLERANCE)}."]
    return lines


def _artifact_rows(directory, tables, errors):
    for name, spec in ARTIFACTS.items():
        if name in errors:
            status = f"unreadable: {errors[name]}"
        elif name in tables:
            status = f"present ({tables[name].nrows} rows)"
        else:
            status = "missing"
        figure = _FIGURE_OF.get(name, name) + (", table1" if name == "fig3" else "")
        yield name, spec.title, status, figure


def _table1_html(tables) -> str:
    rows = table1_comparison(tables)
    if not rows:
        return "<p class='muted'>Table 1: not computed (table1.csv and fig3.csv missing).</p>"
    head = "".join(f"<th>{_e(q[4])} [{q[2]}] standoff</th><th>paper</th>"
                   for q in TABLE1_QUANTITIES)
    out = [f"<table><tr><th>policy</th>{head}<th>verdict</th></tr>"]
    for row in rows:
        cells = "".join(
            f"<td class='num {_verdict_class(row['grades'][q[0]])}'>"
            f"{row['standoff'][q[0]]:.2f}</td>"
            f"<td class='num'>{row['paper'][q[0]]:.{TABLE1_DECIMALS}f}</td>"
            for q in TABLE1_QUANTITIES)
        out.append(f"<tr><td>{_e(POLICY_TEXT.get(row['policy'], row['policy']))}</td>{cells}"
                   f"<td><span class='v {_verdict_class(row['verdict'])}'>{_e(row['verdict'])}"
                   f"</span></td></tr>")
    out.append("</table>")
    out.append(f"<p class='muted'>standoff's numbers from {_e(rows[0]['source'])}. "
               f"Tolerance: {_e(_TABLE1_TOL)}.</p>")
    notes = [f"{POLICY_TEXT.get(r['policy'], r['policy'])}: {r['detail']}" for r in rows
             if r["detail"]]
    if notes:
        out.append("<ul class='muted'>" + "".join(f"<li>{_e(n)}</li>" for n in notes) + "</ul>")
    return "\n".join(out)


def _sec4_rows(tables):
    if "sec4" not in tables:
        return []
    t = tables["sec4"]
    return [(str(t["quantity"][i]), t["sigma_hat"][i], t["value"][i], t["paper_value"][i])
            for i in range(t.nrows)]


def _html(directory, tables, errors, outcomes, counts, version, missing,
          bound=((), ())) -> str:
    parts = ["<!DOCTYPE html>", "<html lang='en'><head><meta charset='utf-8'>",
             "<meta name='viewport' content='width=device-width, initial-scale=1'>",
             f"<title>{_e(_TITLE)}</title><style>{_CSS}</style></head><body>",
             f"<h1>{_e(_TITLE)}</h1>",
             f"<p class='muted'>standoff version: <b>{_e(version)}</b> · tables: "
             f"<code>{_e(directory.resolve().name or str(directory))}</code> · {len(tables)} of "
             f"{len(ARTIFACTS)} artifacts present</p>"]
    badges = " ".join(f"<span class='v {_verdict_class(v)}'>{n} {_e(v)}</span>"
                      for v, n in counts.items() if n)
    parts.append(f"<h2>Summary</h2><p>{sum(counts.values())} quantitative statements of the "
                 f"paper checked against the tables: {badges}</p>")
    if missing or errors:
        items = [f"<li><code>{_e(n)}.csv</code> missing — {_e(ARTIFACTS[n].title)}</li>"
                 for n in missing]
        items += [f"<li><code>{_e(n)}.csv</code> unreadable — {_e(m)}</li>"
                  for n, m in errors.items()]
        parts.append("<p><b>Missing artifacts</b> (their checks say “not computed”):</p><ul>"
                     + "".join(items) + "</ul>")
    # checklist
    parts.append("<h2>Checklist</h2><p class='muted'>Verdicts are computed from the tables by "
                 "<code>standoff.report</code>; each row's tolerance is listed below the "
                 "table.</p>")
    parts.append("<table><tr><th>#</th><th>statement</th><th>paper</th><th>standoff</th>"
                 "<th>verdict</th><th>detail</th></tr>")
    for i, o in enumerate(outcomes, start=1):
        parts.append(f"<tr><td>{i}</td><td>{_e(o.statement)}</td><td>{_e(o.paper)}</td>"
                     f"<td>{_e(o.standoff)}</td><td><span class='v {_verdict_class(o.verdict)}'>"
                     f"{_e(o.verdict)}</span></td><td class='muted'>{_e(o.detail)}"
                     + (f"<div class='why'><b>Why:</b> {_e(o.why)}</div>" if o.why else "")
                     + "</td></tr>")
    parts.append("</table>")
    # table 1 and sec 4
    parts.append("<h2>Table 1 — deviations from the optimal configuration</h2>")
    parts.append(_table1_html(tables))
    sec4 = _sec4_rows(tables)
    parts.append("<h2>Sec. IV numbers</h2>")
    if sec4:
        parts.append("<table><tr><th>quantity</th><th>σ̂</th><th>standoff</th><th>paper</th></tr>"
                     + "".join(f"<tr><td>{_e(q)}</td><td class='num'>{_e(_g(s))}</td>"
                               f"<td class='num'>{v:.4f}</td><td class='num'>{_e(_g(p))}</td></tr>"
                               for q, s, v, p in sec4) + "</table>")
    else:
        parts.append("<p class='muted'>sec4.csv missing.</p>")
    parts.append(_bound_html(tables, bound))
    # figures
    parts.append("<h2>Figures</h2>")
    for name in FIGURE_ARTIFACTS:
        title, caption, look = CAPTIONS[name]
        status, png = _figure_status(directory, name, tables)
        parts.append("<figure>")
        if status in ("ok", "stale"):
            data = base64.b64encode(png.read_bytes()).decode("ascii")
            parts.append(f"<img alt='{_e(title)}' src='data:image/png;base64,{data}'>")
        else:
            reason = ("artifact missing" if status == "missing" else
                      "figure not rendered — run python3 -m standoff.render on this folder")
            parts.append(f"<p class='muted'>[{_e(title)}: {_e(reason)}]</p>")
        note = " <i>(image older than its table — re-render)</i>" if status == "stale" else ""
        parts.append(f"<figcaption><b>{_e(title)}.</b> {_e(caption)} <i>What to look for:</i> "
                     f"{_e(look)}{note}</figcaption>")
        params = [(a, _parameters_text(tables[a])) for a in FIGURE_ARTIFACTS[name]
                  if a in tables]
        params = [(a, p) for a, p in params if p]
        if params:
            parts.append("<details><summary>parameters</summary>" + "".join(
                f"<p><code>{_e(a)}.json</code>: <code>{_e(p)}</code></p>" for a, p in params)
                + "</details>")
        parts.append("</figure>")
    parts.append(_info_html(tables))
    # artifacts and tolerances
    parts.append("<h2>Artifacts</h2><table><tr><th>artifact</th><th>content</th><th>status</th>"
                 "<th>figure</th></tr>")
    for name, title, status, figure in _artifact_rows(directory, tables, errors):
        parts.append(f"<tr><td><code>{_e(name)}</code></td><td>{_e(title)}</td>"
                     f"<td>{_e(status)}</td><td>{_e(figure)}</td></tr>")
    parts.append("</table>")
    parts.append("<h2>Tolerances</h2><table><tr><th>check</th><th>rule</th></tr>")
    for o in outcomes:
        parts.append(f"<tr><td><code>{_e(o.id)}</code></td><td>{_e(o.tolerance)}</td></tr>")
    parts.append("</table></body></html>")
    return "\n".join(parts) + "\n"


def _markdown(directory, tables, errors, outcomes, counts, version, missing,
              bound=((), ())) -> str:
    lines = [f"# {_TITLE}", "",
             f"standoff version: **{version}** · {len(tables)} of {len(ARTIFACTS)} artifacts "
             "present", "", "## Summary", "", summary_text(counts) + ".", ""]
    if missing or errors:
        lines += ["Missing artifacts (their checks say “not computed”):", ""]
        lines += [f"- `{n}.csv` missing — {ARTIFACTS[n].title}" for n in missing]
        lines += [f"- `{n}.csv` unreadable — {m}" for n, m in errors.items()]
        lines.append("")
    lines += ["## Checklist", "", "| # | statement | paper | standoff | verdict | detail |",
              "|---|---|---|---|---|---|"]
    for i, o in enumerate(outcomes, start=1):
        lines.append(f"| {i} | {_md(o.statement)} | {_md(o.paper)} | {_md(o.standoff)} | "
                     f"**{_md(o.verdict)}** | {_md(o.detail)}"
                     + (f" **Why:** {_md(o.why)}" if o.why else "") + " |")
    lines += ["", "## Table 1 — deviations from the optimal configuration", ""]
    rows = table1_comparison(tables)
    if rows:
        head = " | ".join(f"{q[4]} [{q[2]}] standoff | paper" for q in TABLE1_QUANTITIES)
        lines += [f"| policy | {head} | verdict |", "|---" * (2 + 2 * len(TABLE1_QUANTITIES))
                  + "|"]
        for row in rows:
            cells = " | ".join(f"{row['standoff'][q[0]]:.2f} | "
                               f"{row['paper'][q[0]]:.{TABLE1_DECIMALS}f}"
                               for q in TABLE1_QUANTITIES)
            lines.append(f"| {POLICY_TEXT.get(row['policy'], row['policy'])} | {cells} | "
                         f"{row['verdict']} |")
        lines += ["", f"standoff's numbers from {rows[0]['source']}. Tolerance: {_TABLE1_TOL}."]
    else:
        lines.append("Not computed (table1.csv and fig3.csv missing).")
    lines += ["", "## Sec. IV numbers", ""]
    sec4 = _sec4_rows(tables)
    if sec4:
        lines += ["| quantity | σ̂ | standoff | paper |", "|---|---|---|---|"]
        lines += [f"| {q} | {_g(s)} | {v:.4f} | {_g(p)} |" for q, s, v, p in sec4]
    else:
        lines.append("sec4.csv missing.")
    lines += _bound_markdown(tables, bound)
    lines += ["", "## Figures", ""]
    for name in FIGURE_ARTIFACTS:
        title, caption, look = CAPTIONS[name]
        status, png = _figure_status(directory, name, tables)
        if status in ("ok", "stale"):
            lines.append(f"![{title}]({png.name})")
        else:
            lines.append(f"*[{title}: {'artifact missing' if status == 'missing' else 'not rendered'}]*")
        stale = " *(image older than its table — re-render)*" if status == "stale" else ""
        lines += ["", f"**{title}.** {caption} *What to look for:* {look}{stale}", ""]
    lines += _info_markdown(tables)
    lines += ["## Artifacts", "", "| artifact | content | status | figure |", "|---|---|---|---|"]
    for name, title, status, figure in _artifact_rows(directory, tables, errors):
        lines.append(f"| `{name}` | {_md(title)} | {_md(status)} | {figure} |")
    lines += ["", "## Tolerances", "", "| check | rule |", "|---|---|"]
    lines += [f"| `{o.id}` | {_md(o.tolerance)} |" for o in outcomes]
    return "\n".join(lines) + "\n"


# -- beyond the paper: the info policy ------------------------------------------------------------
_INFO_INTRO = (
    "μ_info (policy.name = \"info\") plans each aircraft's speed and commanded orbit radius over "
    "a receding horizon to maximise the predicted Fisher information, with r ≥ r_des − 1 m as a "
    "hard constraint. Its bar: η̂_450 at least that of the best paper policy a designer could "
    "pick (μ_gvf or μ_gvf_rad at the best γ_des ∈ {0°, 5°, …, 180°}, chosen per σ̂ after the "
    "fact). Margins are info − best; a negative margin is a shortfall, shown with its size.")


def _info_sections(tables):
    outcomes = run_info_checks(tables) if any(
        n in tables for n in ("info_dominance", "info_sensors", "info_ranges")) else []
    rows = info_dominance_rows(tables)
    sensors = tables.get("info_sensors")
    return outcomes, rows, sensors


_INFO_TITLES = {"table1": "Table 1 scenario (target 10 m/s)",
                "fast_target": "fast target (15 m/s, aircraft 15–25 m/s)",
                "crosswind": "10 m/s crosswind (target 10 m/s)"}


def _sensor_cells(sensors, i: int) -> list[str]:
    """One row of the pure-sensors-and-teams table as text cells (the case name unescaped),
    shared by the HTML and the Markdown report."""
    closed = sensors["closed_form_separation_deg"][i]
    settled = sensors["info_settled_separation_deg"][i]
    return [str(sensors["scenario"][i]), str(int(sensors["aircraft"][i])),
            _sigma_cell(sensors["sigma_hat"][i]), f"{sensors['eta_hat_info'][i]:.4f}",
            f"{sensors['eta_hat_gvf'][i]:.4f}", f"{sensors['gvf_separation_deg'][i]:g}°",
            "—" if math.isnan(settled) else f"{settled:.1f}°",
            "—" if math.isnan(closed) else f"{closed:g}°",
            f"{sensors['info_settled_range_m'][i]:.1f}", f"{sensors['info_min_range_m'][i]:.2f}"]


def _sigma_cell(value: float) -> str:
    return "0" if value == 0 else "inf" if math.isinf(value) else f"{value:.4g}"


def _info_html(tables) -> str:
    outcomes, rows, sensors = _info_sections(tables)
    out = ["<h2>Beyond the paper: the information-seeking policy μ_info</h2>"]
    if not outcomes:
        out.append("<p class='muted'>info_dominance.csv, info_sensors.csv and info_ranges.csv "
                   "missing (standoff reproduce --only info).</p>")
        return "\n".join(out)
    out.append(f"<p>{_e(_INFO_INTRO)}</p>")
    out.append("<table><tr><th>claim</th><th>standoff</th><th>verdict</th><th>detail</th></tr>")
    for o in outcomes:
        out.append(f"<tr><td>{_e(o.statement)}</td><td>{_e(o.standoff)}</td>"
                   f"<td><span class='v {_verdict_class(o.verdict)}'>{_e(o.verdict)}</span></td>"
                   f"<td class='muted'>{_e(o.detail)}"
                   + (f"<div class='why'><b>Why:</b> {_e(o.why)}</div>" if o.why else "")
                   + "</td></tr>")
    out.append("</table>")
    for scenario in INFO_SCENARIOS:
        part = [r for r in rows if r["scenario"] == scenario]
        if not part:
            continue
        out.append(f"<h3>Dominance, {_e(_INFO_TITLES.get(scenario, scenario))}</h3>")
        out.append("<table><tr><th>σ̂</th><th>η̂_450 info</th><th>best paper policy</th>"
                   "<th>η̂_450 best</th><th>margin</th><th>info min r [m]</th><th>verdict</th>"
                   "</tr>")
        for r in part:
            policy = POLICY_TEXT.get(r["best_policy"], r["best_policy"])
            out.append(f"<tr><td class='num'>{_sigma_cell(r['sigma_hat'])}</td>"
                       f"<td class='num'>{r['eta_info']:.4f}</td>"
                       f"<td>{_e(policy)} at {r['best_separation_deg']:g}°</td>"
                       f"<td class='num'>{r['eta_best']:.4f}</td>"
                       f"<td class='num'>{r['margin']:+.4f}</td>"
                       f"<td class='num'>{r['min_range_m']:.2f}</td>"
                       f"<td><span class='v {_verdict_class(r['verdict'])}'>{_e(r['verdict'])}"
                       "</span></td></tr>")
        out.append("</table>")
    if sensors is not None and sensors.nrows:
        out.append("<h3>Pure sensors and larger teams</h3><table><tr><th>case</th><th>N</th>"
                   "<th>σ̂</th><th>η̂_450 info</th><th>η̂_450 μ_gvf</th><th>μ_gvf γ_des</th>"
                   "<th>info settled |γ|</th><th>closed form</th><th>info settled r [m]</th>"
                   "<th>info min r [m]</th></tr>")
        for i in range(sensors.nrows):
            name, *numbers = _sensor_cells(sensors, i)
            out.append(f"<tr><td>{_e(name)}</td>" +
                       "".join(f"<td class='num'>{cell}</td>" for cell in numbers) + "</tr>")
        out.append("</table>")
    return "\n".join(out)


def _info_markdown(tables) -> list[str]:
    outcomes, rows, sensors = _info_sections(tables)
    lines = ["## Beyond the paper: the information-seeking policy μ_info", ""]
    if not outcomes:
        return lines + ["info_dominance.csv, info_sensors.csv and info_ranges.csv missing "
                        "(standoff reproduce --only info).", ""]
    lines += [_INFO_INTRO, "", "| claim | standoff | verdict | detail |", "|---|---|---|---|"]
    for o in outcomes:
        lines.append(f"| {_md(o.statement)} | {_md(o.standoff)} | **{_md(o.verdict)}** | "
                     f"{_md(o.detail)}" + (f" **Why:** {_md(o.why)}" if o.why else "") + " |")
    for scenario in INFO_SCENARIOS:
        part = [r for r in rows if r["scenario"] == scenario]
        if not part:
            continue
        lines += ["", f"### Dominance, {_INFO_TITLES.get(scenario, scenario)}", "",
                  "| σ̂ | η̂_450 info | best paper policy | η̂_450 best | margin | info min r [m] "
                  "| verdict |", "|---|---|---|---|---|---|---|"]
        for r in part:
            policy = POLICY_TEXT.get(r["best_policy"], r["best_policy"])
            lines.append(f"| {_sigma_cell(r['sigma_hat'])} | {r['eta_info']:.4f} | {policy} at "
                         f"{r['best_separation_deg']:g}° | {r['eta_best']:.4f} | "
                         f"{r['margin']:+.4f} | {r['min_range_m']:.2f} | {r['verdict']} |")
    if sensors is not None and sensors.nrows:
        lines += ["", "### Pure sensors and larger teams", "",
                  "| case | N | σ̂ | η̂_450 info | η̂_450 μ_gvf | μ_gvf γ_des | info settled |γ| | "
                  "closed form | info settled r [m] | info min r [m] |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        lines += ["| " + " | ".join(_sensor_cells(sensors, i)) + " |"
                  for i in range(sensors.nrows)]
    return lines + [""]
