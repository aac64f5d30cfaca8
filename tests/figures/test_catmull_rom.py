"""CatmullRomApp: its checked traits, the tangents (arriving and leaving) and jumps it publishes,
its picture (Python), and on the built site what only it does: the knots choice, the tension,
continuity and bias sliders, the fallback to uniform knots where two points coincide
(Chromium)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cubic_curves import numeric
from cubic_curves.figures import CatmullRomApp
from cubic_curves.figures.catmull_rom import DEFAULT_POINTS
from cubic_curves.numeric.knots import KNOT_KINDS
from tests.figures.pages import open_page
from tests.figures.test_site_figures import assert_computed_as_in_python
from tests.support.strategies import point_sets
from tests.test_site import faults

POINTS = [[0.0, 0.5], [1.5, 3.0], [3.0, 1.0], [4.5, 3.5], [6.0, 1.5]]
weights = st.floats(-1, 1)


@pytest.fixture
def app():
    figure = CatmullRomApp(POINTS)
    yield figure
    figure.close()


def test_keeps_the_old_signature_and_defaults():
    figure = CatmullRomApp()
    assert np.array_equal(figure.points, DEFAULT_POINTS) and figure.knots == "uniform"
    assert (figure.tension, figure.continuity, figure.bias) == (0.0, 0.0, 0.0)
    figure.close()
    chord = CatmullRomApp(POINTS, "chord")  # positionally, as the old app
    assert chord.knots == "chord"
    chord.close()


@pytest.mark.parametrize(
    ("arguments", "error", "message"),
    [
        ({"knots": "chords"}, ValueError, r"knots must be one of 'uniform', 'chord', 'centri"),
        ({"knots": None}, TypeError, r"knots must be one of .*, got None \(NoneType\)"),
        ({"knots": [0, 1, 2, 3, 4]}, TypeError, r"knots must be one of"),
        ({"tension": 1.5}, ValueError, r"tension must be a number in \[-1, 1\], got 1.5"),
        ({"continuity": np.nan}, ValueError, r"continuity must be a number in \[-1, 1\], got nan"),
        ({"bias": "0"}, TypeError, r"bias must contain real numbers"),
        ({"bias": [0, 0, 0, 0, 0]}, ValueError, r"bias must be a single number, got shape \(5,\)"),
        ({"point": 5}, ValueError, r"point must be an integer in 0..4"),
    ],
)
def test_a_bad_argument_is_refused_by_name(arguments, error, message):
    with pytest.raises(error, match=message):
        CatmullRomApp(POINTS, **arguments)


def test_setting_a_bad_value_is_refused_and_changes_nothing(app):
    before = app.state
    with pytest.raises(ValueError, match=r"tension must be a number in \[-1, 1\], got -1.01"):
        app.tension = -1.01
    with pytest.raises(ValueError, match=r"knots must be one of"):
        app.knots = "random"
    assert app.state == before


def test_the_state_holds_the_traits_and_what_numeric_computes(app):
    state = json.loads(json.dumps(app.state))
    traits = {"points", "knots", "tension", "continuity", "bias", "point", "limits", "language"}
    assert set(state) == traits | {"tangents", "jumps", "corner"}
    catmull_rom = numeric.catmull_rom_tangents(POINTS)
    assert np.allclose(state["tangents"]["arriving"], catmull_rom, rtol=0, atol=1e-15)
    assert state["tangents"]["arriving"] == state["tangents"]["leaving"]
    assert (
        state["jumps"]["curve"] == numeric.joint_jumps(numeric.catmull_rom_spline(POINTS), 2).max()
    )
    assert state["jumps"]["natural"] < 1e-9 and state["corner"] < 1e-9


def test_at_zero_weights_the_curve_is_catmull_roms_and_continuity_makes_a_corner(app):
    t = np.linspace(0, 4, 41)
    assert np.array_equal(app.spline(t), numeric.catmull_rom_spline(POINTS)(t))
    app.continuity = 0.5
    assert app.corner > 0.1  # Q' jumps at the joints: C0 only
    arriving, leaving = app.tangents["arriving"], app.tangents["leaving"]
    assert not np.allclose(arriving[1:-1], leaving[1:-1])
    app.tension = 1.0  # stops at every inner point: no tangent, no corner
    assert np.all(app.tangents["leaving"][1:-1] == 0) and app.corner < 1e-9


def test_coincident_points_fall_back_to_uniform_knots_for_both_curves():
    points = [[0, 0], [1, 1], [1, 1], [3, 0]]
    figure = CatmullRomApp(points, knots="centripetal")
    t = np.linspace(0, 3, 13)
    assert np.array_equal(figure.spline(t), numeric.catmull_rom_spline(points)(t))
    assert np.array_equal(figure.natural(t), numeric.natural_spline(points)(t))
    figure.close()


@settings(max_examples=30, deadline=None)
@given(
    point_sets(min_points=2, max_points=8, dimensions=(2,)),
    st.sampled_from(KNOT_KINDS),
    weights,
    weights,
    weights,
)
def test_tangents_and_jumps_are_numerics_for_any_state(points, knots, tension, continuity, bias):
    figure = CatmullRomApp(points, knots, tension, continuity, bias)
    try:
        try:
            numeric.resolve_knots(points, knots)
            used = knots
        except ValueError:
            used = "uniform"
        arriving, leaving = numeric.kochanek_bartels_tangents(
            points, tension, continuity, bias, knots=used
        )
        assert np.array_equal(figure.tangents["arriving"], arriving)
        assert np.array_equal(figure.tangents["leaving"], leaving)
        spline = numeric.kochanek_bartels_spline(points, tension, continuity, bias, knots=used)
        natural = numeric.natural_spline(points, knots=used)
        assert figure.jumps["curve"] == numeric.joint_jumps(spline, 2).max(initial=0.0)
        assert figure.jumps["natural"] == numeric.joint_jumps(natural, 2).max(initial=0.0)
        assert figure.corner == numeric.joint_jumps(spline, 1).max(initial=0.0)
    finally:
        figure.close()


def arrows(ax) -> list:
    """The tangent arrows drawn on ``ax`` (quivers that are shown)."""
    from matplotlib.quiver import Quiver

    return [c for c in ax.collections if isinstance(c, Quiver) and c.get_visible()]


def test_the_picture_names_the_curve_and_draws_both_tangents_at_a_corner(app):
    import matplotlib.pyplot as plt

    picture = CatmullRomApp.draw(app.state)
    titles = [ax.get_title() for ax in picture.axes]
    assert "Catmull-Rom and natural" in titles
    assert "Catmull-Rom: Q''(t) across the joints" in titles
    (curve,) = [ax for ax in picture.axes if ax.get_title() == "Catmull-Rom and natural"]
    assert len(arrows(curve)) == 1  # the leaving tangents only: no corner
    plt.close(picture)
    corner = CatmullRomApp(POINTS, continuity=-0.5, language="da")
    picture = CatmullRomApp.draw(corner.state)
    titles = [ax.get_title() for ax in picture.axes]
    assert "Kochanek–Bartels og naturlig" in titles
    assert "naturlig: Q''(t) hen over samlingerne" in titles
    (curve,) = [ax for ax in picture.axes if ax.get_title() == "Kochanek–Bartels og naturlig"]
    leaving, arriving = arrows(curve)  # and three arrows into P1, P2, P3
    assert len(leaving.get_offsets()) == 5 and len(arriving.get_offsets()) == 3
    plt.close(picture)
    corner.close()


# ------------------------------------------------------------------ on the site

PAGE = "notebooks/10_catmull_rom/"
NOTEBOOK_POINTS = [[0.0, 0.5], [1.5, 3.0], [3.0, 1.0], [4.0, 3.5], [6.0, 1.5]]  # its points[:5]
FIGURE = '[data-cubic-figure="catmull_rom"]'


@pytest.mark.browser
@pytest.mark.xdist_group("site")
def test_on_the_site_the_knots_the_weights_and_a_fallback(site_served):
    base, browser = site_served
    context, page, log = open_page(browser, base + PAGE)
    page.evaluate("globalThis.cubicFigures.then(() => true)")
    roots = page.locator(FIGURE)
    assert roots.count() == 2  # Catmull-Rom, then the Kochanek–Bartels section's
    root, second = roots.nth(0), roots.nth(1)

    def state(element=root) -> dict:
        return json.loads(element.get_attribute("data-state"))

    assert state()["points"] == NOTEBOOK_POINTS and state()["continuity"] == 0
    assert "T = C = B = 0: Catmull-Rom" in root.inner_text()
    assert state(second)["continuity"] == -0.5 and state(second)["corner"] > 0.1
    assert "Kochanek–Bartels and natural" in second.inner_text()
    # Chosen from the keyboard (Space on the focused radio), then the state it must make: in a
    # full run on a busy machine a click could land while the page still moved, and miss.
    root.get_by_label("chord").focus()
    page.keyboard.press("Space")
    page.wait_for_function(
        "(e) => JSON.parse(e.dataset.state).knots === 'chord'", arg=root.element_handle()
    )
    assert state()["knots"] == "chord" and root.get_by_label("chord").is_checked()
    assert_computed_as_in_python(state(), "CatmullRomApp")
    root.get_by_label("continuity C").fill("-0.5")
    current = state()
    assert current["continuity"] == -0.5 and current["corner"] > 0.1
    assert current["tangents"]["arriving"] != current["tangents"]["leaving"]
    assert_computed_as_in_python(current, "CatmullRomApp")
    assert "Kochanek–Bartels with T = 0.00, C = −0.50, B = 0.00" in root.inner_text()
    # P2 onto P1: no chord knots, so both curves take uniform ones, and the figure says so
    root.get_by_label("point").select_option("P2")
    root.get_by_label("x", exact=True).fill("1.5")
    root.get_by_label("y", exact=True).fill("3")
    assert state()["points"][2] == [1.5, 3.0] and state()["knots"] == "chord"
    assert "uniform, since two consecutive points coincide (no chord knots)" in root.inner_text()
    assert_computed_as_in_python(state(), "CatmullRomApp")
    context.close()
    assert faults(log) == {}
