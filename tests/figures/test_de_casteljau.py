"""DeCasteljauApp: its checked traits (any number of control points from 2, u in [0, 1]), the
levels and the halves it computes against numeric and against the curve itself (the last level is
Q(u), the halves are the curve on [0, u] and [u, 1]), its picture; and in Chromium what only this
figure does: the u slider, a control point dragged in the right panel, five control points (a
level more), Danish."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import BPoly

from cubic_curves import numeric
from cubic_curves.figures import DeCasteljauApp
from cubic_curves.figures import de_casteljau as module
from tests.figures.pages import drag, figure_element, open_page, page_html
from tests.support.strategies import point_sets
from tests.test_site import faults

FIGURE = '[data-cubic-figure="de_casteljau"]'
CONTROL = [list(p) for p in module.DEFAULT_CONTROL]


@pytest.fixture
def app():
    figure = DeCasteljauApp()
    yield figure
    figure.close()


def test_keeps_the_old_signature_and_defaults(app):
    assert app.control.tolist() == CONTROL and app.u == 0.4 and app.point == 0
    assert app.limits == (-1.0, 7.0, -1.0, 5.5)
    assert DeCasteljauApp(CONTROL[:2], 0.5).levels[-1].tolist() == [[0.5, 2.0]]  # positional


@pytest.mark.parametrize(
    ("arguments", "error", "message"),
    [
        ({"u": -0.1}, ValueError, r"^u must be a number in \[0, 1\], got -0.1"),
        ({"u": [0.2, 0.3]}, ValueError, r"^u must be a single number, got shape \(2,\)"),
        ({"u": None}, TypeError, r"^u must"),
        ({"control": [[0, 0]]}, ValueError, r"^control must hold at least 2 points, got 1"),
        ({"control": [[0, 0], [1, "b"]]}, TypeError, r"^control must contain real numbers"),
        ({"point": 4}, ValueError, r"^point must be an integer in 0..3 \(the index of one of 4"),
    ],
)
def test_a_bad_argument_is_refused_by_name(arguments, error, message):
    with pytest.raises(error, match=message):
        DeCasteljauApp(**arguments)


def test_the_state_holds_every_level_ragged_and_the_halves(app):
    state = json.loads(json.dumps(app.state))  # as data-state gives it
    assert [len(level) for level in state["levels"]] == [4, 3, 2, 1]
    assert state["levels"][1][0] == pytest.approx([0.4, 1.6])  # P0 + 0.4 (P1 − P0)
    assert state["left"][-1] == state["right"][0] == state["levels"][-1][0]
    assert set(state) == {"control", "u", "point", "limits", "language", "levels", "left", "right"}


def test_fewer_control_points_keep_the_chosen_one_and_the_levels_follow(app):
    app.point = 3
    app.control = CONTROL[:2]
    assert app.point == 1 and [len(level) for level in app.levels] == [2, 1]


@given(point_sets(min_points=2, max_points=12, dimensions=(2,)), st.floats(0.0, 1.0))
def test_the_levels_end_in_q_and_the_halves_are_the_curve_on_either_side(control, u):
    figure = DeCasteljauApp(control, u)
    levels, left, right = figure.levels, figure.left, figure.right
    figure.close()
    expected = numeric.de_casteljau_levels(control, u)
    assert all(np.array_equal(a, b) for a, b in zip(levels, expected, strict=True))
    curve = BPoly(control[:, None, :], [0.0, 1.0])  # SciPy's Bernstein form, independent
    scale = max(1.0, np.abs(control).max())
    assert np.allclose(levels[-1][0], curve(u), rtol=0, atol=1e-11 * scale)
    s = np.linspace(0.0, 1.0, 7)
    assert np.allclose(numeric.bezier(left, s), curve(u * s), rtol=0, atol=1e-10 * scale)
    assert np.allclose(numeric.bezier(right, s), curve(u + (1 - u) * s), rtol=0, atol=1e-10 * scale)


def test_the_picture_draws_the_levels_and_the_halves_in_danish():
    import matplotlib.pyplot as plt

    figure = DeCasteljauApp(u=0.25, language="da")
    picture = DeCasteljauApp.draw(figure.state)
    axes = {ax.get_title(): ax for ax in picture.axes}
    assert set(axes) == {"niveauerne ved u", "delt ved u"}
    levels = axes["niveauerne ved u"]
    labels = [line.get_label() for line in levels.get_lines()]
    assert {"niveau 1", "niveau 2", "Q(u), det sidste niveau"} <= set(labels)
    (level_2,) = [line for line in levels.get_lines() if line.get_label() == "niveau 2"]
    assert np.allclose(level_2.get_xydata(), figure.levels[2])
    assert "u = 0,25" in [text.get_text() for text in levels.texts]
    names = [text.get_text() for text in axes["delt ved u"].texts]
    assert names == ["P0", "P1", "P2", "P3"]
    plt.close(picture)
    figure.close()


# ------------------------------------------------------------------------- browser


@pytest.fixture
def mounted(static_pages):
    base, folder, browser = static_pages
    opened = []

    def mount(width=1280, **arguments):
        figure = DeCasteljauApp(**arguments)
        name = f"de-casteljau-{len(opened)}-{figure.language}.html"
        page = page_html(figure_element(figure.bundle()), lang=figure.language)
        (folder / name).write_text(page, encoding="utf-8")
        figure.close()
        context, page, log = open_page(browser, base + name, width)
        page.evaluate("globalThis.cubicFigures.then(() => true)")
        opened.append((context, log))
        return page

    yield mount
    for context, log in opened:
        context.close()
        assert faults(log) == {}


def state(page) -> dict:
    return json.loads(page.locator(FIGURE).get_attribute("data-state"))


def assert_computed_as_in_python(current: dict) -> None:
    figure = DeCasteljauApp(current["control"], current["u"])
    for key in ("left", "right"):
        assert np.allclose(current[key], getattr(figure, key), rtol=0, atol=1e-12 * 7), key
    for got, want in zip(current["levels"], figure.levels, strict=True):
        assert np.array_equal(got, want)  # the same interpolations, bit for bit
    figure.close()


@pytest.mark.browser
def test_the_u_slider_moves_every_level_and_the_cut(mounted):
    page = mounted()
    root = page.locator(FIGURE)
    root.get_by_role("slider", name="u", exact=True).fill("0.75")
    current = state(page)
    assert current["u"] == 0.75 and current["levels"][1][0] == [0.75, 3.0]
    assert_computed_as_in_python(current)
    legend = root.locator(".cubic-figure__legend").first.inner_text()
    assert "level 1" in legend and "level 2" in legend and "level 3" not in legend


@pytest.mark.browser
def test_a_control_point_dragged_in_the_right_panel_moves_both(mounted):
    page = mounted()
    root = page.locator(FIGURE)
    right = root.locator(".cubic-figure__panel").nth(1).locator('[data-handle="2"]')
    assert right.get_attribute("tabindex") == "-1"  # Tab meets each control point once
    drag(page, right, -40, 30)
    current = state(page)
    moved = np.subtract(current["control"][2], CONTROL[2])
    assert moved[0] < -0.3 and moved[1] < -0.3 and current["point"] == 2
    left = root.locator(".cubic-figure__panel").first.locator('[data-handle="2"]')
    assert left.get_attribute("aria-label") == "P2, x {:.1f}, y {:.1f}".format(
        *current["control"][2]
    )
    assert_computed_as_in_python(current)


@pytest.mark.browser
def test_more_control_points_give_a_level_more_and_danish_words(mounted):
    five = [*CONTROL[:3], [5.5, 3.0], [6.0, 0.5]]
    page = mounted(width=390, control=five, language="da")
    root = page.locator(FIGURE)
    assert root.locator('.cubic-figure__panel [data-handle][tabindex="0"]').count() == 5
    captions = root.locator("figcaption").all_inner_texts()
    assert captions == ["niveauerne ved u", "delt ved u"]
    legend = root.locator(".cubic-figure__legend").first.inner_text()
    assert "niveau 3" in legend and "kontrolpolygon (niveau 0)" in legend
    assert "venstre halvdel, på [0, u]" in root.locator(".cubic-figure__legend").nth(1).inner_text()
    current = state(page)
    assert [len(level) for level in current["levels"]] == [5, 4, 3, 2, 1]
    assert_computed_as_in_python(current)
    box = root.bounding_box()
    assert box["x"] >= 0 and box["x"] + box["width"] <= 390
