"""The natural spline and its end conditions, live: move any point and every tangent follows.

`NaturalSplineApp` (notebook 03) and `EndConditionsApp` (notebook 07). The browser halves are
``static/natural.js`` and ``static/end_conditions.js`` (which natural.js re-exports); they
solve the same tridiagonal systems with the mirror of `cubic_curves.numeric` and draw at
once, so nothing a student drags waits for the kernel.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import traitlets

from .. import numeric
from ..language import Table
from ..numeric._validate import as_real_array
from ..palette import TANGENT_SCALE
from .base import ARRAY_JSON, Checked, PointsFigure, drawn_area, flag, plane_points, real
from .hermite import MAX_ANGLE, MAX_LENGTH, label_points, polar_tangents

DEFAULT_POINTS = ((0.0, 0.0), (1.5, 3.0), (3.0, 1.0), (4.5, 3.5), (6.0, 1.5))

STRINGS: Table = {  # English, Danish (the slides' terms); math symbols stay as they are
    "title": ("Natural spline", "Naturlig spline"),
    "point": ("point", "punkt"),
    "point prefix": ("P", "P"),
    "x": ("x", "x"),
    "y": ("y", "y"),
    "compare": ("hand-chosen tangents (dashed)", "håndvalgte tangenter (stiplet)"),
    "curve panel": ("natural spline", "naturlig spline"),
    "curve": ("Q", "Q"),
    "points": ("points", "punkter"),
    "tangents": ("tangents (× {scale})", "tangentvektorer (× {scale})"),
    "hand-chosen": ("hand-chosen", "håndvalgt"),
    "acceleration panel": ("Q''(t) across the joints", "Q''(t) hen over samlingerne"),
    "t": ("t", "t"),
    "x''": ("x''(t)", "x''(t)"),
    "y''": ("y''(t)", "y''(t)"),
    "x'' hand": ("x''(t) hand", "x''(t) håndvalgt"),
    "y'' hand": ("y''(t) hand", "y''(t) håndvalgt"),
}
"""Every word the natural spline's figure shows, in the browser and in its picture."""


