"""Sphinx extension used by the book's build (``sphinx.extra_extensions`` in ``_config.yml``).

It works around one Sphinx 7.4 behaviour that breaks the rendered pages: an
inline script registered by an extension after the builder starts (as
sphinx-thebe and sphinx-togglebutton do) is emitted twice in every page, and
the second copy of sphinx-thebe's ``const THEBE_JS_URL = ...`` is a
JavaScript ``SyntaxError`` in the reader's console.  Each page's scripts are
de-duplicated before it is written.

It also makes each chapter's download button give the *executed* notebook: the
page's source copy (``_sources/<page>.ipynb``, which the book stores without
outputs) is replaced, once the build has finished, by the notebook myst-nb
executed for the page (``jupyter_execute/<page>.ipynb`` beside the HTML
output), so a reader downloads the chapter with every table and figure as built.

Finally it turns on the repository, "open issue" and "edit this page" buttons
when the build knows where the book's repository lives: ``TBAL_REPOSITORY_URL``
(and ``TBAL_REPOSITORY_BRANCH``), or, in a GitHub Actions build, the
``GITHUB_SERVER_URL``/``GITHUB_REPOSITORY``/``GITHUB_REF_NAME`` variables that
every workflow run sets.  A local build without them shows no such buttons
rather than links to a guessed address.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path
from typing import Mapping
from typing import Any

__all__ = ["dedupe_scripts", "executed_sources", "redirect_icon", "repository_options",
           "repository_buttons", "setup"]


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


def executed_sources(app: Any, exception: Exception | None) -> None:
    """Replace each notebook page's downloadable source by its executed notebook.

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application: ``app.outdir`` is the HTML output folder, and myst-nb
        writes the executed notebooks to ``jupyter_execute`` beside it.
    exception : Exception or None
        The build's exception; nothing is copied after a failed build.
    """
    if exception is not None or getattr(app.builder, "format", "") != "html":
        return
    outdir = Path(app.outdir)
    executed = outdir.parent / "jupyter_execute"
    sources = outdir / "_sources"
    for notebook in executed.rglob("*.ipynb"):
        target = sources / notebook.relative_to(executed)
        if target.is_file():
            shutil.copyfile(notebook, target)


def redirect_icon(app: Any, exception: Exception | None) -> None:
    """Give the book's root redirect page the site icon.

    Jupyter Book writes ``index.html`` as a bare redirect to the first page; without
    an icon link a browser asks the server for ``/favicon.ico`` and logs a 404 when
    the request outlives the redirect.

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application (``app.outdir`` is the HTML output folder).
    exception : Exception or None
        The build's exception; nothing is changed after a failed build.
    """
    if exception is not None or getattr(app.builder, "format", "") != "html":
        return
    outdir = Path(app.outdir)
    page, icon = outdir / "index.html", outdir / "_static" / "favicon.svg"
    if not (page.is_file() and icon.is_file()):
        return
    text = page.read_text(encoding="utf-8")
    if 'http-equiv="Refresh"' in text and 'rel="icon"' not in text:
        page.write_text('<link rel="icon" href="_static/favicon.svg" type="image/svg+xml" />\n'
                        + text, encoding="utf-8")


def repository_options(environ: Mapping[str, str]) -> dict[str, Any]:
    """The theme options that show the repository, issue and edit buttons, if a repository is known.

    Parameters
    ----------
    environ : mapping
        Environment variables: ``TBAL_REPOSITORY_URL`` and ``TBAL_REPOSITORY_BRANCH``,
        else GitHub Actions' ``GITHUB_SERVER_URL``, ``GITHUB_REPOSITORY`` and
        ``GITHUB_REF_NAME``.

    Returns
    -------
    dict
        sphinx-book-theme options (empty when no repository is known).
    """
    url = environ.get("TBAL_REPOSITORY_URL", "").strip()
    branch = environ.get("TBAL_REPOSITORY_BRANCH", "").strip()
    if not url and environ.get("GITHUB_REPOSITORY"):
        server = environ.get("GITHUB_SERVER_URL", "https://github.com").rstrip("/")
        url = f"{server}/{environ['GITHUB_REPOSITORY']}"
        branch = branch or environ.get("GITHUB_REF_NAME", "")
    if not url:
        return {}
    return {"repository_url": url.rstrip("/"), "repository_branch": branch or "main",
            "path_to_docs": "", "use_repository_button": True, "use_issues_button": True,
            "use_edit_page_button": True}


def repository_buttons(app: Any, config: Any) -> None:
    """Add :func:`repository_options` from the environment to the theme options.

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application (unused).
    config : sphinx.config.Config
        The configuration; its ``html_theme_options`` are updated in place.
    """
    options = repository_options(os.environ)
    if options:
        config.html_theme_options = {**(config.html_theme_options or {}), **options}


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
    app.connect("build-finished", executed_sources)
    app.connect("build-finished", redirect_icon)
    app.connect("config-inited", repository_buttons)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
