"""Sphinx extension used by the book's build (``sphinx.extra_extensions`` in ``_config.yml``).

It works around one Sphinx 7.4 behaviour that breaks the rendered pages: an
inline script registered by an extension after the builder starts (as
sphinx-thebe and sphinx-togglebutton do) is emitted twice in every page, and
the second copy of sphinx-thebe's ``const THEBE_JS_URL = ...`` is a
JavaScript ``SyntaxError`` in the reader's console.  Each page's scripts are
de-duplicated before it is written.  The extension adds nothing else and has
no options.
"""

from __future__ import annotations

from typing import Any

__all__ = ["dedupe_scripts", "setup"]


def _key(script: Any) -> tuple:
    attributes = getattr(script, "attributes", {}) or {}
    return (
        str(getattr(script, "filename", script) or ""),
        getattr(script, "priority", None),
        tuple(sorted((str(k), str(v)) for k, v in attributes.items())),
    )


def dedupe_scripts(app: Any, pagename: str, templatename: str, context: dict, doctree: Any) -> None:
    """Drop repeated ``<script>`` entries from one page's template context.

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application (unused).
    pagename : str
        Name of the page being written (unused).
    templatename : str
        Template of the page (unused).
    context : dict
        The page's template context; its ``script_files`` list is replaced by a
        copy without repeats (the first occurrence of each script is kept).
    doctree : docutils.nodes.document or None
        The page's document (unused).
    """
    scripts = context.get("script_files")
    if not scripts:
        return
    seen: set[tuple] = set()
    kept = []
    for script in scripts:
        key = _key(script)
        if key not in seen:
            seen.add(key)
            kept.append(script)
    context["script_files"] = kept


def setup(app: Any) -> dict:
    """Register the extension with Sphinx.

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application.

    Returns
    -------
    dict
        Extension metadata (parallel-safe).
    """
    app.connect("html-page-context", dedupe_scripts, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
