"""The reference site: built once with ``mkdocs build --strict``, then checked as files and in
headless Chromium with every request to another host blocked.

The build uses every notebook in ``notebooks/``; a notebook that a docstring links to but
that does not exist yet gets a small stand-in (math in Markdown, a SymPy result, a figure),
so the API pages' links resolve and the pipeline is exercised end to end.  The benchmark
page is built from a fixture results file written here.  One worker builds; with
``pytest -n 2`` the other waits for it and reuses the result.
"""

from __future__ import annotations

import fcntl
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import time
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urljoin, urlsplit

import nbformat
import pytest

# With `pytest --dist loadgroup` every test of the built site runs on one worker, which builds
# once and visits every page once (conftest's `every_page`), but ProperDocs' build ("properdocs"),
# which goes to the other; the lock in `built` keeps it to one build. (On the other worker the
# figures' site tests gained nothing: the browser pages of both compete for the same two cores.)
pytestmark = pytest.mark.xdist_group("site")

ROOT = Path(__file__).resolve().parents[1]
MKDOCS = [sys.executable, "-m", "mkdocs"]
LINKED_NOTEBOOK = re.compile(r"\.\./notebooks/([0-9A-Za-z_]+\.ipynb)")
LOOPBACK = re.compile(r"^(localhost|127(\.\d{1,3}){3}|\[::1\])$")

BENCHMARKS = {
    "date": "2026-01-01T00:00:00+00:00",
    "python": "3.12.0",
    "numpy": "2.0.0",
    "scipy": "1.14.0",
    "tangents": [
        {"n": 1000, "ours_s": 4.0e-5, "scipy_s": 2.0e-4, "ratio": 0.2},
        {"n": 10000, "ours_s": 3.0e-4, "scipy_s": 1.5e-3, "ratio": 0.2},
        {"n": 100000, "ours_s": 4.0e-3, "scipy_s": 1.6e-2, "ratio": 0.25},
    ],
    "evaluation": [
        {"n": 1000, "samples": 10**7, "ours_s": 0.13, "scipy_s": 0.17, "ratio": 0.76},
        {"n": 100000, "samples": 10**7, "ours_s": 0.14, "scipy_s": 0.16, "ratio": 0.87},
    ],
    "derivation": [{"n": 5, "seconds": 0.14}, {"n": 50, "seconds": 0.25}],
    "slider": {"app": "NaturalSplineApp", "median_ms": 12.5, "samples": 50},
}


# --------------------------------------------------------------------------- the build


def package_dir() -> Path:
    spec = importlib.util.find_spec("cubic_curves")
    return Path(next(iter(spec.submodule_search_locations)))


def linked_notebooks() -> set[str]:
    """Notebook names the package's docstrings link to."""
    return {
        name
        for path in package_dir().rglob("*.py")
        for name in LINKED_NOTEBOOK.findall(path.read_text(encoding="utf-8"))
    }


def stand_in(name: str) -> nbformat.NotebookNode:
    """A small notebook with what a lecture page has: math, a derived result, a figure."""
    v4 = nbformat.v4
    nb = v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3"}
    nb.cells = [
        v4.new_markdown_cell(
            f"# Stand-in for {name}\n\n"
            "A segment $Q(u) = U M G$ with $U = [u^3\\; u^2\\; u\\; 1]$ solves\n\n"
            "$$\nP'_{i-1} + 4 P'_i + P'_{i+1} = 3\\,(P_{i+1} - P_{i-1})\n$$\n\n"
            "See the [errata](../errata.md)."
        ),
        v4.new_code_cell(
            "from cubic_curves.symbolic import Named, hermite_matrix\nNamed('M', hermite_matrix())"
        ),
        v4.new_code_cell(
            "%matplotlib inline\n"
            "import matplotlib.pyplot as plt\n"
            "import numpy as np\n"
            "from cubic_curves.numeric import natural_spline\n"
            "curve = natural_spline([[0, 0], [1, 2], [3, 2], [4, 0]])\n"
            "xy = curve(np.linspace(0, 3, 100))\n"
            "plt.plot(xy[:, 0], xy[:, 1], lw=3);"
        ),
    ]
    return nb


