"""The automatic generation: the derived systems equal the slides' and agree with SciPy."""

import random
import re

import numpy as np
import pytest
import sympy
from scipy.interpolate import CubicSpline

from cubic_curves.conditions import EACH_END
from cubic_curves.symbolic import (
    ERRATUM,
    end_row_derivation,
    end_second_derivative_symbols,
    end_tangent_symbols,
    natural_spline_derivation,
    natural_spline_general_row,
    natural_spline_system,
    point_symbols,
    segment_derivative,
    spacing_symbols,
    spline_derivation,
    spline_end_rows,
    spline_system,
    tangent_symbols,
    unknowns_left,
)


def P(k):
    return sympy.Symbol(f"P{k}")


def slides_A(n):
    """The slides' matrix: 2 1 / 1 4 1 / ... / 1 2."""
    A = sympy.zeros(n + 1, n + 1)
    for k in range(n + 1):
        A[k, k] = 2 if k in (0, n) else 4
        if k > 0:
            A[k, k - 1] = 1
        if k < n:
            A[k, k + 1] = 1
    return A


def slides_b(n):
    """The slides' right side: 3(P1 − P0), 3(P2 − P0), 3(P3 − P1), …, 3(Pn − Pn−1)."""
    return sympy.Matrix([3 * (P(min(k + 1, n)) - P(max(k - 1, 0))) for k in range(n + 1)])


@pytest.mark.parametrize("n", range(1, 11))
def test_natural_system_equals_the_slides(n):
    A, b = natural_spline_system(n)
    assert isinstance(A, sympy.Matrix) and isinstance(b, sympy.Matrix)
    assert A.shape == (n + 1, n + 1) and b.shape == (n + 1, 1)
    assert A == slides_A(n)
    assert sympy.expand(b - slides_b(n)) == sympy.zeros(n + 1, 1)
    # Expanded entries, so even a structural comparison holds.
    assert b == slides_b(n)


def test_one_segment():
    A, b = natural_spline_system(1)
    assert A == sympy.Matrix([[2, 1], [1, 2]])
    assert b == sympy.Matrix([3 * (P(1) - P(0))] * 2)


def test_fifty_segments_run():
    A, b = natural_spline_system(50)
    assert A == slides_A(50)
    assert b == slides_b(50)


def test_b_is_in_the_point_symbols_only():
    _, b = natural_spline_system(4)
    assert b.free_symbols == set(point_symbols(4))
    assert {s.name for s in b.free_symbols} == {"P0", "P1", "P2", "P3", "P4"}


def test_normalized_rows_are_multiples_of_the_collected_rows():
    d = natural_spline_derivation(5)
    raw, normalized = d["the linear system"].value, d["in the slides' normalization"].value
    for k in range(6):
        raw_row = raw.A.row(k).row_join(raw.b.row(k))
        row = normalized.A.row(k).row_join(normalized.b.row(k))
        ratio = raw_row[k] / row[k]
        assert sympy.expand(raw_row - ratio * row) == sympy.zeros(1, 7)
    assert raw.x == normalized.x == sympy.Matrix(tangent_symbols(5))
    assert d.result == (normalized.A, normalized.b)


def test_the_derivation_uses_the_corrected_condition():
    d = natural_spline_derivation(3)
    positions = d["positions at the joints"].value
    # Segment i ends at P(i+1) (the slides misprint Pi), where segment i+1 begins.
    ends = [eq.rhs for eq in positions[1::2]]
    starts = [eq.rhs for eq in positions[0::2]]
    assert ends == [P(1), P(2), P(3)]
    assert starts == [P(0), P(1), P(2)]
    tangents = d["tangents at the joints"].value
    assert [eq.rhs for eq in tangents[1::2]] == tangent_symbols(3)[1:]
    assert "Erratum" in natural_spline_system.__doc__
    assert "must be" in natural_spline_derivation.__doc__


