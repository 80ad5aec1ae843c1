"""A standalone HTML page of an executed chapter, readable without the book.

:func:`to_html` turns an executed notebook (e.g. one written by
:func:`tbal.booktools.rerun.rerun`) into one HTML file: images embedded, math
typeset by a local MathJax 3 when installed, and the book's MyST roles (glued
numbers, figure references, citations) replaced by plain text, since a single
page cannot resolve them.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

__all__ = ["to_html"]


def _mathjax_url() -> str:
    """Local MathJax 3 (django-static-mathjax), else the public CDN."""
    try:
        import mathjax
    except ImportError:
        return "https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-mml-chtml.js"
    local = Path(mathjax.__file__).parent / "static" / "mathjax" / "es5" / "tex-mml-chtml.js"
    if local.is_file():
        return local.as_uri()
    return "https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-mml-chtml.js"


_TEMPLATE = r"""{%- extends 'index.html.j2' -%}
{%- block html_head_js_requirejs -%}{%- endblock html_head_js_requirejs -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
{%- block html_head_js_mathjax -%}
<script>
window.MathJax = {
  tex: {inlineMath: [['$', '$'], ['\\(', '\\)']], displayMath: [['$$', '$$'], ['\\[', '\\]']],
        processEscapes: true, tags: 'ams'},
  options: {ignoreHtmlClass: 'tex2jax_ignore', processHtmlClass: 'tex2jax_process'}
};
</script>
<script src="{{ resources.mathjax_url }}" defer></script>
{%- endblock html_head_js_mathjax -%}
"""


_GLUE_MIME = "application/papermill.record/"


def _without_glue(output: dict) -> dict | None:
    """Drop myst-nb ``glue`` records (values kept for the book's prose, not shown)."""
    data = output.get("data")
    if data is None:
        return output
    kept = {k: v for k, v in data.items() if not k.startswith(_GLUE_MIME)}
    if not kept:
        return None
    output["data"] = kept
    return output


_ROLE = re.compile(r"\{([A-Za-z:]+)\}`([^`]*)`")


def _glue_values(nb: Any) -> dict[str, str]:
    """Glued values by name, as their ``text/plain`` representation."""
    values = {}
    for cell in nb.cells:
        for out in cell.get("outputs", []) if cell.get("cell_type") == "code" else []:
            name = out.get("metadata", {}).get("scrapbook", {}).get("name")
            text = out.get("data", {}).get(_GLUE_MIME + "text/plain")
            if name and text is not None:
                values[name] = str(text)
    return values


def _render_roles(nb: Any) -> None:
    """Replace the book's MyST roles, which a standalone page cannot resolve, by text.

    ``{glue:text}`key:fmt``` becomes the formatted value, ``{numref}`` the figure
    number (figures numbered in page order, captions added below them),
    ``{cite}`` the bracketed keys, ``{math}`` inline math, and any other role
    its text.
    """
    import nbformat

    glued = _glue_values(nb)
    figures: dict[str, int] = {}
    cells = []
    for cell in nb.cells:
        cells.append(cell)
        fig = cell.get("metadata", {}).get("mystnb", {}).get("figure", {})
        if cell.get("cell_type") == "code" and fig:
            number = len(figures) + 1
            if fig.get("name"):
                figures[fig["name"]] = number
            caption = f"**Figure {number}.** {fig.get('caption', '')}".strip()
            cells.append(nbformat.v4.new_markdown_cell(caption))
    nb.cells = cells

    def glue_text(body: str) -> str:
        key, _, fmt = body.partition(":")
        value = glued.get(key)
        if value is None:
            return key
        if fmt:
            try:
                return format(float(value), fmt)
            except ValueError:
                return value
        return value

    def replace(m: re.Match) -> str:
        role, body = m.group(1), m.group(2)
        if role.startswith("glue"):
            return glue_text(body)
        if role == "numref":
            label = re.sub(r"^.*<(.+)>$", r"\1", body)
            n = figures.get(label)
            template = body[: body.index("<")].strip() if "<" in body else "Figure %s"
            return template.replace("%s", str(n)) if n else label
        if role == "cite":
            return "[" + ", ".join(k.strip() for k in body.split(",")) + "]"
        if role == "math":
            return f"${body}$"
        return re.sub(r"^(.*?)\s*<.+>$", r"\1", body) or body

    for cell in nb.cells:
        if cell.get("cell_type") == "markdown":
            cell["source"] = _ROLE.sub(replace, cell["source"])


def to_html(notebook: str | Path, html: str | Path) -> Path:
    """Write a standalone HTML page of an executed notebook.

    Images are embedded; math is typeset by MathJax 3 from the local
    ``django-static-mathjax`` package (no network needed to read the page on
    this machine); the book's MyST roles are replaced by text (glued numbers,
    figure numbers with captions below the figures, citation keys).

    Parameters
    ----------
    notebook : str or pathlib.Path
        The executed notebook.
    html : str or pathlib.Path
        The page to write.

    Returns
    -------
    pathlib.Path
        ``html``.
    """
    import jinja2
    import nbformat
    from nbconvert import HTMLExporter

    exporter = HTMLExporter(
        template_name="lab",
        extra_loaders=[jinja2.DictLoader({"tbal_standalone.html.j2": _TEMPLATE})],
        template_file="tbal_standalone.html.j2",
        embed_images=True,
        mathjax_url=_mathjax_url(),
    )
    nb = nbformat.read(str(notebook), as_version=4)
    _render_roles(nb)
    for cell in nb.cells:
        if cell.get("cell_type") == "code":
            cell["outputs"] = [o for o in map(_without_glue, cell.get("outputs", [])) if o]
    body, _ = exporter.from_notebook_node(nb, resources={"metadata": {"name": Path(notebook).stem}})
    out = Path(html)
    out.write_text(body, encoding="utf-8")
    return out
