"""Arc length, live: dots at equal steps of t against dots at equal lengths along the curve.

The browser half is ``static/arc_length.js``: it computes the natural spline, its length
(Gauss–Legendre per piece, as `cubic_curves.numeric.arc_length`) and the parameters of equal
lengths (`cubic_curves.numeric.arc_length_parameter`) with the mirror of numeric, and draws at
once, so nothing a student drags waits for the kernel.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import numeric
from ..language import Table
from ..numeric._validate import as_index
from .base import Checked, PointsFigure, plane_points
from .bezier import label_points
from .export import knot_kind, usable_knots

DEFAULT_POINTS = ((0.0, 0.0), (0.5, 3.0), (1.2, 3.6), (5.5, 3.4), (6.5, 0.5))
COUNT_RANGE = (2, 60)  # how many dots: the slider's range, the limits of ``count``
DOT_SIZE = 9  # the picture's dots (matplotlib points)

STRINGS: Table = {  # English, Danish (the slides' terms); math symbols stay as they are
    "title": ("Arc length", "Buelængde"),
    "point": ("point", "punkt"),
    "point prefix": ("P", "P"),
    "x": ("x", "x"),
    "y": ("y", "y"),
    "knots": ("knots", "knuder"),
    "uniform": ("uniform", "ensartede"),
    "chord": ("chord", "kordelængde"),
    "centripetal": ("centripetal", "centripetale"),
    "count": ("number of dots", "antal prikker"),
    "curve panel": ("natural spline", "naturlig spline"),
    "curve": ("Q", "Q"),
    "points": ("points", "punkter"),
    "equal t": ("Q(t) at equal steps in t", "Q(t) med lige store skridt i t"),
    "equal length": ("Q(t) at equal arc lengths", "Q(t) ved lige store buelængder"),
    "speed panel": ("speed |Q'(t)|", "hastighed |Q'(t)|"),
    "speed": ("|Q'(t)|", "|Q'(t)|"),
    "length panel": ("arc length s(t)", "buelængde s(t)"),
    "length": ("s(t)", "s(t)"),
    "t": ("t", "t"),
    "total": ("total length:", "samlet længde:"),
    "knots note": ("knots:", "knuder:"),
    "knots instead": (
        "uniform, since two consecutive points coincide (no {kind} knots)",
        "ensartede, da to på hinanden følgende punkter falder sammen (ingen {kind}-knuder)",
    ),
}
"""Every word the arc length figure shows, in the browser and in its picture."""


def dot_count(value: Any, name: str) -> int:
    """How many dots: an integer in `COUNT_RANGE`."""
    return as_index(value, name, *COUNT_RANGE)


def arc_spline(points: Any, knots: str) -> numeric.HermiteSpline:
    """The natural spline of the figure, with ``knots`` where they exist (else uniform ones)."""
    return numeric.natural_spline(points, knots=usable_knots(points, knots))


def total_length(spline: numeric.HermiteSpline) -> float:
    """The whole length of ``spline``, `cubic_curves.numeric.arc_length` at its domain's end."""
    return float(numeric.arc_length(spline, spline.domain[1]))


def equal_steps(spline: numeric.HermiteSpline, count: int) -> np.ndarray:
    """``count`` equal steps of t over the domain, its ends included."""
    return np.linspace(*spline.domain, count)


def equal_lengths(spline: numeric.HermiteSpline, count: int) -> np.ndarray:
    """The t of ``count`` equal lengths 0 … L along the curve (`numeric.arc_length_parameter`)."""
    return numeric.arc_length_parameter(spline, np.linspace(0.0, total_length(spline), count))


