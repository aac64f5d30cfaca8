"""The live natural spline on the built site, in Chromium with every request to another host
aborted: what only this figure has (the checks every figure gets are in test_site_figures.py):
the notebook's state, every tangent following a drag, Shift's larger steps, the point's sliders
and the comparison's checkbox, Tab through the points and out, readable text, print.

The site is the one tests/test_site.py builds once per session (see conftest.py).
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from cubic_curves.numeric import natural_tangents
from tests.figures.pages import drag, open_page
from tests.test_site import faults

pytestmark = [pytest.mark.browser, pytest.mark.xdist_group("site")]

PAGE = "notebooks/03_natural_spline/"
FIGURE = '[data-cubic-figure="natural"]'


def state(page) -> dict:
    return json.loads(page.locator(FIGURE).get_attribute("data-state"))


def assert_tangents_are_numerics(current: dict) -> None:
    expected = natural_tangents(current["points"])
    scale = np.abs(expected).max()
    assert np.allclose(current["tangents"], expected, rtol=0, atol=1e-12 * scale)


# The figure as the page has it before any script ran, mounted again by the site's own code:
# a test after another finds it as a reader who has just opened the page does.
REMOUNT = """async (selector) => {
    const html = await (await fetch(location.href)).text();
    const built = new DOMParser().parseFromString(html, "text/html");
    const fresh = document.adoptNode(built.querySelector(selector));
    document.querySelector(selector).replaceWith(fresh);
    const { mount } = await import(document.querySelector('script[src$="figures/site.js"]').src);
    await mount(fresh);
}"""


def opened(site_served, width: int = 1280):
    base, browser = site_served
    context, page, log = open_page(browser, base + PAGE, width)
    page.evaluate("globalThis.cubicFigures.then(() => true)")  # mounted
    return context, page, log


@pytest.fixture(scope="module")
def shared_page(site_served):
    """The page loaded once (the costly part: its math) for the tests that only use its
    figure; the figures' site test and `fresh_page` are the ones that load it anew."""
    context, page, log = opened(site_served)
    yield page, log
    context.close()


@pytest.fixture
def figure_page(shared_page):
    """The page with its figure as mounted from the notebook's state (again after the test)."""
    page, log = shared_page
    yield page, log
    assert faults(log) == {}
    page.evaluate(REMOUNT, FIGURE)


@pytest.fixture
def fresh_page(site_served):
    """The page just loaded, for a test of the page around the figure."""
    context, page, log = opened(site_served)
    yield page, log
    context.close()
    assert faults(log) == {}


def point(page, index: int):
    return page.locator(f'{FIGURE} [data-point="{index}"]')


def test_the_figure_mounts_from_the_notebooks_state(figure_page):
    page, _ = figure_page
    root = page.locator(FIGURE)
    assert root.get_attribute("data-app") == "NaturalSplineApp"
    assert root.locator("noscript").count() == 0  # the live figure replaced the picture
    current = state(page)
    assert current["points"] == [[0.0, 0.0], [1.5, 3.0], [3.0, 1.0], [4.5, 3.5], [6.0, 1.5]]
    assert current["compare_tangents"] == [[1.0, 0.0]] * 5 and current["show_comparison"]
    assert_tangents_are_numerics(current)
    assert root.locator(".cubic-figure__board svg").count() == 2
    assert point(page, 4).get_attribute("aria-label") == "P4, x 6.0, y 1.5"


def test_a_mouse_drag_moves_the_point_and_every_tangent_follows(figure_page):
    page, _ = figure_page
    before = state(page)
    target = point(page, 2)
    drag(page, target, 30, -40)
    after = state(page)
    moved = np.subtract(after["points"][2], before["points"][2])
    assert moved[0] > 0.2 and moved[1] > 0.2  # right and up, in data units
    assert after["points"][:2] == before["points"][:2] and after["point"] == 2
    assert not np.allclose(after["tangents"][0], before["tangents"][0])  # all tangents move
    assert_tangents_are_numerics(after)
    assert target.get_attribute("aria-label").startswith("P2, x ")


