"""EndConditionsApp: its checked traits, the state it publishes, its picture (Python), and on the
built site what only it does: a clamped tangent's tip and a given second derivative dragged or
moved by keys, a point dragged in another panel than the first, the sliders (Chromium)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cubic_curves import numeric
from cubic_curves.figures import EndConditionsApp
from cubic_curves.figures.natural import DEFAULT_POINTS, END_LIMITS, ENDS
from tests.figures.pages import drag, open_page
from tests.figures.test_site_figures import assert_computed_as_in_python
from tests.support.strategies import point_sets
from tests.test_site import faults

POINTS = [[0.0, 0.0], [1.5, 3.0], [3.0, 1.0], [4.5, 3.5], [6.0, 1.5]]


@pytest.fixture
def app():
    figure = EndConditionsApp(POINTS)
    yield figure
    figure.close()


def polar(angle: float, length: float) -> np.ndarray:
    return length * np.array([np.cos(np.radians(angle)), np.sin(np.radians(angle))])


# ------------------------------------------------------------------- construction


def test_keeps_the_old_signature_and_defaults():
    figure = EndConditionsApp()
    assert np.array_equal(figure.points, DEFAULT_POINTS)
    assert figure.start == (90.0, 4.0) and figure.end == (-90.0, 4.0)
    assert figure.end_second_derivatives.tolist() == [[0.0, -15.0], [0.0, 15.0]]
    assert figure.limits == END_LIMITS and figure.point == 0
    assert set(figure.tangents) == set(ENDS) == set(figure.notes)
    figure.close()


@pytest.mark.parametrize(
    ("arguments", "error", "message"),
    [
        ({"points": [[0, 0]]}, ValueError, r"points must hold at least 2 points, got 1"),
        (
            {"start": (190, 4)},
            ValueError,
            r"start angle must be a number in \[-180, 180\], got 190",
        ),
        ({"end": (0, -1)}, ValueError, r"end length must be a number in \[0, 12\], got -1.0"),
        ({"end": (0, np.nan)}, ValueError, r"end length must be a number in \[0, 12\], got nan"),
        ({"start": (90,)}, ValueError, r"start must be \(angle in degrees, length\), got shape"),
        ({"start": ("90", 4)}, TypeError, r"start must contain real numbers"),
        (
            {"end_second_derivatives": [[0, 0], [0, 41]]},
            ValueError,
            r"end_second_derivatives\[1, 1\] must be a number in \[-40, 40\], got 41.0",
        ),
        (
            {"end_second_derivatives": [0, 0]},
            ValueError,
            r"end_second_derivatives must be \(Q'' at P0, Q'' at Pn\), shape \(2, 2\)",
        ),
        ({"point": 5}, ValueError, r"point must be an integer in 0..4"),
    ],
)
def test_a_bad_argument_is_refused_by_name(arguments, error, message):
    with pytest.raises(error, match=message):
        EndConditionsApp(**{"points": POINTS, **arguments})


def test_setting_a_bad_value_is_refused_and_changes_nothing(app):
    before = app.state
    for name, value in (("start", (0, 12.5)), ("end", [1, 2, 3])):
        with pytest.raises(ValueError, match=name):
            setattr(app, name, value)
    with pytest.raises(ValueError, match=r"end_second_derivatives\[0, 0\]"):
        app.end_second_derivatives = [[np.inf, 0], [0, 0]]
    assert app.state == before


def test_the_given_values_are_read_only_so_an_item_assignment_fails_loudly(app):
    with pytest.raises(ValueError, match="read-only"):
        app.end_second_derivatives[0, 0] = 1.0


# -------------------------------------------------------------------------- state


def test_the_state_holds_the_traits_and_every_condition_numeric_computes(app):
    state = json.loads(json.dumps(app.state))
    traits = {"points", "start", "end", "end_second_derivatives", "point", "limits", "language"}
    assert set(state) == traits | {"tangents", "notes"}
    assert set(state["tangents"]) == set(ENDS)
    clamped = (polar(90, 4), polar(-90, 4))
    second = ([0.0, -15.0], [0.0, 15.0])
    expected = {
        "natural": numeric.natural_tangents(POINTS),
        "clamped": numeric.natural_tangents(POINTS, ends="clamped", end_tangents=clamped),
        "not-a-knot": numeric.natural_tangents(POINTS, ends="not-a-knot"),
        "second-derivative": numeric.natural_tangents(
            POINTS, ends="second-derivative", end_second_derivatives=second
        ),
        "closed": numeric.natural_tangents(POINTS, ends="closed"),
    }
    for ends, tangents in expected.items():
        assert np.allclose(state["tangents"][ends], tangents, rtol=0, atol=1e-12), ends
    assert np.allclose(state["notes"]["clamped"], clamped, rtol=0, atol=1e-15)


def test_each_note_shows_what_its_ends_promise(app):
    notes = app.notes
    splines = app.splines
    assert notes["natural"] < 1e-12  # Q'' = 0 at both natural ends
    assert np.allclose(notes["second-derivative"], app.end_second_derivatives, atol=1e-12)
    assert notes["not-a-knot"] < 1e-9 and notes["closed"] < 1e-9
    # the not-a-knot note measures Q''' where the other ends do jump
    clamped_jumps = numeric.joint_jumps(splines["clamped"], 3)[[0, -1]]
    assert clamped_jumps.max() > 1.0
    assert numeric.joint_jumps(splines["natural"], 2, closed=False).max() < 1e-9


@settings(max_examples=25, deadline=None)
@given(
    point_sets(min_points=2, max_points=9, dimensions=(2,)),
    st.floats(-180, 180),
    st.floats(0, 12),
    st.lists(st.floats(-40, 40), min_size=4, max_size=4),
)
def test_tangents_and_notes_are_numerics_for_any_state(points, angle, length, second):
    given_second = np.reshape(second, (2, 2))
    figure = EndConditionsApp(points, start=(angle, length), end=(-angle, length),
                              end_second_derivatives=given_second)  # fmt: skip
    try:
        end_tangents = (polar(angle, length), polar(-angle, length))
        assert np.allclose(figure.end_tangents, end_tangents, rtol=0, atol=1e-12)
        clamped = numeric.natural_tangents(points, ends="clamped", end_tangents=end_tangents)
        assert np.allclose(figure.tangents["clamped"], clamped, rtol=1e-12, atol=1e-9)
        assert np.array_equal(
            figure.tangents["not-a-knot"], numeric.natural_tangents(points, ends="not-a-knot")
        )
        second_spline = numeric.natural_spline(
            points, ends="second-derivative", end_second_derivatives=tuple(given_second)
        )
        assert np.array_equal(
            figure.notes["second-derivative"], second_spline([0, len(points) - 1], 2)
        )
        closed = numeric.natural_spline(points, ends="closed")
        assert figure.notes["closed"] == numeric.joint_jumps(closed, 2, closed=True)[0]
    finally:
        figure.close()


@pytest.mark.parametrize("count", [2, 3])
def test_few_points_give_scipys_not_a_knot_and_a_note_without_a_missing_joint(count):
    figure = EndConditionsApp(POINTS[:count])
    tangents = figure.tangents["not-a-knot"]
    assert np.array_equal(tangents, numeric.natural_tangents(POINTS[:count], ends="not-a-knot"))
    assert figure.notes["not-a-knot"] < 1e-9  # two points: no joint; three: the parabola's
    figure.close()


def test_what_the_browser_sends_is_checked_like_what_a_cell_sets(app):
    """A drag of a tip arrives as JSON lists through ipywidgets' set_state."""
    app.set_state({"start": [45.0, 6.0], "end_second_derivatives": [[1, 2], [3, 4]]})
    assert app.start == (45.0, 6.0) and app.end_second_derivatives.tolist() == [[1, 2], [3, 4]]
    assert np.allclose(app.tangents["clamped"][0], polar(45, 6))


