"""Catmull-Rom and Kochanek–Bartels, live: local tangents against the natural spline's.

The browser half is ``static/catmull_rom.js``: the curve with the Kochanek–Bartels tangents
(Catmull-Rom's when tension, continuity and bias are 0) and the natural spline through the
same points, and Q''(t) of each across the joints, computed and drawn in the browser by the
mirror of `cubic_curves.numeric`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import numeric
from ..language import Table
from ..numeric.knots import KNOT_KINDS
from ..palette import TANGENT_SCALE
from .base import Checked, PointsFigure, real
from .hermite import label_points
from .knots import knots_of

DEFAULT_POINTS = ((0.0, 0.5), (1.5, 3.0), (3.0, 1.0), (4.5, 3.5), (6.0, 1.5))
PARAMETERS = ("tension", "continuity", "bias")

STRINGS: Table = {  # English, Danish (the slides' terms); math symbols stay as they are
    "title": ("Catmull-Rom", "Catmull-Rom"),
    "point": ("point", "punkt"),
    "point prefix": ("P", "P"),
    "x": ("x", "x"),
    "y": ("y", "y"),
    "knots": ("knots", "knuder"),
    "uniform": ("uniform", "ensartede"),
    "chord": ("chord", "kordelængde"),
    "centripetal": ("centripetal", "centripetale"),
    "tension": ("tension T", "spænding T"),
    "continuity": ("continuity C", "kontinuitet C"),
    "bias": ("bias B", "skævhed B"),
    "Catmull-Rom": ("Catmull-Rom", "Catmull-Rom"),
    "Kochanek-Bartels": ("Kochanek–Bartels", "Kochanek–Bartels"),
    "natural": ("natural", "naturlig"),
    "curve panel": ("{name} and natural", "{name} og naturlig"),
    "curve note": ("curve:", "kurve:"),
    "is Catmull-Rom": ("T = C = B = 0: Catmull-Rom", "T = C = B = 0: Catmull-Rom"),
    "is Kochanek-Bartels": (
        "Kochanek–Bartels with T = {T}, C = {C}, B = {B} (all 0: Catmull-Rom)",
        "Kochanek–Bartels med T = {T}, C = {C}, B = {B} (alle 0: Catmull-Rom)",
    ),
    "natural curve": ("natural (dashed)", "naturlig (stiplet)"),
    "points": ("points", "punkter"),
    "tangents": ("tangents (× {scale})", "tangentvektorer (× {scale})"),
    "knots note": ("knots:", "knuder:"),
    "knots used": ("{kind}", "{kind}"),
    "knots instead": (
        "uniform, since two consecutive points coincide (no {kind} knots)",
        "ensartede, da to på hinanden følgende punkter falder sammen (ingen {kind}-knuder)",
    ),
    "corner note": ("largest jump of Q' at a joint:", "største spring i Q' i en samling:"),
    "acceleration panel": (
        "{name}: Q''(t) across the joints",
        "{name}: Q''(t) hen over samlingerne",
    ),
    "t": ("t", "t"),
    "x''": ("x''(t)", "x''(t)"),
    "y''": ("y''(t)", "y''(t)"),
    "jump note": ("largest jump at a joint:", "største spring i en samling:"),
}
"""Every word the Catmull-Rom figure shows, in the browser and in its picture."""


def knot_kind(value: Any, name: str) -> str:
    """One of the named kinds of knots: "uniform", "chord" or "centripetal".

    Examples
    --------
    >>> knot_kind("chords", "knots")
    Traceback (most recent call last):
    ValueError: knots must be one of 'uniform', 'chord', 'centripetal', got 'chords'
    """
    kinds = ", ".join(map(repr, KNOT_KINDS))
    if not isinstance(value, str):
        raise TypeError(f"{name} must be one of {kinds}, got {value!r} ({type(value).__name__})")
    if value not in KNOT_KINDS:
        raise ValueError(f"{name} must be one of {kinds}, got {value!r}")
    return value


def weight(value: Any, name: str) -> float:
    """A tension, continuity or bias: one number in [-1, 1] (the same at every point).

    Examples
    --------
    >>> weight(1.5, "bias")
    Traceback (most recent call last):
    ValueError: bias must be a number in [-1, 1], got 1.5
    """
    return real(value, name, -1.0, 1.0)


def usable_knots(points: Any, knots: str) -> str:
    """``knots``, or "uniform" where chord or centripetal knots do not exist (two points coincide).

    Examples
    --------
    >>> usable_knots([[0, 0], [1, 1], [1, 1]], "chord"), usable_knots([[0, 0], [1, 1]], "chord")
    ('uniform', 'chord')
    """
    return knots if knots_of(points)[knots] is not None else "uniform"


def curves_of(state: dict[str, Any]) -> tuple[numeric.HermiteSpline, numeric.HermiteSpline]:
    """The Kochanek–Bartels curve and the natural spline of a state (its usable knots)."""
    knots = usable_knots(state["points"], state["knots"])
    weights = {name: state[name] for name in PARAMETERS}
    return (
        numeric.kochanek_bartels_spline(state["points"], **weights, knots=knots),
        numeric.natural_spline(state["points"], knots=knots),
    )


def largest_jump(spline: numeric.HermiteSpline, nu: int) -> float:
    """The largest jump of Q^(nu) at a joint (0 without joints)."""
    return float(numeric.joint_jumps(spline, nu).max(initial=0.0))


class CatmullRomApp(PointsFigure):
    """Catmull-Rom and Kochanek–Bartels tangents against the natural spline's.

    Notebook: [10 · Catmull-Rom](../notebooks/10_catmull_rom.ipynb).

    The Catmull-Rom tangent at Pi is (P(i+1) − P(i−1))/2 for uniform knots (the knot-aware
    form for chord and centripetal knots); the natural spline's comes from the tridiagonal
    system. Both curves are drawn through the same points, the natural one dashed; the
    right plots show Q'' of each: the natural one is continuous at the joints, the
    Catmull-Rom one jumps. Chord and centripetal knots fall back to uniform ones (with a
    note) while two consecutive points coincide.

    Tension T, continuity C and bias B (the same at every point) turn the Catmull-Rom
    tangents into Kochanek–Bartels': T = 1 stops the curve at the points, C ≠ 0 makes a
    corner (the tangent arriving at a point and the one leaving it differ: both arrows are
    drawn), B tilts the tangents toward the chord before (B > 0) or after (B < 0) each
    point. With T = C = B = 0 the curve is the Catmull-Rom curve.

    Drag a point, or focus it (Tab) and move it with the arrow keys (Shift: steps of 1), or
    choose it and move the x and y sliders; a point stays inside ``limits``.

    Parameters
    ----------
    points : array_like, shape (m, 2)
        P0 … Pn, m >= 2.
    knots : {"uniform", "chord", "centripetal"}
        The knots of both curves.
    tension, continuity, bias : float
        Kochanek–Bartels' T, C and B, each in [-1, 1].

    Attributes
    ----------
    points, knots, tension, continuity, bias
        Synced with the figure: read them after a drag, set them and it follows.
    point : int
        The point the sliders move (the one last dragged or focused).
    limits : tuple of float
        The drawn area ``(xmin, xmax, ymin, ymax)``: the points with a margin, at least
        ``(-1, 7, -1, 5)``; it widens when points set from Python leave it.
    tangents : dict of ndarray, shape (m, 2) each
        ``"arriving"`` and ``"leaving"``: `cubic_curves.numeric.kochanek_bartels_tangents`
        of the points (both the Catmull-Rom tangents when T = C = B = 0).
    jumps : dict of float
        The largest jump of Q'' at a joint (`cubic_curves.numeric.joint_jumps`) of the
        ``"curve"`` and of the ``"natural"`` spline.
    corner : float
        The largest jump of Q' at a joint of the curve: 0 (C1) unless C ≠ 0.
    spline, natural : HermiteSpline
        The Kochanek–Bartels (Catmull-Rom) curve and the natural spline.

    Raises
    ------
    ValueError, TypeError
        For points that are not an (m, 2) array of finite numbers (m >= 2), knots that are
        not one of the three kinds, a tension, continuity or bias outside [-1, 1] or not a
        number, or a ``point`` outside 0 … m−1 (each named).

    Examples
    --------
    >>> app = CatmullRomApp([[0, 0], [1, 1], [2, 0], [3, 1]])
    >>> app.tangents["leaving"][1:3]                     # (P(i+1) − P(i−1)) / 2
    array([[1., 0.],
           [1., 0.]])
    >>> bool(app.jumps["curve"] > 0.1), bool(app.jumps["natural"] < 1e-9)  # C2 or not
    (True, True)
    >>> app.continuity = -1                             # a corner at every inner point
    >>> app.tangents["arriving"][1], app.tangents["leaving"][1]
    (array([1., 1.]), array([ 1., -1.]))
    >>> app.tension = 2
    Traceback (most recent call last):
    ValueError: tension must be a number in [-1, 1], got 2.0
    """

    topic = "catmull_rom"
    strings = STRINGS
    computed = ("tangents", "jumps", "corner")
    shared = {"parameters": PARAMETERS}

    knots = Checked(knot_kind, default_value="uniform").tag(sync=True, state=True)
    tension = Checked(weight, default_value=0.0).tag(sync=True, state=True)
    continuity = Checked(weight, default_value=0.0).tag(sync=True, state=True)
    bias = Checked(weight, default_value=0.0).tag(sync=True, state=True)

    def __init__(
        self,
        points: Any = DEFAULT_POINTS,
        knots: Any = "uniform",
        tension: Any = 0.0,
        continuity: Any = 0.0,
        bias: Any = 0.0,
        **state: Any,
    ) -> None:
        super().__init__(
            points, knots=knots, tension=tension, continuity=continuity, bias=bias, **state
        )

    @property
    def spline(self) -> numeric.HermiteSpline:
        """The Kochanek–Bartels curve (the Catmull-Rom curve when T = C = B = 0)."""
        return curves_of(self._values())[0]

    @property
    def natural(self) -> numeric.HermiteSpline:
        """The natural spline through the points, with the same knots."""
        return curves_of(self._values())[1]

    def _values(self) -> dict[str, Any]:
        return {"points": self.points, "knots": self.knots} | {
            name: getattr(self, name) for name in PARAMETERS
        }

    @property
    def tangents(self) -> dict[str, np.ndarray]:
        """The tangents arriving at and leaving each point, by `cubic_curves.numeric`."""
        weights = {name: getattr(self, name) for name in PARAMETERS}
        knots = usable_knots(self.points, self.knots)
        arriving, leaving = numeric.kochanek_bartels_tangents(self.points, **weights, knots=knots)
        return {"arriving": arriving, "leaving": leaving}

    @property
    def jumps(self) -> dict[str, float]:
        """The largest jump of Q'' at a joint, of the curve and of the natural spline."""
        curve, natural = curves_of(self._values())
        return {"curve": largest_jump(curve, 2), "natural": largest_jump(natural, 2)}

    @property
    def corner(self) -> float:
        """The largest jump of Q' at a joint of the curve (0 unless continuity ≠ 0)."""
        return largest_jump(self.spline, 1)

    @classmethod
    def draw(cls, state: dict[str, Any]) -> Any:
        """The figure of a state with matplotlib: both curves, the tangents, Q''(t) of each."""
        from .. import plotting

        words = cls.texts(state["language"])
        decimal = words["decimal"]
        curve, natural = curves_of(state)
        plain = all(state[name] == 0 for name in PARAMETERS)
        name = words["Catmull-Rom" if plain else "Kochanek-Bartels"]
        fig, axes = plotting.figure(
            [["curve", "curve Q''"], ["curve", "natural Q''"]], width=6.5, height=7.5
        )
        ax = axes["curve"]
        plotting.curve_axes(ax, state["limits"], words["curve panel"].format(name=name))
        plotting.axis_labels(ax, words["x"], words["y"])
        drawn = plotting.curve_with_tangents(ax, curve, tangents=False, label=name)
        drawn.points.set_label(words["points"])
        plotting.curve_with_tangents(
            ax, natural, kind="comparison", label=words["natural curve"], points=False,
            tangents=False,
        )  # fmt: skip
        points = curve.points[: len(state["points"])]
        leaving = TANGENT_SCALE * curve.outgoing[: len(points)]
        arriving = TANGENT_SCALE * curve.tangents[: len(points)]
        corner = np.any(arriving != leaving, axis=1)  # two tangents at a point: a corner
        scale = f"{TANGENT_SCALE:g}".replace(".", decimal)
        colour = plotting.PALETTE["tangent"]
        ax.quiver(
            *points.T, *leaving.T, angles="xy", scale_units="xy", scale=1, color=colour,
            width=0.008, zorder=4, label=words["tangents"].format(scale=scale),
        )  # fmt: skip
        if corner.any():  # the arriving tangent ends at its point
            ax.quiver(
                *(points[corner] - arriving[corner]).T, *arriving[corner].T, angles="xy",
                scale_units="xy", scale=1, color=colour, width=0.008, zorder=4,
            )  # fmt: skip
        label_points(ax, points, [f"{words['point prefix']}{i}" for i in range(len(points))])
        plotting.legend(ax)
        for key, spline, title in (
            ("curve Q''", curve, name),
            ("natural Q''", natural, words["natural"]),
        ):
            second = axes[key]
            lines = plotting.derivative_plot(second, spline, nu=2).lines
            for line, label in zip(lines, (words["x''"], words["y''"]), strict=False):
                line.set_label(label)
            plotting.title(second, words["acceleration panel"].format(name=title))
            second.set_xlabel(words["t"], fontsize=plotting.FONT_SIZE, loc="right")
            second.set_xticks(
                spline.knots, [f"{k:.3g}".replace(".", decimal) for k in spline.knots]
            )
            jump = f"{largest_jump(spline, 2):.2g}".replace(".", decimal)
            second.text(
                0.02, 0.97, f"{words['jump note']} {jump}", transform=second.transAxes,
                va="top", fontsize=plotting.FONT_SIZE - 3, zorder=10,
                bbox={"facecolor": "white", "alpha": 0.8, "edgecolor": "none"},
            )  # fmt: skip
            plotting.legend(second)
        return fig
