"""The book's Sphinx extension: repeated inline scripts are dropped from each page."""

from __future__ import annotations

from sphinx.builders.html._assets import _JavaScript

from tbal.booktools import sphinxext


def test_duplicate_inline_script_is_dropped():
    # Sphinx 7.4 lists an inline script added after builder start twice (None and '' filename)
    body = 'const THEBE_JS_URL = "x"'
    scripts = [_JavaScript("_static/doctools.js", priority=200), _JavaScript(None, body=body),
               _JavaScript("_static/sphinx-thebe.js", **{"async": "async"}),
               _JavaScript("", body=body), _JavaScript("_static/doctools.js", priority=200)]
    context = {"script_files": scripts}
    sphinxext.dedupe_scripts(None, "page", "page.html", context, None)
    kept = context["script_files"]
    assert [s.attributes.get("body") for s in kept].count(body) == 1
    assert len(kept) == 3 and kept[0] is scripts[0]
    assert len(scripts) == 5  # the builder's own list is not changed


def test_distinct_scripts_are_kept():
    scripts = [_JavaScript(None, body="var a = 1"), _JavaScript(None, body="var b = 2")]
    context = {"script_files": scripts}
    sphinxext.dedupe_scripts(None, "page", "page.html", context, None)
    assert context["script_files"] == scripts


def test_page_without_scripts():
    context: dict = {}
    sphinxext.dedupe_scripts(None, "page", "page.html", context, None)
    assert context == {}


def test_setup_registers_the_handler():
    calls = []

    class App:
        def connect(self, event, fn, priority=500):
            calls.append((event, fn, priority))

    meta = sphinxext.setup(App())
    assert calls == [("html-page-context", sphinxext.dedupe_scripts, 900)]
    assert meta["parallel_read_safe"] and meta["parallel_write_safe"]