# ------------------------------------------------------------------------- picture


def test_the_picture_has_a_panel_per_condition_with_its_note(app):
    import matplotlib.pyplot as plt

    picture = EndConditionsApp.draw(app.state)
    titles = [ax.get_title() for ax in picture.axes if ax.get_title()]
    assert titles == [
        "natural ends",
        "clamped ends",
        "not-a-knot ends",
        "given second derivatives",
        "closed curve",
    ]
    texts = " ".join(text.get_text() for ax in picture.axes for text in ax.texts)
    assert "P0' = (0.0, 4.0), P4' = (0.0, −4.0)" in texts
    assert "jump of Q''' at P1 and P3:" in texts and "jump of Q'' at P0:" in texts
    plt.close(picture)


def test_a_danish_picture_speaks_danish():
    import matplotlib.pyplot as plt

    figure = EndConditionsApp(POINTS, language="da")
    picture = EndConditionsApp.draw(figure.state)
    titles = [ax.get_title() for ax in picture.axes if ax.get_title()]
    assert titles[:2] == ["naturlige ender", "fastspændte ender"]
    assert "not-a-knot-ender (ingen knude)" in titles and "lukket kurve" in titles
    texts = " ".join(text.get_text() for ax in picture.axes for text in ax.texts)
    assert "(0,0; 4,0)" in texts and "|Q''| i begge ender:" in texts
    plt.close(picture)
    figure.close()