def prepare_notebooks(folder: Path) -> list[str]:
    """The project's notebooks, plus a stand-in for each linked one not written yet."""
    folder.mkdir(parents=True, exist_ok=True)
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        shutil.copy2(path, folder / path.name)
    missing = sorted(linked_notebooks() - {p.name for p in folder.glob("*.ipynb")})
    for name in missing:
        nbformat.write(stand_in(name), folder / name)
    return missing


def build_editions(generator: list[str], site: Path, env: dict) -> tuple[int, str]:
    """English into ``site``, then the Danish edition into ``site/da`` (its notebooks are
    notebooks/da, named by mkdocs.da.yml), as `make site` does: the English build empties its
    folder. The first non-zero return code, and both builds' logs."""
    log, returncode = "", 0
    for config, folder in (("mkdocs.yml", site), ("mkdocs.da.yml", site / "da")):
        done = subprocess.run(
            [*generator, "build", "--strict", "-f", config, "-d", str(folder)],
            cwd=ROOT,
            env=env,
            capture_output=True,
            text=True,
            timeout=600,
        )
        log += f"{config}:\n" + done.stdout[-20000:] + done.stderr[-20000:]
        returncode = returncode or done.returncode
    return returncode, log


def build(out: Path) -> dict:
    notebooks, site = out / "notebooks", out / "site"
    stand_ins = prepare_notebooks(notebooks)
    results = out / "results.json"
    results.write_text(json.dumps(BENCHMARKS), encoding="utf-8")
    env = {
        **os.environ,
        "CUBIC_CURVES_SITE_NOTEBOOKS": str(notebooks),
        "CUBIC_CURVES_SITE_BENCHMARKS": str(results),
        "NO_MKDOCS_2_WARNING": "1",
    }
    start = time.monotonic()
    returncode, log = build_editions(MKDOCS, site, env)
    return {
        "site": str(site),
        "notebooks": str(notebooks),
        "stand_ins": stand_ins,
        "returncode": returncode,
        "log": log,
        "seconds": time.monotonic() - start,
    }


