"""CurvatureApp: its checked traits, what it computes (against numeric on generated states), its
picture (Python); and in Chromium what only it does: the choice of tangents, the comb's length,
the jumps below each plot, a drag, all computed as Python computes them."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cubic_curves import numeric
from cubic_curves.figures import CurvatureApp
from cubic_curves.figures.curvature import DEFAULT_HAND_TANGENTS, DEFAULT_POINTS, TANGENTS
from tests.figures.pages import drag, figure_element, open_page, page_html
from tests.figures.test_site_figures import assert_computed_as_in_python
from tests.support.strategies import point_sets
from tests.test_site import faults

POINTS = [[0.0, 0.5], [1.5, 3.0], [3.0, 1.0], [4.5, 3.5], [6.0, 1.5]]
HAND = [[2.0, 2.0], [2.0, 0.0], [2.0, 0.0], [2.0, 0.0], [2.0, -2.0]]


def expected_spline(points, tangents, hand):
    """The curve the app must have, built from numeric here."""
    return {
        "natural": lambda: numeric.natural_spline(points),
        "Catmull-Rom": lambda: numeric.catmull_rom_spline(points),
        "by hand": lambda: numeric.HermiteSpline(points, hand),
    }[tangents]()


# ------------------------------------------------------------------- construction


def test_keeps_the_old_signature_and_defaults():
    figure = CurvatureApp()
    assert np.array_equal(figure.points, DEFAULT_POINTS) and figure.points.tolist() == POINTS
    assert np.array_equal(figure.hand_tangents, DEFAULT_HAND_TANGENTS)
    assert figure.tangents == "natural" and figure.scale == -0.25 and figure.point == 0
    figure.close()
    positional = CurvatureApp(POINTS, HAND, "by hand", 0.5)  # as the old app was called
    assert positional.tangents == "by hand" and positional.scale == 0.5
    positional.close()


@pytest.mark.parametrize(
    ("arguments", "error", "message"),
    [
        ({"points": [[0, 0]]}, ValueError, r"points must hold at least 2 points, got 1"),
        (
            {"hand_tangents": [[1, 0]] * 3},
            ValueError,
            r"hand_tangents must have the shape of points \(5, 2\), got shape \(3, 2\)",
        ),
        ({"hand_tangents": [[1, 0, 0]] * 5}, ValueError, r"hand_tangents must have shape \(m, 2\)"),
        ({"tangents": "smooth"}, ValueError, r"tangents must be one of 'natural', 'Catmull-Rom'"),
        ({"tangents": 1}, TypeError, r"tangents must be a string, one of 'natural'"),
        ({"scale": 2}, ValueError, r"scale must be a number in \[-1, 1\], got 2.0"),
        ({"scale": float("nan")}, ValueError, r"scale must be a number in \[-1, 1\], got nan"),
        ({"scale": "0.5"}, TypeError, r"scale must contain real numbers, got '0.5'"),
        ({"scale": True}, TypeError, r"scale must contain real numbers, got dtype bool"),
        ({"point": 5}, ValueError, r"point must be an integer in 0..4"),
    ],
)
def test_a_bad_argument_is_refused_by_name(arguments, error, message):
    with pytest.raises(error, match=message):
        CurvatureApp(**arguments)


@pytest.mark.parametrize(
    ("name", "value", "error", "message"),
    [
        ("tangents", "by foot", ValueError, r"tangents must be one of"),
        ("scale", -1.5, ValueError, r"scale must be a number in \[-1, 1\], got -1.5"),
        ("hand_tangents", [[1, 0]] * 4, ValueError, r"hand_tangents must have the shape of"),
        ("points", [[0, 0]] * 6, ValueError, r"points must have the shape of hand_tangents"),
    ],
)
def test_setting_a_bad_value_is_refused_and_changes_nothing(name, value, error, message):
    figure = CurvatureApp()
    before = figure.state
    with pytest.raises(error, match=message):
        setattr(figure, name, value)
    assert json.dumps(figure.state) == json.dumps(before)
    figure.close()


def test_other_points_come_with_their_hand_tangents_at_once():
    figure = CurvatureApp()
    figure.point = 4
    with figure.hold_trait_notifications():
        figure.points = POINTS[:3]
        figure.hand_tangents = HAND[:3]
    assert figure.point == 2 and len(figure.state["curvature"]) == 1
    figure.close()


# ------------------------------------------------------------------------ computed


@settings(max_examples=40, deadline=None)
@given(
    point_sets(min_points=2, max_points=9, dimensions=(2,)),
    st.sampled_from(TANGENTS),
    st.floats(-1, 1),
)
def test_the_state_is_what_numeric_computes_for_any_points(points, tangents, scale):
    hand = np.roll(points, 1, axis=0) - points + 0.5  # any tangents, as many as points
    spline = expected_spline(points, tangents, hand)
    joints = spline.knots[1:-1]
    left = np.nextafter(joints, -np.inf)  # the left limit, as numeric.joint_jumps takes it
    try:
        kappa = np.column_stack([numeric.curvature(spline, t) for t in (left, joints)])
    except ValueError:  # a curve so small that κ is beyond the floats: the app refuses it too
        with pytest.raises(ValueError, match=r"^(points|tangents) give a curve that bends by"):
            CurvatureApp(points, hand, tangents, scale)
        return
    figure = CurvatureApp(points, hand, tangents, scale)
    try:
        assert np.array_equal(figure.tangent_vectors, spline.tangents)
        assert np.array_equal(figure.curvature, kappa, equal_nan=True)
        for name, nu in (("Q'", 1), ("Q''", 2)):
            sizes = [np.linalg.norm(spline(t, nu), axis=-1) for t in (left, joints)]
            assert figure.jumps[name] == (
                float(np.max(numeric.joint_jumps(spline, nu), initial=0.0)),
                float(np.max(sizes, initial=0.0)),
            )
        with np.errstate(invalid="ignore"):  # a NaN κ (Q' = 0) is no jump, no size
            jumps = np.abs(kappa[:, 1] - kappa[:, 0])
        assert figure.jumps["curvature"] == (
            float(np.nanmax(jumps, initial=0.0)),
            float(np.nanmax(np.abs(kappa), initial=0.0)),
        )
        json.loads(json.dumps(figure.state))
    finally:
        figure.close()


@pytest.mark.parametrize("tangents", TANGENTS)
def test_every_kind_is_c1_and_only_the_natural_spline_is_c2(tangents):
    figure = CurvatureApp(tangents=tangents)
    jumps = figure.jumps
    assert jumps["Q'"][0] < 1e-12 * jumps["Q'"][1]  # shared tangents: Q' never jumps
    if tangents == "natural":
        assert jumps["Q''"][0] < 1e-12 * jumps["Q''"][1]
        assert jumps["curvature"][0] < 1e-12 * jumps["curvature"][1]
    else:
        assert jumps["Q''"][0] > 0.1 * jumps["Q''"][1]
        assert jumps["curvature"][0] > 0.1 * jumps["curvature"][1]
    figure.close()


def test_the_default_curve_turns_right_over_p1_and_left_through_p2():
    figure = CurvatureApp()
    (right_before, right_after), (left_before, left_after), _ = figure.curvature
    assert right_before < 0 and right_after < 0 < left_before and 0 < left_after
    figure.close()


def test_a_joint_where_the_curve_stops_has_no_curvature_and_no_jump_is_made_of_it():
    """Catmull-Rom with P0 = P2 gives P1 the tangent 0: Q'(1) = 0, κ(1) is NaN (no direction)."""
    figure = CurvatureApp([[0, 0], [2, 2], [0, 0], [3, 0]], [[1, 0]] * 4, "Catmull-Rom")
    assert np.array_equal(figure.tangent_vectors[1], [0.0, 0.0])
    assert np.isnan(figure.curvature[0, 1]) and np.isfinite(figure.curvature[1]).all()
    assert all(np.isfinite(pair).all() for pair in figure.jumps.values())
    figure.close()


