"""HermiteSegmentApp: its checked traits (exactly two points, angles, lengths, u in [0, 1]), what
it computes (the tangents, Q(u), the weights U M) against numeric and the closed-form basis, its
picture; and in Chromium what only this figure does: a tangent's tip dragged and moved by keys,
the u slider and handle, the weighted sum, its words in Danish."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cubic_curves import numeric
from cubic_curves.figures import HermiteSegmentApp
from cubic_curves.figures import hermite as module
from tests.figures.pages import centre, figure_element, open_page, page_html
from tests.support.strategies import point_sets
from tests.test_site import faults

STATIC = Path(module.__file__).parent / "static"
FIGURE = '[data-cubic-figure="hermite"]'


@pytest.fixture
def app():
    figure = HermiteSegmentApp()
    yield figure
    figure.close()


def basis(u: float) -> np.ndarray:
    """The Hermite basis written out (the slides' H0 … H3), independent of M and of numeric."""
    return np.array(
        [2 * u**3 - 3 * u**2 + 1, -2 * u**3 + 3 * u**2, u**3 - 2 * u**2 + u, u**3 - u**2]
    )


# ------------------------------------------------------------------- construction


def test_keeps_the_old_signature_and_defaults(app):
    assert app.points.tolist() == [[0.0, 0.0], [4.0, 0.0]]
    assert app.angles == (60.0, -60.0) and app.lengths == (6.0, 6.0) and app.u == 0.3
    assert app.limits == module.LIMITS and app.point == 0
    again = HermiteSegmentApp(((1, 1), (3, 0)), (0, 90), (2, 3), 0.5)  # positional, as before
    assert again.angles == (0.0, 90.0) and again.lengths == (2.0, 3.0) and again.u == 0.5


@pytest.mark.parametrize(
    ("arguments", "error", "message"),
    [
        ({"points": [[0, 0], [2, 1], [4, 0]]}, ValueError, r"points must hold exactly 2 points"),
        ({"points": [[0, 0]]}, ValueError, r"points must hold at least 2 points, got 1"),
        ({"points": [[0, 0], [1, np.nan]]}, ValueError, r"points must be finite"),
        ({"u": 2.0}, ValueError, r"^u must be a number in \[0, 1\], got 2.0$"),
        ({"u": -1e-300}, ValueError, r"^u must be a number in \[0, 1\], got -1e-300$"),
        ({"u": np.nan}, ValueError, r"^u must be a number in \[0, 1\], got nan$"),
        ({"u": "0.3"}, TypeError, r"^u must contain real numbers, got '0.3'"),
        ({"u": True}, TypeError, r"^u must contain real numbers"),
        ({"u": [0.3, 0.4]}, ValueError, r"^u must be a single number, got shape \(2,\)"),
        ({"angles": (60, 181)}, ValueError, r"^angles\[1\] must be a number in \[-180, 180\]"),
        ({"angles": (60,)}, ValueError, r"^angles must be two numbers, for P0' and P1'"),
        ({"lengths": (-1, 6)}, ValueError, r"^lengths\[0\] must be a number in \[0, 12\], got -1"),
        ({"lengths": (6, 12.5)}, ValueError, r"^lengths\[1\] must be a number in \[0, 12\]"),
        ({"lengths": (6, np.inf)}, ValueError, r"^lengths\[1\] must be a number in \[0, 12\]"),
    ],
)
def test_a_bad_argument_is_refused_by_name_never_clamped(arguments, error, message):
    with pytest.raises(error, match=message):
        HermiteSegmentApp(**arguments)


@pytest.mark.parametrize(
    ("name", "value", "message"),
    [
        (
            "points",
            [[0, 0], [1, 1], [2, 0]],
            r"points must hold exactly 2 points, P0 and P1, got 3",
        ),
        ("u", 1.5, r"u must be a number in \[0, 1\], got 1.5"),
        ("angles", (0, -190), r"angles\[1\] must be a number in \[-180, 180\]"),
        ("lengths", (1, 2, 3), r"lengths must be two numbers"),
        ("point", 2, r"point must be an integer in 0..1"),
    ],
)
def test_setting_a_bad_value_is_refused_and_changes_nothing(app, name, value, message):
    before = app.state
    with pytest.raises(ValueError, match=message):
        setattr(app, name, value)
    assert app.state == before


# -------------------------------------------------------------------------- state


def test_the_state_holds_the_traits_and_what_they_compute(app):
    state = app.state
    assert set(state) == {
        *("points", "point", "limits", "angles", "lengths", "u", "language"),
        *("tangents", "position", "weights"),
    }
    assert state["angles"] == (60.0, -60.0)
    assert np.allclose(state["tangents"], [[3, 3 * 3**0.5], [3, -3 * 3**0.5]], rtol=1e-15)
    assert json.loads(json.dumps(state))["weights"] == pytest.approx(basis(0.3).tolist())


@given(
    point_sets(min_points=2, max_points=2, dimensions=(2,)),
    st.lists(st.floats(-180, 180), min_size=2, max_size=2),
    st.lists(st.floats(0, 12), min_size=2, max_size=2),
    st.floats(0, 1),
)
def test_what_it_computes_is_numerics_and_the_weighted_sum_of_the_geometry(
    points, angles, lengths, u
):
    figure = HermiteSegmentApp(points, angles, lengths, u)
    try:
        radians = np.radians(angles)
        tangents = np.array(lengths)[:, None] * np.column_stack([np.cos(radians), np.sin(radians)])
        assert np.array_equal(figure.tangents, tangents)
        assert np.array_equal(figure.position, numeric.hermite_segment(*points, *tangents, u))
        assert np.allclose(figure.weights, basis(u), rtol=0, atol=1e-15)
        geometry = np.vstack([points, tangents])  # Q(u) = U M G: the weights times G
        size = np.abs(geometry).max() + 1
        assert np.allclose(figure.weights @ geometry, figure.position, rtol=0, atol=1e-13 * size)
        low, high = np.array(figure.limits).reshape(2, 2).T  # the points and tips are drawn
        tips = points + module.TANGENT_SCALE * tangents
        assert np.all(low < np.vstack([points, tips]).min(axis=0))
        assert np.all(np.vstack([points, tips]).max(axis=0) < high)
    finally:
        figure.close()


def test_setting_a_trait_updates_what_is_computed(app):
    app.angles, app.lengths, app.u = (90, -90), (4, 4), 0.5
    assert app.tangents.round(12).tolist() == [[0, 4], [0, -4]]
    assert app.position.round(12).tolist() == [2.0, 1.0]  # half way, pushed up by P0'
    app.points = [[0, 0], [4, 8]]
    assert app.limits[3] == 9.0  # the area widened, with a margin
    assert app.position.round(12).tolist() == [2.0, 5.0]


def test_what_the_browser_sends_is_checked_like_what_a_cell_sets(app):
    app.set_state({"angles": [10.5, -20.25], "lengths": [3.5, 0.0], "u": 0.75})
    assert app.angles == (10.5, -20.25) and app.lengths == (3.5, 0.0) and app.u == 0.75
    with pytest.raises(ValueError, match=r"^u must be a number in \[0, 1\]"):
        app.set_state({"u": 1.25})


# ------------------------------------------------------------------------- picture


def test_the_picture_labels_the_points_and_tangents_and_speaks_danish():
    import matplotlib.pyplot as plt

    figure = HermiteSegmentApp(language="da")
    picture = HermiteSegmentApp.draw(figure.state)
    curve, basis_axes = picture.axes
    assert [curve.get_title(), basis_axes.get_title()] == ["Q(u) = U M G", "elementerne i U M"]
    names = {text.get_text(): text.xy for text in curve.texts}
    assert set(names) == {"P0", "P1", "P0'", "P1'"}
    assert np.allclose(names["P1'"], figure.points[1] + 0.5 * figure.tangents[1])
    legend = [text.get_text() for text in basis_axes.get_legend().get_texts()]
    assert legend == ["vægt af P0", "vægt af P1", "vægt af P0'", "vægt af P1'"]
    assert basis_axes.texts[0].get_text() == "u = 0,30"
    (moving,) = [line for line in curve.get_lines() if line.get_label() == "Q(u)"]
    assert np.allclose(moving.get_xydata()[0], figure.position)
    plt.close(picture)
    figure.close()


# ------------------------------------------------------------------------- browser


@pytest.fixture
def mounted(static_pages):
    base, folder, browser = static_pages
    opened = []

    def mount(width=1280, **arguments):
        figure = HermiteSegmentApp(**arguments)
        name = f"hermite-{len(opened)}-{figure.language}.html"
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
    traits = {k: current[k] for k in HermiteSegmentApp.class_traits(state=True)}
    figure = HermiteSegmentApp(**traits)
    for key in HermiteSegmentApp.computed:
        assert np.allclose(current[key], getattr(figure, key), rtol=0, atol=1e-12), key
    figure.close()


@pytest.mark.browser
def test_dragging_a_tangents_tip_turns_and_stretches_it(mounted):
    page = mounted()
    tip = page.locator(f'{FIGURE} [data-handle="1"]')
    assert tip.get_attribute("aria-label") == "P1', x 5.5, y −2.6"
    x, y = centre(tip)
    px, _ = centre(page.locator(f'{FIGURE} [data-point="1"]'))
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(px, y - 400, steps=6)  # far straight up: the tip stops at the edge
    page.mouse.up()
    current = state(page)
    assert current["points"] == [[0, 0], [4, 0]] and current["angles"][0] == 60
    assert current["angles"][1] == pytest.approx(90, abs=2) and current["lengths"][1] <= 12
    assert current["lengths"][1] > 6
    assert_computed_as_in_python(current)


@pytest.mark.browser
def test_keys_move_a_tip_and_the_u_slider_and_handle_move_q(mounted):
    page = mounted(angles=(0, 0), lengths=(4, 4))
    page.locator(f'{FIGURE} [data-handle="0"]').first.focus()  # P0''s tip (then u's handle)
    page.keyboard.press("Shift+ArrowUp")  # the tip from (2, 0) to (2, 1): P0' = (4, 2)
    current = state(page)
    assert current["lengths"][0] == pytest.approx(20**0.5)
    assert current["angles"][0] == pytest.approx(np.degrees(np.arctan2(2, 4)))
    page.locator(FIGURE).get_by_label("u", exact=True).fill("0.7")
    handle = page.locator(f'{FIGURE} [data-handle="0"]').nth(1)  # u on the basis panel's axis
    assert handle.get_attribute("aria-label") == "u, x 0.7, y −0.2"
    handle.focus()
    page.keyboard.press("Shift+ArrowRight")  # u by 0.1
    current = state(page)
    assert current["u"] == pytest.approx(0.8, abs=1e-15)
    assert_computed_as_in_python(current)
    readout = page.locator(FIGURE).get_by_role("status", name="Q(u) as a weighted sum:")
    w = basis(current["u"])
    expected = f"{w[0]:.3f} P0 + {w[1]:.3f} P1 + {w[2]:.3f} P0' − {-w[3]:.3f} P1'"
    assert readout.inner_text().startswith(expected)
    x, y = numeric.hermite_segment(*current["points"], *current["tangents"], current["u"])
    assert readout.inner_text().endswith(f" = ({x:.2f}, {y:.2f})".replace("-", "−"))


@pytest.mark.browser
def test_the_sliders_set_each_tangent_and_danish_is_spoken(mounted):
    page = mounted(width=390, language="da")
    root = page.locator(FIGURE)
    root.get_by_label("vinkel for P1' (°)").fill("90")
    root.get_by_label("længde af P0'").fill("0")
    current = state(page)
    assert current["angles"] == [60, 90] and current["lengths"] == [0, 6]
    assert_computed_as_in_python(current)
    assert root.locator('[data-point="0"]').get_attribute("aria-label") == "P0, x 0,0, y 0,0"
    assert root.locator("figcaption").all_inner_texts() == ["Q(u) = U M G", "elementerne i U M"]
    assert "vægt af P0'" in root.locator(".cubic-figure__legend").nth(1).inner_text()
    assert (
        root.get_by_role("status", name="Q(u) som vægtet sum:")
        .inner_text()
        .endswith("(0,86; −0,38)")
    )
