"""The site for every reader: axe-core's audit of every page (both editions), alt text for every
image, speech for every formula, and what the page build does for them (the blockquote of a
notebook's first cell, the search index without TeX, the 404 page from any depth).

axe-core comes bundled with ``axe-playwright-python`` and runs offline. One browser, one
context: the pages are visited in turn on the session's one build (``test_site.built``).
"""

from __future__ import annotations

import re
import sys
from html.parser import HTMLParser
from pathlib import Path

import pytest

from tests import test_site
from tests.support.axe import axe_violations, serious
from tests.support.servers import free_port, running
from tests.test_site import SETTLED, local_context, pages, url_of

# test_site.py's fixtures: the session's one build (`served` and `every_page` are conftest's).
built, site = test_site.built, test_site.site
pytestmark = pytest.mark.xdist_group("site")

NO_ALT = "No description has been provided for this image"
SAMPLE = ("", "notebooks/03_natural_spline/", "api/numeric/")


def sample(site: Path) -> list[str]:
    """Home, a notebook page and an API page of each edition that the build has."""
    editions = [""] + [f"{p.parent.name}/" for p in site.glob("*/search/search_index.json")]
    return [e + path for e in editions for path in SAMPLE if (site / e / path).exists()]


def serious_violations(page) -> list[str]:
    return serious(axe_violations(page))


def audit(page, base: str, paths: list[str], widths: tuple[int, ...]) -> dict[str, list[str]]:
    """`serious_violations` of each page, opened and settled in turn, at each of ``widths`` (the
    page narrowed, not loaded again); pages with none are left out."""
    found = {}
    for path in paths:
        page.set_viewport_size({"width": widths[0], "height": 800})
        page.goto(base + path, wait_until="load")
        page.evaluate(SETTLED)
        for width in widths:
            page.set_viewport_size({"width": width, "height": 800})
            page.evaluate(SETTLED)  # two frames: the layout follows the width
            if serious := serious_violations(page):
                found[f"{path or '/'} at {width} px"] = serious
    return found


# ------------------------------------------------------------------------- the audit


@pytest.mark.browser
def test_axe_finds_nothing_serious_on_any_page(every_page):
    """On every page of both editions at 1280 px (test_site's one visit of each page; its
    requests to other hosts are test_site's check)."""
    assert len(every_page) > 20
    assert {path: seen["axe"] for path, seen in every_page.items() if seen["axe"]} == {}


@pytest.mark.browser
@pytest.mark.parametrize("scheme", ["light", "dark"])
def test_each_section_of_the_phones_navigation_drawer_passes_axe_opened(served, scheme):
    base, browser = served
    context = local_context(browser, viewport={"width": 390, "height": 800}, color_scheme=scheme)
    found = {}
    try:
        page = context.new_page()
        page.goto(base, wait_until="load")
        page.click('.md-header label[for="__drawer"]')
        sections = page.locator(".md-nav--primary > .md-nav__list > .md-nav__item--nested > label")
        assert sections.count() >= 3  # Lectures, Beyond the slides, API reference
        for index in range(sections.count()):
            section = sections.nth(index)
            name = section.inner_text().strip()
            section.click()
            page.evaluate(SETTLED)  # slid in
            found[name] = serious_violations(page)
            page.locator(f'label.md-nav__title[for="{section.get_attribute("for")}"]').click()
            page.evaluate(SETTLED)
    finally:
        context.close()
    assert found and {name: seen for name, seen in found.items() if seen} == {}


FAINT = """<!doctype html><html lang="en"><head><title>faint</title><style>
  body { background: #fff; color: #000 } .faint { color: #bbb }</style></head><body><main>
  <p>Readable, <span class="faint">and not</span>.</p>
  <pre><code><span class="faint">def</span> f(): <span class="faint">return</span> 1</code></pre>
  <pre><code><b>g</b> = <span class="faint">2</span></code></pre></main></body></html>"""