def test_the_erratum_is_markdown_whose_math_has_subscripts():
    """Shown with IPython's Markdown, every index is a subscript: no "Pi+1" left to misread."""
    math = re.findall(r"\$([^$]+)\$", ERRATUM)
    assert ERRATUM.count("$") == 2 * len(math), "every $ opens or closes one formula"
    assert "Q_i(1) = Q_{i+1}(0) = P_i" in math  # what the slides print
    assert "Q_i(1) = Q_{i+1}(0) = P_{i+1}" in math  # what it must be
    prose = re.sub(r"\$[^$]+\$", "", ERRATUM)
    assert not re.search(r"[PQ]_?i?\s*[+-]\s*1|[PQ]i\b", prose), f"an index outside math: {prose}"


def test_the_derivation_shows_conditions_as_equations():
    d = natural_spline_derivation(4)
    joints = d["equal second derivatives at the joints"].value
    assert len(joints) == 3 and all(isinstance(eq, sympy.Eq) for eq in joints)
    assert all(eq.rhs == 0 for eq in d["end conditions"].value)
    assert "\\begin{matrix}" in d._repr_markdown_()


def _solve(A, b, values):
    """The tangents for numeric point values, by an exact solve of the small system."""
    return A.LUsolve(b.xreplace(values))


def _random_points(n, rng):
    return {P(k): sympy.Rational(rng.randint(-50, 50), 7) for k in range(n + 1)}


@pytest.mark.parametrize("n", [1, 2, 5])
def test_solution_is_C2_with_natural_ends(n):
    """Independent of the slides: solve, then check the defining conditions."""
    rng = random.Random(n)
    values = _random_points(n, rng)
    A, b = natural_spline_system(n)
    tangents = list(_solve(A, b, values))
    points = [values[p] for p in point_symbols(n)]
    pieces = [(points[i], points[i + 1], tangents[i], tangents[i + 1]) for i in range(n)]
    for left, right in zip(pieces, pieces[1:], strict=False):
        assert segment_derivative(*left, 2, 1) == segment_derivative(*right, 2, 0)
    assert segment_derivative(*pieces[0], 2, 0) == 0
    assert segment_derivative(*pieces[-1], 2, 1) == 0


def _scipy_tangents(knots, points, ends, end_tangents=(0.0, 0.0)):
    knots, points = np.array(knots, float), np.array(points, float)
    if ends == "closed":  # knots has one more entry, the return to P0
        spline = CubicSpline(knots, np.append(points, points[0]), bc_type="periodic")
        return spline(knots[:-1], 1)
    bc = "natural" if ends == "natural" else ((1, end_tangents[0]), (1, end_tangents[1]))
    return CubicSpline(knots, points, bc_type=bc)(knots, 1)


@pytest.mark.parametrize("ends", ["natural", "clamped", "closed"])
@pytest.mark.parametrize("n", [2, 4])
def test_symbolic_spacings_agree_with_scipy(ends, n):
    rng = np.random.default_rng(n)
    count = n + 1 if ends == "closed" else n
    spacings = rng.uniform(0.2, 3.0, count)
    knots = np.concatenate([[0.0], np.cumsum(spacings)])
    points = rng.normal(size=n + 1)
    ends_tangents = rng.normal(size=2)
    A, b = spline_system(n, ends, "symbolic")
    values = {s: float(v) for s, v in zip(spacing_symbols(count), spacings, strict=True)}
    values |= {s: float(v) for s, v in zip(point_symbols(n), points, strict=True)}
    values |= dict(zip(end_tangent_symbols(n), map(float, ends_tangents), strict=True))
    A_num = np.array(A.xreplace(values), dtype=float)
    b_num = np.array(b.xreplace(values), dtype=float).ravel()
    ours = np.linalg.solve(A_num, b_num)
    np.testing.assert_allclose(
        ours, _scipy_tangents(knots, points, ends, ends_tangents), atol=1e-10
    )


