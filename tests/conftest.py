"""Test-wide settings. Hypothesis gets no deadline: timing belongs to `make bench`, not to tests.

matplotlib draws without a screen (Agg), chosen here once, before any test module imports pyplot.
"""

import os
import sys

import matplotlib
import pytest
from hypothesis import settings

matplotlib.use("Agg")

settings.register_profile("default", deadline=None, max_examples=60)
settings.register_profile("thorough", deadline=None, max_examples=1000)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "default"))


@pytest.fixture(autouse=True)
def _close_figures():
    """Every figure a test opened is closed after it (only where pyplot is in use at all)."""
    yield
    if "matplotlib.pyplot" in sys.modules:
        sys.modules["matplotlib.pyplot"].close("all")


# The site's browser fixtures, one of each per test process. They are here, not in
# tests/test_site.py, because a session fixture that several modules import is a fixture of each
# module: every_page, the costly one, ran once per module that named it.
@pytest.fixture(scope="session")
def served(site):
    """The built site (test_site.py's `site`) on a local server, and a browser: (base, browser)."""
    from tests.support.servers import chromium, free_port, running

    port = free_port()
    base = f"http://127.0.0.1:{port}/"
    command = [sys.executable, "-m", "http.server", str(port), "--bind", "127.0.0.1"]
    with running([*command, "--directory", str(site)], base), chromium() as browser:
        yield base, browser


@pytest.fixture(scope="session")
def every_page(site, served) -> dict[str, dict]:
    """Every page, visited once as a reader's browser shows it (one load and typeset each, the
    costly part): at 1280 px its report (test_site.PAGE_REPORT), its log and axe-core's findings
    (test_site_a11y); then its live figures moved by key and drag (test_site_figures); then
    narrowed to a phone's 390 px, its layout (test_site_phone) and its figures' boxes again.
    Path -> "report", "log", "axe" (serious), "figure_axe" (any inside a figure), "figures",
    "phone"."""
    from tests.figures.pages import figure_fits, figures_moved
    from tests.support.axe import axe_violations, by_place, serious
    from tests.test_site import PAGE_REPORT, pages, url_of, visit
    from tests.test_site_phone import LAYOUT

    base, browser = served
    visited = {}
    for html in pages(site):
        path = url_of(site, html)
        context, page, log = visit(browser, base + path)
        try:
            report = page.evaluate(PAGE_REPORT)
            violations = axe_violations(page)
            figure_axe, _ = by_place(page, violations)  # any impact inside a figure
            # Moved only after the audit: a press on a figure lets the browser skip drawing the
            # cells off screen (site.js), and the audit is of the whole page as it loads.
            figures = figures_moved(page)
            figure_fits(page, figures)
            page.set_viewport_size({"width": 390, "height": 800})
            phone = page.evaluate(LAYOUT)
            figure_fits(page, figures)
            # What the page fetches late (search index, speech rules) is in the log; by now it
            # has mostly been quiet for the half second this waits for.
            page.wait_for_load_state("networkidle")
        finally:
            context.close()
        visited[path] = {
            "report": report,
            "log": log,
            "axe": serious(violations),
            "figure_axe": figure_axe,
            "figures": figures,
            "phone": phone,
        }
    return visited