class ArcLengthApp(PointsFigure):
    """Dots at equal steps of t against dots at equal arc lengths, on a curve you move.

    Notebook: [13 · Arc length](../notebooks/13_arc_length.ipynb).

    The natural spline through the points (uniform, chord or centripetal knots) carries two
    sets of ``count`` dots: Q(t) at equal steps of t (they spread where the curve runs fast)
    and Q(t) at equal lengths along it (`cubic_curves.numeric.arc_length_parameter`: what an
    animation at constant speed or a cutter at a constant feed rate needs). Beside it the
    speed |Q'(t)| and the length s(t) = ∫ |Q'| dt against t, with both sets of dots on them;
    below, the curve's total length. Where two consecutive points coincide, chord and
    centripetal knots do not exist and the curve takes uniform ones (a note says so).

    Drag a point, or focus it (Tab) and move it with the arrow keys (Shift: steps of 1),
    or choose it and move the x and y sliders. A point stays inside ``limits``.

    Parameters
    ----------
    points : array_like, shape (m, 2)
        P0 … Pn, m >= 2.
    knots : {"uniform", "chord", "centripetal"}
        The knots of the natural spline.
    count : int
        How many dots of each kind, 2 … 60 (both sets start at P0 and end at Pn).

    Attributes
    ----------
    points, knots, count
        Synced with the figure: read them after a drag or a choice, set them and it follows.
    point : int
        The point the sliders move (the one last dragged or focused).
    limits : tuple of float
        The drawn area ``(xmin, xmax, ymin, ymax)``: the points with a margin, at least
        ``(-1, 7, -1, 5)``; it widens when points set from Python leave it.
    spline : HermiteSpline
        `cubic_curves.numeric.natural_spline` of the points with these (usable) knots.
    length : float
        Its whole length, `cubic_curves.numeric.arc_length` at the end of its domain.
    equal_t : ndarray, shape (count, 2)
        Q at ``count`` equal steps of t over the domain.
    equal_length : ndarray, shape (count, 2)
        Q at the t where the length from P0 is 0, L/(count − 1), …, L.

    Raises
    ------
    ValueError, TypeError
        For points that are not an (m, 2) array of finite numbers (m >= 2), ``knots`` not
        among the three kinds, a ``count`` that is not an integer in 2 … 60, a ``point``
        outside 0 … m−1, or limits that do not increase (each named).

    Examples
    --------
    >>> app = ArcLengthApp([[0, 0], [3, 4]], count=3)     # a straight segment, 5 long
    >>> round(app.length, 12)
    5.0
    >>> app.equal_length.round(12)                       # 0, 2.5 and 5 along it
    array([[0. , 0. ],
           [1.5, 2. ],
           [3. , 4. ]])
    >>> app.points, app.count = [[0, 0], [1, 3], [6, 4]], 30
    >>> chords = np.linalg.norm(np.diff(app.equal_length, axis=0), axis=1)
    >>> bool(np.ptp(chords) < 0.01 * chords.mean())      # equal lengths: nearly equal chords
    True
    >>> chords = np.linalg.norm(np.diff(app.equal_t, axis=0), axis=1)
    >>> bool(np.ptp(chords) < 0.01 * chords.mean())      # equal steps of t: far from it
    False
    >>> app.count = 1
    Traceback (most recent call last):
    ValueError: count must be an integer in 2..60, got 1
    """

    topic = "arc_length"
    strings = STRINGS
    computed = ("length", "equal_t", "equal_length")
    shared = {"count_range": COUNT_RANGE}

    knots = Checked(knot_kind, default_value="uniform").tag(sync=True, state=True)
    count = Checked(dot_count, default_value=16).tag(sync=True, state=True)

    def __init__(
        self, points: Any = DEFAULT_POINTS, knots: str = "uniform", count: int = 16, **state: Any
    ) -> None:
        super().__init__(points, knots=knots, count=count, **state)

    @property
    def spline(self) -> numeric.HermiteSpline:
        """The natural spline through the points with these (usable) knots."""
        return arc_spline(self.points, self.knots)

    @property
    def length(self) -> float:
        """The curve's whole length, by `cubic_curves.numeric.arc_length`."""
        return total_length(self.spline)

    @property
    def equal_t(self) -> np.ndarray:
        """Q at ``count`` equal steps of t."""
        spline = self.spline
        return spline(equal_steps(spline, self.count))

    @property
    def equal_length(self) -> np.ndarray:
        """Q at ``count`` equal lengths along the curve, by `numeric.arc_length_parameter`."""
        spline = self.spline
        return spline(equal_lengths(spline, self.count))

    @classmethod
    def draw(cls, state: dict[str, Any]) -> Any:
        """The figure of a state with matplotlib: the curve and its dots, the speed, s(t)."""
        from .. import plotting

        words = cls.texts(state["language"])
        points = plane_points(state["points"], "points")
        spline = arc_spline(points, state["knots"])
        steps, parameters = (at(spline, state["count"]) for at in (equal_steps, equal_lengths))
        fig, axes = plotting.figure([["curve", "speed"], ["curve", "length"]], height=6.5)
        ax = axes["curve"]
        plotting.curve_axes(ax, state["limits"], words["curve panel"])
        plotting.axis_labels(ax, words["x"], words["y"])
        drawn = plotting.curve_with_tangents(ax, spline, tangents=False)
        drawn.curve.set_label(words["curve"])
        drawn.points.set_label(words["points"])
        label_points(ax, points, [f"{words['point prefix']}{i}" for i in range(len(points))])
        marks = {  # equal t: the course's dots of notebook 08; equal lengths: rings around them
            "equal t": {"color": plotting.PALETTE["curve"], "ms": DOT_SIZE, "mec": "white"},
            "equal length": {
                "color": plotting.PALETTE["moving point"], "ms": DOT_SIZE + 7, "mfc": "none",
                "mew": 2.5,
            },
        }  # fmt: skip
        for key, at in (("equal t", steps), ("equal length", parameters)):
            ax.plot(*spline(at).T, "o", zorder=6, label=words[key], **marks[key])
        plotting.legend(ax)
        t, velocity = plotting.derivative_samples(spline, 1)
        along = np.linspace(*spline.domain, plotting.SAMPLES_PER_SEGMENT * spline.segments + 1)
        curves = (
            ("speed", t, np.linalg.norm(velocity, axis=1), plotting.PALETTE["tangent"]),
            ("length", along, numeric.arc_length(spline, along), plotting.PALETTE["curve"]),
        )
        for key, x, y, colour in curves:
            second = axes[key]
            second.plot(x, y, color=colour, lw=plotting.LINE_WIDTH, label=words[key])
            for at, mark in ((steps, "equal t"), (parameters, "equal length")):
                value = np.linalg.norm(spline(at, 1), axis=1) if key == "speed" else None
                value = numeric.arc_length(spline, at) if value is None else value
                second.plot(at, value, "o", zorder=6, **marks[mark])
            for knot in plotting.joint_times(spline):
                second.axvline(knot, color=plotting.PALETTE["joint"], lw=2, ls=":", zorder=0)
            second.set_xlim(*spline.domain)
            second.set_ylim(bottom=0.0)  # a speed, a length: from 0
            second.set_xlabel(words["t"], fontsize=plotting.FONT_SIZE, loc="right")
            plotting.title(second, words[f"{key} panel"])
            plotting.legend(second)
        total = f"{total_length(spline):.2f}".replace(".", words["decimal"])
        plotting.note(axes["length"]).set_text(f"{words['total']} {total}")
        return fig