@pytest.mark.browser
def test_the_audit_finds_faint_text_and_faint_code_once_for_its_style(served):
    _, browser = served
    page = browser.new_page()
    try:
        page.set_content(FAINT)
        nodes = [
            node["target"][0]
            for violation in axe_violations(page)
            if violation["id"] == "color-contrast"
            for node in violation["nodes"]
        ]
        in_code = page.evaluate(
            "(found) => found.map((s) => !!document.querySelector(s).closest('pre'))", nodes
        )
    finally:
        page.close()
    assert sorted(in_code) == [False, True]  # the faint words, and one of the three faint tokens


@pytest.mark.browser
def test_axe_finds_nothing_serious_on_a_phone_and_a_laptop_in_the_dark(site, served):
    # Every page is audited at 1280 px and laid out at 390 px (test_site's one visit of each);
    # the sample is audited at both widths in the dark, where the colours change.
    base, browser = served
    context = local_context(browser, viewport={"width": 1280, "height": 800}, color_scheme="dark")
    try:
        page = context.new_page()
        found = audit(page, base, sample(site), widths=(1280, 390))
        # The scheme Material chose from the system's preference, not its default.
        page.goto(base, wait_until="load")
        chosen = page.evaluate("document.body.getAttribute('data-md-color-scheme')")
    finally:
        context.close()
    assert found == {}
    assert chosen == "slate"


# -------------------------------------------------------------------------- alt text