def test_a_curve_that_bends_beyond_the_floats_is_refused_by_the_trait_that_makes_it():
    tiny = np.array(POINTS) * 1e-310
    with pytest.raises(ValueError, match=r"^points give a curve that bends by more than 1.8e308"):
        CurvatureApp(tiny, HAND)
    figure = CurvatureApp(tangents="by hand")
    with pytest.raises(ValueError, match=r"^hand_tangents give a curve that bends"):
        figure.hand_tangents = np.array(HAND) * 1e-310
    figure.tangents = "natural"
    figure.hand_tangents = np.array(HAND) * 1e-310  # not drawn with natural tangents
    with pytest.raises(ValueError, match=r"^tangents give a curve that bends"):
        figure.tangents = "by hand"
    assert figure.tangents == "natural"
    figure.close()


def test_two_points_have_no_joints():
    figure = CurvatureApp([[0, 0], [3, 1]], [[1, 1], [1, -1]], "by hand")
    assert figure.curvature.shape == (0, 2)
    assert figure.jumps == {"Q'": (0.0, 0.0), "Q''": (0.0, 0.0), "curvature": (0.0, 0.0)}
    figure.close()


# ------------------------------------------------------------------------- picture


def test_the_picture_has_the_comb_and_three_plots_with_their_jumps():
    import matplotlib.pyplot as plt

    figure = CurvatureApp(tangents="Catmull-Rom", scale=0.5)
    picture = CurvatureApp.draw(figure.state)
    axes = {ax.get_title(): ax for ax in picture.axes}
    assert set(axes) == {
        "curvature comb",
        "Q'(t) across the joints",
        "Q''(t) across the joints",
        "curvature κ(t) across the joints",
    }
    comb = axes["curvature comb"]
    labels = {text.get_text() for text in comb.get_legend().get_texts()}
    assert {"Q", "points", "tangents (× 0.5)", "comb: teeth 0.5 × κ long"} <= labels
    tips = comb.get_lines()[0].get_xydata()  # the comb's tips, from numeric's comb
    t = np.linspace(0, 1, 64)
    t[-1] = np.nextafter(1.0, 0)
    expected = numeric.curvature_comb(figure.spline, t, 0.5)[1]
    assert np.allclose(tips[:64], expected)
    notes = [
        text.get_text() for ax in picture.axes for text in ax.texts if "jump" in text.get_text()
    ]
    jump = figure.jumps["Q''"][0]
    assert f"largest jump of Q'' at a joint: {jump:.1e}".replace("-", "\u2212") in notes
    plt.close(picture)
    figure.close()


