"""ArcLengthApp: its checked traits, what it computes (against numeric on generated states, and
against SciPy's quad), its picture (Python); and in Chromium what only it does: the number of
dots, the knots, a drag, points put on top of each other — each computed as Python computes it."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from cubic_curves import numeric
from cubic_curves.figures import ArcLengthApp
from cubic_curves.figures.arc_length import COUNT_RANGE, DEFAULT_POINTS
from cubic_curves.numeric.knots import KNOT_KINDS
from tests.figures.pages import drag, figure_element, open_page, page_html
from tests.figures.test_site_figures import assert_computed_as_in_python
from tests.support.strategies import point_sets
from tests.test_site import faults


def test_keeps_its_signature_and_defaults():
    figure = ArcLengthApp()
    assert np.array_equal(figure.points, DEFAULT_POINTS)
    assert (figure.knots, figure.count, figure.point) == ("uniform", 16, 0)
    assert figure.limits == (-1.0, 7.5, -1.0, 5.0)
    figure.close()
    positional = ArcLengthApp(DEFAULT_POINTS, "chord", 5)
    assert (positional.knots, positional.count) == ("chord", 5)
    positional.close()


@pytest.mark.parametrize(
    ("arguments", "error", "message"),
    [
        ({"points": [[0, 0]]}, ValueError, r"points must hold at least 2 points, got 1"),
        ({"knots": "arc"}, ValueError, r"knots must be one of 'uniform', 'chord', 'centripetal'"),
        ({"knots": 3}, TypeError, r"knots must be a string"),
        ({"count": 1}, ValueError, r"count must be an integer in 2..60, got 1"),
        ({"count": 61}, ValueError, r"count must be an integer in 2..60, got 61"),
        ({"count": 2.5}, TypeError, r"count must be an integer, got 2.5 \(float\)"),
        ({"count": True}, TypeError, r"count must be an integer, got True \(bool\)"),
        ({"point": 5}, ValueError, r"point must be an integer in 0..4"),
    ],
)
def test_a_bad_argument_is_refused_by_name(arguments, error, message):
    with pytest.raises(error, match=message):
        ArcLengthApp(**arguments)


def test_setting_a_bad_value_is_refused_and_changes_nothing():
    figure = ArcLengthApp()
    before = figure.state
    for name, value in (("count", 0), ("knots", None)):
        with pytest.raises((TypeError, ValueError), match=rf"^{name} must"):
            setattr(figure, name, value)
    assert figure.state == before
    figure.close()


@settings(max_examples=40, deadline=None)
@given(
    point_sets(min_points=2, max_points=8, dimensions=(2,)),
    st.sampled_from(KNOT_KINDS),
    st.integers(*COUNT_RANGE),
)
def test_the_length_and_the_dots_are_numerics_for_any_state(points, knots, count):
    figure = ArcLengthApp(points, knots, count)
    try:
        try:
            spline = numeric.natural_spline(points, knots=knots)
        except ValueError:  # two consecutive points coincide: no such knots, uniform ones
            spline = numeric.natural_spline(points)
        length = float(numeric.arc_length(spline, spline.domain[1]))
        assert figure.length == length
        assert np.array_equal(figure.equal_t, spline(np.linspace(*spline.domain, count)))
        t = numeric.arc_length_parameter(spline, np.linspace(0, length, count))
        assert np.array_equal(figure.equal_length, spline(t))
        assert figure.equal_t.shape == figure.equal_length.shape == (count, 2)
        json.loads(json.dumps(figure.state))
    finally:
        figure.close()


def test_the_length_is_scipys_quad_of_the_speed():
    figure = ArcLengthApp()
    spline = figure.spline
    pieces = [
        quad(lambda t: np.linalg.norm(spline(t, 1)), a, b, epsabs=0, epsrel=1e-13)[0]
        for a, b in zip(spline.knots[:-1], spline.knots[1:], strict=True)
    ]
    assert figure.length == pytest.approx(sum(pieces), rel=1e-12)
    figure.close()


def test_dots_at_equal_lengths_are_equally_far_apart_along_the_curve_and_equal_t_are_not():
    figure = ArcLengthApp(count=12)
    spline = figure.spline
    step = figure.length / 11
    # each dot's length from P0, measured by quad on the curve: k times the step
    for k, point in enumerate(figure.equal_length):
        t = numeric.arc_length_parameter(spline, k * step)
        assert np.allclose(spline(t), point)
        s = quad(lambda t: np.linalg.norm(spline(t, 1)), 0, float(t), epsrel=1e-12, limit=200)[0]
        assert s == pytest.approx(k * step, rel=1e-9, abs=1e-9)
    along_t = numeric.arc_length(spline, np.linspace(*spline.domain, 12))
    assert np.ptp(np.diff(along_t)) > 0.3 * step  # uniform knots: the steps of t are uneven
    figure.close()


def test_a_straight_segment_is_as_long_as_it_is_and_its_dots_split_it_evenly():
    figure = ArcLengthApp([[0, 0], [3, 4]], count=6)
    assert figure.length == pytest.approx(5.0, rel=1e-14)
    assert np.allclose(figure.equal_length, np.linspace([0, 0], [3, 4], 6))
    figure.close()


def test_where_two_points_coincide_the_knots_are_uniform_and_a_point_has_no_length():
    coincide = [[0.0, 0.0], [1.0, 2.0], [1.0, 2.0], [4.0, 0.0]]
    chord, uniform = ArcLengthApp(coincide, "chord"), ArcLengthApp(coincide, "uniform")
    assert chord.length == uniform.length and chord.knots == "chord"
    point = ArcLengthApp([[1.0, 1.0], [1.0, 1.0]], count=3)
    assert point.length == 0.0 and np.array_equal(point.equal_length, [[1.0, 1.0]] * 3)
    for figure in (chord, uniform, point):
        figure.close()


def test_the_picture_has_the_curve_the_speed_and_the_length_with_both_dots():
    import matplotlib.pyplot as plt

    figure = ArcLengthApp(count=7)
    picture = ArcLengthApp.draw(figure.state)
    axes = {ax.get_title(): ax for ax in picture.axes}
    assert set(axes) == {"natural spline", "speed |Q'(t)|", "arc length s(t)"}
    curve = axes["natural spline"]
    labels = {text.get_text() for text in curve.get_legend().get_texts()}
    assert labels == {"Q", "points", "Q(t) at equal steps in t", "Q(t) at equal arc lengths"}
    (rings,) = [
        line for line in curve.get_lines() if line.get_label() == "Q(t) at equal arc lengths"
    ]
    assert np.allclose(rings.get_xydata(), figure.equal_length)
    notes = [text.get_text() for text in axes["arc length s(t)"].texts]
    assert f"total length: {figure.length:.2f}" in notes
    plt.close(picture)
    danish = ArcLengthApp(language="da")
    picture = ArcLengthApp.draw(danish.state)
    titles = {ax.get_title() for ax in picture.axes}
    assert titles == {"naturlig spline", "hastighed |Q'(t)|", "buelængde s(t)"}
    legend = {text.get_text() for text in picture.axes[0].get_legend().get_texts()}
    assert {"Q(t) med lige store skridt i t", "Q(t) ved lige store buelængder"} <= legend
    plt.close(picture)
    for app in (figure, danish):
        app.close()


# ---------------------------------------------------------------- in the browser

FIGURE = '[data-cubic-figure="arc_length"]'


@pytest.fixture
def browser_figure(static_pages):
    base, folder, browser = static_pages
    app = ArcLengthApp()
    (folder / "arc_length.html").write_text(
        page_html(figure_element(app.bundle()), styles=True), encoding="utf-8"
    )
    app.close()
    context, page, log = open_page(browser, f"{base}arc_length.html")
    page.evaluate("globalThis.cubicFigures.then(() => true)")
    yield page, page.locator(FIGURE)
    context.close()
    assert faults(log) == {}


def state(root) -> dict:
    return json.loads(root.get_attribute("data-state"))


@pytest.mark.browser
def test_in_the_browser_the_count_the_knots_and_a_drag_are_computed_as_python(browser_figure):
    page, root = browser_figure
    assert_computed_as_in_python(state(root), "ArcLengthApp")
    root.get_by_label("number of dots").fill("40")
    current = state(root)
    assert current["count"] == 40 and len(current["equal_length"]) == 40
    assert_computed_as_in_python(current, "ArcLengthApp")
    for knots in ("chord", "centripetal", "uniform"):
        root.get_by_label(knots, exact=True).check()
        current = state(root)
        assert current["knots"] == knots
        assert_computed_as_in_python(current, "ArcLengthApp")
        total = root.locator(".cubic-figure__readout-value").first.inner_text()
        traits = {name: current[name] for name in ArcLengthApp.class_traits(state=True)}
        assert total == f"{ArcLengthApp(**traits).length:.2f}"
    target = root.locator('[data-point="3"]')
    drag(page, target, -60, 40, steps=4)
    dragged = state(root)
    assert dragged["point"] == 3 and dragged["points"][3] != list(DEFAULT_POINTS[3])
    assert_computed_as_in_python(dragged, "ArcLengthApp")


@pytest.mark.browser
def test_in_the_browser_a_point_put_on_its_neighbour_leaves_uniform_knots(browser_figure):
    page, root = browser_figure
    root.get_by_label("chord", exact=True).check()
    root.get_by_label("point").select_option("P2")
    root.get_by_label("x", exact=True).fill("0.5")  # P2 onto P1 = (0.5, 3)
    root.get_by_label("y", exact=True).fill("3")
    current = state(root)
    assert current["points"][1] == current["points"][2] == [0.5, 3.0]
    assert_computed_as_in_python(current, "ArcLengthApp")
    note = root.locator(".cubic-figure__readout-value").nth(1).inner_text()
    assert note == "uniform, since two consecutive points coincide (no chord knots)"