class _Images(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.alts: list[str | None] = []

    def handle_starttag(self, tag, attrs):
        if tag == "img":
            self.alts.append(dict(attrs).get("alt"))


def test_every_image_has_alt_text_of_its_own(built, site):
    # A stand-in notebook (tests/test_site.py) is a fixture of the build, not a page of the
    # course: its figure has no description to carry.
    stand_ins = {f"notebooks/{Path(name).stem}/" for name in built["stand_ins"]}
    missing, images = {}, 0
    for page in pages(site):
        parser = _Images()
        parser.feed(page.read_text(encoding="utf-8"))
        images += len(parser.alts)
        bad = [alt for alt in parser.alts if not (alt or "").strip() or alt == NO_ALT]
        if bad and url_of(site, page) not in stand_ins:
            missing[url_of(site, page)] = len(bad)
    assert missing == {}
    assert images > 10


def test_a_cells_alt_metadata_becomes_its_images_alt(site):
    html = (site / "notebooks" / "03_natural_spline" / "index.html").read_text(encoding="utf-8")
    assert 'alt="Two panels, the polynomial through all the points (grey, dashed)' in html


# ---------------------------------------------------------------------------- speech


def speech(browser, base: str, path: str) -> tuple[list[str], list[str]]:
    """The speech of the page's first formulas, and every request the page made."""
    context = local_context(browser)
    requests = []
    try:
        page = context.new_page()
        page.on("request", lambda r: requests.append(r.url))
        page.goto(base + path, wait_until="load")
        page.evaluate(SETTLED)
        spoken = page.evaluate(
            """[...document.querySelectorAll('.md-content mjx-container')].slice(0, 5)
                 .map(c => c.getAttribute('aria-label') || '')"""
        )
    finally:
        context.close()
    assert context.external == []
    return spoken, requests


@pytest.mark.browser
def test_formulas_are_spoken_in_english_offline(served):
    base, browser = served
    spoken, requests = speech(browser, base, "")
    # The home page's first formula, Q(u) = U M G, as MathJax's speech rules read it.
    assert (
        spoken[0] == "upper Q left parenthesis u right parenthesis equals upper U upper M upper G"
    )
    assert all(spoken)
    assert any(url.endswith("/sre/mathmaps/en.json") for url in requests)


@pytest.mark.browser
def test_formulas_are_spoken_in_danish_on_a_danish_page(served):
    base, browser = served
    spoken, requests = speech(browser, base, "da/notebooks/01_hermite_segment/")
    # Q(u) and 0 <= u <= 1, the page's first formulas, by the Danish speech rules.
    assert spoken[:2] == [
        "stort Q venstre parantes u højre parantes",
        "0 mindre end eller lig med u mindre end eller lig med 1",
    ]
    assert any(url.endswith("/sre/mathmaps/da.json") for url in requests)


# ------------------------------------------------------------ what the build does


def test_every_notebook_page_opens_with_its_blockquote(built, site):
    # The first cell's "> *Curves through points*, unit 1 of 6 …" (a stand-in has none).
    stand_ins = {f"notebooks/{Path(name).stem}/" for name in built["stand_ins"]}
    notebooks = [
        page
        for page in sorted(site.glob("**/notebooks/*/index.html"))
        if url_of(site, page) not in stand_ins
    ]
    assert len(notebooks) >= 12
    unquoted = {}
    for page in notebooks:
        text = page.read_text(encoding="utf-8")
        if "<p>&gt; " in text or "<blockquote>" not in text:
            unquoted[url_of(site, page)] = re.findall(r"<p>&gt; .{0,40}", text)[:1]
    assert unquoted == {}


def test_the_setup_cell_is_on_no_page(site):
    notebooks = sorted(site.glob("**/notebooks/*/index.html"))
    assert notebooks
    shown = [
        url_of(site, page)
        for page in notebooks
        if "setup_notebook(" in page.read_text(encoding="utf-8")
    ]
    assert shown == []


# Math delimiters; the TeX inside them is either plain text now or gone. (Code keeps its own
# backslashes: a code cell's r"\frac{ds}{dt}" is what the reader typed.)
TEX_SOURCE = re.compile(r"\\\(|\\\)|\\\[|\\\]|\$\$")


def test_search_snippets_carry_no_tex_source(site):
    import json

    indexes = sorted(site.glob("**/search/search_index.json"))
    assert indexes
    found = {}
    for index in indexes:
        for doc in json.loads(index.read_text(encoding="utf-8"))["docs"]:
            if hits := TEX_SOURCE.findall(doc["title"] + " " + doc["text"]):
                found[f"{index.parent.parent.name}:{doc['location']}"] = hits[:3]
    assert found == {}
    home = json.loads(indexes[0].read_text(encoding="utf-8"))["docs"][0]["text"]
    assert "Q(u) = U M G" in home  # inline formulas stay, as plain text


# Serves the site as a static host does: a path that is not there gets 404.html, status 404.
NOT_FOUND_SERVER = """
import functools, http.server, sys
class Handler(http.server.SimpleHTTPRequestHandler):
    def send_error(self, code, message=None, explain=None):
        if code != 404:
            return super().send_error(code, message, explain)
        body = open(self.directory + '/404.html', 'rb').read()
        self.send_response(404)
        self.send_header('Content-Type', 'text/html; charset=utf-8')
        self.send_header('Content-Length', str(len(body)))
        self.end_headers()
        self.wfile.write(body)
port, folder = int(sys.argv[1]), sys.argv[2]
http.server.ThreadingHTTPServer(
    ('127.0.0.1', port), functools.partial(Handler, directory=folder)).serve_forever()
"""


@pytest.mark.browser
def test_the_404_page_is_styled_from_any_depth(site, served):
    _, browser = served
    port = free_port()
    base = f"http://127.0.0.1:{port}/"
    command = [sys.executable, "-c", NOT_FOUND_SERVER, str(port), str(site)]
    with running(command, base):
        context = local_context(browser, viewport={"width": 1280, "height": 900})
        failed = []
        try:
            page = context.new_page()
            page.on("response", lambda r: r.status >= 400 and failed.append(r.url))
            response = page.goto(base + "notebooks/nope/x/", wait_until="networkidle")
            styled = page.evaluate(
                """() => [getComputedStyle(document.querySelector('.md-header')).position,
                          document.querySelector('.md-content h1').textContent]"""
            )
        finally:
            context.close()
    assert response.status == 404
    assert failed == [base + "notebooks/nope/x/"]  # the page itself; its CSS and JS load
    assert styled == ["sticky", "404 - Not found"]
