"""The rendered book, checked as a reader sees it, in headless Chromium.

Run by ``make test`` after the book build (``pytest tests/ -m browser``).  Every
HTML page of the build is opened from a local web server on 127.0.0.1 and must
load without a JavaScript console error, with every image loaded, every math
element typeset by MathJax (no raw ``$$``/``\\(`` left, no TeX error), a
title, and nothing wider than the main column at a 1280 px window (neither the
column itself nor a long list's table scrolls sideways); every plot in a chapter
must be a numbered figure with a caption; the search page must find "tether".
The long lists (the interactive tables of the scorecard, calibrations and errata
pages) must hold every row: typing in the scorecard's search box narrows its
rows, each list holds as many rows as the CSV file its page links, and the
plain copy under it as many again.  Screenshots of the landing page, of the
first chapter of each report and of the scorecard go to ``_build/screenshots/``.

The build folder is ``_build/html`` or ``$TBAL_BOOK_HTML``.  Without a build,
or without Debian's ``chromium`` and ``chromedriver``, the tests skip with a
message -- unless ``TBAL_BROWSER_REQUIRED`` is set (``make test`` sets it), when
they fail instead.
"""

from __future__ import annotations

import functools
import http.server
import os
import re
import shutil
import tempfile
import threading
import time
import urllib.parse
import urllib.request
from pathlib import Path

import pytest

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[2]
HTML = Path(os.environ.get("TBAL_BOOK_HTML", ROOT / "_build" / "html")).resolve()
SCREENSHOTS = HTML.parent / "screenshots"
REQUIRED = bool(os.environ.get("TBAL_BROWSER_REQUIRED", ""))
CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-dev-shm-usage",
    "--window-size=1280,900",
]
PAGE_TIMEOUT_S = 30.0


def _pages() -> list[str]:
    if not HTML.is_dir():
        return []
    skip = ("_static", "_sources", "_images", "_downloads")
    return sorted(
        p.relative_to(HTML).as_posix()
        for p in HTML.rglob("*.html")
        if not p.relative_to(HTML).parts[0] in skip
    )


PAGES = _pages()


def _missing(reason: str) -> None:
    if REQUIRED:
        pytest.fail(reason, pytrace=False)
    pytest.skip(reason)


@pytest.fixture(scope="module")
def server():
    """A local web server for the build folder; yields its base URL."""
    if not (HTML / "index.html").is_file() and not PAGES:
        _missing(f"no rendered book in {HTML}: run `make book` (or set TBAL_BOOK_HTML)")

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args: object) -> None:
            pass

    handler = functools.partial(Quiet, directory=str(HTML))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    httpd.shutdown()
    httpd.server_close()


@pytest.fixture(scope="module")
def driver():
    """Headless Debian chromium through chromedriver, with a fresh profile."""
    chromium = shutil.which("chromium")
    chromedriver = shutil.which("chromedriver")
    if not chromium or not chromedriver:
        _missing("needs Debian's chromium and chromedriver: "
                 "apt-get install -y chromium chromium-driver")
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    profile = tempfile.mkdtemp(prefix="tbal-chromium-")
    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for flag in CHROMIUM_FLAGS:
        options.add_argument(flag)
    options.add_argument(f"--user-data-dir={profile}")
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    drv = webdriver.Chrome(options=options, service=Service(executable_path=chromedriver))
    drv.set_page_load_timeout(PAGE_TIMEOUT_S)
    drv.set_script_timeout(PAGE_TIMEOUT_S)
    yield drv
    drv.quit()
    shutil.rmtree(profile, ignore_errors=True)


_WAIT_READY = """
const done = arguments[arguments.length - 1];
function mathjax() {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
    MathJax.startup.promise.then(() => done("ok"), (e) => done("MathJax failed: " + e));
  } else {
    done(window.MathJax ? "MathJax did not start" : "no MathJax");
  }
}
document.querySelectorAll('img[loading="lazy"]').forEach((i) => { i.loading = "eager"; });
if (document.readyState === "complete") { mathjax(); }
else { window.addEventListener("load", mathjax); }
"""