def test_a_danish_picture_speaks_danish():
    import matplotlib.pyplot as plt

    figure = CurvatureApp(language="da")
    picture = CurvatureApp.draw(figure.state)
    titles = {ax.get_title() for ax in picture.axes}
    assert {"krumningskam", "krumning κ(t) hen over samlingerne"} <= titles
    labels = {text.get_text() for ax in picture.axes for text in ax.get_legend().get_texts()}
    assert {"punkter", "tangentvektorer (× 0,5)", "krumningskam: tænder −0,25 × κ lange"} <= labels
    assert figure.alt_text() == "Krumning: figuren med startværdierne"
    plt.close(picture)
    figure.close()


# ---------------------------------------------------------------- in the browser

FIGURE = '[data-cubic-figure="curvature"]'


@pytest.fixture
def browser_figure(static_pages):
    """The default figure on a page of its own: (page, root)."""
    base, folder, browser = static_pages
    app = CurvatureApp()
    (folder / "curvature.html").write_text(
        page_html(figure_element(app.bundle()), styles=True), encoding="utf-8"
    )
    app.close()
    context, page, log = open_page(browser, f"{base}curvature.html")
    page.evaluate("globalThis.cubicFigures.then(() => true)")
    yield page, page.locator(FIGURE)
    context.close()
    assert faults(log) == {}


def state(root) -> dict:
    return json.loads(root.get_attribute("data-state"))


def shown_number(text: str) -> float:
    """A number as the figure writes it ("6,8e+0", "−1.2"), read back."""
    return float(text.replace("\u2212", "-").replace(",", "."))


@pytest.mark.browser
def test_in_the_browser_each_kind_of_tangents_comb_length_and_jump_as_python(browser_figure):
    page, root = browser_figure
    assert_computed_as_in_python(state(root), "CurvatureApp")
    for label, kind in (
        ("Catmull-Rom", "Catmull-Rom"),
        ("by hand", "by hand"),
        ("natural", "natural"),
    ):
        root.get_by_label(label, exact=True).check()
        current = state(root)
        assert current["tangents"] == kind
        assert_computed_as_in_python(current, "CurvatureApp")
        if kind == "by hand":
            assert current["tangent_vectors"] == HAND
    root.get_by_label("Catmull-Rom", exact=True).check()
    shown = [
        shown_number(text)
        for text in root.locator(".cubic-figure__readout-value").all_inner_texts()
    ]
    jumps = CurvatureApp(tangents="Catmull-Rom").jumps
    assert shown[0] < 1e-12 * jumps["Q'"][1]  # Q' does not jump: rounding
    for got, name in zip(shown[1:], ("Q''", "curvature"), strict=True):  # 2 digits of each jump
        assert got == pytest.approx(jumps[name][0], rel=0.01)
    root.get_by_label("comb length").fill("0.6")
    current = state(root)
    assert current["scale"] == 0.6
    assert "comb: teeth 0.60 × κ long" in root.locator(".cubic-figure__legend").first.inner_text()


@pytest.mark.browser
def test_in_the_browser_a_drag_and_a_key_move_a_point_and_everything_follows(browser_figure):
    page, root = browser_figure
    root.get_by_label("Catmull-Rom", exact=True).check()
    target = root.locator('[data-point="2"]')
    drag(page, target, 20, -30, steps=4)
    dragged = state(root)
    assert dragged["point"] == 2 and dragged["points"][2] != POINTS[2]
    assert_computed_as_in_python(dragged, "CurvatureApp")
    target.focus()
    page.keyboard.press("Shift+ArrowDown")
    moved = state(root)
    assert np.allclose(np.subtract(moved["points"][2], dragged["points"][2]), [0, -1])
    assert_computed_as_in_python(moved, "CurvatureApp")
