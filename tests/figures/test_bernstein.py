"""BernsteinApp: its checked traits (n an integer in 1..20, u in [0, 1]), its values against
numeric, exact fractions and SciPy's binomial distribution, its picture; and in Chromium the
degree slider by keys (up to the highest degree), u's slider and handle, the readouts, Danish."""

from __future__ import annotations

import json
from fractions import Fraction
from math import comb
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.stats import binom

from cubic_curves import numeric
from cubic_curves.figures import BernsteinApp
from cubic_curves.figures import bernstein as module
from tests.figures.pages import drag, figure_element, open_page, page_html
from tests.test_site import faults

STATIC = Path(module.__file__).parent / "static"
FIGURE = '[data-cubic-figure="bernstein"]'


def test_keeps_the_old_signature_and_defaults():
    app = BernsteinApp()
    assert (app.n, app.u) == (3, 0.3)
    assert BernsteinApp(5, 0.75).state["n"] == 5  # positional, as before
    app.close()


@pytest.mark.parametrize(
    ("arguments", "error", "message"),
    [
        ({"n": 100}, ValueError, r"^n must be an integer in 1..20 \(the figure's highest degree\)"),
        ({"n": 0}, ValueError, r"^n must be an integer in 1..20"),
        ({"n": 2.5}, TypeError, r"^n must be an integer, got 2.5 \(float\)"),
        ({"n": 3.0}, TypeError, r"^n must be an integer, got 3.0 \(float\)"),
        ({"n": "3"}, TypeError, r"^n must be an integer, got '3' \(str\)"),
        ({"n": True}, TypeError, r"^n must be an integer, got True \(bool\)"),
        ({"u": 1.0000000000000002}, ValueError, r"^u must be a number in \[0, 1\], got 1.00000"),
        ({"u": np.nan}, ValueError, r"^u must be a number in \[0, 1\], got nan"),
    ],
)
def test_a_bad_argument_is_refused_by_name_never_rounded_or_clamped(arguments, error, message):
    with pytest.raises(error, match=message):
        BernsteinApp(**arguments)


def test_setting_a_bad_value_is_refused_and_changes_nothing():
    app = BernsteinApp()
    before = app.state
    for name, value in (("n", 21), ("u", -0.5), ("n", np.int64(0))):
        with pytest.raises(ValueError, match=f"^{name} must be"):
            setattr(app, name, value)
    assert app.state == before
    app.n = np.int64(20)  # NumPy's integers are integers
    assert app.values.shape == (21,)
    app.close()


@given(st.integers(1, module.MAX_DEGREE), st.floats(0, 1))
def test_the_values_are_numerics_the_exact_ones_and_the_binomial_distributions(n, u):
    app = BernsteinApp(n, u)
    try:
        expected = [float(numeric.bernstein(n, i, u)) for i in range(n + 1)]
        assert app.values.tolist() == expected
        exact = [
            float(comb(n, i) * (1 - Fraction(u)) ** (n - i) * Fraction(u) ** i)
            for i in range(n + 1)
        ]
        assert np.allclose(app.values, exact, rtol=1e-14, atol=0)
        if u == 0 or u > 1e-300:  # SciPy's own binomial overflows at subnormal u
            assert np.allclose(
                app.values, binom.pmf(np.arange(n + 1), n, u), rtol=1e-12, atol=1e-300
            )
        assert app.total == pytest.approx(1.0, abs=1e-14)
        assert app.state["values"] == expected and app.state["total"] == app.total
    finally:
        app.close()