class NaturalSplineApp(PointsFigure):
    """The natural spline: move any point and every tangent follows from the system.

    Notebook: [03 · Natural spline](../notebooks/03_natural_spline.ipynb).

    The tangents solve the tridiagonal system of C1, C2 and the natural ends; the right
    plot shows Q'' continuous at every joint and zero at both ends. With
    ``compare_tangents`` a second curve through the same points with those fixed,
    hand-chosen tangents is drawn dashed (a checkbox hides it), with its Q''.

    Drag a point, or focus it (Tab) and move it with the arrow keys (Shift: steps of 1),
    or choose it and move the x and y sliders. A point stays inside ``limits``.

    Parameters
    ----------
    points : array_like, shape (m, 2)
        P0 … Pn, m >= 2.
    compare_tangents : array_like, shape (m, 2), optional
        Tangents of the dashed comparison curve; None draws none.

    Attributes
    ----------
    points, compare_tangents : ndarray or None
        Synced with the figure: read them after a drag, set them and it follows. Setting
        ``points`` of another length needs ``compare_tangents`` of that length too (set both
        inside ``with app.hold_trait_notifications():``) or None.
    show_comparison : bool
        Whether the comparison is drawn (the checkbox).
    point : int
        The point the sliders move (the one last dragged or focused).
    limits : tuple of float
        The drawn area ``(xmin, xmax, ymin, ymax)``: the points with a margin, at least
        ``(-1, 7, -1, 5)``; it widens when points set from Python leave it.
    tangents : ndarray, shape (m, 2)
        `cubic_curves.numeric.natural_tangents` of the points (computed on access).

    Raises
    ------
    ValueError, TypeError
        For points that are not an (m, 2) array of finite numbers (m >= 2), tangents whose
        shape differs from the points', a ``point`` outside 0 … m−1, a ``show_comparison``
        that is not a bool, or limits that do not increase.

    Examples
    --------
    >>> app = NaturalSplineApp([[0, 0], [2, 2], [4, 0]])
    >>> app.tangents
    array([[ 2.,  3.],
           [ 2.,  0.],
           [ 2., -3.]])
    >>> app.points = [[0, 0], [2, 2], [4, 4]]
    >>> app.state["tangents"]
    [[2.0, 2.0], [2.0, 2.0], [2.0, 2.0]]
    >>> app.point = 3
    Traceback (most recent call last):
    ValueError: point must be an integer in 0..2 (the index of one of 3 points), got 3
    """

    topic = "natural"
    strings = STRINGS
    computed = ("tangents",)

    compare_tangents = Checked(plane_points, allow_none=True, default_value=None).tag(
        sync=True, state=True, **ARRAY_JSON
    )
    show_comparison = Checked(flag, default_value=True).tag(sync=True, state=True)

    def __init__(
        self, points: Any = DEFAULT_POINTS, compare_tangents: Any = None, **state: Any
    ) -> None:
        points = plane_points(points, "points")
        if compare_tangents is not None:  # named first: the traits' checks run in any order
            compare_tangents = plane_points(compare_tangents, "compare_tangents")
            self._same_shape(compare_tangents, points)
        super().__init__(points, compare_tangents=compare_tangents, **state)

    @staticmethod
    def _same_shape(tangents: np.ndarray, points: np.ndarray) -> None:
        if tangents.shape != points.shape:
            raise ValueError(
                f"compare_tangents must have the shape of points {points.shape}, "
                f"got shape {tangents.shape}"
            )

    def _check_points(self, points: np.ndarray) -> None:
        if self.compare_tangents is not None and self.compare_tangents.shape != points.shape:
            raise ValueError(
                f"points must have the shape of compare_tangents {self.compare_tangents.shape}, "
                f"got shape {points.shape} (set both at once, or compare_tangents = None first)"
            )

    @traitlets.validate("compare_tangents")
    def _comparison_fits_the_points(self, proposal: Any) -> np.ndarray | None:
        tangents = proposal["value"]
        if tangents is not None:
            self._same_shape(tangents, self.points)
        return tangents

    @property
    def tangents(self) -> np.ndarray:
        """The natural spline's tangents at the points, by `cubic_curves.numeric`."""
        return numeric.natural_tangents(self.points)

    @property
    def spline(self) -> numeric.HermiteSpline:
        """The natural spline through the points."""
        return numeric.natural_spline(self.points)

    @classmethod
    def draw(cls, state: dict[str, Any]) -> Any:
        """The figure of a state with matplotlib: curve and tangents, Q''(t), the comparison."""
        from .. import plotting

        words = cls.texts(state["language"])
        spline = numeric.natural_spline(state["points"])
        fig, axes = plotting.figure(("curve", "Q''"))
        ax, second = axes["curve"], axes["Q''"]
        plotting.curve_axes(ax, state["limits"], words["curve panel"])
        plotting.axis_labels(ax, words["x"], words["y"])
        drawn = plotting.curve_with_tangents(ax, spline, tangent_scale=TANGENT_SCALE)
        scale = f"{TANGENT_SCALE:g}".replace(".", words["decimal"])
        for artist, label in ((drawn.curve, words["curve"]), (drawn.points, words["points"])):
            artist.set_label(label)
        drawn.tangents.set_label(words["tangents"].format(scale=scale))
        lines = plotting.derivative_plot(second, spline, nu=2).lines
        if state["compare_tangents"] is not None and state["show_comparison"]:
            hand = numeric.HermiteSpline(state["points"], state["compare_tangents"])
            plotting.curve_with_tangents(
                ax,
                hand,
                kind="comparison",
                label=words["hand-chosen"],
                points=False,
                tangents=False,
            )
            lines += plotting.derivative_plot(second, hand, nu=2, kind="comparison").lines
        keys = ("x''", "y''", "x'' hand", "y'' hand")
        for line, key in zip(lines, keys, strict=False):
            line.set_label(words[key])
        plotting.title(second, words["acceleration panel"])
        second.set_xlabel(words["t"], fontsize=plotting.FONT_SIZE, loc="right")
        plotting.legend(ax)
        plotting.legend(second)
        return fig


