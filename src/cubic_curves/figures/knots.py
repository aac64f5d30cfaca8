"""Knots, live: uniform, chord and centripetal knots side by side, on points you move.

The browser half is ``static/knots.js``: the same natural spline through the same points
three times, only the parameter values t at the points differ, computed and drawn in the
browser by the mirror of `cubic_curves.numeric`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import numeric
from ..language import Table
from ..notebook import UNEVEN_POINTS
from ..numeric.knots import KNOT_KINDS
from .base import Checked, PointsFigure, flag
from .hermite import label_points

STEPS_PER_SEGMENT = 6  # dots at equal steps of t: this many per segment, on average

STRINGS: Table = {  # English, Danish (the slides' terms); math symbols stay as they are
    "title": ("Knots", "Knuder"),
    "point": ("point", "punkt"),
    "point prefix": ("P", "P"),
    "x": ("x", "x"),
    "y": ("y", "y"),
    "steps": ("dots at equal steps of t", "prikker med lige store skridt i t"),
    "uniform": ("uniform knots", "ensartede knuder"),
    "chord": ("chord knots", "knuder efter kordelængde"),
    "centripetal": ("centripetal knots", "centripetale knuder"),
    "curve": ("Q", "Q"),
    "points": ("points", "punkter"),
    "dots": ("Q(t), equal steps of t", "Q(t), lige store skridt i t"),
    "knots": ("knots:", "knuder:"),
    "values": ("t = {values}", "t = {values}"),
    "no knots": (
        "none, two consecutive points coincide (a step of length 0): no curve",
        "ingen, to på hinanden følgende punkter falder sammen (et skridt af længde 0): ingen kurve",
    ),
}
"""Every word the knots' figure shows, in the browser and in its picture."""


def knots_of(points: Any) -> dict[str, np.ndarray | None]:
    """The knots of each kind for ``points``; None where two consecutive points coincide.

    Knots that do not increase strictly count as none either: points closer than the
    float's precision at the knot values (1 + 1e-160 is 1) give two equal knots too.

    Examples
    --------
    >>> knots_of([[0, 0], [3, 4], [3, 4], [0, 1]])["chord"] is None
    True
    >>> knots_of([[1, 0], [1e-160, 0], [0, 0]])["chord"] is None
    True
    """
    knots: dict[str, np.ndarray | None] = {}
    for kind in KNOT_KINDS:
        try:
            values = numeric.resolve_knots(points, kind)
            knots[kind] = numeric.resolve_knots(points, values)  # checked: strictly increasing
        except ValueError:  # chord, centripetal: a step of length 0 gives two equal knots
            knots[kind] = None
    return knots


def splines_of(points: Any) -> dict[str, numeric.HermiteSpline | None]:
    """The natural spline through ``points`` with each kind of knots (None where none exist)."""
    return {
        kind: None if knots is None else numeric.natural_spline(points, knots=knots)
        for kind, knots in knots_of(points).items()
    }


def step_times(spline: numeric.HermiteSpline) -> np.ndarray:
    """t at equal steps over the spline's domain, `STEPS_PER_SEGMENT` per segment on average."""
    return np.linspace(*spline.domain, STEPS_PER_SEGMENT * spline.segments + 1)


def short(value: float, decimal: str) -> str:
    """A knot for a reader: three significant digits, the language's decimal mark.

    Examples
    --------
    >>> short(3.6124, ","), short(0.0, "."), short(12.345, ".")
    ('3,61', '0', '12.3')
    """
    return f"{float(f'{value:.3g}'):g}".replace(".", decimal).replace("-", "\u2212")