_INSPECT = """
const skip = new Set(["PRE", "CODE", "SCRIPT", "STYLE", "TEXTAREA", "MJX-CONTAINER", "NOSCRIPT"]);
const raw = [];
const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
for (let n = walker.nextNode(); n; n = walker.nextNode()) {
  let p = n.parentElement, inside = false;
  while (p) {
    if (skip.has(p.tagName) || p.classList.contains("highlight")) { inside = true; break; }
    p = p.parentElement;
  }
  if (!inside && /\\$\\$|\\\\\\(|\\\\\\[/.test(n.textContent)) raw.push(n.textContent.trim().slice(0, 80));
}
const math = Array.from(document.querySelectorAll(".math"));
const [mainColumn, tolerance] = arguments;
const column = document.querySelector(mainColumn);
const wide = [];
if (column && column.scrollWidth > column.clientWidth + tolerance) {  // what sticks out, outermost
  const right = column.getBoundingClientRect().right + tolerance;
  for (const e of column.querySelectorAll("*")) {
    if (e.getBoundingClientRect().right > right && !wide.some((w) => w.contains(e))) {
      let clipped = false;
      for (let p = e.parentElement; p && p !== column; p = p.parentElement) {
        if (getComputedStyle(p).overflowX !== "visible") { clipped = true; break; }
      }
      if (!clipped) wide.push(e);
    }
  }
}
const lists = Array.from(document.querySelectorAll(".tbal-longlist table.dataTable[id]"))
  .filter((t) => t.closest(".dt-scroll-body") && !t.closest(".dtsp-panesContainer"))
  .map((t) => {
    const body = t.closest(".dt-scroll-body");
    return [t.id, body.scrollWidth, body.clientWidth];
  });
let h1 = document.querySelector("main h1, article h1, h1");
if (h1) {  // the heading's own words, without its section number and anchor link
  h1 = h1.cloneNode(true);
  h1.querySelectorAll(".section-number, .headerlink").forEach((e) => e.remove());
}
return {
  title: document.title,
  h1: h1 ? h1.textContent.replace(/[#¶]/g, "").replace(/\\s+/g, " ").trim() : "",
  images: Array.from(document.images).map((i) => [i.currentSrc || i.src, i.complete, i.naturalWidth]),
  raw_math: raw,
  math: math.length,
  math_untypeset: math.filter((m) => !m.querySelector("mjx-container")).map((m) => m.textContent.slice(0, 80)),
  mjx: document.querySelectorAll("mjx-container").length,
  tex_errors: Array.from(document.querySelectorAll("mjx-merror")).map((m) => m.getAttribute("data-mjx-error") || m.textContent),
  column: column ? [column.scrollWidth, column.clientWidth] : null,
  page_width: [document.documentElement.scrollWidth, document.documentElement.clientWidth],
  wide: wide.slice(0, 3).map((e) => `<${e.tagName.toLowerCase()} class="${e.className}">`
                                    + ` ${Math.round(e.getBoundingClientRect().width)} px wide`),
  lists: lists,
};
"""


#: the main content column of a page (sphinx-book-theme), and how far a page may stick out of it.
MAIN_COLUMN = ".bd-article-container"
OVERFLOW_TOLERANCE_PX = 3

# every long list (tbal.booktools.longlists) initialised: DataTables adds the class dataTable
_LISTS_PENDING = ("return document.querySelectorAll("
                  "'.tbal-longlist table[id]:not(.dataTable)').length;")


#: the plots of a page that are not numbered figures with a caption
_FIGURES = """
return Array.from(document.querySelectorAll("main img")).filter((img) => {
  if (!img.closest(".cell_output, .output")) return false;   // plots, not theme icons
  const fig = img.closest("figure");
  return !(fig && fig.querySelector("figcaption .caption-number"));
}).map((img) => (img.getAttribute("alt") || img.getAttribute("src") || "").slice(0, 60));
"""