# ------------------------------------------------------------------------ end conditions

ENDS = ("natural", "clamped", "not-a-knot", "second-derivative", "closed")
"""The end conditions side by side, one panel each, in this order."""
END_LIMITS = (-1.5, 7.5, -2.0, 5.5)  # the drawn area, at least (the old app's)
MAX_SECOND_DERIVATIVE = 40.0  # each component of a given Q'' at an end, in [-40, 40]
SECOND_DERIVATIVE_SCALE = 0.1  # Q'' at the ends is drawn at a tenth of its length

END_STRINGS: Table = {  # English, Danish (the slides' terms); math symbols stay as they are
    "title": ("End conditions", "Endebetingelser"),
    "point": ("point", "punkt"),
    "point prefix": ("P", "P"),
    "x": ("x", "x"),
    "y": ("y", "y"),
    "angle": ("angle of {name} (°)", "vinkel for {name} (°)"),
    "length": ("length of {name}", "længde af {name}"),
    "natural": ("natural ends", "naturlige ender"),
    "clamped": ("clamped ends", "fastspændte ender"),
    "not-a-knot": ("not-a-knot ends", "not-a-knot-ender (ingen knude)"),
    "second-derivative": ("given second derivatives", "givne andenafledede"),
    "closed": ("closed curve", "lukket kurve"),
    "curve": ("Q", "Q"),
    "points": ("points", "punkter"),
    "tangents": ("tangents (× {scale})", "tangentvektorer (× {scale})"),
    "second derivatives": ("Q'' at the ends (× {scale})", "Q'' i enderne (× {scale})"),
    "natural note": ("|Q''| at both ends:", "|Q''| i begge ender:"),
    "clamped note": ("end tangents:", "endetangenter:"),
    "not-a-knot note": (
        "jump of Q''' at {first} and {last}:",
        "spring i Q''' i {first} og {last}:",
    ),
    "second-derivative note": ("Q'' at the ends:", "Q'' i enderne:"),
    "closed note": ("jump of Q'' at {name}:", "spring i Q'' i {name}:"),
    "and": ("{first} and {last}", "{first} og {last}"),
}
"""Every word the end conditions' figure shows, in the browser and in its picture."""


def polar_tangent(value: Any, name: str) -> tuple[float, float]:
    """A clamped end tangent as (angle in degrees, length): in [-180, 180] and [0, 12].

    Examples
    --------
    >>> polar_tangent((90, 4), "start")
    (90.0, 4.0)
    >>> polar_tangent((90, 13), "end")
    Traceback (most recent call last):
    ValueError: end length must be a number in [0, 12], got 13.0
    """
    array = as_real_array(value, name, check_finite=False)
    if array.shape != (2,):
        raise ValueError(f"{name} must be (angle in degrees, length), got shape {array.shape}")
    angle = real(array[0], f"{name} angle", -MAX_ANGLE, MAX_ANGLE)
    return angle, real(array[1], f"{name} length", 0.0, MAX_LENGTH)


def end_values(value: Any, name: str) -> np.ndarray:
    """Q'' at P0 and at Pn, shape (2, 2), each component in [-40, 40]; not writable.

    Examples
    --------
    >>> end_values([[0, 50], [0, 0]], "end_second_derivatives")
    Traceback (most recent call last):
    ValueError: end_second_derivatives[0, 1] must be a number in [-40, 40], got 50.0
    """
    array = as_real_array(value, name, check_finite=False)
    if array.shape != (2, 2):
        raise ValueError(
            f"{name} must be (Q'' at P0, Q'' at Pn), shape (2, 2), got shape {array.shape}"
        )
    for (end, axis), number in np.ndenumerate(array):
        real(number, f"{name}[{end}, {axis}]", -MAX_SECOND_DERIVATIVE, MAX_SECOND_DERIVATIVE)
    array = array.copy()
    array.setflags(write=False)
    return array


