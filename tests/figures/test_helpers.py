"""The shared helpers of figure.js, each driven in Chromium through tests/figures/helpers.mjs: a
small figure that uses all of them (sliders, a choice, a readout, points shared by two panels,
handles, a marker, functions of u, joints). What it draws is read back and compared with
`cubic_curves.numeric`."""

from __future__ import annotations

import json

import numpy as np
import pytest

from cubic_curves import numeric
from tests.figures.pages import drag, open_page, page_html
from tests.test_site import faults

pytestmark = pytest.mark.browser

FIGURE = '[data-cubic-figure="helpers"]'
STATE = {
    "points": [[0.0, 0.0], [2.0, 3.0], [4.0, 1.0], [6.0, 2.0]],
    "tips": [[1.0, 1.0], [3.0, 3.0], [5.0, 0.0], [6.5, 3.0]],
    "u": 0.25,
    "degree": 3,
    "knots": "uniform",
    "language": "en",
}
MOUNT = """async (state) => {
    const { mountDemo } = await import("./helpers.mjs");
    window.demo = mountDemo(state);
}"""


@pytest.fixture
def demo(static_pages):
    base, folder, browser = static_pages
    (folder / "helpers.html").write_text(page_html(styles=True), encoding="utf-8")

    def mount(**changes):
        context, page, log = open_page(browser, f"{base}helpers.html")
        page.evaluate(MOUNT, {**STATE, **changes})
        opened.append((context, log))
        return page

    opened = []
    yield mount
    for context, log in opened:
        context.close()
        assert faults(log) == {}


def state(page) -> dict:
    return json.loads(page.locator(FIGURE).get_attribute("data-state"))


def spline_of(current: dict) -> numeric.HermiteSpline:
    points, tips = np.array(current["points"]), np.array(current["tips"])
    knots = numeric.resolve_knots(points, current["knots"])
    return numeric.HermiteSpline(points, tips - points, knots)


def test_the_slider_shows_its_value_and_sets_u(demo):
    page = demo()
    slider = page.locator(FIGURE).get_by_label("u", exact=True)
    slider.fill("0.6")
    assert state(page)["u"] == 0.6
    assert page.locator(f"{FIGURE} output").first.inner_text() == "0.60"
    assert slider.get_attribute("aria-valuetext") == "0.60"


def test_the_integer_slider_steps_the_degree_and_the_basis_follows(demo):
    page = demo()
    page.locator(FIGURE).get_by_label("degree n").focus()
    page.keyboard.press("ArrowRight")
    current = state(page)
    assert current["degree"] == 4 and current["lines"] == 5
    u = current["u"]
    expected = [[u, float(numeric.bernstein(4, i, u))] for i in range(5)]
    assert np.allclose(current["dots"], expected, rtol=1e-12, atol=0)
    page.keyboard.press("Home")
    assert state(page)["lines"] == 2  # degree 1: the others are hidden, not left behind


def test_the_choice_is_a_labelled_group_of_radios_moved_by_keys(demo):
    page = demo()
    group = page.locator(FIGURE).get_by_role("group", name="knots")
    assert group.get_by_role("radio", name="uniform").is_checked()
    group.get_by_role("radio", name="uniform").focus()
    page.keyboard.press("ArrowRight")
    assert state(page)["knots"] == "chord"
    assert group.get_by_role("radio", name="chord").is_checked()


def test_the_readout_follows_the_state_and_can_be_selected_and_wraps(demo):
    page = demo()
    output = page.locator(FIGURE).get_by_role("status", name="sum at u:")
    assert output.inner_text() == "1.00"  # the basis sums to 1
    assert page.locator(FIGURE).get_by_text("sum at u:").is_visible()
    style = output.evaluate("e => getComputedStyle(e)")
    assert style["userSelect"] != "none" and style["overflowWrap"] == "anywhere"


def test_handles_have_their_own_names_and_move_by_keys_and_the_marker_rides_the_curve(demo):
    page = demo()
    handle = page.locator(f'{FIGURE} [data-handle="0"]')
    assert handle.get_attribute("aria-roledescription") == "movable handle"
    assert handle.get_attribute("aria-label") == "P0', x 1.0, y 1.0"
    handle.focus()
    page.keyboard.press("Shift+ArrowUp")
    current = state(page)
    assert current["tips"][0] == [1.0, 2.0] and current["points"] == STATE["points"]
    assert handle.get_attribute("aria-label") == "P0', x 1.0, y 2.0"
    spline = spline_of(current)
    low, high = spline.domain
    assert np.allclose(current["marker"], spline(low + current["u"] * (high - low)), rtol=1e-12)