def _wait_for_lists(driver) -> int:
    """Wait until the page's interactive tables are drawn; return how many are still pending."""
    deadline = time.monotonic() + PAGE_TIMEOUT_S
    pending = driver.execute_script(_LISTS_PENDING)
    while pending and time.monotonic() < deadline:
        time.sleep(0.1)
        pending = driver.execute_script(_LISTS_PENDING)
    return pending


def _open(driver, url: str) -> dict:
    driver.get_log("browser")  # drop what earlier pages logged
    driver.get(url)
    state = driver.execute_async_script(_WAIT_READY)
    pending = _wait_for_lists(driver)
    deadline = time.monotonic() + PAGE_TIMEOUT_S
    info = driver.execute_script(_INSPECT, MAIN_COLUMN, OVERFLOW_TOLERANCE_PX)
    while any(not ok for _, ok, _ in info["images"]) and time.monotonic() < deadline:
        time.sleep(0.1)
        info = driver.execute_script(_INSPECT, MAIN_COLUMN, OVERFLOW_TOLERANCE_PX)
    info["mathjax"] = state
    info["lists_pending"] = pending
    info["console"] = [e for e in driver.get_log("browser") if e.get("level") == "SEVERE"]
    info["bare_figures"] = driver.execute_script(_FIGURES)
    return info


#: what :func:`test_page_renders` saw of each page, for the later tests of the same page
#: (each page is opened once for both checks).
_OPENED: dict[str, dict] = {}


def _bare_title(title: str) -> str:
    """A page title without its section number ("1.2. Wind" -> "Wind")."""
    return re.sub(r"^\d+(\.\d+)*\.?\s+", "", " ".join(title.split()))


def _source_has_math(page: str) -> bool:
    text = (HTML / page).read_text(encoding="utf-8", errors="replace")
    return bool(re.search(r'class="[^"]*\bmath\b', text))


def _overflow_problems(info: dict) -> list[str]:
    """What is wider than the main column at the 1280 px window (see :data:`CHROMIUM_FLAGS`)."""
    problems = []
    tol = OVERFLOW_TOLERANCE_PX
    if info["lists_pending"]:
        problems.append(f"{info['lists_pending']} interactive table(s) never drawn")
    if info["column"] and info["column"][0] > info["column"][1] + tol:
        problems.append(f"main column ({MAIN_COLUMN}) overflows: scrollWidth {info['column'][0]}"
                        f" > clientWidth {info['column'][1]}; too wide: {info['wide']}")
    if info["page_width"][0] > info["page_width"][1] + tol:
        problems.append(f"page scrolls sideways: {info['page_width'][0]}"
                        f" > {info['page_width'][1]} px")
    problems += [f"long list {tid} is wider than the column ({sw} > {cw} px): columns cut off"
                 for tid, sw, cw in info["lists"] if sw > cw + tol]
    return problems


@pytest.mark.parametrize("page", PAGES or ["(no build)"])
def test_page_renders(server, driver, page):
    """Each page: no console error, images loaded, math typeset, a title, nothing too wide."""
    info = _OPENED[page] = _open(driver, server + page)
    problems = []
    problems += [f"console: {e['message']}" for e in info["console"]]
    problems += [f"image not loaded: {src}" for src, ok, w in info["images"] if not ok or w == 0]
    problems += [f"raw math left: {t!r}" for t in info["raw_math"]]
    problems += [f"math not typeset: {t!r}" for t in info["math_untypeset"]]
    problems += [f"TeX error: {t!r}" for t in info["tex_errors"]]
    if _source_has_math(page):
        if info["mathjax"] != "ok":
            problems.append(f"page has math but {info['mathjax']}")
        elif info["mjx"] == 0:
            problems.append("page has math but no MathJax container")
    if not info["title"].strip():
        problems.append("page has no <title>")
    problems += _overflow_problems(info)
    if page not in ("genindex.html", "search.html") and not info["h1"]:
        problems.append("page has no heading (h1)")
    elif info["h1"] and not _bare_title(info["title"]).startswith(info["h1"][:40]):
        problems.append(f"title {info['title']!r} does not start with heading {info['h1']!r}")
    assert not problems, f"{page}:\n  " + "\n  ".join(problems)