@pytest.fixture(scope="session")
def built(tmp_path_factory) -> dict:
    """Build once for all xdist workers: the first takes the lock and builds, the rest reuse."""
    base = tmp_path_factory.getbasetemp()
    # Under xdist every worker's basetemp sits in one folder of this run; share that one.
    shared = (base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base) / "site-build"
    shared.mkdir(exist_ok=True)
    record = shared / "build.json"
    with open(shared / "lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not record.exists():
            record.write_text(json.dumps(build(shared)), encoding="utf-8")
    result = json.loads(record.read_text(encoding="utf-8"))
    assert result["returncode"] == 0, f"mkdocs build --strict failed:\n{result['log']}"
    return result


@pytest.fixture(scope="session")
def site(built) -> Path:
    return Path(built["site"])


def pages(site: Path) -> list[Path]:
    return sorted(site.rglob("*.html"))


def url_of(site: Path, page: Path) -> str:
    relative = page.relative_to(site).as_posix()
    return relative[: -len("index.html")] if relative.endswith("index.html") else relative


# ------------------------------------------------------------- external loads, as files


class _Loads(HTMLParser):
    """Collects from one HTML file: URLs a browser would load, anchors, inline CSS and JS."""

    LOADING = {
        ("script", "src"), ("link", "href"), ("img", "src"), ("img", "srcset"),
        ("iframe", "src"), ("source", "src"), ("source", "srcset"), ("video", "src"),
        ("video", "poster"), ("audio", "src"), ("embed", "src"), ("object", "data"),
        ("input", "src"), ("track", "src"), ("image", "href"), ("use", "href"),
    }  # fmt: skip

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.loads: list[str] = []
        self.anchors: list[str] = []
        self.css: list[str] = []
        self.js: list[str] = []
        self._inline: str | None = None

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if value is None:
                continue
            if (tag, name) in self.LOADING and name == "srcset":
                self.loads += [part.split()[0] for part in value.split(",") if part.strip()]
            elif (tag, name) in self.LOADING:
                self.loads.append(value.strip())
            elif tag == "a" and name == "href":
                self.anchors.append(value)
            elif name == "style":
                self.css.append(value)
            elif tag == "meta" and name == "content" and "url=" in value.lower():
                self.loads.append(value.lower().split("url=", 1)[1])
        if tag in ("style", "script") and not dict(attrs).get("src"):
            self._inline = tag

    def handle_endtag(self, tag):
        if tag == self._inline:
            self._inline = None

    def handle_data(self, data):
        if self._inline == "style":
            self.css.append(data)
        elif self._inline == "script":
            self.js.append(data)


CSS_LOADS = re.compile(r"""url\(\s*['"]?([^'")\s]+)|@import\s+(?:url\()?\s*['"]([^'"]+)""")
JS_LOADS = re.compile(
    r"""(?:fetch|import|importScripts|Worker|SharedWorker|EventSource|WebSocket|sendBeacon)\s*\(\s*[`'"]([^`'"]+)"""
    r"""|\bfrom\s*[`'"]([^`'"]+)"""
    r"""|\.(?:src|href)\s*=\s*[`'"]([^`'"]+)"""
    r"""|\.open\(\s*[`'"][A-Z]+[`'"]\s*,\s*[`'"]([^`'"]+)"""
)


def external(url: str) -> bool:
    """Whether a browser would go to another host for this URL (http(s) or //host)."""
    url = url.strip()
    if not (url.startswith("//") or re.match(r"(?i)^(https?|wss?):", url)):
        return False
    host = urlsplit(url if not url.startswith("//") else "http:" + url).hostname or ""
    return not LOOPBACK.match(host)


def css_loads(text: str) -> list[str]:
    return [a or b for a, b in CSS_LOADS.findall(text)]


def js_loads(text: str) -> list[str]:
    return [next(g for g in groups if g) for groups in JS_LOADS.findall(text)]


def external_loads(path: Path) -> list[str]:
    """External URLs that loading this HTML, CSS or JS file would request."""
    text = path.read_text(encoding="utf-8", errors="replace")
    if path.suffix == ".css":
        urls = css_loads(text)
    elif path.suffix == ".js":
        urls = js_loads(text)
    else:
        parser = _Loads()
        parser.feed(text)
        urls = parser.loads + [u for css in parser.css for u in css_loads(css)]
        urls += [u for js in parser.js for u in js_loads(js)]
    return [url for url in urls if external(url)]


def test_scanner_finds_every_kind_of_external_load(tmp_path):
    page = tmp_path / "page.html"
    page.write_text(
        '<link rel="stylesheet" href="https://fonts.example.org/css">'
        '<script src="//cdn.example.org/require.js"></script>'
        '<img srcset="a.png 1x, https://img.example.org/b.png 2x">'
        '<div style="background: url(https://bg.example.org/x.png)"></div>'
        "<style>@import 'https://css.example.org/a.css';</style>"
        "<script>fetch('https://api.example.org/x')</script>"
        '<a href="https://anchor.example.org/">not a load</a>'
        '<script src="http://127.0.0.1:8000/local.js"></script>'
        '<img src="data:image/png;base64,AAAA">'
    )
    css = tmp_path / "a.css"
    css.write_text("@font-face{src:url('https://font.example.org/f.woff2')}")
    js = tmp_path / "a.js"
    js.write_text(
        "import x from 'https://esm.example.org/x.js'; s.src = \"https://s.example.org/s.js\";"
        " xhr.open('GET', 'https://xhr.example.org/'); const ns = 'http://www.w3.org/2000/svg';"
    )
    hosts = [urlsplit(u if not u.startswith("//") else "http:" + u).hostname for u in
             external_loads(page) + external_loads(css) + external_loads(js)]  # fmt: skip
    assert sorted(hosts) == sorted(
        ["fonts.example.org", "cdn.example.org", "img.example.org", "bg.example.org",
         "css.example.org", "api.example.org", "font.example.org", "esm.example.org",
         "s.example.org", "xhr.example.org"]
    )  # fmt: skip


def test_no_file_of_the_site_loads_anything_from_another_host(site):
    files = [p for p in site.rglob("*") if p.suffix in (".html", ".css", ".js")]
    assert len(files) > 10
    found = {str(p.relative_to(site)): urls for p in files if (urls := external_loads(p))}
    assert found == {}


def test_pages_link_to_no_other_site(site):
    found = {}
    for page in pages(site):
        parser = _Loads()
        parser.feed(page.read_text(encoding="utf-8"))
        if urls := [url for url in parser.anchors if external(url)]:
            found[url_of(site, page)] = urls
    assert found == {}


def test_every_local_link_and_image_resolves(site):
    broken = []
    for page in pages(site):
        parser = _Loads()
        parser.feed(page.read_text(encoding="utf-8"))
        for url in parser.anchors + parser.loads:
            parts = urlsplit(url)
            if parts.scheme or parts.netloc or not parts.path:
                continue
            target = Path(unquote(urljoin("/" + url_of(site, page), parts.path)).lstrip("/"))
            target = site / target
            if target.is_dir():
                target = target / "index.html"
            if not target.exists():
                broken.append(f"{url_of(site, page)} -> {url}")
    assert broken == []


# ------------------------------------------------------------------ content, as files


def test_every_notebook_is_a_page_in_the_nav(built, site):
    names = sorted(p.stem for p in Path(built["notebooks"]).glob("*.ipynb"))
    assert names, "no notebooks were built"
    home = (site / "index.html").read_text(encoding="utf-8")
    for name in names:
        assert (site / "notebooks" / name / "index.html").exists(), name
        assert f'href="notebooks/{name}/"' in home, f"{name} is not in the navigation"


def test_api_entries_link_to_the_pages_that_derive_them(site):
    for module in ("numeric", "symbolic"):
        html = (site / "api" / module / "index.html").read_text(encoding="utf-8")
        targets = set(re.findall(r'href="\.\./\.\./notebooks/([^/"#]+)/', html))
        assert targets, f"api/{module} links to no notebook page"
        assert {f"{t}.ipynb" for t in targets} <= linked_notebooks()


def test_no_page_carries_a_widget_or_a_widget_script(site):
    markers = ("widget-view+json", "widget-state+json", "@jupyter-widgets", 'type="range"',
               "require.js", "requirejs")  # fmt: skip
    found = {
        url_of(site, page): [m for m in markers if m in page.read_text(encoding="utf-8")]
        for page in pages(site)
    }
    assert {page: hits for page, hits in found.items() if hits} == {}


def test_notebook_pages_show_no_markup_as_text(site):
    shown = {
        url_of(site, page): text.count("&lt;style")
        for page in sorted((site / "notebooks").glob("*/index.html"))
        if "&lt;style" in (text := page.read_text(encoding="utf-8"))
    }
    assert shown == {}


def test_performance_page_is_built_from_the_results_file(site):
    html = (site / "performance" / "index.html").read_text(encoding="utf-8")
    tables = re.findall(r"<table>.*?</table>", html, flags=re.S)
    sections = [key for key, value in BENCHMARKS.items() if isinstance(value, list | dict)]
    assert len(tables) == len(sections)
    for table, key in zip(tables, sections, strict=True):
        rows = BENCHMARKS[key] if isinstance(BENCHMARKS[key], list) else [BENCHMARKS[key]]
        assert table.count("<tr>") == len(rows) + 1, key
    assert "0.76×" in html and "0.87×" in html  # the fixture's evaluation ratios
    assert "12.5 ms" in html
    images = re.findall(r'<img[^>]+src="([^"]+\.png)"', html)
    assert len(images) == 3  # tangents, evaluation and derivation are measured over n


# ------------------------------------------------------------------------ in Chromium

# What an interactive control looks like on a page: sliders, ipywidgets' DOM, widget outputs.
WIDGET_SELECTORS = (
    "input[type=range]",
    ".widget-slider",
    ".jupyter-widgets",
    ".widget-box",
    '[data-mime-type*="widget"]',
)

# A page laid out for good: the site's math typeset (Markdown pages: MathJax's startup promise;
# notebook pages: mkdocs-jupyter's queue of its own, which may end well after the load on a busy
# machine), its fonts in and two frames drawn (a11y.js marks the boxes that scroll in one). A
# bracket measured before its font has loaded sits at the wrong height; a point found before the
# math above it is typeset may have moved when the pointer presses it.
SETTLED = """async () => {
  if (window.MathJax && MathJax.startup) await MathJax.startup.promise;
  if (window.mkdocsJupyterMathJax) await window.mkdocsJupyterMathJax.refresh();
  if (window.MathJax && MathJax.startup) await MathJax.startup.promise;
  await document.fonts.ready;
  await new Promise(done => requestAnimationFrame(() => requestAnimationFrame(done)));
  // Transitions under way end first (the phone's drawer fades its sections after a resize):
  // halfway, a text's colour is not the one it settles at.
  const ending = document.getAnimations().filter(a => a.effect?.getTiming().iterations < Infinity);
  await Promise.all(ending.map(a => a.finished.catch(() => {})));
}"""

PAGE_REPORT = """async () => {
  await (SETTLED)();
  const content = document.querySelector('.md-content');
  // The text a reader sees: visible text nodes outside code and typeset math.
  const parts = [];
  const walker = document.createTreeWalker(content, NodeFilter.SHOW_TEXT);
  while (walker.nextNode()) {
    const parent = walker.currentNode.parentElement;
    if (!parent || parent.closest('pre, code, mjx-container, script, style')) continue;
    if (parent.checkVisibility()) parts.push(walker.currentNode.textContent);
  }
  const text = parts.join(' ');
  const math = [...content.querySelectorAll('.arithmatex, .jp-RenderedLatex')];
  const start = n => n.textContent.slice(0, 80);
  return {
    math: math.length,
    untypeset: math.filter(n => !n.querySelector('mjx-container')).map(start),
    typeset: content.querySelectorAll('mjx-container').length,
    tex_errors: [...content.querySelectorAll('mjx-merror')].map(start),
    // TeX that Markdown ate the delimiters of still shows its commands: \\qquad, \\dots, _{.
    leftover_tex: (text.match(/\\\\(?:[a-zA-Z]{2,}|[,;!])|[_^]\\{/g) || []).slice(0, 5),
    raw_tex: ['$$', '\\\\(', '\\\\)', '\\\\[', '\\\\]', '\\\\begin{'].filter(s => text.includes(s)),
    // The navigation and the table of contents show headings as text: no TeX there either.
    nav_tex: [...document.querySelectorAll('.md-nav__link')].map(n => n.textContent.trim())
      .filter(t => /[$]|\\\\[()\\[\\]]/.test(t)).slice(0, 5),
    // A bracket \\left[ … \\right] and its matrix must start at the same height.
    misaligned: [...content.querySelectorAll('mjx-mo > mjx-stretchy-v')].filter(bracket => {
      const table = bracket.parentElement.parentElement.querySelector(':scope > mjx-mtable');
      if (!table) return false;
      return Math.abs(bracket.getBoundingClientRect().top - table.getBoundingClientRect().top) > 3;
    }).length,
    images: [...document.images].map(
      i => ({src: i.src.slice(0, 80), ok: i.complete && i.naturalWidth > 0})),
    // Live figures bring their own native controls; any other control is a dead widget.
    controls: [...document.querySelectorAll(WIDGETS)].filter(
      e => !e.closest('[data-cubic-figure]')).length,
  };
}""".replace("WIDGETS", repr(", ".join(WIDGET_SELECTORS))).replace("SETTLED", SETTLED)


def local_context(browser, **options):
    """A browser context (1280 x 900 unless ``viewport`` says) that aborts every request to
    another host; the URLs it aborted are in its ``external`` list."""
    context = browser.new_context(**{"viewport": {"width": 1280, "height": 900}, **options})
    context.external = []

    def route(route):
        if external(route.request.url):
            context.external.append(route.request.url)
            route.abort()
        else:
            route.continue_()

    context.route("**/*", route)
    return context


def visit(browser, url: str, width: int = 1280):
    """Open one page in a `local_context` of its own: (context, page, log). The log holds the
    page's console errors, failed requests, requests to other hosts and its status."""
    context = local_context(browser, viewport={"width": width, "height": 900})
    page = context.new_page()
    log = {"console": [], "failed": [], "external": context.external}
    page.on("console", lambda m: m.type == "error" and log["console"].append(m.text))
    page.on("pageerror", lambda e: log["console"].append(str(e)))
    page.on("requestfailed", lambda r: log["failed"].append(f"{r.url} {r.failure}"))
    page.on("response", lambda r: r.status >= 400 and log["failed"].append(f"{r.url} {r.status}"))
    response = page.goto(url, wait_until="load")
    log["status"] = response.status if response else None
    return context, page, log


def faults(log: dict) -> dict[str, list[str]]:
    """What went wrong on a visited page: its log's console errors, failed requests and
    requests to other hosts, those that are not empty."""
    return {kind: log[kind] for kind in ("console", "failed", "external") if log[kind]}


@pytest.mark.browser
def test_every_page_in_chromium(site, every_page):
    problems = {}
    for html in pages(site):
        path = url_of(site, html)
        report, log = every_page[path]["report"], every_page[path]["log"]
        found = []
        if html.name != "404.html" and log["status"] != 200:
            found.append(f"status {log['status']}")
        found += [f"console error: {text}" for text in log["console"]]
        found += [f"failed request: {text}" for text in log["failed"]]
        found += [f"request to another host: {url}" for url in log["external"]]
        found += [f"math not typeset: {text!r}" for text in report["untypeset"]]
        found += [f"TeX error: {text!r}" for text in report["tex_errors"]]
        found += [f"raw TeX in the text: {text!r}" for text in report["raw_tex"]]
        found += [f"TeX in the navigation: {text!r}" for text in report["nav_tex"]]
        found += [f"TeX left as text: {text!r}" for text in report["leftover_tex"]]
        if report["misaligned"]:
            found.append(f"{report['misaligned']} matrices shifted against their brackets")
        found += [f"image did not load: {i['src']}" for i in report["images"] if not i["ok"]]
        if report["controls"]:
            found.append(f"{report['controls']} widget controls")
        within = path.removeprefix("da/")  # the Danish pages have math where the English do
        expects_math = within in ("", "errata/") or within.startswith("notebooks/")
        if expects_math and not report["typeset"]:
            found.append("no typeset math")
        if found:
            problems[path or "/"] = found
    assert problems == {}


@pytest.mark.browser
def test_search_finds_tridiagonal(served):
    base, browser = served
    context, page, log = visit(browser, base)
    try:
        results = page.locator(".md-search-result__item")
        deadline = time.monotonic() + 20
        while not results.count() and time.monotonic() < deadline:
            # Typed key by key, as a reader does (Material listens to the keys); a query typed
            # before the search worker has read its index finds nothing, so type it again.
            box = page.locator("input.md-search__input")
            box.fill("")
            box.press_sequentially("tridiagonal")
            page.wait_for_timeout(500)
        assert results.count() > 0
        assert "tridiagonal" in results.first.inner_text().lower()
    finally:
        context.close()
    assert log["console"] == [] and log["external"] == []


# ------------------------------------------------------------------ the Danish edition

DANISH = "da"  # the Danish edition's folder in the site (mkdocs.da.yml's site_dir)
HTML_LANG = re.compile(r"<html\s[^>]*\blang=\"([^\"]+)\"")
SWITCHER = re.compile(r'<a href="([^"]*)" hreflang="([a-z]+)" class="md-select__link"')
GLOSSARY_ROW = re.compile(r"^\| ([^|]+?) \| ([^|]+?) \|", re.M)
FIELD = re.compile(r"\{[^}]*\}")  # a field of a figure's template, "{name}"


# What a figure shows in words: its text and the names of its parts (for a screen reader).
def edition(site: Path, page: Path) -> str:
    return DANISH if url_of(site, page).startswith(f"{DANISH}/") else "en"


def test_every_page_names_the_language_of_its_edition(site):
    languages = {
        url_of(site, page): HTML_LANG.search(page.read_text("utf-8")) for page in pages(site)
    }
    assert {url: found and found.group(1) for url, found in languages.items()} == {
        url_of(site, page): edition(site, page) for page in pages(site)
    }
    assert sum(url.startswith(f"{DANISH}/") for url in languages) >= 10


def test_each_edition_searches_in_its_own_language(site):
    for folder, language in ((site, "en"), (site / DANISH, "da")):
        index = json.loads((folder / "search" / "search_index.json").read_text("utf-8"))
        assert index["config"]["lang"] == [language]
        assert any(doc["location"].startswith("notebooks/") for doc in index["docs"])
    # lunr's Danish stemmer and stop words, served by the edition itself
    assert (site / DANISH / "assets" / "javascripts" / "lunr" / "min" / "lunr.da.min.js").exists()


def test_the_language_switcher_of_every_page_leads_to_both_editions(site):
    homes = {"en": site / "index.html", DANISH: site / DANISH / "index.html"}
    wrong = {}
    # The 404 pages are left out: MkDocs renders them for the server's root, "/" (absolute links).
    for page in (page for page in pages(site) if page.name != "404.html"):
        links = dict((lang, href) for href, lang in SWITCHER.findall(page.read_text("utf-8")))
        reached = {
            lang: (page.parent / href / "index.html").resolve() for lang, href in links.items()
        }
        if reached != {lang: home.resolve() for lang, home in homes.items()}:
            wrong[url_of(site, page)] = links
    assert wrong == {}


def test_the_danish_lectures_are_the_danish_notebooks_in_the_nav(site):
    names = sorted(path.stem for path in (ROOT / "notebooks" / DANISH).glob("*.ipynb"))
    assert len(names) == 6
    home = (site / DANISH / "index.html").read_text("utf-8")
    for name in names:
        page = (site / DANISH / "notebooks" / name / "index.html").read_text("utf-8")
        assert f'href="notebooks/{name}/"' in home, f"{name} is not in the Danish navigation"
        assert "setup_notebook" not in page  # the setup cell is removed from the page
    for reference in ("../api/numeric/", "../api/symbolic/"):
        assert f'href="{reference}"' in home  # the English API reference, one folder up


def test_the_glossary_pairs_the_same_terms_in_both_editions(site):
    def pairs(path: Path, danish_first: bool) -> set[tuple[str, str]]:
        rows = GLOSSARY_ROW.findall(path.read_text("utf-8"))[1:]  # below the header
        return {(b, a) if danish_first else (a, b) for a, b in rows}

    english = pairs(ROOT / "docs" / "glossary.md", danish_first=False)
    danish = pairs(ROOT / "docs-da" / "glossary.md", danish_first=True)
    assert len(english) >= 30 and english == danish
    for folder in (site, site / DANISH):
        assert (folder / "glossary" / "index.html").exists()


def test_the_checks_on_danish_pages_answer_in_danish(site):
    from cubic_curves.exercises.base import MESSAGES

    english, danish = (text.split(":")[0] for text in MESSAGES["unanswered"])
    for notebook in sorted((ROOT / "notebooks" / DANISH).glob("*.ipynb")):
        checks = notebook.read_text("utf-8").count(".check(answer)")
        html = (site / DANISH / "notebooks" / notebook.stem / "index.html").read_text("utf-8")
        assert checks >= 3 and html.count(danish) == checks and english not in html, notebook.name


def words(app, language: str) -> set[str]:
    """The words of a figure that its two languages do not share (a template's literal parts)."""
    english, danish = app.texts("en"), app.texts(DANISH)
    chosen = danish if language == DANISH else english
    return {
        piece.strip()
        for key in english
        if english[key] != danish[key]
        for piece in FIELD.split(chosen[key])
        if len(piece.strip()) >= 4
    }


@pytest.mark.browser
def test_danish_notebook_pages_mount_their_figures_in_danish(site, every_page):
    from cubic_curves.figures import Figure

    notebook_pages = sorted((site / DANISH / "notebooks").glob("*/index.html"))
    assert len(notebook_pages) == 6
    found = {}
    for html in notebook_pages:
        figures = []
        for figure in every_page[url_of(site, html)]["figures"]:  # as mounted, before a move
            app = Figure.apps[figure["app"]]
            danish = words(app, DANISH)
            english = {w for w in words(app, "en") if not any(w in d for d in danish)}
            figures.append(
                {
                    "lang": figure["lang"],
                    "mounted": figure["mounted"],
                    "danish words": bool({w for w in danish if w in figure["shown"]}),
                    "english words": sorted(w for w in english if w in figure["shown"]),
                }
            )
        found[html.parent.name] = figures
    expected = {"lang": DANISH, "mounted": True, "danish words": True, "english words": []}
    assert found == {name: [expected] * max(1, len(figures)) for name, figures in found.items()}


@pytest.mark.browser
def test_danish_search_finds_the_convex_hull(served):
    base, browser = served
    context, page, log = visit(browser, f"{base}{DANISH}/")
    try:
        results = page.locator(".md-search-result__item")
        deadline = time.monotonic() + 20
        while not results.count() and time.monotonic() < deadline:
            box = page.locator("input.md-search__input")
            box.fill("")
            box.press_sequentially("hylsteret")  # the Danish stemmer finds "hylster" too
            page.wait_for_timeout(500)
        assert results.count() > 0
        assert "hylster" in results.first.inner_text().lower()
    finally:
        context.close()
    assert log["console"] == [] and log["external"] == []