def test_the_picture_names_each_polynomial_and_speaks_danish():
    import matplotlib.pyplot as plt

    app = BernsteinApp(n=12, u=0.5, language="da")
    picture = BernsteinApp.draw(app.state)
    (ax,) = picture.axes
    assert ax.get_title() == "Bernstein-polynomier af grad n = 12"
    legend = [text.get_text() for text in ax.get_legend().get_texts()]
    assert legend[:3] == ["sum", "J₁₂,₀", "J₁₂,₁"] and legend[-1] == "J₁₂,₁₂" and len(legend) == 14
    assert ax.texts[0].get_text() == "u = 0,50   summen af vægtene i u: 1,000"
    dots = [line for line in ax.get_lines() if line.get_marker() == "o"]
    assert [dot.get_ydata()[0] for dot in dots] == pytest.approx(app.values.tolist())
    plt.close(picture)
    app.close()


# ------------------------------------------------------------------------- browser


@pytest.fixture
def mounted(static_pages):
    base, folder, browser = static_pages
    opened = []

    def mount(**arguments):
        app = BernsteinApp(**arguments)
        name = f"bernstein-{len(opened)}-{app.language}.html"
        page = page_html(figure_element(app.bundle()), lang=app.language)
        (folder / name).write_text(page, encoding="utf-8")
        app.close()
        context, page, log = open_page(browser, base + name)
        page.evaluate("globalThis.cubicFigures.then(() => true)")
        opened.append((context, log))
        return page

    yield mount
    for context, log in opened:
        context.close()
        assert faults(log) == {}


def state(page) -> dict:
    return json.loads(page.locator(FIGURE).get_attribute("data-state"))


def assert_values_are_numerics(current: dict) -> None:
    n, u = current["n"], current["u"]
    expected = [float(numeric.bernstein(n, i, u)) for i in range(n + 1)]
    assert np.allclose(current["values"], expected, rtol=1e-12, atol=1e-300)
    assert current["total"] == pytest.approx(1.0, abs=1e-14)


@pytest.mark.browser
def test_the_degree_slider_steps_by_keys_up_to_twenty(mounted):
    page = mounted()
    root = page.locator(FIGURE)
    degree = root.get_by_role("slider", name="degree n")
    degree.focus()
    page.keyboard.press("ArrowRight")
    current = state(page)
    assert current["n"] == 4 and len(current["values"]) == 5
    assert_values_are_numerics(current)
    assert root.locator("figcaption").inner_text() == "Bernstein polynomials of degree n = 4"
    page.keyboard.press("End")
    current = state(page)
    assert current["n"] == 20
    assert_values_are_numerics(current)
    legend = root.locator(".cubic-figure__legend li").all_inner_texts()
    assert legend[0] == "J₂₀,₀" and legend[20] == "J₂₀,₂₀" and legend[21] == "sum"
    page.keyboard.press("Home")
    assert state(page)["n"] == 1


@pytest.mark.browser
def test_the_u_slider_moves_the_dots_and_the_readouts_follow(mounted):
    page = mounted(language="da")
    root = page.locator(FIGURE)
    root.get_by_label("u", exact=True).fill("0.75")
    current = state(page)
    assert current["u"] == 0.75
    assert_values_are_numerics(current)
    total = root.get_by_role("status", name="summen af vægtene i u:")
    assert total.inner_text() == "1,000"
    largest = root.get_by_role("status", name="største vægt i u:")
    assert largest.inner_text() == f"J₃,₂ = {float(numeric.bernstein(3, 2, 0.75)):.3f}".replace(
        ".", ","
    )


@pytest.mark.browser
def test_the_u_handle_is_dragged_along_the_axis_and_moved_by_keys(mounted):
    page = mounted(n=5)
    handle = page.locator(f'{FIGURE} [data-handle="0"]')
    assert handle.get_attribute("aria-label") == "u, x 0.3, y −0.1"
    drag(page, handle, 2000, -300)  # far right and up: u stops at 1, on the axis
    current = state(page)
    assert current["u"] == 1.0 and current["values"][-1] == 1.0
    assert handle.get_attribute("aria-label") == "u, x 1.0, y −0.1"
    handle.focus()
    page.keyboard.press("ArrowLeft")
    current = state(page)
    assert current["u"] == pytest.approx(0.99, abs=1e-15)
    assert_values_are_numerics(current)
