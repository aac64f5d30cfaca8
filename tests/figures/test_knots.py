"""KnotsApp: its checked traits, the knots it publishes, its picture (Python), and on the built
site what only it does: the checkbox of dots at equal steps of t, and two points put on top of
each other, after which chord and centripetal knots and their curves do not exist (Chromium)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings

from cubic_curves import numeric
from cubic_curves.figures import KnotsApp
from cubic_curves.figures.base import BASE_LIMITS
from cubic_curves.figures.knots import STEPS_PER_SEGMENT
from cubic_curves.notebook import UNEVEN_POINTS
from cubic_curves.numeric.knots import KNOT_KINDS
from tests.figures.pages import open_page
from tests.figures.test_site_figures import assert_computed_as_in_python
from tests.support.strategies import point_sets
from tests.test_site import faults

COINCIDE = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [3.0, 1.0]]  # P1 = P2


def test_keeps_the_old_signature_and_defaults():
    figure = KnotsApp()
    assert np.array_equal(figure.points, UNEVEN_POINTS) and figure.steps is False
    assert figure.limits == (-1.0, 7.2, -1.0, 5.0) and figure.point == 0
    figure.close()
    shown = KnotsApp(UNEVEN_POINTS, True)  # positionally, as the old app
    assert shown.steps is True and shown.limits[0] == BASE_LIMITS[0]
    shown.close()


@pytest.mark.parametrize(
    ("arguments", "error", "message"),
    [
        ({"points": [[0, 0]]}, ValueError, r"points must hold at least 2 points, got 1"),
        ({"steps": 1}, TypeError, r"steps must be True or False, got 1 \(int\)"),
        ({"steps": None}, TypeError, r"steps must be True or False, got None"),
        ({"point": 6}, ValueError, r"point must be an integer in 0..5"),
    ],
)
def test_a_bad_argument_is_refused_by_name(arguments, error, message):
    with pytest.raises(error, match=message):
        KnotsApp(**arguments)


def test_the_state_holds_the_traits_and_the_knots_of_each_kind():
    figure = KnotsApp()
    state = json.loads(json.dumps(figure.state))
    assert set(state) == {"points", "steps", "point", "limits", "language", "knots"}
    for kind in KNOT_KINDS:
        assert np.allclose(state["knots"][kind], numeric.resolve_knots(UNEVEN_POINTS, kind))
    figure.close()


def test_coincident_points_leave_chord_and_centripetal_knots_and_curves_out():
    figure = KnotsApp(COINCIDE)
    assert figure.knots["chord"] is None and figure.knots["centripetal"] is None
    assert figure.splines["chord"] is None and figure.splines["uniform"] is not None
    assert json.loads(json.dumps(figure.state))["knots"]["chord"] is None
    figure.points = [[0, 0], [3, 4], [3, 5], [0, 1]]  # apart again: the notebook's exercise
    assert np.allclose(figure.knots["chord"], [0, 5, 6, 11])
    assert np.allclose(figure.knots["centripetal"], np.cumsum([0, np.sqrt(5), 1, np.sqrt(5)]))
    figure.close()


@settings(max_examples=30, deadline=None)
@given(point_sets(min_points=2, max_points=10, dimensions=(2,)))
def test_knots_and_splines_are_numerics_for_any_points(points):
    figure = KnotsApp(points)
    try:
        for kind in KNOT_KINDS:
            try:
                expected = numeric.resolve_knots(points, kind)
                numeric.resolve_knots(points, expected)  # and they increase strictly
            except ValueError:  # no such knots, no curve
                assert figure.knots[kind] is None and figure.splines[kind] is None
                continue
            assert np.array_equal(figure.knots[kind], expected)
            t = np.linspace(expected[0], expected[-1], 9)
            spline = numeric.natural_spline(points, knots=kind)
            assert np.array_equal(figure.splines[kind](t), spline(t))
    finally:
        figure.close()


def test_the_picture_notes_the_knots_and_shows_the_dots_when_asked():
    import matplotlib.pyplot as plt

    state = KnotsApp(steps=True).state
    picture = KnotsApp.draw(state)
    axes = {ax.get_title(): ax for ax in picture.axes}
    assert list(axes) == ["uniform knots", "chord knots", "centripetal knots"]
    notes = [axes[title].texts[-1].get_text() for title in axes]
    assert notes[0] == "knots: t = 0, 1, 2, 3, 4, 5"
    assert notes[1].startswith("knots: t = 0, 3.61, 3.91, 9.11")
    (dots,) = [line for line in axes["uniform knots"].lines if line.get_label().startswith("Q(t)")]
    assert len(dots.get_xdata()) == STEPS_PER_SEGMENT * 5 + 1
    plt.close(picture)
    missing = KnotsApp.draw(KnotsApp(COINCIDE, language="da").state)
    notes = [ax.texts[-1].get_text() for ax in missing.axes]
    assert notes[0] == "knuder: t = 0, 1, 2, 3" and notes[1].startswith("knuder: ingen, to på")
    assert [ax.get_title() for ax in missing.axes][1] == "knuder efter kordelængde"
    plt.close(missing)


# ------------------------------------------------------------------ on the site

PAGE = "notebooks/08_knots/"
FIGURE = '[data-cubic-figure="knots"]'


@pytest.mark.browser
@pytest.mark.xdist_group("site")
def test_on_the_site_the_checkbox_and_coincident_points(site_served):
    base, browser = site_served
    context, page, log = open_page(browser, base + PAGE)
    page.evaluate("globalThis.cubicFigures.then(() => true)")
    root = page.locator(FIGURE)

    def state() -> dict:
        return json.loads(root.get_attribute("data-state"))

    assert state()["points"] == [list(p) for p in UNEVEN_POINTS] and state()["steps"] is False
    assert root.locator(".cubic-figure__board svg").count() == 3
    root.get_by_label("dots at equal steps of t").check()
    assert state()["steps"] is True
    assert root.get_by_text("Q(t), equal steps of t").count() == 3  # in each panel's legend
    # P2 onto P1 with the sliders: chord and centripetal knots no longer exist
    root.get_by_label("point").select_option("P2")
    root.get_by_label("x", exact=True).fill("0.3")
    current = state()
    assert current["points"][2] == [0.3, 3.6] and current["knots"]["chord"] is None
    assert current["knots"]["centripetal"] is None and len(current["knots"]["uniform"]) == 6
    assert_computed_as_in_python(current, "KnotsApp")
    notes = root.locator(".cubic-figure__panel .cubic-figure__readout")
    assert "t = 0, 1, 2, 3, 4, 5" in notes.nth(0).inner_text()
    assert "two consecutive points coincide" in notes.nth(1).inner_text()
    # and apart again, by a key: the chord panel has its curve back
    root.locator('[data-point="2"][tabindex="0"]').focus()
    page.keyboard.press("ArrowRight")
    assert state()["knots"]["chord"] is not None
    assert_computed_as_in_python(state(), "KnotsApp")
    context.close()
    assert faults(log) == {}
