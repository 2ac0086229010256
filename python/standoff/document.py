"""A document as plain data, and its two emitters: HTML and Markdown.

:mod:`standoff.report` builds the report once as a list of blocks; :func:`to_html` and
:func:`to_markdown` write it out.  Nothing here knows what the report says.

Inline content is a list of items, each a ``str`` (plain text) or one of :class:`Bold`,
:class:`Italic`, :class:`Code`, :class:`Verbatim` (text written unescaped), :class:`Verdict` (a tinted badge in HTML, bold or plain in
Markdown) and :class:`Why` (the one-sentence reason of a verdict).  Blocks are
:class:`Heading`, :class:`Paragraph`, :class:`BulletList`, :class:`Table`, :class:`Figure`,
:class:`Details` (collapsed extras: HTML only) and :class:`Line` (blocks HTML writes on one
line; a layout hint only).  Where the two formats say different things -- the HTML names the
folder, the Markdown summary is one sentence -- an :class:`Alt` holds one variant per format
(``None``: nothing in that format).

Text is escaped by the emitters: HTML entities (quotes included) in HTML; in Markdown ``|``
is written ``\\|`` and a line break as a space, so any text can sit in a table cell.
"""
from __future__ import annotations

import base64
import html
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence, Union

__all__ = ["Alt", "Bold", "BulletList", "Cell", "Code", "Details", "Document", "Figure",
           "Heading", "Italic", "Line", "Verbatim", "Paragraph", "Table", "Verdict", "Why", "to_html",
           "to_markdown", "verdict_class"]


# -- inline -------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Bold:
    text: str


@dataclass(frozen=True)
class Italic:
    text: str


@dataclass(frozen=True)
class Code:
    text: str


@dataclass(frozen=True)
class Verdict:
    """A verdict badge tinted by ``verdict``; ``label`` is its text (default: the verdict).
    ``strong``: bold in Markdown (else plain)."""

    verdict: str
    label: str | None = None
    strong: bool = True


@dataclass(frozen=True)
class Why:
    """Why a verdict is what it is: a block of its own in HTML, appended in Markdown."""

    text: str


@dataclass(frozen=True)
class Verbatim:
    """Text written as is, unescaped, in both formats (it must be valid in both)."""

    text: str


@dataclass(frozen=True)
class Alt:
    """One variant per format (inline content or a block; ``None`` for nothing)."""

    html: Any = None
    markdown: Any = None


Inline = Union[str, Bold, Italic, Code, Verdict, Why, Verbatim, Alt]


# -- blocks -------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Heading:
    level: int
    text: str


@dataclass(frozen=True)
class Paragraph:
    content: Sequence[Inline]
    muted: bool = False


@dataclass(frozen=True)
class BulletList:
    items: Sequence[Sequence[Inline]]
    muted: bool = False


@dataclass(frozen=True)
class Cell:
    content: Sequence[Inline]
    numeric: bool = False
    muted: bool = False
    #: a verdict whose colour tints the cell (HTML)
    tint: str | None = None


@dataclass(frozen=True)
class Table:
    header: Sequence[Inline]
    rows: Sequence[Sequence[Cell]]
    #: HTML: the whole table on one line
    compact: bool = False


@dataclass(frozen=True)
class Figure:
    title: str
    #: the PNG to show (embedded in HTML, referenced by name in Markdown); ``None``: a
    #: placeholder instead
    image: Path | None
    placeholder: Sequence[Inline]
    caption: Sequence[Inline]
    details: Sequence[Any] = ()


@dataclass(frozen=True)
class Details:
    """Collapsed extras (HTML only): ``summary`` and paragraphs."""

    summary: str
    paragraphs: Sequence[Paragraph]


@dataclass(frozen=True)
class Line:
    """Blocks that HTML writes on one line (Markdown: as separate blocks)."""

    blocks: Sequence[Any]


@dataclass
class Document:
    title: str
    blocks: list = field(default_factory=list)
    #: CSS of the HTML page
    style: str = ""


def verdict_class(verdict: str) -> str:
    """The CSS class of a verdict: ``v-`` and the verdict with dashes for spaces."""
    if verdict.startswith("not computed"):
        return "v-not-computed"
    return "v-" + verdict.replace(" ", "-")


# -- HTML ---------------------------------------------------------------------------------------
def _e(text: Any) -> str:
    return html.escape(str(text), quote=True)


def _html_inline(content: Sequence[Inline]) -> str:
    out = []
    for item in content:
        if isinstance(item, Alt):
            item = item.html
            if item is None:
                continue
            out.append(_html_inline(item if isinstance(item, (list, tuple)) else [item]))
        elif isinstance(item, str):
            out.append(_e(item))
        elif isinstance(item, Verbatim):
            out.append(item.text)
        elif isinstance(item, Bold):
            out.append(f"<b>{_e(item.text)}</b>")
        elif isinstance(item, Italic):
            out.append(f"<i>{_e(item.text)}</i>")
        elif isinstance(item, Code):
            out.append(f"<code>{_e(item.text)}</code>")
        elif isinstance(item, Verdict):
            label = item.verdict if item.label is None else item.label
            out.append(f"<span class='v {verdict_class(item.verdict)}'>{_e(label)}</span>")
        elif isinstance(item, Why):
            out.append(f"<div class='why'><b>Why:</b> {_e(item.text)}</div>")
        else:
            raise TypeError(f"not inline content: {item!r}")
    return "".join(out)


