"""Export, live: a spline as the cubic Bézier segments an SVG path is made of, and its path data.

The browser half is ``static/export.js``: it computes the natural spline, its Bézier segments
and the SVG path data with the mirror of `cubic_curves.numeric` — the very text
`cubic_curves.numeric.svg_path` writes — and draws that text with the browser's own SVG
renderer, so nothing a student drags waits for the kernel.
"""

from __future__ import annotations

import textwrap
from typing import Any

import numpy as np

from .. import numeric
from ..language import Table
from ..numeric._validate import as_index
from ..numeric.knots import KNOT_KINDS
from .base import Checked, PointsFigure, option, plane_points
from .bezier import label_points

DEFAULT_POINTS = ((0.0, 1.0), (2.0, 4.0), (4.0, 0.5), (6.0, 3.0))
ENDS = ("natural", "closed")
MAX_DIGITS = 6
"""The most digits the figure rounds to. Its spline is the browser's (the tangents of a
tridiagonal solve agree with numeric's to the last bits, not in them), so its path data is
numeric's text wherever it is rounded well above those bits: up to 6 digits after the point."""

STRINGS: Table = {  # English, Danish (the slides' terms); math symbols stay as they are
    "title": ("Export", "Eksport"),
    "point": ("point", "punkt"),
    "point prefix": ("P", "P"),
    "x": ("x", "x"),
    "y": ("y", "y"),
    "ends": ("ends", "ender"),
    "natural": ("natural", "naturlige"),
    "closed": ("closed", "lukket"),
    "knots": ("knots", "knuder"),
    "uniform": ("uniform", "ensartede"),
    "chord": ("chord", "kordelængde"),
    "centripetal": ("centripetal", "centripetale"),
    "digits": ("digits", "decimaler"),
    "curve panel": ("Bézier segments: {count}", "Bézier-segmenter: {count}"),
    "path": ("the SVG path below, drawn by the browser", "SVG-stien nedenfor, tegnet af browseren"),
    "matplotlib path": ("matplotlib Path (Bézier segments)", "matplotlib-Path (Bézier-segmenter)"),
    "control": ("Bézier control points", "Bézier-kontrolpunkter"),
    "sampled": ("the spline, sampled", "splinen, punkt for punkt"),
    "points": ("points", "punkter"),
    "path data": ("SVG path data:", "SVG-stiens data:"),
    "knots note": ("knots:", "knuder:"),
    "knots instead": (
        "uniform, since two consecutive points coincide (no {kind} knots)",
        "ensartede, da to på hinanden følgende punkter falder sammen (ingen {kind}-knuder)",
    ),
}
"""Every word the export figure shows, in the browser and in its picture."""


def end_kind(value: Any, name: str) -> str:
    """One of `ENDS`: a natural spline open at both ends, or closed back to P0."""
    return option(value, name, ENDS)


def knot_kind(value: Any, name: str) -> str:
    """One of numeric's kinds of knots: "uniform", "chord" or "centripetal"."""
    return option(value, name, KNOT_KINDS)


def digit_count(value: Any, name: str) -> int:
    """Digits after the point, 0 … `MAX_DIGITS`."""
    return as_index(value, name, 0, MAX_DIGITS)


def usable_knots(points: Any, knots: str, closed: bool = False) -> str:
    """``knots``, or "uniform" where chord or centripetal knots do not exist (two points coincide).

    Examples
    --------
    >>> usable_knots([[0, 0], [1, 1], [1, 1]], "chord"), usable_knots([[0, 0], [1, 1]], "chord")
    ('uniform', 'chord')
    >>> usable_knots([[0, 0], [1, 1], [0, 0]], "chord", closed=True)   # P2 back to P0: no step
    'uniform'
    """
    try:
        numeric.resolve_knots(points, knots, closed=closed)
    except ValueError:  # a step of length 0 gives two equal knots
        return "uniform"
    return knots


def export_spline(points: Any, ends: str, knots: str) -> numeric.HermiteSpline:
    """The natural spline of the figure: ``ends``, and ``knots`` where they exist."""
    usable = usable_knots(points, knots, closed=ends == "closed")
    return numeric.natural_spline(points, ends=ends, knots=usable)