@pytest.mark.parametrize("page", [p for p in PAGES if p.startswith("book/")] or ["(no build)"])
def test_figures_have_numbered_captions(server, driver, page):
    """Every plot a chapter shows is a numbered figure with a caption."""
    info = _OPENED.pop(page, None) or _open(driver, server + page)
    bare = info["bare_figures"]
    assert not bare, f"{page}: {len(bare)} figure(s) without a numbered caption: {bare}"


def test_landing_page_links_scorecard_and_errata(server, driver):
    """The landing page leads to the full scorecard and to the errata."""
    driver.get(_landing(server))
    hrefs = driver.execute_script(
        "return Array.from(document.querySelectorAll('main a')).map((a) => a.href);")
    for target in ("scorecard", "errata"):
        assert any(target in h for h in hrefs), f"the landing page has no link to the {target}"


_ROWS = """
const info = document.getElementById(arguments[0] + "_info");
const plain = document.querySelector("#" + arguments[0] + "-list details.tbal-plain-rows");
return {
  info: info ? info.textContent : "",
  plain: plain ? plain.querySelectorAll("table tbody tr").length : null,
};
"""


def _entries(text: str) -> tuple[int, int]:
    """(rows the search and filters leave, rows in all) from a DataTables info line.

    "Showing 1 to 10 of 1,076 entries" gives (1076, 1076), "Showing 1 to 5 of 5 entries
    (filtered from 1,076 total entries)" gives (5, 1076), a line that is neither (-1, -1).
    """
    match = re.search(r"of ([\d,]+) entr", text)
    if not match:
        return -1, -1
    left = int(match.group(1).replace(",", ""))
    total = re.search(r"filtered from ([\d,]+)", text)
    return left, int(total.group(1).replace(",", "")) if total else left


def _list_page(server: str, driver, page: str) -> None:
    if page not in PAGES:
        pytest.fail(f"the build has no {page}")
    driver.get(server + page)
    driver.execute_async_script(_WAIT_READY)
    assert not _wait_for_lists(driver), f"{page}: the interactive tables were never drawn"


def test_scorecard_search_box_narrows_the_rows(server, driver):
    """Typing in the scorecard list's search box leaves fewer rows; clearing it brings them back."""
    from selenium.webdriver.common.by import By

    _list_page(server, driver, "book/scorecard.html")
    table = "scorecard-rows"
    shown, total = _entries(driver.execute_script(_ROWS, table)["info"])
    assert shown == total > 100, f"the scorecard list starts with {shown} of {total} rows"
    first_item = driver.execute_script(
        f"return document.querySelector('#{table} tbody tr td:nth-child(3)').textContent;")
    box = driver.find_element(By.CSS_SELECTOR, f"#{table}_wrapper .dt-search input")
    box.send_keys(first_item)
    deadline = time.monotonic() + PAGE_TIMEOUT_S
    narrowed = (shown, total)
    while time.monotonic() < deadline:
        narrowed = _entries(driver.execute_script(_ROWS, table)["info"])
        if narrowed[0] != shown:
            break
        time.sleep(0.1)
    assert 0 < narrowed[0] < total and narrowed[1] == total, (
        f"searching for {first_item!r} left {narrowed[0]} of {narrowed[1]} rows")
    box.clear()
    box.send_keys(" ")  # clear() sends no key event; a blank search is no search
    deadline = time.monotonic() + PAGE_TIMEOUT_S
    while _entries(driver.execute_script(_ROWS, table)["info"])[0] != total:
        assert time.monotonic() < deadline, "clearing the search did not bring the rows back"
        time.sleep(0.1)