class EndConditionsApp(PointsFigure):
    """One set of points, five end conditions side by side: drag a point in any panel.

    Notebook: [07 · End conditions](../notebooks/07_end_conditions.ipynb).

    Each panel shows the C2 curve through the same points (tangents drawn at half their
    length) with one condition at the ends, and a note with what that condition promises:

    - **natural**: Q'' = 0 at P0 and Pn (the note: the largest |Q''| there);
    - **clamped**: P0' and Pn' given by their angle and length (``start``, ``end``; the
      sliders, or drag the tip of an end tangent's arrow);
    - **not-a-knot**: Q''' does not jump at P1 and P(n−1) (the note: the jump there);
    - **second derivative**: Q'' at P0 and Pn given (``end_second_derivatives``, drawn at a
      tenth of their length; drag their tips);
    - **closed**: one more segment from Pn back to P0, C2 there too (the note: the jump of
      Q'' at P0).

    Drag a point in any panel, or focus it (Tab) and move it with the arrow keys (Shift:
    steps of 1), or choose it and move the x and y sliders; a point stays inside ``limits``.

    Parameters
    ----------
    points : array_like, shape (m, 2)
        P0 … Pn, m >= 2 (not-a-knot with 2 or 3 points does what SciPy does: the straight
        line, the parabola; see `cubic_curves.numeric.natural_tangents`).
    start, end : (float, float)
        The clamped tangents P0' and Pn' as (angle in degrees, length), the angle in
        [-180, 180] from the x axis, the length in [0, 12].
    end_second_derivatives : array_like, shape (2, 2)
        Q'' at P0 and at Pn for the second-derivative ends, each component in [-40, 40].

    Attributes
    ----------
    points, start, end, end_second_derivatives
        Synced with the figure: read them after a drag, set them and it follows.
    point : int
        The point the sliders move (the one last dragged or focused).
    limits : tuple of float
        The drawn area ``(xmin, xmax, ymin, ymax)``: the points with a margin, at least
        ``(-1.5, 7.5, -2, 5.5)``; it widens when points set from Python leave it.
    end_tangents : ndarray, shape (2, 2)
        The clamped P0' and Pn' as vectors.
    tangents : dict of ndarray, shape (m, 2) each
        `cubic_curves.numeric.natural_tangents` of the points under each end condition, by
        its name (``"natural"``, ``"clamped"``, ``"not-a-knot"``, ``"second-derivative"``,
        ``"closed"``).
    notes : dict
        The numbers of the notes, by end condition: the largest |Q''| at the natural ends,
        the clamped end tangents (2, 2), the largest jump of Q''' at P1 and P(n−1) of the
        not-a-knot curve (0 without such a joint), Q'' at the two ends of the
        second-derivative curve (2, 2), the jump of Q'' at P0 of the closed curve.

    Raises
    ------
    ValueError, TypeError
        For points that are not an (m, 2) array of finite numbers (m >= 2), a ``start`` or
        ``end`` that is not two numbers in the ranges above, end second derivatives that are
        not a (2, 2) array in [-40, 40], a ``point`` outside 0 … m−1 (each named).

    Examples
    --------
    >>> app = EndConditionsApp(start=(0, 0), end=(0, 0))
    >>> app.tangents["clamped"][[0, -1]]               # clamped to zero tangents
    array([[0., 0.],
           [0., 0.]])
    >>> bool(app.notes["natural"] < 1e-12), bool(app.notes["closed"] < 1e-9)
    (True, True)
    >>> app.end_second_derivatives = [[0, 8], [0, -8]]
    >>> app.notes["second-derivative"].round(12)       # Q'' at P0 and Pn: as given
    array([[ 0.,  8.],
           [ 0., -8.]])
    >>> app.start = (200, 4)
    Traceback (most recent call last):
    ValueError: start angle must be a number in [-180, 180], got 200.0
    """

    topic = "natural"
    strings = END_STRINGS
    computed = ("tangents", "notes")
    shared = {
        "ends": ENDS,
        "max_angle": MAX_ANGLE,
        "max_length": MAX_LENGTH,
        "max_second_derivative": MAX_SECOND_DERIVATIVE,
        "second_derivative_scale": SECOND_DERIVATIVE_SCALE,
    }

    start = Checked(polar_tangent).tag(sync=True, state=True)
    end = Checked(polar_tangent).tag(sync=True, state=True)
    end_second_derivatives = Checked(end_values).tag(sync=True, state=True, **ARRAY_JSON)

    def __init__(
        self,
        points: Any = DEFAULT_POINTS,
        start: Any = (90.0, 4.0),
        end: Any = (-90.0, 4.0),
        end_second_derivatives: Any = ((0.0, -15.0), (0.0, 15.0)),
        **state: Any,
    ) -> None:
        points = plane_points(points, "points")
        state.setdefault("limits", drawn_area(points, END_LIMITS))
        super().__init__(
            points, start=start, end=end, end_second_derivatives=end_second_derivatives, **state
        )

    @property
    def end_tangents(self) -> np.ndarray:
        """The clamped P0' and Pn' as vectors, from their angles and lengths."""
        return polar_tangents([self.start[0], self.end[0]], [self.start[1], self.end[1]])

    @property
    def tangents(self) -> dict[str, np.ndarray]:
        """The tangents at the points under each end condition, by `cubic_curves.numeric`."""
        given = end_keywords(self.end_tangents, self.end_second_derivatives)
        return {
            ends: numeric.natural_tangents(self.points, ends=ends, **given.get(ends, {}))
            for ends in ENDS
        }

    @property
    def splines(self) -> dict[str, numeric.HermiteSpline]:
        """The curve of each end condition (the closed one with its segment back to P0)."""
        return end_splines(self.points, self.end_tangents, self.end_second_derivatives)

    @property
    def notes(self) -> dict[str, Any]:
        """The numbers of each panel's note (see the class's Attributes)."""
        return end_notes(self.splines, self.end_tangents)

    @classmethod
    def draw(cls, state: dict[str, Any]) -> Any:
        """The figure of a state with matplotlib: one panel per end condition, with its note."""
        from .. import plotting

        words = cls.texts(state["language"])
        points = np.asarray(state["points"], dtype=float)
        start, end = state["start"], state["end"]
        end_tangents = polar_tangents([start[0], end[0]], [start[1], end[1]])
        second = np.asarray(state["end_second_derivatives"], dtype=float)
        splines = end_splines(points, end_tangents, second)
        notes = end_texts(words, len(points), end_notes(splines, end_tangents))
        fig, axes = plotting.figure([list(ENDS[:3]), [*ENDS[3:], "."]], height=11.0)
        names = [f"{words['point prefix']}{i}" for i in range(len(points))]
        scale = f"{TANGENT_SCALE:g}".replace(".", words["decimal"])
        for ends, spline in splines.items():
            ax = axes[ends]
            plotting.curve_axes(ax, state["limits"], words[ends])
            plotting.axis_labels(ax, words["x"], words["y"])
            drawn = plotting.curve_with_tangents(ax, spline, tangent_scale=TANGENT_SCALE)
            drawn.curve.set_label(words["curve"])
            drawn.points.set_label(words["points"])
            drawn.tangents.set_label(words["tangents"].format(scale=scale))
            label_points(ax, points, names)
            if ends == "second-derivative":
                arrows = SECOND_DERIVATIVE_SCALE * second
                shown = f"{SECOND_DERIVATIVE_SCALE:g}".replace(".", words["decimal"])
                ax.quiver(
                    *points[[0, -1]].T, *arrows.T, angles="xy", scale_units="xy", scale=1,
                    color=plotting.PALETTE["second derivative"], width=0.008, zorder=4,
                    label=words["second derivatives"].format(scale=shown),
                )  # fmt: skip
            ax.text(
                0.02, 0.97, notes[ends], transform=ax.transAxes, va="top",
                fontsize=plotting.FONT_SIZE - 3, zorder=10,
                bbox={"facecolor": "white", "alpha": 0.8, "edgecolor": "none"},
            )  # fmt: skip
            plotting.legend(ax)
        return fig