class ExportApp(PointsFigure):
    """A spline as the cubic Bézier segments an SVG path or a matplotlib Path is made of.

    Notebook: [12 · Export](../notebooks/12_export.ipynb).

    The thick curve is the SVG path data written below the figure, drawn by the browser's own
    SVG renderer (in the static picture: the matplotlib Path, drawn by matplotlib's Bézier
    code); the dashed one is the spline sampled by its evaluator: they are the same curve.
    Each segment's Bézier control points are shown; the path data keeps as many digits as
    you choose (with 0 the drawn path no longer quite passes through the points). Close the
    curve, change the knots; where two consecutive points coincide, chord and centripetal
    knots do not exist and the curve takes uniform ones (a note says so).

    Drag a point, or focus it (Tab) and move it with the arrow keys (Shift: steps of 1),
    or choose it and move the x and y sliders. A point stays inside ``limits``.

    Parameters
    ----------
    points : array_like, shape (m, 2)
        P0 … Pn, m >= 2.
    ends : {"natural", "closed"}
        A natural spline, or a closed one with a segment from Pn back to P0.
    knots : {"uniform", "chord", "centripetal"}
        The knots of the spline.
    digits : int
        Digits after the decimal point of the path data, 0 … 6.

    Attributes
    ----------
    points, ends, knots, digits
        Synced with the figure: read them after a drag or a choice, set them and it follows.
    point : int
        The point the sliders move (the one last dragged or focused).
    limits : tuple of float
        The drawn area ``(xmin, xmax, ymin, ymax)``: the points with a margin, at least
        ``(-1, 7, -1, 5)``; it widens when points set from Python leave it.
    spline : HermiteSpline
        `cubic_curves.numeric.natural_spline` of the points with these ends and knots.
    segments : ndarray, shape (n, 4, 2)
        Its Bézier segments, `cubic_curves.numeric.bezier_segments`.
    path_data : str
        `cubic_curves.numeric.svg_path` of the spline, rounded to ``digits``: the text the
        figure shows (and the browser writes the same).

    Raises
    ------
    ValueError, TypeError
        For points that are not an (m, 2) array of finite numbers (m >= 2), ``ends`` or
        ``knots`` that are not among the names above, ``digits`` that is not an integer in
        0 … 6, a ``point`` outside 0 … m−1, or limits that do not increase (each named).

    Examples
    --------
    >>> app = ExportApp()
    >>> app.ends = "closed"
    >>> app.path_data.endswith("Z")
    True
    >>> app.digits = 0
    >>> app.path_data.split()[:3]
    ['M', '0', '1']
    >>> app.segments.shape                  # four segments of a closed curve through 4 points
    (4, 4, 2)
    >>> app.digits = 7
    Traceback (most recent call last):
    ValueError: digits must be an integer in 0..6, got 7
    """

    topic = "export"
    strings = STRINGS
    computed = ("segments", "path_data")
    shared = {"ends": ENDS, "max_digits": MAX_DIGITS}

    ends = Checked(end_kind, default_value="natural").tag(sync=True, state=True)
    knots = Checked(knot_kind, default_value="uniform").tag(sync=True, state=True)
    digits = Checked(digit_count, default_value=2).tag(sync=True, state=True)

    def __init__(
        self,
        points: Any = DEFAULT_POINTS,
        ends: str = "natural",
        knots: str = "uniform",
        digits: int = 2,
        **state: Any,
    ) -> None:
        super().__init__(points, ends=ends, knots=knots, digits=digits, **state)

    @property
    def spline(self) -> numeric.HermiteSpline:
        """The natural spline through the points with these ends and (usable) knots."""
        return export_spline(self.points, self.ends, self.knots)

    @property
    def segments(self) -> np.ndarray:
        """The control points of its cubic Bézier segments, by `cubic_curves.numeric`."""
        return numeric.bezier_segments(self.spline)

    @property
    def path_data(self) -> str:
        """Its SVG path data with ``digits`` digits, by `cubic_curves.numeric.svg_path`."""
        return numeric.svg_path(self.spline, precision=self.digits)

    @classmethod
    def draw(cls, state: dict[str, Any]) -> Any:
        """The figure of a state with matplotlib: the Path of Bézier segments, the path data."""
        from .. import plotting

        words = cls.texts(state["language"])
        points = plane_points(state["points"], "points")
        spline = export_spline(points, state["ends"], state["knots"])
        knots = usable_knots(points, state["knots"], closed=state["ends"] == "closed")
        fig, axes = plotting.figure(width=7.0, height=7.5)
        ax = axes["curve"]
        plotting.curve_axes(ax, state["limits"], words["curve panel"].format(count=spline.segments))
        plotting.axis_labels(ax, words["x"], words["y"])
        drawn = plotting.bezier_export(ax, spline)
        for artist, key in ((drawn.patch, "matplotlib path"), (drawn.polygons, "control"),
                            (drawn.sampled, "sampled"), (drawn.points, "points")):  # fmt: skip
            artist.set_label(words[key])
        label_points(ax, points, [f"{words['point prefix']}{i}" for i in range(len(points))])
        plotting.legend(ax)
        used = (
            words[knots]
            if knots == state["knots"]
            else words["knots instead"].format(kind=words[state["knots"]])
        )
        path = numeric.svg_path(spline, precision=state["digits"])
        lines = [f"{words['knots note']} {used}", words["path data"], *textwrap.wrap(path, 84)]
        # below the legend: constrained layout makes room for a figure's x label
        fig.supxlabel("\n".join(lines), x=0.02, ha="left", fontsize=9, family="monospace")
        return fig
