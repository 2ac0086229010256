"""The document model and its two emitters (standoff.document): each construct written as HTML
and as Markdown, compared with the exact text expected (the report's bytes depend on it)."""
from __future__ import annotations

import base64

import pytest

from standoff.document import (Alt, Bold, BulletList, Cell, Code, Details, Document, Figure,
                               Heading, Italic, Line, Paragraph, Table, Verbatim, Verdict, Why,
                               to_html, to_markdown, verdict_class)

HEAD = ("<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>\n"
        "<meta name='viewport' content='width=device-width, initial-scale=1'>\n"
        "<title>T &amp; U</title><style>css</style></head><body>\n<h1>T &amp; U</h1>\n")


def both(*blocks):
    document = Document("T & U", list(blocks), style="css")
    html, markdown = to_html(document), to_markdown(document)
    assert html.startswith(HEAD) and html.endswith("</body></html>\n")
    assert markdown.startswith("# T & U\n\n") and markdown.endswith("\n")
    return html[len(HEAD):-len("</body></html>\n")], markdown[len("# T & U\n\n"):-1]


def test_inline_content_is_escaped_per_format():
    html, md = both(Paragraph(["a|b <c> 'd'\nnext ", Bold("B"), " ", Italic("I"), " ",
                               Code("x|y"), " ", Verbatim("it's <i>raw</i> |")], muted=True))
    assert html == ("<p class='muted'>a|b &lt;c&gt; &#x27;d&#x27;\nnext <b>B</b> <i>I</i> "
                    "<code>x|y</code> it's <i>raw</i> |</p>")
    assert md == "a\\|b <c> 'd' next **B** *I* `x|y` it's <i>raw</i> |"


def test_verdicts_and_reasons():
    html, md = both(Paragraph([Verdict("not reproduced"), " ", Verdict("holds", strong=False),
                               " ", Verdict("reproduced", label="3 reproduced"), Why("because")]))
    assert html == ("<p><span class='v v-not-reproduced'>not reproduced</span> <span class='v "
                    "v-holds'>holds</span> <span class='v v-reproduced'>3 reproduced</span>"
                    "<div class='why'><b>Why:</b> because</div></p>")
    assert md == "**not reproduced** holds **3 reproduced** **Why:** because"
    assert verdict_class("not computed (data missing)") == "v-not-computed"


def test_alternatives_say_different_things_per_format():
    html, md = both(Paragraph(["x", Alt(html=[" in ", Code("html")]), Alt(markdown=" md")]),
                    Alt(html=Paragraph(["only html"])), Alt(markdown=Heading(3, "only md")))
    assert html == "<p>x in <code>html</code></p>\n<p>only html</p>"
    assert md == "x md\n\n### only md"


def test_tables_lists_and_lines():
    table = Table(["n", "a|b"], [[Cell(["1"], numeric=True), Cell(["x"], muted=True)],
                                 [Cell(["2"], numeric=True, tint="not attained"), Cell(["y|z"])]])
    html, md = both(Heading(2, "H"), table, Line([Heading(2, "G"), BulletList([["i"], ["j"]])]),
                    Table(["q"], [[Cell(["v"])]], compact=True), BulletList([["k"]], muted=True))
    assert html == ("<h2>H</h2>\n<table><tr><th>n</th><th>a|b</th></tr>\n"
                    "<tr><td class='num'>1</td><td class='muted'>x</td></tr>\n"
                    "<tr><td class='num v-not-attained'>2</td><td>y|z</td></tr>\n</table>\n"
                    "<h2>G</h2><ul><li>i</li><li>j</li></ul>\n"
                    "<table><tr><th>q</th></tr><tr><td>v</td></tr></table>\n"
                    "<ul class='muted'><li>k</li></ul>")
    assert md == ("## H\n\n| n | a\\|b |\n|---|---|\n| 1 | x |\n| 2 | y\\|z |\n\n## G\n\n- i\n- j"
                  "\n\n| q |\n|---|\n| v |\n\n- k")


def test_figures_embed_or_reference_the_image(tmp_path):
    png = tmp_path / "f.png"
    png.write_bytes(b"\x89PNG-bytes")
    caption = [Bold("Fig. 1."), " says ", Italic("look")]
    details = [Details("parameters", [Paragraph([Code("f.json"), ": ", Code("{}")])])]
    html, md = both(Figure("Fig. 1", png, ["unused"], caption, details),
                    Figure("Fig. 2", None, ["[Fig. 2: ", Alt(html="long", markdown="short"), "]"],
                           caption))
    data = base64.b64encode(png.read_bytes()).decode("ascii")
    assert html == (f"<figure>\n<img alt='Fig. 1' src='data:image/png;base64,{data}'>\n"
                    "<figcaption><b>Fig. 1.</b> says <i>look</i></figcaption>\n"
                    "<details><summary>parameters</summary><p><code>f.json</code>: "
                    "<code>{}</code></p></details>\n</figure>\n<figure>\n"
                    "<p class='muted'>[Fig. 2: long]</p>\n"
                    "<figcaption><b>Fig. 1.</b> says <i>look</i></figcaption>\n</figure>")
    assert md == ("![Fig. 1](f.png)\n\n**Fig. 1.** says *look*\n\n*[Fig. 2: short]*\n\n"
                  "**Fig. 1.** says *look*")


def test_anything_else_is_refused():
    with pytest.raises(TypeError, match="not a block"):
        to_html(Document("t", [42]))
    with pytest.raises(TypeError, match="not inline content"):
        to_markdown(Document("t", [Paragraph([3.5])]))