def _html_class(classes: Sequence[str]) -> str:
    return f" class='{' '.join(classes)}'" if classes else ""


def _html_cell(cell: Cell) -> str:
    classes = (["num"] if cell.numeric else []) + (["muted"] if cell.muted else []) + \
        ([verdict_class(cell.tint)] if cell.tint else [])
    return f"<td{_html_class(classes)}>{_html_inline(cell.content)}</td>"


def _html_block(block: Any) -> str:
    if isinstance(block, Alt):
        return "" if block.html is None else _html_block(block.html)
    if isinstance(block, Heading):
        return f"<h{block.level}>{_e(block.text)}</h{block.level}>"
    if isinstance(block, Paragraph):
        return f"<p{_html_class(['muted'] if block.muted else [])}>" \
               f"{_html_inline(block.content)}</p>"
    if isinstance(block, BulletList):
        return f"<ul{_html_class(['muted'] if block.muted else [])}>" + "".join(
            f"<li>{_html_inline(item)}</li>" for item in block.items) + "</ul>"
    if isinstance(block, Table):
        lines = ["<table><tr>" + "".join(f"<th>{_html_inline([h])}</th>" for h in block.header) + "</tr>"]
        lines += ["<tr>" + "".join(_html_cell(c) for c in row) + "</tr>" for row in block.rows]
        lines.append("</table>")
        return ("" if block.compact else "\n").join(lines)
    if isinstance(block, Figure):
        if block.image is not None:
            data = base64.b64encode(block.image.read_bytes()).decode("ascii")
            shown = f"<img alt='{_e(block.title)}' src='data:image/png;base64,{data}'>"
        else:
            shown = _html_block(Paragraph(block.placeholder, muted=True))
        lines = ["<figure>", shown, f"<figcaption>{_html_inline(block.caption)}</figcaption>"]
        lines += [_html_block(b) for b in block.details]
        lines.append("</figure>")
        return "\n".join(line for line in lines if line)
    if isinstance(block, Details):
        return f"<details><summary>{_e(block.summary)}</summary>" + "".join(
            _html_block(p) for p in block.paragraphs) + "</details>"
    if isinstance(block, Line):
        return "".join(_html_block(b) for b in block.blocks)
    raise TypeError(f"not a block: {block!r}")


def to_html(document: Document) -> str:
    """A self-contained page: CSS inline, images as data URIs, no scripts."""
    head = ["<!DOCTYPE html>", "<html lang='en'><head><meta charset='utf-8'>",
            "<meta name='viewport' content='width=device-width, initial-scale=1'>",
            f"<title>{_e(document.title)}</title><style>{document.style}</style></head><body>",
            f"<h1>{_e(document.title)}</h1>"]
    body = [text for text in (_html_block(b) for b in document.blocks) if text]
    return "\n".join(head + body) + "</body></html>\n"


# -- Markdown -----------------------------------------------------------------------------------
def _md(text: Any) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _md_inline(content: Sequence[Inline]) -> str:
    out = []
    for item in content:
        if isinstance(item, Alt):
            item = item.markdown
            if item is None:
                continue
            out.append(_md_inline(item if isinstance(item, (list, tuple)) else [item]))
        elif isinstance(item, str):
            out.append(_md(item))
        elif isinstance(item, Verbatim):
            out.append(item.text)
        elif isinstance(item, Bold):
            out.append(f"**{_md(item.text)}**")
        elif isinstance(item, Italic):
            out.append(f"*{_md(item.text)}*")
        elif isinstance(item, Code):
            out.append(f"`{item.text}`")
        elif isinstance(item, Verdict):
            label = _md(item.verdict if item.label is None else item.label)
            out.append(f"**{label}**" if item.strong else label)
        elif isinstance(item, Why):
            out.append(f" **Why:** {_md(item.text)}")
        else:
            raise TypeError(f"not inline content: {item!r}")
    return "".join(out)


def _md_row(cells: Sequence[str]) -> str:
    return "| " + " | ".join(cells) + " |"


def _md_block(block: Any) -> list[str]:
    """The block's text, one string per blank-line-separated chunk ([] for nothing)."""
    if isinstance(block, Alt):
        return [] if block.markdown is None else _md_block(block.markdown)
    if isinstance(block, Heading):
        return ["#" * block.level + " " + _md(block.text)]
    if isinstance(block, Paragraph):
        return [_md_inline(block.content)]
    if isinstance(block, BulletList):
        return ["\n".join(f"- {_md_inline(item)}" for item in block.items)]
    if isinstance(block, Table):
        lines = [_md_row([_md_inline([h]) for h in block.header]), "|" + "---|" * len(block.header)]
        lines += [_md_row([_md_inline(c.content) for c in row]) for row in block.rows]
        return ["\n".join(lines)]
    if isinstance(block, Figure):
        shown = (f"![{block.title}]({block.image.name})" if block.image is not None
                 else f"*{_md_inline(block.placeholder)}*")
        return [shown, _md_inline(block.caption)]
    if isinstance(block, Details):
        return []
    if isinstance(block, Line):
        return [chunk for b in block.blocks for chunk in _md_block(b)]
    raise TypeError(f"not a block: {block!r}")


def to_markdown(document: Document) -> str:
    """Blocks separated by blank lines; images referenced by file name."""
    chunks = [f"# {_md(document.title)}"]
    for block in document.blocks:
        chunks += _md_block(block)
    return "\n\n".join(chunks) + "\n"