@pytest.mark.parametrize("ends", ["natural", "clamped", "closed"])
def test_uniform_systems_agree_with_scipy(ends):
    n = 5
    rng = np.random.default_rng(7)
    points = rng.normal(size=n + 1)
    end_tangents = rng.normal(size=2)
    A, b = spline_system(n, ends)
    values = {s: float(v) for s, v in zip(point_symbols(n), points, strict=True)}
    values |= dict(zip(end_tangent_symbols(n), map(float, end_tangents), strict=True))
    ours = np.linalg.solve(np.array(A, float), np.array(b.xreplace(values), float).ravel())
    knots = np.arange(n + 2 if ends == "closed" else n + 1)
    np.testing.assert_allclose(ours, _scipy_tangents(knots, points, ends, end_tangents), atol=1e-10)


def test_clamped_end_rows_are_the_given_tangents():
    A, b = spline_system(3, "clamped")
    T0, T3 = end_tangent_symbols(3)
    assert A.row(0) == sympy.Matrix([[1, 0, 0, 0]]) and b[0] == T0
    assert A.row(3) == sympy.Matrix([[0, 0, 0, 1]]) and b[3] == T3
    assert A[1:3, :] == slides_A(3)[1:3, :]


@pytest.mark.parametrize("n", [1, 2, 3, 6])
def test_closed_system_is_cyclic(n):
    A, b = spline_system(n, "closed")
    m = n + 1
    expected = sympy.zeros(m, m)
    for k in range(m):
        expected[k, k] += 4
        expected[k, (k - 1) % m] += 1
        expected[k, (k + 1) % m] += 1
    if n == 1:  # P0 and P1 are each other's neighbours on both sides
        expected = expected / 2
    assert A == expected
    expected_b = [3 * (P((k + 1) % m) - P((k - 1) % m)) for k in range(m)]
    assert b == sympy.Matrix(expected_b) / (2 if n == 1 else 1)


def test_general_row_equals_the_slides_interior_row():
    i = sympy.Symbol("i", integer=True)
    Pi, Ti = sympy.IndexedBase("P"), sympy.IndexedBase("P'")
    row = natural_spline_general_row()
    assert isinstance(row, sympy.Eq)
    assert sympy.expand(row.lhs - (Ti[i - 1] + 4 * Ti[i] + Ti[i + 1])) == 0
    assert sympy.expand(row.rhs - 3 * (Pi[i + 1] - Pi[i - 1])) == 0


def test_general_row_at_a_concrete_index_is_that_row_of_the_system():
    n, k = 6, 3
    A, b = natural_spline_system(n)
    i = sympy.Symbol("i", integer=True)
    Pi, Ti = sympy.IndexedBase("P"), sympy.IndexedBase("P'")
    to_symbols = {Pi[j]: P(j) for j in range(n + 1)} | {
        Ti[j]: s for j, s in enumerate(tangent_symbols(n))
    }
    row = natural_spline_general_row().subs(i, k).xreplace(to_symbols)
    x = sympy.Matrix(tangent_symbols(n))
    assert sympy.expand(row.lhs - (A.row(k) * x)[0]) == 0
    assert sympy.expand(row.rhs - b[k]) == 0


