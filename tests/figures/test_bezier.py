"""BezierApp and BezierAsHermiteApp: their checked traits (the degree within the control points,
u in [0, 1], the elevation's range, exactly four control points for the twin), what they compute
against numeric and against SciPy's Bernstein polynomials (Q(u), Q'(u), the hull, the elevated
polygon, G and the distance of the twin), their pictures; and in Chromium what only these
figures do: the degree, u and elevation sliders, the hodograph's checkbox, the names B0 = P0 …
and P0', P1' following a drag, the readouts, Danish."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.interpolate import BPoly

from cubic_curves import numeric
from cubic_curves.figures import BezierApp, BezierAsHermiteApp
from cubic_curves.figures import bezier as module
from tests.figures.pages import drag, figure_element, open_page, page_html
from tests.test_site import faults

STATIC = Path(module.__file__).parent / "static"
FIGURE = '[data-cubic-figure="bezier"]'
EIGHT = [list(p) for p in module.DEFAULT_CONTROL]
CUBIC = [list(p) for p in module.CUBIC_CONTROL]
HALVES = st.integers(-12, 14).map(lambda k: k / 2)  # a figure's coordinates: lines, edges, repeats


@pytest.fixture
def app():
    figure = BezierApp()
    yield figure
    figure.close()


@pytest.fixture
def twin():
    figure = BezierAsHermiteApp()
    yield figure
    figure.close()


# ------------------------------------------------------------------- construction


def test_both_keep_the_old_signatures_and_defaults(app, twin):
    assert app.control.tolist() == EIGHT and (app.degree, app.u, app.point) == (3, 0.5, 0)
    assert app.show_tangent is False and app.elevate == 0
    assert app.limits == (-1.0, 7.5, -1.0, 5.5) and app.curve_control.tolist() == EIGHT[:4]
    assert BezierApp(EIGHT[:3], 2, 0.25).u == 0.25  # positional, as the old app
    assert twin.control.tolist() == CUBIC and twin.limits == (-1.0, 7.0, -1.0, 5.5)


@pytest.mark.parametrize(
    ("arguments", "error", "message"),
    [
        (
            {"degree": 8},
            ValueError,
            r"^degree must be an integer in 1..7 \(the curve uses the first",
        ),
        ({"degree": 0}, ValueError, r"^degree must be an integer >= 1, got 0"),
        ({"degree": 2.0}, TypeError, r"^degree must be an integer, got 2.0"),
        ({"control": [[0, 0], [1, 1]]}, ValueError, r"^degree must be an integer in 1..1"),
        ({"u": -1}, ValueError, r"^u must be a number in \[0, 1\], got -1.0"),
        ({"u": 1 + 2**-52}, ValueError, r"^u must be a number in \[0, 1\], got 1.0000000000000002"),
        ({"u": float("nan")}, ValueError, r"^u must be a number in \[0, 1\], got nan"),
        ({"u": "0.5"}, TypeError, r"^u must contain real numbers"),
        (
            {"elevate": 31},
            ValueError,
            r"^elevate must be an integer in 0..30 \(the slider's range\)",
        ),
        ({"elevate": -1}, ValueError, r"^elevate must be an integer in 0..30"),
        ({"show_tangent": 1}, TypeError, r"^show_tangent must be True or False, got 1"),
        ({"point": 4}, ValueError, r"^point must be an integer in 0..3 \(the index of one of 4"),
        ({"control": [[0, 0]]}, ValueError, r"^control must hold at least 2 points, got 1"),
        ({"control": [[0, 0, 0]] * 4}, ValueError, r"^control must have shape \(m, 2\)"),
        ({"control": [[0, 0], [1, np.inf]]}, ValueError, r"^control must be finite, got inf"),
    ],
)
def test_a_bad_argument_of_the_bezier_app_is_refused_by_name(arguments, error, message):
    with pytest.raises(error, match=message):
        BezierApp(**arguments)


@pytest.mark.parametrize(
    ("control", "message"),
    [
        (CUBIC + [[6, 0]], r"^control must hold 4 points \(a cubic Bézier curve\), got 5"),
        (CUBIC[:3], r"^control must hold 4 points \(a cubic Bézier curve\), got 3"),
        ([[0, 0, 1]] * 4, r"^control must have shape \(m, 2\)"),
    ],
)
def test_the_twin_takes_exactly_four_control_points(twin, control, message):
    with pytest.raises(ValueError, match=message):
        BezierAsHermiteApp(control)
    before = twin.state
    with pytest.raises(ValueError, match=message):
        twin.control = control
    assert twin.state == before


@pytest.mark.parametrize(
    ("name", "value", "message"),
    [
        ("degree", 8, r"^degree must be an integer in 1..7"),
        ("u", 1.5, r"^u must be a number in \[0, 1\], got 1.5"),
        ("point", 5, r"^point must be an integer in 0..3"),
        ("control", EIGHT[:3], r"^control must hold at least degree \+ 1 = 4 points, got 3"),
        ("elevate", True, r"^elevate must be an integer, got True"),
    ],
)
def test_setting_a_bad_value_is_refused_and_changes_nothing(app, name, value, message):
    before = app.state
    with pytest.raises((TypeError, ValueError), match=message):
        setattr(app, name, value)
    assert app.state == before


# -------------------------------------------------------------------------- state


def test_a_lower_degree_keeps_the_chosen_point_one_of_the_curve(app):
    app.degree = 5
    app.point = 5
    app.degree = 2
    assert app.point == 2 and app.state["position"] == numeric.bezier(EIGHT[:3], 0.5).tolist()
    with pytest.raises(ValueError, match=r"^point must be an integer in 0..2"):
        app.point = 3


def test_fewer_control_points_with_a_lower_degree_at_once(app):
    with app.hold_trait_notifications():
        app.control = EIGHT[:2]
        app.degree = 1
    assert len(app.state["elevated"]) == 2 and app.state["hull"] == [[0.0, 0.0], [1.0, 3.5]]
    assert app.state["derivative"] == [1.0, 3.5]  # degree 1: Q' = P1 − P0 everywhere


def test_control_points_set_outside_widen_the_area_and_a_drag_to_its_edge_does_not(app):
    app.set_state({"control": [[7.5, 5.5], *EIGHT[1:]]})  # the browser keeps drags inside
    assert app.limits == (-1.0, 7.5, -1.0, 5.5)
    app.control = [[9.0, 5.5], *EIGHT[1:]]
    assert app.limits == (-1.0, 10.0, -1.0, 6.5)


def test_what_the_browser_sends_is_checked_like_what_a_cell_sets(app):
    app.set_state({"degree": 4, "point": 4, "u": 0.25, "show_tangent": True, "elevate": 2})
    assert (app.degree, app.point, app.u, app.show_tangent, app.elevate) == (4, 4, 0.25, True, 2)
    with pytest.raises(ValueError, match=r"^u must be a number in \[0, 1\]"):
        app.set_state({"u": 2})


@st.composite
def bezier_states(draw):
    """Control points of a figure (half steps: repeats, lines and edges happen), a degree, u."""
    control = draw(arrays(np.float64, (draw(st.integers(2, 9)), 2), elements=HALVES))
    degree = draw(st.integers(1, len(control) - 1))
    u = draw(st.floats(0.0, 1.0))
    return control, degree, u, draw(st.integers(0, module.ELEVATE_MAX))


@given(bezier_states())
def test_q_q_prime_and_the_elevated_curve_are_numerics_and_scipys(drawn):
    control, degree, u, elevate = drawn
    figure = BezierApp(control, degree, u, elevate=elevate)
    curve = control[: degree + 1]
    reference = BPoly(curve[:, None, :], [0.0, 1.0])  # SciPy's Bernstein form, independent
    scale = max(1.0, np.abs(curve).max())
    assert np.array_equal(figure.position, numeric.bezier(curve, u))
    assert np.allclose(figure.position, reference(u), rtol=0, atol=1e-12 * scale)
    assert np.allclose(figure.derivative, reference.derivative()(u), rtol=0, atol=1e-11 * scale)
    samples = np.linspace(0.0, 1.0, 9)
    assert figure.elevated.shape == (degree + 1 + elevate, 2)
    assert np.allclose(
        numeric.bezier(figure.elevated, samples), reference(samples), atol=1e-11 * scale
    )
    figure.close()


def turns(corners: np.ndarray) -> np.ndarray:
    """The cross product at each corner of a closed polygon (> 0: a left turn)."""
    before, after = corners - np.roll(corners, 1, axis=0), np.roll(corners, -1, axis=0) - corners
    return before[:, 0] * after[:, 1] - before[:, 1] * after[:, 0]


@given(bezier_states())
def test_the_hull_is_counter_clockwise_from_the_lowest_left_and_holds_every_control_point(drawn):
    control, degree, u, _ = drawn
    figure = BezierApp(control, degree, u)
    curve, hull = figure.curve_control, figure.hull
    figure.close()
    assert {tuple(p) for p in hull} <= {tuple(p) for p in curve}  # corners are control points
    assert tuple(hull[0]) == min(map(tuple, curve))
    if len(hull) >= 3:
        assert np.all(turns(hull) > 0)  # strictly convex: no corner on an edge
        for start, end in zip(hull, np.roll(hull, -1, axis=0), strict=True):
            edge, to = end - start, curve - start
            assert np.all(edge[0] * to[:, 1] - edge[1] * to[:, 0] >= 0)  # nothing outside
    else:  # on one line: its two ends (in one place: that point); half steps cross exactly
        low, high = hull[0], hull[-1]
        along, to = high - low, curve - low
        assert np.all(along[0] * to[:, 1] - along[1] * to[:, 0] == 0)
        assert tuple(high) == max(map(tuple, curve))


@given(arrays(np.float64, (4, 2), elements=st.floats(-50, 50)))
def test_the_twin_is_the_bezier_curve_and_its_g_is_numerics(control):
    figure = BezierAsHermiteApp(control)
    geometry = figure.geometry
    assert np.array_equal(geometry, np.stack(numeric.bezier_to_hermite(control)))
    assert np.allclose(geometry[0] + geometry[2] / 3, control[1], atol=1e-12 * 50)  # tip at B1
    assert figure.distance <= 1e-12 * max(1.0, np.abs(control).max())
    figure.close()


def test_the_state_publishes_g_as_four_rows_and_the_distance(twin):
    state = twin.state
    assert state["geometry"] == [[0.0, 0.5], [5.5, 2.5], [3.0, 10.5], [3.0, -6.0]]
    assert 0 <= state["distance"] < 1e-14 and BezierAsHermiteApp.measured_against == {
        "distance": "control"
    }


# ------------------------------------------------------------------------- pictures


def test_the_picture_names_the_control_points_and_draws_what_is_asked():
    import matplotlib.pyplot as plt

    plain = BezierApp(degree=4)
    picture = BezierApp.draw(plain.state)
    (ax,) = picture.axes
    assert ax.get_title() == "Bézier curve of degree n = 4"
    assert [text.get_text() for text in ax.texts] == [f"P{i}" for i in range(5)]
    legend = [text.get_text() for text in ax.get_legend().get_texts()]
    assert legend == ["convex hull", "control polygon", "Q", "control points", "Q(u)"]
    plt.close(picture)
    asked = BezierApp(degree=4, show_tangent=True, elevate=2, language="da")
    picture = BezierApp.draw(asked.state)
    (ax,) = picture.axes
    legend = [text.get_text() for text in ax.get_legend().get_texts()]
    assert legend[0] == "konvekst hylster" and "tangentvektor Q'(u) (× 1/4)" in legend
    assert "kontrolpolygon, graden hævet til 6" in legend
    (arrows,) = ax.collections[-1:]
    assert np.allclose(arrows.U, asked.derivative[0] / 4)
    plt.close(picture)
    for figure in (plain, asked):
        figure.close()


def test_the_twins_picture_names_b_and_p_and_reads_the_distance(twin):
    import matplotlib.pyplot as plt

    picture = BezierAsHermiteApp.draw(twin.state)
    (ax,) = picture.axes
    names = {text.get_text(): text.xy for text in ax.texts if hasattr(text, "xy")}
    assert set(names) == {"B0 = P0", "B1", "B2", "B3 = P1", "P0'", "P1'"}
    assert np.allclose(names["P0'"], np.mean(CUBIC[:2], axis=0))  # half way along B0 → B1
    (note,) = [text.get_text() for text in ax.texts if not hasattr(text, "xy")]
    assert re.fullmatch(r"largest distance between the two: \d\.\de-1\d", note)
    plt.close(picture)


# ------------------------------------------------------------------------- browser


@pytest.fixture
def mounted(static_pages):
    base, folder, browser = static_pages
    opened = []

    def mount(app_class=BezierApp, width=1280, **arguments):
        figure = app_class(**arguments)
        name = f"bezier-{len(opened)}-{figure.language}.html"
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


def assert_computed_as_in_python(current: dict, app_class=BezierApp) -> None:
    traits = {k: current[k] for k in app_class.class_traits(state=True)}
    figure = app_class(**traits)
    expected = json.loads(json.dumps(figure.state))
    figure.close()
    scale = np.abs(current["control"]).max()
    for key in app_class.computed:
        got, want = np.array(current[key], dtype=float), np.array(expected[key], dtype=float)
        assert got.shape == want.shape, key
        assert np.allclose(got, want, rtol=0, atol=1e-12 * scale), key


@pytest.mark.browser
def test_the_degree_slider_takes_more_control_points_and_keeps_the_chosen_one(mounted):
    page = mounted()
    root = page.locator(FIGURE)
    degree = root.get_by_role("slider", name="degree n")
    assert degree.get_attribute("max") == "7"
    degree.focus()
    page.keyboard.press("ArrowRight")
    current = state(page)
    assert current["degree"] == 4 and len(current["hull"]) == 5  # P4 = (6, 1) is a corner
    assert root.locator("figcaption").inner_text() == "Bézier curve of degree n = 4"
    assert (
        root.get_by_role("combobox", name="control point").locator("option").all_inner_texts()[-1]
        == "P4"
    )
    assert_computed_as_in_python(current)
    root.locator('[data-handle="4"]').focus()
    degree.focus()
    page.keyboard.press("Home")
    current = state(page)
    assert current["degree"] == 1 and current["point"] == 1  # P4 went: P1 is chosen
    assert root.locator("[data-handle]").count() == 2
    assert_computed_as_in_python(current)


@pytest.mark.browser
def test_u_the_hodographs_checkbox_and_the_elevation_follow_numeric(mounted):
    page = mounted()
    root = page.locator(FIGURE)
    root.get_by_role("slider", name="u", exact=True).fill("0.25")
    name = root.locator("text", has_text="Q'(u)")
    assert state(page)["u"] == 0.25 and name.is_hidden()
    root.get_by_role("checkbox", name="show Q'(u), the hodograph's direction").check()
    current = state(page)
    assert current["show_tangent"] is True and name.is_visible()
    assert "tangent Q'(u) (× 1/3)" in root.locator(".cubic-figure__legend").inner_text()
    elevate = root.get_by_role("slider", name="elevate the degree by")
    assert elevate.get_attribute("max") == str(module.ELEVATE_MAX)
    elevate.fill("5")
    current = state(page)
    assert current["elevate"] == 5 and len(current["elevated"]) == 9
    assert "degree elevated to 8" in root.locator(".cubic-figure__legend").inner_text()
    assert_computed_as_in_python(current)
    tip = np.add(current["position"], np.divide(current["derivative"], 3))
    drag(page, root.locator('[data-handle="1"]'), -30, 40)
    moved = state(page)
    assert moved["control"][1] != current["control"][1] and moved["point"] == 1
    assert not np.allclose(np.add(moved["position"], np.divide(moved["derivative"], 3)), tip)
    assert_computed_as_in_python(moved)


@pytest.mark.browser
def test_the_twin_names_b_and_p_and_its_names_follow_a_drag(mounted):
    page = mounted(BezierAsHermiteApp)
    root = page.locator(FIGURE)
    names = [root.locator(f'[data-handle="{i}"]').get_attribute("aria-label") for i in range(4)]
    assert names == [
        "B0 = P0, x 0.0, y 0.5",
        "B1, x 1.0, y 4.0",
        "B2, x 4.5, y 4.5",
        "B3 = P1, x 5.5, y 2.5",
    ]
    tangent = root.locator("text", has_text="P0'")
    before = tangent.bounding_box()
    drag(page, root.locator('[data-handle="1"]'), 40, 30)
    current = state(page)
    b0, b1 = np.array(current["control"][:2])
    assert np.allclose(current["geometry"][2], 3 * (b1 - b0)) and current["point"] == 1
    assert_computed_as_in_python(current, BezierAsHermiteApp)
    after = tangent.bounding_box()
    assert after["x"] > before["x"] + 10 and after["y"] > before["y"] + 5  # half way to B1
    distance = root.get_by_role("status", name="largest distance between the two:")
    assert re.fullmatch(r"\d\.\de−1\d", distance.inner_text())
    geometry = root.get_by_role("status", name="G = [P0, P1, P0', P1']:").inner_text()
    assert geometry.startswith("(0.0, 0.5), (5.5, 2.5), (")


@pytest.mark.browser
def test_both_figures_speak_danish(mounted):
    page = mounted(BezierApp, width=390, language="da", show_tangent=True, elevate=1)
    root = page.locator(FIGURE)
    assert (
        root.get_attribute("lang") == "da"
        and root.get_by_role("combobox", name="kontrolpunkt").is_visible()
    )
    assert root.locator("figcaption").inner_text() == "Bézierkurve af grad n = 3"
    legend = root.locator(".cubic-figure__legend").inner_text()
    assert "konvekst hylster" in legend and "graden hævet til 4" in legend
    assert root.get_by_role("slider", name="hæv graden med").is_visible()
    page = mounted(BezierAsHermiteApp, width=390, language="da")
    root = page.locator(FIGURE)
    assert "Hermite-tvilling" in root.locator(".cubic-figure__legend").inner_text()
    geometry = root.get_by_role("status", name="G = [P0, P1, P0', P1']:").inner_text()
    assert geometry == "(0,0; 0,5); (5,5; 2,5); (3,0; 10,5); (3,0; −6,0)"
    assert root.get_by_role("status", name="største afstand mellem de to:").is_visible()
    box = root.bounding_box()
    assert box["x"] >= 0 and box["x"] + box["width"] <= 390