def end_keywords(end_tangents: Any, end_second_derivatives: Any) -> dict[str, dict[str, Any]]:
    """The keywords of `cubic_curves.numeric.natural_spline` for the ends that take values."""
    return {
        "clamped": {"end_tangents": tuple(np.asarray(end_tangents, dtype=float))},
        "second-derivative": {
            "end_second_derivatives": tuple(np.asarray(end_second_derivatives, dtype=float))
        },
    }


def end_splines(
    points: Any, end_tangents: Any, end_second_derivatives: Any
) -> dict[str, numeric.HermiteSpline]:
    """The curve of each end condition through ``points`` with the given end values."""
    given = end_keywords(end_tangents, end_second_derivatives)
    return {ends: numeric.natural_spline(points, ends=ends, **given.get(ends, {})) for ends in ENDS}


def end_notes(splines: dict[str, numeric.HermiteSpline], end_tangents: Any) -> dict[str, Any]:
    """The numbers each end condition's note shows (`EndConditionsApp.notes`)."""
    natural, second = splines["natural"], splines["second-derivative"]
    # Q''' at P1 and P(n−1): the first and the last joint (none with two points)
    beside_ends = (
        numeric.joint_jumps(splines["not-a-knot"], 3)[[0, -1]] if natural.segments > 1 else []
    )
    return {
        "natural": float(np.linalg.norm(natural(list(natural.domain), 2), axis=1).max()),
        "clamped": np.asarray(end_tangents, dtype=float),
        "not-a-knot": float(np.max(beside_ends, initial=0.0)),
        "second-derivative": second(list(second.domain), 2),
        "closed": float(numeric.joint_jumps(splines["closed"], 2, closed=True)[0]),
    }