# ------------------------------------------------------------------ on the site

PAGE = "notebooks/07_end_conditions/"
FIGURE = '[data-cubic-figure="natural"][data-app="EndConditionsApp"]'


def state(page) -> dict:
    return json.loads(page.locator(FIGURE).get_attribute("data-state"))


@pytest.fixture
def figure_page(site_served):
    base, browser = site_served
    context, page, log = open_page(browser, base + PAGE)
    page.evaluate("globalThis.cubicFigures.then(() => true)")  # mounted
    yield page
    context.close()
    assert faults(log) == {}


@pytest.mark.browser
@pytest.mark.xdist_group("site")
def test_on_the_site_tips_sliders_and_any_panel_move_the_state_as_python_computes(figure_page):
    page = figure_page
    root = page.locator(FIGURE)
    before = state(page)
    assert before["points"] == POINTS and before["start"] == [90.0, 4.0]
    assert root.locator(".cubic-figure__board svg").count() == len(ENDS)
    # a clamped tangent's tip, dragged right: the angle of P0' turns from 90 degrees
    drag(page, root.locator('[data-handle="0"]').first, 30, 0)
    after = state(page)
    assert after["start"][0] < 85 and after["points"] == before["points"]
    assert_computed_as_in_python(after, "EndConditionsApp")
    # a given second derivative's tip, by a key: one step of 0.1 is 1 in Q''
    second = root.locator('[data-handle="1"]').nth(1)
    assert second.get_attribute("aria-label").startswith("P4'', x ")
    second.focus()
    page.keyboard.press("ArrowUp")
    moved = state(page)["end_second_derivatives"]
    assert np.allclose(moved, [[0.0, -15.0], [0.0, 16.0]])
    # a point dragged in the last panel (the closed curve): every panel follows
    boards = root.locator(".cubic-figure__board")
    drag(page, boards.nth(len(ENDS) - 1).locator('[data-point="2"]'), 0, -30)
    dragged = state(page)
    assert dragged["points"][2][1] > 1.3 and dragged["point"] == 2
    assert_computed_as_in_python(dragged, "EndConditionsApp")
    # the sliders of Pn'
    root.get_by_label("length of P4'").fill("8")
    assert state(page)["end"] == [-90.0, 8.0]
    assert_computed_as_in_python(state(page), "EndConditionsApp")
    notes = root.locator(".cubic-figure__panel .cubic-figure__readout")
    assert notes.count() == len(ENDS)
    assert "P4' = (0.0, −8.0)" in notes.nth(1).inner_text()