class KnotsApp(PointsFigure):
    """Uniform, chord and centripetal knots side by side, on points you move.

    Notebook: [08 · Knots](../notebooks/08_knots.ipynb).

    The same points and the same natural ends, only the parameter values t at the points
    differ; each panel notes its knots. With ``steps`` (the checkbox) dots mark Q(t) at
    equal steps of t: uniform knots give every segment the same share of t, so the curve
    rushes through long gaps. Where two consecutive points coincide, chord and centripetal
    knots do not exist (a step of length 0 gives two equal knots): those panels show the
    points and say so, with no curve.

    Drag a point in any panel, or focus it (Tab) and move it with the arrow keys (Shift:
    steps of 1), or choose it and move the x and y sliders; a point stays inside ``limits``.

    Parameters
    ----------
    points : array_like, shape (m, 2)
        P0 … Pn, m >= 2; by default `cubic_curves.notebook.UNEVEN_POINTS`.
    steps : bool
        Whether the dots at equal steps of t are shown.

    Attributes
    ----------
    points, steps
        Synced with the figure: read them after a drag, set them and it follows.
    point : int
        The point the sliders move (the one last dragged or focused).
    limits : tuple of float
        The drawn area ``(xmin, xmax, ymin, ymax)``: the points with a margin, at least
        ``(-1, 7, -1, 5)``; it widens when points set from Python leave it.
    knots : dict of ndarray or None
        `cubic_curves.numeric.resolve_knots` of the points for each kind (``"uniform"``,
        ``"chord"``, ``"centripetal"``), None where they do not exist.
    splines : dict of HermiteSpline or None
        The natural spline with each kind of knots, None where the knots do not exist.

    Raises
    ------
    ValueError, TypeError
        For points that are not an (m, 2) array of finite numbers (m >= 2), a ``steps``
        that is not a bool, or a ``point`` outside 0 … m−1 (each named).

    Examples
    --------
    >>> app = KnotsApp([[0, 0], [1, 0], [1, 0], [3, 1]])   # P1 = P2: no chord length
    >>> app.knots["chord"] is None, app.knots["uniform"]
    (True, array([0., 1., 2., 3.]))
    >>> app.points = [[0, 0], [3, 4], [3, 5], [0, 1]]
    >>> app.knots["chord"]
    array([ 0.,  5.,  6., 11.])
    >>> app.steps = "yes"
    Traceback (most recent call last):
    TypeError: steps must be True or False, got 'yes' (str)
    """

    topic = "knots"
    strings = STRINGS
    computed = ("knots",)
    shared = {"steps_per_segment": STEPS_PER_SEGMENT}

    steps = Checked(flag, default_value=False).tag(sync=True, state=True)

    def __init__(self, points: Any = UNEVEN_POINTS, steps: Any = False, **state: Any) -> None:
        super().__init__(points, steps=steps, **state)

    @property
    def knots(self) -> dict[str, np.ndarray | None]:
        """The knots of each kind, by `cubic_curves.numeric` (None where they do not exist)."""
        return knots_of(self.points)

    @property
    def splines(self) -> dict[str, numeric.HermiteSpline | None]:
        """The natural spline with each kind of knots (None where they do not exist)."""
        return splines_of(self.points)

    @classmethod
    def draw(cls, state: dict[str, Any]) -> Any:
        """The figure of a state with matplotlib: one panel per kind of knots, its knots noted."""
        from .. import plotting

        words = cls.texts(state["language"])
        points = np.asarray(state["points"], dtype=float)
        names = [f"{words['point prefix']}{i}" for i in range(len(points))]
        fig, axes = plotting.figure(KNOT_KINDS)
        for kind, spline in splines_of(points).items():
            ax = axes[kind]
            plotting.curve_axes(ax, state["limits"], words[kind])
            plotting.axis_labels(ax, words["x"], words["y"])
            if spline is None:
                note = words["no knots"]
                ax.plot(*points.T, "o", color=plotting.PALETTE["points"],
                        ms=plotting.MARKER_SIZE, zorder=5, label=words["points"])  # fmt: skip
            else:
                values = ", ".join(short(knot, words["decimal"]) for knot in spline.knots)
                note = words["values"].format(values=values)
                drawn = plotting.curve_with_tangents(ax, spline, tangents=False)
                drawn.curve.set_label(words["curve"])
                drawn.points.set_label(words["points"])
                if state["steps"]:
                    ax.plot(
                        *spline(step_times(spline)).T, "o", color=plotting.PALETTE["curve"],
                        ms=plotting.MARKER_SIZE - 6, mec="white", zorder=4, label=words["dots"],
                    )  # fmt: skip
            label_points(ax, points, names)
            ax.text(
                0.02, 0.97, f"{words['knots']} {note}", transform=ax.transAxes, va="top",
                fontsize=plotting.FONT_SIZE - 3, zorder=10, wrap=True,
                bbox={"facecolor": "white", "alpha": 0.8, "edgecolor": "none"},
            )  # fmt: skip
            plotting.legend(ax)
        return fig
