"""math.js's end conditions against numeric (notebook 07), under Node's test runner and in Chromium.

Every end condition and every pair (start, end) of the four open ones, with their given end
tangents and second derivatives, on uniform, chord and uneven knots, with 2, 3, 4 and 7 points
in 1-D to 3-D: the few-point rows SciPy chooses for not-a-knot (the chord's slope, the
parabola) included. math.js must agree to 1e-12 relative to the largest value of each case.
"""

from __future__ import annotations

import itertools
import json
import shutil

import numpy as np
import pytest

from cubic_curves import numeric
from cubic_curves.conditions import EACH_END, SPLINE_END_CONDITIONS
from cubic_curves.figures.library import write_static
from tests.figures.pages import serving
from tests.figures.test_math import CHECK_IN_PAGE, HERE, case, node_test

RNG = np.random.default_rng(7)
EVERY_ENDS = [*SPLINE_END_CONDITIONS, *itertools.product(EACH_END, EACH_END)]
VALUES = {"clamped": "end_tangents", "second-derivative": "end_second_derivatives"}


def given_values(ends, dimension: int) -> dict:
    """The keywords the ends take: a random vector at each end that uses one, None elsewhere."""
    pair = (ends, ends) if isinstance(ends, str) else ends
    keywords = {}
    for condition, keyword in VALUES.items():
        if condition in pair:
            keywords[keyword] = [
                RNG.normal(size=dimension) * 3 if c == condition else None for c in pair
            ]
    return keywords


def fixtures() -> list[dict]:
    cases = []
    for count, dimension in ((2, 1), (3, 2), (4, 3), (7, 2)):
        points = RNG.normal(size=(count, dimension)) * 2
        for kind in ("uniform", "chord", "array"):
            for ends in EVERY_ENDS:
                closed = ends == "closed"
                knots = (
                    np.cumsum(RNG.uniform(0.1, 3.0, count + closed)) if kind == "array" else kind
                )
                options = {"ends": ends, "knots": knots, **given_values(ends, dimension)}
                name = f"{count} points {kind} {ends}"
                tangents = numeric.natural_tangents(points, **options)
                cases.append(case(name, "natural_tangents", tangents, points=points, **options))
                spline = numeric.natural_spline(points, **options)
                t = np.linspace(*spline.domain, 13)
                for nu in range(4):
                    values = spline(t, nu)
                    if np.abs(values).max() < 1e-9 * np.abs(points).max():
                        continue  # zero but for rounding (Q''' of a parabola): nothing to compare
                    cases.append(
                        case(
                            f"{name} nu={nu}",
                            "natural_spline",
                            values,
                            points=points,
                            t=t,
                            nu=nu,
                            **options,
                        )
                    )
    return cases


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    """The site's copy of the browser code, the checks, and numeric's fixtures."""
    folder = tmp_path_factory.mktemp("math-end-conditions")
    write_static(folder)
    for name in ("math_checks.mjs", "math.test.mjs"):
        shutil.copy(HERE / name, folder / name)
    (folder / "fixtures.json").write_text(json.dumps(fixtures()), encoding="utf-8")
    return folder


def test_the_fixtures_hold_every_end_condition_and_pair_with_few_points_and_uneven_knots(folder):
    cases = json.loads((folder / "fixtures.json").read_text())
    ends = {json.dumps(c["args"]["ends"]) for c in cases}
    assert len(ends) == len(SPLINE_END_CONDITIONS) + len(EACH_END) ** 2 == 21
    counts = {len(c["args"]["points"]) for c in cases}
    assert counts == {2, 3, 4, 7}
    assert any(isinstance(c["args"]["knots"], list) for c in cases)
    assert {c["function"] for c in cases} == {"natural_tangents", "natural_spline"}


def test_math_js_end_conditions_equal_numeric_under_node(folder):
    done = node_test(folder, folder / "fixtures.json")
    assert done.returncode == 0, done.stdout[-6000:] + done.stderr[-3000:]
    assert "# fail 0" in done.stdout and "# pass 2" in done.stdout


@pytest.mark.browser
def test_math_js_end_conditions_equal_numeric_in_chromium(folder, chromium_session):
    (folder / "index.html").write_text("<!doctype html><title>math</title>", encoding="utf-8")
    with serving(folder) as base:
        page = chromium_session.new_page()
        page.goto(base, wait_until="load")
        result = page.evaluate(CHECK_IN_PAGE)
        page.close()
    assert result["failures"] == [] and result["count"] > 21 * 3 * 4 * 4