def end_texts(words: dict[str, str], count: int, notes: dict[str, Any]) -> dict[str, str]:
    """Each note as the picture writes it, in ``words``' language (the browser writes its own)."""
    decimal, prefix, last = words["decimal"], words["point prefix"], count - 1

    def number(value: float, exponential: bool = False) -> str:
        text = f"{value:.1e}" if exponential else f"{value + 0.0:.1f}"
        return text.replace(".", decimal).replace("-", "\u2212")

    def vector(value: Any) -> str:
        separator = "; " if decimal == "," else ", "  # (1,3; 0,5) beside decimal commas
        return f"({number(value[0])}{separator}{number(value[1])})"

    start, end = notes["clamped"]
    beside = {"first": f"{prefix}{min(1, last)}", "last": f"{prefix}{max(last - 1, 0)}"}
    at_ends = words["and"].format(
        first=vector(notes["second-derivative"][0]), last=vector(notes["second-derivative"][1])
    )
    return {
        "natural": f"{words['natural note']} {number(notes['natural'], True)}",
        "clamped": (
            f"{words['clamped note']} {prefix}0' = {vector(start)}, {prefix}{last}' = {vector(end)}"
        ),
        "not-a-knot": (
            f"{words['not-a-knot note'].format(**beside)} {number(notes['not-a-knot'], True)}"
        ),
        "second-derivative": f"{words['second-derivative note']} {at_ends}",
        "closed": (
            f"{words['closed note'].format(name=f'{prefix}0')} {number(notes['closed'], True)}"
        ),
    }
