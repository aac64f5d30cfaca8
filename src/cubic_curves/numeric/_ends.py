"""The end conditions of a piecewise Hermite curve: their names, their checks, the closing segment.

Internal to `cubic_curves.numeric`: every constructor that takes ``ends`` (natural,
Catmull-Rom) checks them here, so all give the same messages.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from ..conditions import EACH_END, END_CONDITIONS, SPLINE_END_CONDITIONS
from ._validate import as_points, as_vector
from .knots import knot_values
from .piecewise import HermiteSpline

# The value each condition takes, by keyword: (keyword, what one value is, its pattern).
_VALUES = {
    "clamped": ("end_tangents", "tangent", ("t_start", "t_end")),
    "second-derivative": ("end_second_derivatives", "second derivative", ("a_start", "a_end")),
}


class End(NamedTuple):
    """The condition at one end and its given value (a (d,) tangent or second derivative)."""

    condition: str
    value: np.ndarray | None = None


class Ends(NamedTuple):
    """Checked end conditions: at P0, at Pn (both "closed" for a closed curve)."""

    start: End
    end: End

    @property
    def closed(self) -> bool:
        return self.start.condition == "closed"

    @property
    def keywords(self) -> tuple[str, ...]:
        """The keywords that gave these ends their values (end_tangents, …)."""
        used = (self.start.condition, self.end.condition)
        return tuple(keyword for condition, (keyword, *_) in _VALUES.items() if condition in used)


def spline_through(
    points: np.ndarray,
    tangents: np.ndarray,
    knots: np.ndarray,
    ends: str,
    *,
    extrapolate: bool | str = False,
    values: tuple[str, ...] | None = None,
) -> HermiteSpline:
    """The curve of checked points and their tangents; a closed one gets the segment back to P0.

    ``tangents`` become the spline's own (computed for it alone); ``extrapolate`` is a
    checked value of `HermiteSpline`'s keyword; ``values`` names the end-value keywords
    the tangents came from (by default ``end_tangents`` for clamped ends).
    """
    if ends == "closed":
        points = np.concatenate([points, points[:1]])
        tangents = np.concatenate([tangents, tangents[:1]])
    try:
        return HermiteSpline.construct_fast(points, tangents, knots, extrapolate=extrapolate)
    except ValueError as error:
        # Finite tangents can still give segments beyond the floats (h P', or the cubic's a
        # and b); the caller passed points, knots and end values, not tangents: name those.
        if values is None:
            values = ("end_tangents",) if ends == "clamped" else ()
        names = ["points", "knots", *values]
        named = f"{', '.join(names[:-1])} and {names[-1]}"
        raise ValueError(f"{named} give a curve out of the representable range ({error})") from None


def check_ends(
    points: Any, ends: Any, end_tangents: Any, knots: Any
) -> tuple[np.ndarray, str, tuple[np.ndarray, np.ndarray] | None, np.ndarray]:
    """Checked points, ends, end tangents (a pair of (d,) vectors or None) and knots.

    The three `END_CONDITIONS`, for both ends alike.
    """
    points, checked, knots = check_spline_ends(
        points, ends, end_tangents, None, knots, conditions=END_CONDITIONS, pairs=False
    )
    if checked.start.condition == "clamped":
        return points, "clamped", (checked.start.value, checked.end.value), knots
    return points, checked.start.condition, None, knots


def check_spline_ends(
    points: Any,
    ends: Any,
    end_tangents: Any,
    end_second_derivatives: Any,
    knots: Any,
    *,
    conditions: tuple[str, ...] = SPLINE_END_CONDITIONS,
    pairs: bool = True,
) -> tuple[np.ndarray, Ends, np.ndarray]:
    """Checked points, end conditions with their values, and knots.

    ``ends`` is one of ``conditions`` or, with ``pairs``, a pair (start, end) of
    `EACH_END`; each value keyword must be given exactly where an end uses it.
    """
    points = as_points(points)
    start, end = _conditions(ends, conditions, pairs)
    given = {"clamped": end_tangents, "second-derivative": end_second_derivatives}
    values = {
        condition: _values(given[condition], condition, (start, end), ends, points.shape[1])
        for condition in _VALUES
    }
    checked = Ends(
        End(start, values[start][0] if start in values else None),
        End(end, values[end][1] if end in values else None),
    )
    return points, checked, knot_values(points, knots, checked.closed)


def _conditions(ends: Any, conditions: tuple[str, ...], pairs: bool) -> tuple[str, str]:
    """``ends`` as (start, end)."""
    if isinstance(ends, str) and ends in conditions:
        return ends, ends
    each = tuple(c for c in EACH_END if c in conditions)
    names = ", ".join(map(repr, conditions))
    if not pairs or not isinstance(ends, tuple | list) or len(ends) != 2:
        pair = f", or a pair (start, end) of {', '.join(map(repr, each))}" if pairs else ""
        raise ValueError(f"ends must be one of {names}{pair}; got {ends!r}")
    for k, item in enumerate(ends):
        if isinstance(item, str) and item == "closed":
            raise ValueError(
                f"ends[{k}] = 'closed' is a condition of the whole curve, not of one end: "
                f"pass ends='closed'; got ends={ends!r}"
            )
        if not isinstance(item, str) or item not in each:
            raise ValueError(f"ends[{k}] must be one of {', '.join(map(repr, each))}; got {item!r}")
    return ends[0], ends[1]


def _values(
    value: Any, condition: str, conditions: tuple[str, str], ends: Any, d: int
) -> tuple[np.ndarray | None, np.ndarray | None]:
    """The pair of values that ``condition`` takes: a (d,) vector at each end that has it."""
    keyword, what, pattern = _VALUES[condition]
    users = [c == condition for c in conditions]
    expected = (
        "(" + ", ".join(p if used else "None" for p, used in zip(pattern, users, strict=True)) + ")"
    )
    if not any(users):
        if value is not None:
            raise ValueError(
                f'{keyword} is only used with ends="{condition}" (at one end or both), '
                f"got ends={ends!r}"
            )
        return None, None
    if value is None:
        raise ValueError(f"ends={ends!r} needs {keyword}={expected}, got None")
    try:
        first, second = value
    except (TypeError, ValueError):
        raise ValueError(f"{keyword} must be a pair {expected}, got {value!r}") from None
    pair = []
    for k, (item, used) in enumerate(zip((first, second), users, strict=True)):
        name, side = f"{keyword}[{k}]", ("start", "end")[k]
        if used and item is None:
            raise ValueError(f"{name} is the {what} at the {condition} {side}, got None")
        if not used and item is not None:
            raise ValueError(
                f"{name} must be None: the {side} is not {condition} (ends={ends!r}), got {item!r}"
            )
        pair.append(as_vector(item, name, d, like="points") if used else None)
    return pair[0], pair[1]