def test_end_rows_for_a_symbolic_n():
    n = sympy.Symbol("n", integer=True)
    Pi, Ti, T = sympy.IndexedBase("P"), sympy.IndexedBase("P'"), sympy.IndexedBase("T")
    first, last = spline_end_rows()
    assert sympy.expand(first.lhs - (2 * Ti[0] + Ti[1])) == 0
    assert sympy.expand(first.rhs - 3 * (Pi[1] - Pi[0])) == 0
    assert sympy.expand(last.lhs - (Ti[n - 1] + 2 * Ti[n])) == 0
    assert sympy.expand(last.rhs - 3 * (Pi[n] - Pi[n - 1])) == 0
    assert spline_end_rows("clamped") == (sympy.Eq(Ti[0], T[0]), sympy.Eq(Ti[n], T[n]))
    first, last = spline_end_rows("closed")
    assert sympy.expand(first.lhs - (Ti[n] + 4 * Ti[0] + Ti[1])) == 0
    assert sympy.expand(last.rhs - 3 * (Pi[0] - Pi[n - 1])) == 0
    first, _ = spline_end_rows("natural", "symbolic")
    h = sympy.IndexedBase("h")
    assert sympy.expand(first.rhs - 3 * (Pi[1] - Pi[0]) / h[0]) == 0


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda: natural_spline_system(0), ValueError, "n must be an integer >= 1, got 0"),
        (lambda: natural_spline_system(-3), ValueError, "n must be an integer >= 1, got -3"),
        (lambda: natural_spline_system(2.5), ValueError, "n must be an integer >= 1, got 2.5"),
        (lambda: natural_spline_system("3"), TypeError, "n must be an integer >= 1, got str '3'"),
        (lambda: natural_spline_system(None), TypeError, "got NoneType None"),
        (lambda: natural_spline_system(True), TypeError, "got bool True"),
        (lambda: spline_system(3, ends="periodic"), ValueError, "ends must be one of 'natural'"),
        (lambda: spline_system(3, knots="chord"), ValueError, "knots must be one of None"),
        (lambda: natural_spline_general_row("chord"), ValueError, "got 'chord'"),
        (lambda: spline_end_rows("free"), ValueError, "ends must be one of"),
        (lambda: spline_end_rows(knots=1), ValueError, "knots must be one of"),
    ],
)
def test_bad_input(call, error, message):
    with pytest.raises(error, match=message):
        call()


def test_natural_accepts_a_sympy_integer():
    assert natural_spline_system(sympy.Integer(2))[0] == slides_A(2)


def test_closed_derivation_shows_the_closing_segment():
    positions = spline_derivation(2, "closed")["positions at the joints"].value
    # in the slides' local parameter: the closing segment Q_2 runs from P2 (u = 0) to P0 (u = 1)
    assert [str(eq.lhs) for eq in positions[-2:]] == ["Q_{2}(0)", "Q_{2}(1)"]
    assert [eq.rhs for eq in positions[-2:]] == [P(2), P(0)]


# --- every end condition, each end its own ----------------------------------------------------

PAIRS = [(start, end) for start in EACH_END for end in EACH_END]


def _numbers(n, ends, knots, points, values):
    """Floats for the symbols of spline_system(n, ends, knots): spacings, points, end values."""
    pair = ("closed", "closed") if ends == "closed" else ends
    numbers = dict(zip(point_symbols(n), points, strict=True))
    if knots is not None:
        count = n + 1 if ends == "closed" else n
        numbers |= dict(zip(spacing_symbols(count), np.diff(knots), strict=True))
    for condition, symbols in [
        ("clamped", end_tangent_symbols(n)),
        ("second-derivative", end_second_derivative_symbols(n)),
    ]:
        for c, symbol, value in zip(pair, symbols, values, strict=True):
            if c == condition:
                numbers[symbol] = value
    return {s: float(v) for s, v in numbers.items()}


def _bc_type(pair, values):
    words = {"natural": "natural", "not-a-knot": "not-a-knot"}
    orders = {"clamped": 1, "second-derivative": 2}
    return tuple(
        words[c] if c in words else (orders[c], v) for c, v in zip(pair, values, strict=True)
    )


@pytest.mark.parametrize("pair", PAIRS, ids=str)
@pytest.mark.parametrize("n", [1, 2, 3, 5])
@pytest.mark.parametrize("knots", [None, "symbolic"])
def test_every_pair_of_ends_solved_equals_scipy(pair, n, knots):
    """The derived system, numbers put in and solved, gives SciPy's tangents."""
    rng = np.random.default_rng(n)
    t = np.arange(n + 1.0) if knots is None else np.cumsum(rng.uniform(0.2, 3.0, n + 1))
    points, values = rng.normal(size=n + 1), rng.normal(size=2)
    A, b = spline_system(n, pair, knots)
    numbers = _numbers(n, pair, t if knots else None, points, values)
    ours = np.linalg.solve(
        np.array(A.xreplace(numbers), float), np.array(b.xreplace(numbers), float).ravel()
    )
    theirs = CubicSpline(t, points, bc_type=_bc_type(pair, values))(t, 1)
    np.testing.assert_allclose(ours, theirs, rtol=1e-10, atol=1e-10)


