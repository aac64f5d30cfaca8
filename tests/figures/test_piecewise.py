"""PiecewiseHermiteApp: its checked traits (points, tangents, outgoing: one shape; at the end
points one tangent), what it computes per joint (the jump of Q', C1, G1) against numeric and the
tangents themselves, its picture; and in Chromium what only this figure does: a tangent chosen
and set by sliders, its tip dragged, the leaving tangent scaled and turned, the readout."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cubic_curves import numeric
from cubic_curves.figures import PiecewiseHermiteApp
from cubic_curves.figures import piecewise as module
from tests.figures.pages import drag, figure_element, open_page, page_html
from tests.support.strategies import point_sets
from tests.test_site import faults

STATIC = Path(module.__file__).parent / "static"
FIGURE = '[data-cubic-figure="piecewise"]'
POINTS = [[0.0, 0.0], [2.0, 3.0], [4.0, 1.0], [6.0, 3.0]]
TANGENTS = [[2.0, 2.0], [2.0, 0.0], [2.0, 0.0], [2.0, 2.0]]
SCALED_AND_TURNED = [[2.0, 2.0], [4.0, 0.0], [0.0, 2.0], [2.0, 2.0]]  # P1: k = 2; P2: 90°


@pytest.fixture
def app():
    figure = PiecewiseHermiteApp()
    yield figure
    figure.close()


# ------------------------------------------------------------------- construction


def test_keeps_the_old_signature_and_defaults(app):
    assert app.points.tolist() == POINTS and app.tangents.tolist() == TANGENTS
    assert app.outgoing is None and app.point == 0
    assert app.limits == (-1.0, 7.5, -1.5, 4.5)  # the old area, and P3''s tip in it
    again = PiecewiseHermiteApp(POINTS[:2], TANGENTS[:2])  # positional, as the notebook calls it
    assert again.tangents.shape == (2, 2) and again.jumps.shape == (0,)


@pytest.mark.parametrize(
    ("arguments", "error", "message"),
    [
        ({"tangents": TANGENTS[:3]}, ValueError, r"^tangents must have the shape of points \(4, 2"),
        ({"tangents": [[1, "a"]] * 4}, TypeError, r"^tangents must contain real numbers"),
        ({"outgoing": TANGENTS[:3]}, ValueError, r"^outgoing must have the shape of points"),
        ({"outgoing": [[0, 0, 0]] * 4}, ValueError, r"^outgoing must have shape \(m, 2\)"),
        (
            {"outgoing": [[1.0, 1.0], *SCALED_AND_TURNED[1:]]},
            ValueError,
            r"^outgoing must equal tangents at P0, an end point, got \[1.0, 1.0\] and \[2.0, 2.0\]",
        ),
        (
            {"outgoing": [*SCALED_AND_TURNED[:3], [0.0, 0.0]]},
            ValueError,
            r"^outgoing must equal tangents at P3, an end point",
        ),
        ({"points": [[0, 0]], "tangents": [[1, 0]]}, ValueError, r"^points must hold at least 2"),
        ({"point": 4}, ValueError, r"^point must be an integer in 0..3"),
    ],
)
def test_a_bad_argument_is_refused_by_name(arguments, error, message):
    with pytest.raises(error, match=message):
        PiecewiseHermiteApp(**arguments)


@pytest.mark.parametrize(
    ("name", "value", "message"),
    [
        ("points", POINTS[:3], r"^points must have the shape of tangents \(4, 2\)"),
        ("tangents", TANGENTS[:3], r"^tangents must have the shape of points"),
        ("outgoing", [[0.0, 0.0]] + TANGENTS[1:], r"^outgoing must equal tangents at P0"),
    ],
)
def test_setting_a_bad_value_is_refused_and_changes_nothing(app, name, value, message):
    before = app.state
    with pytest.raises(ValueError, match=message):
        setattr(app, name, value)
    assert app.state == before


def test_tangents_that_leave_the_ends_of_outgoing_are_refused_by_name(app):
    app.outgoing = SCALED_AND_TURNED
    with pytest.raises(ValueError, match=r"^tangents must equal outgoing at P3, an end point"):
        app.tangents = [*TANGENTS[:3], [1.0, 1.0]]
    with app.hold_trait_notifications():  # both at once: accepted
        app.tangents = [*TANGENTS[:3], [1.0, 1.0]]
        app.outgoing = [*SCALED_AND_TURNED[:3], [1.0, 1.0]]
    assert app.tangents[3].tolist() == [1.0, 1.0]


def test_fewer_points_with_their_tangents_at_once_keep_the_chosen_point_valid(app):
    app.point, app.outgoing = 3, SCALED_AND_TURNED
    with app.hold_trait_notifications():
        app.points, app.tangents, app.outgoing = POINTS[:3], TANGENTS[:3], None
    assert app.point == 2 and app.jumps.shape == (1,) and app.c1 == [True]


# -------------------------------------------------------------- what it computes


def test_the_same_tangent_on_both_sides_is_c1_scaled_g1_turned_c0(app):
    assert app.c1 == [True, True] and app.g1 == [True, True]
    app.outgoing = SCALED_AND_TURNED
    assert app.c1 == [False, False] and app.g1 == [True, False]
    assert app.jumps == pytest.approx([2.0, 8**0.5], rel=1e-12)
    assert app.state["jumps"] == app.jumps.tolist()


def test_a_zero_tangent_is_c1_yet_has_no_direction_so_not_g1(app):
    app.tangents = [TANGENTS[0], [0.0, 0.0], *TANGENTS[2:]]
    assert app.c1 == [True, True] and app.g1 == [False, True]


tangent_rows = st.lists(st.floats(-5, 5), min_size=2, max_size=2)


@given(
    point_sets(min_points=3, max_points=8, dimensions=(2,)),
    st.data(),
)
def test_the_jump_of_q_at_a_joint_is_the_difference_of_its_tangents(points, data):
    m = len(points)
    tangents = np.array(data.draw(st.lists(tangent_rows, min_size=m, max_size=m)))
    scales = data.draw(st.lists(st.sampled_from([1.0, 0.5, 3.0]), min_size=m, max_size=m))
    turns = data.draw(st.lists(st.sampled_from([0.0, 90.0, -45.0]), min_size=m, max_size=m))
    outgoing = tangents.copy()
    for i in range(1, m - 1):
        c, s = np.cos(np.radians(turns[i])), np.sin(np.radians(turns[i]))
        outgoing[i] = scales[i] * (np.array([[c, -s], [s, c]]) @ tangents[i])
    figure = PiecewiseHermiteApp(points, tangents, outgoing)
    try:
        spline = numeric.HermiteSpline(points, tangents, outgoing=outgoing)
        assert np.array_equal(figure.jumps, numeric.joint_jumps(spline, 1))
        size = np.abs(np.vstack([points, tangents, outgoing])).max() + 1
        difference = np.hypot(*(outgoing - tangents)[1:-1].T)
        assert np.allclose(figure.jumps, difference, rtol=0, atol=1e-9 * size)
        moving = np.hypot(*tangents[1:-1].T) > 1e-3  # a direction and a jump far above rounding
        same = np.array(scales[1:-1]) == 1.0
        straight = np.array(turns[1:-1]) == 0.0
        assert np.array_equal(np.array(figure.c1)[moving], (same & straight)[moving])
        assert np.array_equal(np.array(figure.g1)[moving], straight[moving])
    finally:
        figure.close()


# ------------------------------------------------------------------------- picture


def test_the_picture_draws_and_labels_the_leaving_tangents_where_they_differ():
    import matplotlib.pyplot as plt

    figure = PiecewiseHermiteApp(outgoing=SCALED_AND_TURNED, language="da")
    picture = PiecewiseHermiteApp.draw(figure.state)
    axes = {ax.get_title(): ax for ax in picture.axes}
    assert set(axes) == {
        "tangenter valgt i hånden",
        "Q'(t) hen over samlingerne",
        "Q''(t) hen over samlingerne",
    }
    curve = axes["tangenter valgt i hånden"]
    names = {text.get_text(): text.xy for text in curve.texts}
    assert set(names) == {f"P{i}" for i in range(4)} | {f"P{i}'" for i in range(4)} | {
        "P1'⁺",
        "P2'⁺",
    }
    assert np.allclose(names["P2'⁺"], [4.0, 2.0])  # P2 + half the turned (0, 2)
    legend = [text.get_text() for text in curve.get_legend().get_texts()]
    assert "tangentvektorer (× 0,5)" in legend and "punkter" in legend
    plt.close(picture)
    figure.close()


# ------------------------------------------------------------------------- browser


@pytest.fixture
def mounted(static_pages):
    base, folder, browser = static_pages
    opened = []

    def mount(width=1280, **arguments):
        figure = PiecewiseHermiteApp(**arguments)
        name = f"piecewise-{len(opened)}-{figure.language}.html"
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
    traits = {k: current[k] for k in PiecewiseHermiteApp.class_traits(state=True)}
    figure = PiecewiseHermiteApp(**traits)
    assert current["c1"] == figure.c1 and current["g1"] == figure.g1
    assert np.allclose(current["jumps"], figure.jumps, rtol=0, atol=1e-12)
    figure.close()


def readout(page):
    return page.locator(FIGURE).get_by_role("status", name="continuity at the joints:")


@pytest.mark.browser
def test_scaling_then_turning_the_leaving_tangent_makes_g1_then_a_corner(mounted):
    page = mounted()
    root = page.locator(FIGURE)
    assert readout(page).inner_text() == "P1: C1; P2: C1"
    scale = root.get_by_label("scale the leaving tangent (k)")
    assert scale.is_disabled()  # P0 has one tangent only
    root.get_by_label("tangent", exact=True).select_option("P1'")
    scale.fill("2")
    current = state(page)
    assert current["outgoing"] == [TANGENTS[0], [4.0, 0.0], *TANGENTS[2:]]
    assert current["c1"] == [False, True] and current["g1"] == [True, True]
    assert readout(page).inner_text() == "P1: G1 but not C1; P2: C1"
    assert_computed_as_in_python(current)
    leaving = root.locator('[data-handle="1"]').nth(1)  # the tip of P1'⁺, drawn now
    assert leaving.get_attribute("aria-label") == "P1'⁺, x 4.0, y 3.0" and leaving.is_visible()
    root.get_by_label("turn the leaving tangent (°)").fill("90")
    current = state(page)
    assert np.allclose(current["outgoing"][1], [0.0, 4.0], atol=1e-12)
    assert readout(page).inner_text() == "P1: C0 only, a corner; P2: C1"
    assert_computed_as_in_python(current)
    root.get_by_label("length", exact=True).fill("1")  # the arriving one: k and the turn kept
    current = state(page)
    assert np.allclose(current["tangents"][1], [1.0, 0.0]) and current["tangents"][0] == [2, 2]
    assert np.allclose(current["outgoing"][1], [0.0, 2.0], atol=1e-12)
    assert_computed_as_in_python(current)


@pytest.mark.browser
def test_dragging_a_tip_sets_its_tangent_and_an_end_keeps_one_tangent(mounted):
    page = mounted(outgoing=SCALED_AND_TURNED)
    root = page.locator(FIGURE)
    assert root.locator('[data-handle="0"]').nth(1).is_hidden()  # an end: no tip of its own
    tip = root.locator('[data-handle="3"]').first
    drag(page, tip, 0, 60, steps=4)  # straight down
    current = state(page)
    assert current["point"] == 3 and current["tangents"][3][0] == pytest.approx(2.0, abs=0.1)
    assert current["tangents"][3][1] < 1.0
    assert current["outgoing"][3] == current["tangents"][3]  # one tangent at the end
    assert_computed_as_in_python(current)
    leaving = root.locator('[data-handle="2"]').nth(1)
    leaving.focus()
    page.keyboard.press("Shift+ArrowRight")  # P2'⁺'s tip from (4, 2) to (5, 2): (2, 2)
    current = state(page)
    assert current["outgoing"][2] == [2.0, 2.0] and current["point"] == 2
    assert readout(page).inner_text() == "P1: G1 but not C1; P2: C0 only, a corner"
    assert root.get_by_label("turn the leaving tangent (°)").input_value() == "45"


@pytest.mark.browser
def test_the_figure_speaks_danish_and_stops_a_point(mounted):
    page = mounted(width=390, language="da")
    root = page.locator(FIGURE)
    root.get_by_label("tangent", exact=True).select_option("P2'")
    root.get_by_label("længde").fill("0")
    text = root.get_by_role("status", name="kontinuitet i samlingerne:").inner_text()
    assert text == "P1: C1; P2: C1, men Q' = 0 dér, så kurven kan have et knæk"
    assert root.locator("figcaption").all_inner_texts() == [
        "tangenter valgt i hånden",
        "Q'(t) hen over samlingerne",
        "Q''(t) hen over samlingerne",
    ]
    assert_computed_as_in_python(state(page))
    root.get_by_label("vinkel (°)").fill("90")  # a zero tangent keeps the angle set for it
    root.get_by_label("længde").fill("1")
    assert np.allclose(state(page)["tangents"][2], [0.0, 1.0], atol=1e-15)
