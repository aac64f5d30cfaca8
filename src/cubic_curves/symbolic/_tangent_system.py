"""The rows of the tangent system: each kind derived once, for a symbolic index, and placed.

Internal to `cubic_curves.symbolic` (plain names): `cubic_curves.symbolic.natural`
shows these rows and their systems. Each kind of row (C2 at an interior point, each
end condition) is one equation of the segments that meet there, derived once in the
indexed symbols of `_indexed`; a `Plan` says which kind goes where and puts each at its
point by renaming, O(n) in all.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from typing import Literal, NamedTuple

import sympy

from ..conditions import EACH_END
from ._indexed import (
    GIVEN_SECOND,
    GIVEN_TANGENT,
    INDEX,
    KNOTS,
    LAST,
    TANGENT,
    Knots,
    Place,
    Row,
    collected,
    eq,
    joint_condition,
    normalize,
    normalized,
    piece,
)
from ._validate import as_ends, as_integer, check_option

End = Literal["natural", "clamped", "not-a-knot", "second-derivative"]
Ends = Literal["natural", "clamped", "closed", "not-a-knot", "second-derivative"] | tuple[End, End]
MAX_SEGMENTS = 2000  # A is a dense SymPy matrix: (n+1)^2 entries, 32 MB of references at 2000


class Generic(NamedTuple):
    """A kind of row: its condition, the row as collected, and the normalized row.

    ``elimination`` is set for a not-a-knot end: the C2 row at the neighbouring
    point, the tangent it is solved for, and the condition with it put in.
    """

    condition: sympy.Eq
    collected: Row
    row: Row
    elimination: tuple[sympy.Eq, sympy.Eq, sympy.Eq] | None = None


@cache
def interior_row(knots: Knots) -> Generic:
    """C2 at Pi: the row of every interior point (and of every point of a closed curve)."""
    joint = joint_condition(piece(INDEX - 1, INDEX, knots), piece(INDEX, INDEX + 1, knots))
    unknowns = [TANGENT[INDEX - 1], TANGENT[INDEX], TANGENT[INDEX + 1]]
    return Generic(joint, collected(joint, unknowns), normalized(joint, unknowns, 1))


@cache
def end_row(condition: str, side: int, knots: Knots, variant: str = "regular") -> Generic:
    """The row at P0 (``side`` 0) or at Pn (``side`` 1), n symbolic.

    ``variant`` is "regular", or for a not-a-knot end with no inner knot to
    remove: "chord" (one segment: the tangent is the chord's slope) or "parabola"
    (two segments, not-a-knot at both ends: Q''' = 0 on each segment, the
    parabola through the three points) -- what SciPy's ``CubicSpline`` does.
    """
    if side == 0:  # the end segment, its neighbour, the closing segment Pn -> P0
        outer, inner, closing = piece(0, 1, knots), piece(1, 2, knots), piece(LAST, 0, knots)
        given, unknowns, far = 0, [TANGENT[0], TANGENT[1]], TANGENT[2]
    else:
        outer, inner, closing = piece(LAST - 1, LAST, knots), piece(LAST - 2, LAST - 1, knots), None
        given, unknowns, far = LAST, [TANGENT[LAST - 1], TANGENT[LAST]], TANGENT[LAST - 2]
    if condition == "closed":  # the closing segment makes the end a joint like any other
        equation = (
            joint_condition(closing, outer)
            if side == 0
            else joint_condition(outer, piece(LAST, 0, knots))
        )
        unknowns = [TANGENT[LAST], *unknowns] if side == 0 else [*unknowns, TANGENT[0]]
        return Generic(equation, collected(equation, unknowns), normalized(equation, unknowns, 1))
    if condition == "not-a-knot" and variant == "regular":
        # Q''' continuous at the inner knot: the condition also holds the far tangent, which
        # the C2 row at that knot gives in terms of the other two.
        left, right = (outer, inner) if side == 0 else (inner, outer)
        equation = eq(left.derivative(3, 1), right.derivative(3, 0))
        joint = joint_condition(left, right)
        solved = eq(far, sympy.solve(joint, far)[0])
        reduced = eq(*(part.xreplace({far: solved.rhs}) for part in equation.args))
        in_order = [*unknowns, far] if side == 0 else [far, *unknowns]
        return Generic(
            equation,
            collected(equation, in_order),
            normalized(reduced, unknowns, side),
            (joint, solved, reduced),
        )
    if condition == "natural":
        equation = eq(outer.derivative(2, side), 0)
    elif condition == "second-derivative":
        equation = eq(outer.derivative(2, side), GIVEN_SECOND[given])
    elif condition == "clamped":
        equation = eq(outer.derivative(1, side), GIVEN_TANGENT[given])
    elif variant == "chord":
        equation = eq(outer.derivative(1, side), (outer.p1 - outer.p0) / outer.spacing)
    else:  # the parabola
        equation = eq(outer.derivative(3, side), 0)
    return Generic(equation, collected(equation, unknowns), normalized(equation, unknowns, side))


def variants(n: int, start: str, end: str) -> tuple[str, str]:
    """The variant of each end row (see `end_row`) in a system with n segments."""
    if n == 1:
        variant = "chord"
    elif n == 2 and start == end == "not-a-knot":
        variant = "parabola"
    else:
        variant = "regular"
    return tuple(variant if c == "not-a-knot" else "regular" for c in (start, end))


def checked(n: object, ends: object, knots: object) -> tuple[int, tuple[str, str], Knots]:
    n = as_integer(n, "n", 1)
    if n > MAX_SEGMENTS:
        raise ValueError(
            f"n must be at most {MAX_SEGMENTS}: A is a dense SymPy matrix of (n+1)^2 entries; "
            f"got {n}"
        )
    pair = as_ends(ends, "ends", EACH_END)
    check_option(knots, "knots", KNOTS)
    return n, pair, knots


class Plan(NamedTuple):
    """Which generic row goes where in a system with n segments.

    ``place(n, k)`` puts the indexed symbols of row k (the end rows: k = 0) into the
    system's own symbols.
    """

    n: int
    knots: Knots
    start: Generic
    end: Generic
    closed: bool
    place: Callable[..., Place]

    @classmethod
    def of(cls, n: int, ends: tuple[str, str], knots: Knots, place: Callable[..., Place]) -> Plan:
        kinds = variants(n, *ends)
        start, end = (end_row(ends[side], side, knots, kinds[side]) for side in (0, 1))
        return cls(n, knots, start, end, ends[0] == "closed", place)

    def rows(self) -> list[tuple[Generic, Place]]:
        """(generic row, place) for the rows 0 … n."""
        inner = interior_row(self.knots)
        ends = self.place(self.n)
        return [
            (self.start, ends),
            *((inner, self.place(self.n, k)) for k in range(1, self.n)),
            (self.end, ends),
        ]

    def system(self, as_collected: bool = False) -> tuple[sympy.Matrix, sympy.Matrix]:
        """(A, b): in the slides' normalization, or ``as_collected`` from the conditions."""
        size = self.n + 1
        A, b = sympy.zeros(size, size), sympy.zeros(size, 1)
        for k, (generic, place) in enumerate(self.rows()):
            row = generic.collected if as_collected else generic.row
            columns, rhs = place.row(row)
            if not as_collected and len(columns) < len(row.lhs.terms):
                # Two neighbours are one point (a closed curve through two points): the merged
                # row is normalized again.
                order = sorted(columns)
                scaled, rhs = normalize([columns[j] for j in order], rhs, order.index(k))
                columns = dict(zip(order, scaled, strict=True))
            for j, c in columns.items():
                A[k, j] = c
            b[k] = rhs
        return A, b