def _solved_pieces(n, ends, values):
    """Exact tangents for rational points; the segments as (P_i, P_(i+1), P_i', P_(i+1)')."""
    rng = random.Random(n)
    numbers = _random_points(n, rng) | dict(zip(end_tangent_symbols(n), values, strict=True))
    numbers |= dict(zip(end_second_derivative_symbols(n), values, strict=True))
    A, b = spline_system(n, ends)
    tangents = list(_solve(A, b, numbers))
    points = [numbers[p] for p in point_symbols(n)]
    return [(points[i], points[i + 1], tangents[i], tangents[i + 1]) for i in range(n)]


@pytest.mark.parametrize("n", [3, 4, 7])
def test_not_a_knot_makes_the_third_derivative_continuous_at_p1_and_pn_minus_1(n):
    """Independent of SciPy: the defining condition, checked exactly."""
    pieces = _solved_pieces(n, "not-a-knot", [0, 0])
    third = [segment_derivative(*piece, 3, 0) for piece in pieces]
    assert third[0] == third[1] and third[-2] == third[-1]
    for left, right in zip(pieces, pieces[1:], strict=False):  # still C2 everywhere
        assert segment_derivative(*left, 2, 1) == segment_derivative(*right, 2, 0)


def test_not_a_knot_with_two_segments_is_one_parabola():
    pieces = _solved_pieces(2, "not-a-knot", [0, 0])
    assert [segment_derivative(*piece, 3, 0) for piece in pieces] == [0, 0]


def test_not_a_knot_with_one_segment_is_the_line():
    ((p0, p1, t0, t1),) = _solved_pieces(1, "not-a-knot", [0, 0])
    assert t0 == t1 == p1 - p0


@pytest.mark.parametrize("n", [1, 2, 5])
def test_second_derivative_ends_have_the_given_second_derivatives(n):
    a = [sympy.Rational(3, 7), sympy.Rational(-5, 2)]
    pieces = _solved_pieces(n, "second-derivative", a)
    assert segment_derivative(*pieces[0], 2, 0) == a[0]
    assert segment_derivative(*pieces[-1], 2, 1) == a[1]


def test_mixed_ends_take_the_first_row_of_one_and_the_last_of_the_other():
    A_mixed, b_mixed = spline_system(4, ("clamped", "not-a-knot"))
    A_clamped, b_clamped = spline_system(4, "clamped")
    A_knot, b_knot = spline_system(4, "not-a-knot")
    assert A_mixed[:4, :] == A_clamped[:4, :] and b_mixed[:4, :] == b_clamped[:4, :]
    assert A_mixed[4, :] == A_knot[4, :] and b_mixed[4] == b_knot[4]


def test_not_a_knot_end_rows_are_scipys_rows():
    """SciPy's CubicSpline (scipy/interpolate/_cubic.py) writes the not-a-knot row at x0 as
    h1 s0 + (h0 + h1) s1 = ((h0 + 2 (h0 + h1)) h1 m0 + h0^2 m1) / (h0 + h1), m_i the slopes."""
    P, T, h = sympy.IndexedBase("P"), sympy.IndexedBase("P'"), sympy.IndexedBase("h")
    n = sympy.Symbol("n", integer=True)
    first, last = spline_end_rows("not-a-knot", "symbolic")
    slope = [(P[1] - P[0]) / h[0], (P[2] - P[1]) / h[1]]
    scipy_lhs = h[1] * T[0] + (h[0] + h[1]) * T[1]
    scipy_rhs = ((h[0] + 2 * (h[0] + h[1])) * h[1] * slope[0] + h[0] ** 2 * slope[1]) / (
        h[0] + h[1]
    )
    assert sympy.simplify(first.lhs - scipy_lhs) == 0
    assert sympy.simplify(first.rhs - scipy_rhs) == 0
    # and at the end, SciPy's mirror image
    d = h[n - 1] + h[n - 2]
    slope = [(P[n - 1] - P[n - 2]) / h[n - 2], (P[n] - P[n - 1]) / h[n - 1]]
    scipy_lhs = d * T[n - 1] + h[n - 2] * T[n]
    scipy_rhs = (h[n - 1] ** 2 * slope[0] + (2 * d + h[n - 1]) * h[n - 2] * slope[1]) / d
    assert sympy.simplify(last.lhs - scipy_lhs) == 0
    assert sympy.simplify(last.rhs - scipy_rhs) == 0