def test_chapter_link_opens_the_scorecard_on_its_rows(server, driver):
    """A chapter's link to its rows opens the scorecard list searched for exactly those rows."""
    from selenium.webdriver.common.by import By

    page = "book/r1/s3_mass_characteristics.html"
    if page not in PAGES:
        pytest.fail(f"the build has no {page}")
    driver.get(server + page)
    driver.execute_async_script(_WAIT_READY)
    links = driver.find_elements(By.CSS_SELECTOR, "main a[href*='scorecard.html?search=']")
    target = [a for a in links if a.text == "R1 VII"]
    assert target, f"{page} links none of its tables to the scorecard: {[a.text for a in links]}"
    driver.get(target[0].get_attribute("href"))
    driver.execute_async_script(_WAIT_READY)
    assert not _wait_for_lists(driver), "the scorecard's interactive tables were never drawn"
    rows = _csv_rows(driver, "scorecard.csv")
    expected = sum(1 for r in rows if r["report"] == "R1" and r["table"] == "VII")
    deadline = time.monotonic() + PAGE_TIMEOUT_S
    left = (-1, -1)
    while time.monotonic() < deadline:
        left = _entries(driver.execute_script(_ROWS, "scorecard-rows")["info"])
        if left[0] == expected:
            break
        time.sleep(0.1)
    assert 0 < expected == left[0] < left[1], (
        f"the link left {left[0]} of {left[1]} rows; R1 VII has {expected}")


def _csv_rows(driver, csv_name: str) -> list[dict]:
    """The rows of the CSV file the current page links as ``csv_name``."""
    import csv
    import io

    hrefs = driver.execute_script(
        "return Array.from(document.querySelectorAll('main a.download')).map((a) => a.href);")
    links = [h for h in hrefs if h.split("?")[0].endswith("/" + csv_name)]
    assert links, f"the page links no {csv_name} (download links: {hrefs})"
    with urllib.request.urlopen(links[0], timeout=10) as resp:
        assert resp.status == 200
        return list(csv.DictReader(io.StringIO(resp.read().decode("utf-8"))))


#: the long lists and the CSV file each page links for them.
LISTS = [
    ("book/scorecard.html", "scorecard-rows", "scorecard.csv"),
    ("book/scorecard.html", "scorecard-outside", "outside-agreement.csv"),
    ("book/calibrations.html", "calibrations-list", "calibrations.csv"),
    ("book/errata.html", "errata-list", "errata.csv"),
]


@pytest.mark.parametrize("page,table,csv_name", LISTS, ids=[t for _, t, _ in LISTS])
def test_long_list_holds_every_row_of_its_csv(server, driver, page, table, csv_name):
    """A list shows as many rows as the CSV its page links, and its plain copy as many."""
    _list_page(server, driver, page)
    data = _csv_rows(driver, csv_name)
    assert data and len(data[0]) > 3, f"{csv_name} has no rows or too few columns"
    assert all(None not in r and None not in r.values() for r in data), f"{csv_name} is ragged"
    state = driver.execute_script(_ROWS, table)
    shown, total = _entries(state["info"])
    assert shown == total == len(data), (
        f"{page} {table}: the list holds {total} rows, {csv_name} {len(data)}")
    if state["plain"] is not None:  # a list whose rows the page holds in no other plain copy
        assert state["plain"] == len(data), (
            f"{table}: the plain copy holds {state['plain']} rows, {csv_name} {len(data)}")