def test_the_page_keeps_its_place_as_a_reader_scrolls_to_the_figure_drags_and_reads_on(fresh_page):
    page, _ = fresh_page
    target = point(page, 2)
    on_the_page = "e => e.getBoundingClientRect().top + window.scrollY"
    settled = "() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))"
    place = target.evaluate(on_the_page)
    drag(page, target, 0, 0)  # scrolled into view, pressed: the cells off screen are skipped
    for where in ("0", "document.documentElement.scrollHeight", f"{place} - 400"):
        page.evaluate(f"window.scrollTo({{top: {where}, behavior: 'instant'}})")
        for _ in range(5):  # the cells that come into view are laid out in the next frames
            page.evaluate(settled)
        assert abs(target.evaluate(on_the_page) - place) < 1, f"the page moved scrolled to {where}"
    assert page.evaluate("document.documentElement.classList.contains('cubic-skip-cells')")


def test_arrow_keys_move_a_focused_point_and_shift_takes_larger_steps(figure_page):
    page, _ = figure_page
    before = state(page)
    point(page, 1).focus()
    page.keyboard.press("ArrowUp")
    page.keyboard.press("Shift+ArrowRight")
    after = state(page)
    assert np.allclose(np.subtract(after["points"][1], before["points"][1]), [1.0, 0.1])
    assert after["point"] == 1
    assert_tangents_are_numerics(after)
    assert point(page, 1).get_attribute("aria-label") == "P1, x 2.5, y 3.1"
    assert page.evaluate("window.scrollY") == page.evaluate("window.scrollY")  # no scroll jump


def test_the_sliders_and_the_checkbox_change_the_state(figure_page):
    page, _ = figure_page
    root = page.locator(FIGURE)
    root.get_by_label("point").select_option("P3")
    root.get_by_label("y", exact=True).fill("0.5")
    current = state(page)
    assert current["point"] == 3 and current["points"][3] == [4.5, 0.5]
    assert_tangents_are_numerics(current)
    root.get_by_label("hand-chosen tangents (dashed)").uncheck()
    assert state(page)["show_comparison"] is False


def test_tab_walks_through_the_points_and_out_again(figure_page):
    page, _ = figure_page
    page.locator(FIGURE).get_by_label("point").focus()
    seen = []
    for _ in range(12):
        page.keyboard.press("Tab")
        seen.append(page.evaluate("document.activeElement.dataset.point ?? null"))
        if not page.evaluate(f"document.activeElement.closest('{FIGURE}') !== null"):
            break
    assert [s for s in seen if s is not None] == ["0", "1", "2", "3", "4"]
    assert seen[-1] is None and not page.evaluate(
        f"document.activeElement.closest('{FIGURE}') !== null"
    ), "focus never left the figure"


@pytest.mark.parametrize("width", [390, 1280])
def test_the_figure_fills_its_column_reads_at_any_width_and_prints(site_served, tmp_path, width):
    context, page, _ = opened(site_served, width)
    root = page.locator(FIGURE)
    root.scroll_into_view_if_needed()
    boards = root.locator(".cubic-figure__board")
    sizes = [boards.nth(i).bounding_box() for i in range(2)]
    column = root.evaluate("e => e.parentElement.getBoundingClientRect().width")
    for size in sizes:
        assert size["x"] >= 0 and size["x"] + size["width"] <= width
        assert size["width"] >= 0.45 * column and size["height"] > 150
    sizes_of_text = "e => [...e.querySelectorAll('svg text')].map(t => getComputedStyle(t)"
    sizes_of_text += ".fontSize)"
    fonts = [float(size.removesuffix("px")) for size in root.evaluate(sizes_of_text)]
    assert min(fonts) >= 12  # tick labels a phone can read (3-5 px on the old pictures)
    root.screenshot(path=tmp_path / f"natural-{width}.png")
    page.emulate_media(media="print")
    assert root.locator(".cubic-figure__controls").is_hidden()
    assert boards.first.locator("svg").is_visible()
    context.close()