def test_second_derivative_end_rows_are_the_natural_rows_shifted():
    P, T, a = sympy.IndexedBase("P"), sympy.IndexedBase("P'"), sympy.IndexedBase("a")
    n = sympy.Symbol("n", integer=True)
    first, last = spline_end_rows("second-derivative")
    assert sympy.expand(first.lhs - (2 * T[0] + T[1])) == 0
    assert sympy.expand(first.rhs - (3 * (P[1] - P[0]) - a[0] / 2)) == 0
    assert sympy.expand(last.lhs - (T[n - 1] + 2 * T[n])) == 0
    assert sympy.expand(last.rhs - (3 * (P[n] - P[n - 1]) + a[n] / 2)) == 0


@pytest.mark.parametrize("condition", EACH_END)
@pytest.mark.parametrize("knots", [None, "symbolic"])
def test_end_row_derivation_ends_in_the_end_rows(condition, knots):
    d = end_row_derivation(condition, knots)
    assert d.result == spline_end_rows(condition, knots)
    assert d["in the slides' normalization"].value == list(d.result)
    titles = [step.title for step in d]
    assert titles[0] == "the conditions"
    assert ("the third tangents from them" in titles) == (condition == "not-a-knot")


def test_not_a_knot_derivation_eliminates_the_third_tangent():
    T = sympy.IndexedBase("P'")
    n = sympy.Symbol("n", integer=True)
    d = end_row_derivation("not-a-knot", "symbolic")
    first, last = d["the conditions"].value
    assert T[2] in first.free_symbols and T[n - 2] in last.free_symbols  # Q0''' = Q1''' ...
    solved = d["the third tangents from them"].value
    assert [eq.lhs for eq in solved] == [T[2], T[n - 2]]
    reduced = d["put into the conditions"].value
    assert T[2] not in reduced[0].free_symbols and T[n - 2] not in reduced[1].free_symbols
    # the C2 row at P1 holds after putting the solved P'[2] into it
    joint = d["the C2 rows next to the ends"].value[0]
    assert sympy.simplify((joint.lhs - joint.rhs).xreplace({T[2]: solved[0].rhs})) == 0


@pytest.mark.parametrize("ends", [*PAIRS, "closed"], ids=str)
@pytest.mark.parametrize("knots", [None, "symbolic"])
def test_the_derivation_and_the_system_agree(ends, knots):
    d = spline_derivation(4, ends, knots)
    assert d.result == spline_system(4, ends, knots)
    has_knot = "not-a-knot" in ends
    assert any(step.title.startswith("not-a-knot") for step in d) == has_knot


@pytest.mark.parametrize("pair", [("not-a-knot", "natural"), ("clamped", "not-a-knot")])
@pytest.mark.parametrize("knots", [None, "symbolic"])
def test_the_collected_not_a_knot_row_reaches_the_third_tangent(pair, knots):
    """Q0''' = Q1''' holds P2' (Q(n-2)''' = Q(n-1)''' holds P(n-2)'); the final row does not."""
    row, far = (0, 2) if pair[0] == "not-a-knot" else (5, 3)
    raw = spline_derivation(5, pair, knots)["the linear system"].value.A
    assert raw[row, far] != 0
    A, _ = spline_system(5, pair, knots)
    assert A[row, far] == 0 and A[row, row] != 0  # tridiagonal again