def _search_hits(server: str, driver, query: str) -> list[str]:
    """The pages the book's search page lists for a query (their addresses)."""
    driver.get(server + "search.html?q=" + urllib.parse.quote(query))
    deadline = time.monotonic() + PAGE_TIMEOUT_S
    hits: list[str] = []
    while time.monotonic() < deadline:
        hits = driver.execute_script(
            "return Array.from(document.querySelectorAll('#search-results li a'))"
            ".map((a) => a.href);")
        done = driver.execute_script(
            "const s = document.querySelector('#search-results p.search-summary');"
            "return !!(s && s.textContent.trim());")
        if done:  # Sphinx lists its results one by one and writes the summary after the last
            break
        time.sleep(0.2)
    return hits


def test_site_search_finds_a_row_deep_in_the_scorecard(server, driver):
    """The book's search finds the scorecard page by a word of a row in the middle of its list."""
    if "search.html" not in PAGES:
        pytest.fail("the build has no search.html")
    _list_page(server, driver, "book/scorecard.html")
    rows = _csv_rows(driver, "scorecard.csv")
    explained = [r for r in rows[len(rows) // 2:] if r["explanation"].strip()]
    assert explained, "no row in the second half of the scorecard has an explanation"
    word = max(re.findall(r"[A-Za-z]{6,}", explained[0]["explanation"]), key=len)
    hits = _search_hits(server, driver, word)
    assert any("book/scorecard.html" in h for h in hits), (
        f"searching for {word!r} (row {explained[0]['item']!r}) does not find the scorecard:"
        f" {hits}")


def test_search_finds_tether(server, driver):
    """The search page lists at least one page for "tether"."""
    if "search.html" not in PAGES:
        pytest.fail("the build has no search.html")
    driver.get(server + "search.html?q=tether")
    deadline = time.monotonic() + PAGE_TIMEOUT_S
    hits = []
    while time.monotonic() < deadline:
        hits = driver.execute_script(
            "return Array.from(document.querySelectorAll('#search-results li a'))"
            ".map((a) => a.textContent);"
        )
        if hits:
            break
        time.sleep(0.2)
    errors = [e["message"] for e in driver.get_log("browser") if e.get("level") == "SEVERE"]
    assert hits, f"search for 'tether' found nothing (console: {errors})"
    assert not errors, errors


def _landing(server: str) -> str:
    """The landing page: the target of index.html's redirect (no race with the refresh)."""
    index = HTML / "index.html"
    if not index.is_file():
        return server + PAGES[0]
    match = re.search(r'http-equiv="Refresh" content="0; url=([^"]+)"', index.read_text())
    return server + (match.group(1) if match else "index.html")


def test_screenshots(server, driver):
    """Screenshots of the landing page, the first chapter of each report and the scorecard."""
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    shots = {"landing": _landing(server)}
    driver.get(shots["landing"])
    links = driver.execute_script(  # the table of contents, in reading order
        "return Array.from(document.querySelectorAll('nav a.reference.internal'))"
        ".map((a) => a.href);"
    )
    order = [u[len(server):].split("#")[0] for u in links if u.startswith(server)]
    order += PAGES  # pages the navigation does not list come last
    for report in sorted({p.split("/")[1] for p in PAGES if re.match(r"book/r\d/", p)}):
        first = next(p for p in order if p.startswith(f"book/{report}/") and p in PAGES)
        shots[report] = server + first
    if "book/scorecard.html" in PAGES:
        shots["scorecard"] = server + "book/scorecard.html"
    for name, url in shots.items():
        _open(driver, url)
        height = driver.execute_script("return document.documentElement.scrollHeight")
        driver.set_window_size(1280, max(900, min(int(height), 16000)))  # the whole page
        path = SCREENSHOTS / f"{name}.png"
        try:
            assert driver.save_screenshot(str(path)), f"could not save {path}"
        finally:
            driver.set_window_size(1280, 900)
        assert path.stat().st_size > 10_000, f"{path} looks empty"


def test_server_serves_the_book(server):
    """The fixture's server answers on the loopback address."""
    with urllib.request.urlopen(_landing(server), timeout=10) as resp:
        assert resp.status == 200
