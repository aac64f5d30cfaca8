"""ExportApp: its checked traits, what it computes (against numeric on generated states), the path
data read back, its picture (Python); and in Chromium what only it does: the digits, the ends and
the knots, points put on top of each other, drags — after each the browser's path data is the
very text numeric writes for the state, and the path drawn is that text."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cubic_curves import numeric
from cubic_curves.figures import ExportApp
from cubic_curves.figures.export import DEFAULT_POINTS, MAX_DIGITS
from cubic_curves.numeric.knots import KNOT_KINDS
from tests.figures.pages import drag, figure_element, open_page, page_html
from tests.figures.test_site_figures import assert_computed_as_in_python
from tests.support.strategies import point_sets
from tests.test_site import faults

POINTS = [[0.0, 1.0], [2.0, 4.0], [4.0, 0.5], [6.0, 3.0]]
COINCIDE = [[0.0, 1.0], [2.0, 4.0], [2.0, 4.0], [6.0, 3.0]]  # P1 = P2
NUMBER = r"-?\d+(?:\.\d+)?(?:e[+-]\d+)?"


def test_keeps_the_old_signature_and_defaults():
    figure = ExportApp()
    assert np.array_equal(figure.points, DEFAULT_POINTS) and figure.points.tolist() == POINTS
    assert (figure.ends, figure.knots, figure.digits) == ("natural", "uniform", 2)
    figure.close()
    positional = ExportApp(POINTS, "closed", "chord", 4)  # as the old app was called
    assert (positional.ends, positional.knots, positional.digits) == ("closed", "chord", 4)
    positional.close()


@pytest.mark.parametrize(
    ("arguments", "error", "message"),
    [
        ({"points": [[0, 0]]}, ValueError, r"points must hold at least 2 points, got 1"),
        (
            {"ends": "clamped"},
            ValueError,
            r"ends must be one of 'natural', 'closed', got 'clamped'",
        ),
        ({"ends": None}, TypeError, r"ends must be a string, one of 'natural', 'closed'"),
        ({"knots": "even"}, ValueError, r"knots must be one of 'uniform', 'chord', 'centripetal'"),
        ({"digits": 7}, ValueError, r"digits must be an integer in 0..6, got 7"),
        ({"digits": -1}, ValueError, r"digits must be an integer in 0..6, got -1"),
        ({"digits": 2.0}, TypeError, r"digits must be an integer, got 2.0 \(float\)"),
        ({"digits": True}, TypeError, r"digits must be an integer, got True \(bool\)"),
        ({"point": 4}, ValueError, r"point must be an integer in 0..3"),
    ],
)
def test_a_bad_argument_is_refused_by_name(arguments, error, message):
    with pytest.raises(error, match=message):
        ExportApp(**arguments)


def test_setting_a_bad_value_is_refused_and_changes_nothing():
    figure = ExportApp()
    before = figure.state
    for name, value in (("digits", 17), ("ends", "open"), ("knots", ["chord"])):
        with pytest.raises((TypeError, ValueError), match=rf"^{name} must"):
            setattr(figure, name, value)
    assert figure.state == before
    figure.close()


@settings(max_examples=40, deadline=None)
@given(
    point_sets(min_points=2, max_points=9, dimensions=(2,)),
    st.sampled_from(["natural", "closed"]),
    st.sampled_from(KNOT_KINDS),
    st.integers(0, MAX_DIGITS),
)
def test_segments_and_path_are_numerics_for_any_state(points, ends, knots, digits):
    figure = ExportApp(points, ends, knots, digits)
    try:
        try:
            spline = numeric.natural_spline(points, ends=ends, knots=knots)
        except ValueError:  # two consecutive points coincide: no such knots, uniform ones
            spline = numeric.natural_spline(points, ends=ends)
        assert np.array_equal(figure.segments, numeric.bezier_segments(spline))
        assert figure.path_data == numeric.svg_path(spline, precision=digits)
        assert json.loads(json.dumps(figure.state))["path_data"] == figure.path_data
    finally:
        figure.close()


@pytest.mark.parametrize("digits", range(MAX_DIGITS + 1))
def test_the_path_reads_back_as_the_segments_rounded(digits):
    figure = ExportApp(ends="closed", knots="centripetal", digits=digits)
    numbers = [float(n) for n in re.findall(NUMBER, figure.path_data)]
    segments = figure.segments
    expected = [*segments[0, 0], *segments[:, 1:].ravel()]
    assert np.allclose(numbers, expected, rtol=0, atol=0.5 * 10.0**-digits + 1e-12)
    assert figure.path_data.startswith("M ") and figure.path_data.endswith(" Z")
    assert figure.path_data.count(" C ") == len(segments) == 4
    figure.close()


@pytest.mark.parametrize("ends", ["natural", "closed"])
def test_where_two_points_coincide_the_knots_are_uniform(ends):
    chord = ExportApp(COINCIDE, ends, "chord")
    uniform = ExportApp(COINCIDE, ends, "uniform")
    assert chord.path_data == uniform.path_data
    assert np.array_equal(chord.spline.knots, uniform.spline.knots)
    assert chord.knots == "chord"  # the trait keeps what was asked for
    chord.points = POINTS  # apart again: chord knots
    steps = np.linalg.norm(np.diff(POINTS, axis=0), axis=1)
    assert np.allclose(np.diff(chord.spline.knots)[:3], steps)
    for figure in (chord, uniform):
        figure.close()


def test_a_closed_curve_whose_last_point_is_its_first_takes_uniform_knots_too():
    figure = ExportApp([[0, 0], [2, 2], [4, 0], [0, 0]], "closed", "centripetal")
    assert np.array_equal(figure.spline.knots, np.arange(5.0))
    figure.close()


def test_the_picture_draws_the_path_and_writes_its_data():
    import matplotlib.pyplot as plt

    figure = ExportApp(COINCIDE, knots="chord", digits=1)
    picture = ExportApp.draw(figure.state)
    (ax,) = picture.axes
    assert ax.get_title() == "Bézier segments: 3"
    labels = {text.get_text() for text in ax.get_legend().get_texts()}
    assert labels == {
        "matplotlib Path (Bézier segments)",
        "Bézier control points",
        "the spline, sampled",
        "points",
    }
    assert np.allclose(ax.patches[0].get_path().vertices[1:4], figure.segments[0, 1:])
    written = picture._supxlabel.get_text()
    assert "uniform, since two consecutive points coincide (no chord knots)" in written
    assert figure.path_data in written.replace("\n", " ")
    plt.close(picture)
    danish = ExportApp(language="da", ends="closed")
    picture = ExportApp.draw(danish.state)
    assert picture.axes[0].get_title() == "Bézier-segmenter: 4"
    assert "SVG-stiens data:" in picture._supxlabel.get_text()
    plt.close(picture)
    for app in (figure, danish):
        app.close()


# ---------------------------------------------------------------- in the browser

FIGURE = '[data-cubic-figure="export"]'


@pytest.fixture
def browser_figure(static_pages):
    base, folder, browser = static_pages
    app = ExportApp()
    (folder / "export.html").write_text(
        page_html(figure_element(app.bundle()), styles=True), encoding="utf-8"
    )
    app.close()
    context, page, log = open_page(browser, f"{base}export.html")
    page.evaluate("globalThis.cubicFigures.then(() => true)")
    yield page, page.locator(FIGURE)
    context.close()
    assert faults(log) == {}


def state(root) -> dict:
    return json.loads(root.get_attribute("data-state"))


def assert_shown_as_python(root) -> dict:
    """The state's path data is Python's for the state, shown below and drawn as it is."""
    current = state(root)
    assert_computed_as_in_python(current, "ExportApp")  # path_data letter for letter
    shown = root.locator(".cubic-figure__readout-value").nth(1)
    assert shown.inner_text() == current["path_data"]
    drawn = root.locator("svg path[vector-effect='non-scaling-stroke']").get_attribute("d")
    assert drawn == current["path_data"]
    return current


@pytest.mark.browser
def test_in_the_browser_every_digit_end_and_knot_writes_numerics_text(browser_figure):
    page, root = browser_figure
    assert_shown_as_python(root)
    digits = root.get_by_label("digits")
    for ends in ("closed", "natural"):
        root.get_by_label(ends, exact=True).check()
        for knots in KNOT_KINDS:
            root.get_by_label(knots, exact=True).check()
            for count in range(MAX_DIGITS + 1):
                digits.fill(str(count))
                current = assert_shown_as_python(root)
                assert (current["ends"], current["knots"], current["digits"]) == (
                    ends,
                    knots,
                    count,
                )
    assert root.locator(".cubic-figure__readout-value").nth(1).evaluate(
        "e => [getComputedStyle(e).userSelect, getComputedStyle(e).overflowWrap]"
    ) == ["text", "anywhere"]


@pytest.mark.browser
def test_in_the_browser_drags_and_keys_keep_the_text_numerics(browser_figure):
    page, root = browser_figure
    root.get_by_label("chord", exact=True).check()
    root.get_by_label("digits").fill("6")
    rng = np.random.default_rng(5)
    for _ in range(6):
        index = int(rng.integers(0, 4))
        target = root.locator(f'[data-point="{index}"]')
        dx, dy = rng.uniform(-40, 40, 2)
        drag(page, target, dx, dy, steps=3)
        assert_shown_as_python(root)


@pytest.mark.browser
def test_in_the_browser_a_point_put_on_its_neighbour_leaves_uniform_knots(browser_figure):
    page, root = browser_figure
    root.get_by_label("centripetal", exact=True).check()
    root.get_by_label("point").select_option("P2")
    root.get_by_label("x", exact=True).fill("2")  # P2 onto P1 = (2, 4)
    root.get_by_label("y", exact=True).fill("4")
    current = assert_shown_as_python(root)
    assert current["points"][1] == current["points"][2] == [2.0, 4.0]
    assert current["knots"] == "centripetal"
    note = root.locator(".cubic-figure__readout-value").first.inner_text()
    assert note == "uniform, since two consecutive points coincide (no centripetal knots)"
    root.get_by_label("y", exact=True).fill("3")  # apart again
    assert_shown_as_python(root)
    assert root.locator(".cubic-figure__readout-value").first.inner_text() == "centripetal"