def test_points_shared_by_two_panels_move_when_dragged_in_either(demo):
    page = demo()
    root = page.locator(FIGURE)
    copies = root.locator('[data-point="1"]')
    assert copies.count() == 2  # one in each panel
    first, second = copies.nth(0), copies.nth(1)
    assert first.get_attribute("tabindex") == "0" and second.get_attribute("tabindex") == "-1"
    assert second.get_attribute("aria-hidden") == "true"
    drag(page, second, 40, 40, steps=4)
    moved = state(page)["points"][1]
    assert moved[0] > 2.2 and moved[1] < 2.8  # right and down, in data units
    assert first.get_attribute("aria-label") == f"P1, x {moved[0]:.1f}, y {moved[1]:.1f}"
    dragged_first = [first.bounding_box()[k] for k in ("x", "y")]
    assert dragged_first != [None, None]


def test_the_curve_is_drawn_from_point_to_point_and_the_joints_give_way_when_crowded(demo):
    page = demo()
    current = state(page)
    assert current["curve_ends"] == [0.0, 6.0]
    assert current["joint_lines"] == 2 and current["ticks"] == [0, 1, 2, 3]
    x = np.linspace(0.0, 6.0, 300)
    crowded = np.column_stack([x, np.sin(x)]).tolist()
    page = demo(points=crowded, tips=crowded)
    current = state(page)
    assert current["joint_lines"] == 0 and current["ticks"] is None


def test_a_danish_figure_writes_decimal_commas(demo):
    page = demo(language="da")
    root = page.locator(FIGURE)
    assert root.get_attribute("lang") == "da"
    assert root.get_attribute("aria-label") == "Hjælpere"
    assert page.locator(f"{FIGURE} output").first.inner_text() == "0,25"
    assert root.locator('[data-point="1"]').first.get_attribute("aria-label") == "P1, x 2,0, y 3,0"
    assert root.locator('[data-point="1"]').first.get_attribute("aria-roledescription") == (
        "flytbart punkt"
    )


def test_dots_sit_at_their_positions_in_limits_that_stay_while_the_values_fit(demo):
    page = demo()
    current = state(page)
    ys = [point[1] for point in STATE["points"]]  # 0 … 3: a margin of 0.5 either side
    assert current["range"] == [-0.5, 3.5]
    xs, dots_y = current["knot_dots"]
    assert xs[::3] == xs[1::3] == [0, 1, 2, 3] and dots_y[::3] == ys  # each a piece of length 0
    point = page.locator(f'{FIGURE} [data-point="1"]').first
    point.focus()
    page.keyboard.press("ArrowDown")  # 3.0 to 2.9: inside, and still filling the limits
    assert state(page)["range"] == [-0.5, 3.5]
    for _ in range(2):
        page.keyboard.press("Shift+ArrowUp")  # to 4.9: outside, new limits around the values
    assert state(page)["range"] == pytest.approx([-0.735, 5.635])


def test_a_label_rides_beside_the_marker_a_title_names_n_and_a_shade_lets_the_grid_through(demo):
    page = demo()
    figure = page.locator(FIGURE)
    figure.get_by_role("slider", name="u", exact=True).fill("0.6")
    current = state(page)
    (mx, my), (lx, ly), (ux, uy) = current["marker"], current["marker_name"], current["unit"]
    assert np.allclose([(lx - mx) * ux, (ly - my) * uy], [8, 10])  # pixels right and up
    assert figure.locator("text", has_text="Q(u)").is_visible()
    figure.get_by_role("slider", name="degree n").focus()
    page.keyboard.press("ArrowRight")
    assert "basis, n = 4" in figure.locator("figcaption").all_inner_texts()
    shade = page.evaluate("() => window.demo.figure.shade.element.rendNode.outerHTML")
    assert 'fill-opacity="0.3"' in shade and 'stroke-opacity="0.3"' in shade