def test_a_thousand_segments_in_linear_time():
    """Rows are generic rows renamed: n = 1000 is quick (make bench measures the curve)."""
    A, b = natural_spline_system(1000)
    assert A[500, 499:502] == sympy.Matrix([[1, 4, 1]]) and A[1000, 999:] == sympy.Matrix([[1, 2]])
    assert b[500] == 3 * (P(501) - P(499))


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: natural_spline_system(2001), "n must be at most 2000: A is a dense"),
        (
            lambda: spline_system(3, ("natural", "closed")),
            r"ends\[1\] = 'closed' is a condition of the whole",
        ),
        (lambda: spline_system(3, ("natural",)), "or a pair"),
        (lambda: spline_system(3, ("natural", "free")), r"ends\[1\] must be one of 'natural'"),
        (lambda: spline_system(3, "periodic"), "'not-a-knot', 'second-derivative', 'closed'"),
        (lambda: end_row_derivation("closed"), "condition must be one of"),
        (lambda: end_row_derivation("natural", "chord"), "knots must be one of"),
    ],
)
def test_bad_ends_and_sizes(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_unknowns_left_moves_the_tangents_left_and_the_points_right():
    """The board step of notebook 03: the C2 condition at a joint, rearranged, is twice the row."""
    i = sympy.Symbol("i", integer=True)
    P, T = sympy.IndexedBase("P"), sympy.IndexedBase("P'")
    joint = sympy.Eq(
        6 * P[i - 1] + 2 * T[i - 1] - 6 * P[i] + 4 * T[i],
        -6 * P[i] - 4 * T[i] + 6 * P[i + 1] - 2 * T[i + 1],
    )
    row = unknowns_left(joint, [T[i - 1], T[i], T[i + 1]])
    assert row.lhs == 2 * T[i - 1] + 8 * T[i] + 2 * T[i + 1]
    assert row.rhs == 6 * P[i + 1] - 6 * P[i - 1]
    general = natural_spline_general_row()
    assert sympy.Eq(row.lhs / 2, row.rhs / 2) == general


def test_unknowns_left_keeps_the_equation_and_takes_one_unknown():
    x, y, a = sympy.symbols("x y a")
    equation = sympy.Eq(3 * x - a, y + 2 * a + x)
    row = unknowns_left(equation, (x, y))
    assert row == sympy.Eq(2 * x - y, 3 * a)
    assert sympy.simplify((row.lhs - row.rhs) - (equation.lhs - equation.rhs)) == 0
    assert unknowns_left(equation, x) == sympy.Eq(2 * x, 3 * a + y)
    assert unknowns_left(sympy.Eq(a, 3), [x]) == sympy.Eq(0, 3 - a, evaluate=False)


@pytest.mark.parametrize(
    "equation, unknowns, error, words",
    [
        ("x = 1", [sympy.Symbol("x")], TypeError, ["equation must be a sympy.Eq", "'x = 1'"]),
        (sympy.Eq(sympy.Symbol("x"), 1), [], ValueError, ["unknowns", "at least one"]),
        (sympy.Eq(sympy.Symbol("x"), 1), ["x"], TypeError, ["unknowns", "'x'", "str"]),
        (sympy.Eq(sympy.Symbol("x"), 1), 3, TypeError, ["unknowns", "3", "int"]),
        (
            sympy.Eq(sympy.Symbol("x") ** 2, 1),
            [sympy.Symbol("x")],
            ValueError,
            ["equation must be linear in x", "x**2"],
        ),
    ],
)
def test_unknowns_left_names_a_bad_argument(equation, unknowns, error, words):
    with pytest.raises(error) as caught:
        unknowns_left(equation, unknowns)
    for word in words:
        assert word in str(caught.value), str(caught.value)
