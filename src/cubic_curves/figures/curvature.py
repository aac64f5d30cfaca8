"""Curvature, live: the curvature comb along the curve, and Q', Q'', κ across the joints.

The browser half is ``static/curvature.js``: it computes the tangents of the chosen kind, the
comb and κ(t) with the mirror of `cubic_curves.numeric` and draws at once, so nothing a
student drags waits for the kernel.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import traitlets

from .. import numeric
from ..language import Table
from ..palette import TANGENT_SCALE
from .base import ARRAY_JSON, Checked, PointsFigure, option, plane_points, real
from .bezier import label_points

DEFAULT_POINTS = ((0.0, 0.5), (1.5, 3.0), (3.0, 1.0), (4.5, 3.5), (6.0, 1.5))
DEFAULT_HAND_TANGENTS = ((2.0, 2.0), (2.0, 0.0), (2.0, 0.0), (2.0, 0.0), (2.0, -2.0))
TANGENTS = ("natural", "Catmull-Rom", "by hand")
"""The kinds of tangents: C2 (natural spline), C1 from the neighbours, fixed by hand."""
SCALE_RANGE = (-1.0, 1.0)  # the comb length slider's range, the limits of ``scale``
JUMPS = ("Q'", "Q''", "curvature")
"""What `CurvatureApp.jumps` measures at the joints, by name."""

STRINGS: Table = {  # English, Danish (the slides' terms); math symbols stay as they are
    "title": ("Curvature", "Krumning"),
    "point": ("point", "punkt"),
    "point prefix": ("P", "P"),
    "x": ("x", "x"),
    "y": ("y", "y"),
    "tangents": ("tangents", "tangenter"),
    "natural": ("natural", "naturlige"),
    "Catmull-Rom": ("Catmull-Rom", "Catmull-Rom"),
    "by hand": ("by hand", "håndvalgte"),
    "scale": ("comb length", "tandlængde"),
    "curve panel": ("curvature comb", "krumningskam"),
    "curve": ("Q", "Q"),
    "points": ("points", "punkter"),
    "tangent arrows": ("tangents (× {scale})", "tangentvektorer (× {scale})"),
    "comb": ("comb: teeth {scale} × κ long", "krumningskam: tænder {scale} × κ lange"),
    "velocity panel": ("Q'(t) across the joints", "Q'(t) hen over samlingerne"),
    "acceleration panel": ("Q''(t) across the joints", "Q''(t) hen over samlingerne"),
    "curvature panel": ("curvature κ(t) across the joints", "krumning κ(t) hen over samlingerne"),
    "t": ("t", "t"),
    "x'": ("x'(t)", "x'(t)"),
    "y'": ("y'(t)", "y'(t)"),
    "x''": ("x''(t)", "x''(t)"),
    "y''": ("y''(t)", "y''(t)"),
    "kappa": ("κ(t)", "κ(t)"),
    "Q' jump": ("largest jump of Q' at a joint:", "største spring i Q' i en samling:"),
    "Q'' jump": ("largest jump of Q'' at a joint:", "største spring i Q'' i en samling:"),
    "curvature jump": ("largest jump of κ at a joint:", "største spring i κ i en samling:"),
}
"""Every word the curvature figure shows, in the browser and in its picture."""


def tangent_kind(value: Any, name: str) -> str:
    """One of `TANGENTS`."""
    return option(value, name, TANGENTS)


def comb_scale(value: Any, name: str) -> float:
    """A tooth's length per unit of curvature, in `SCALE_RANGE` (the slider's range)."""
    return real(value, name, *SCALE_RANGE)


class CurvatureApp(PointsFigure):
    """Curvature along a curve, its comb, and Q', Q'', κ across the joints.

    Notebook: [11 · Curvature](../notebooks/11_curvature.ipynb).

    Choose the tangents — natural (C2: Q'' and κ continuous), Catmull-Rom (C1: Q'' and κ
    jump at the joints) or chosen by hand (C1 with whatever jumps they make) — move the
    points and set the length of the comb's teeth (scale · κ along the normal; negative:
    outside the bends, as CAD programs draw them). Below each plot against t, the largest
    jump at a joint.

    Drag a point, or focus it (Tab) and move it with the arrow keys (Shift: steps of 1),
    or choose it and move the x and y sliders. A point stays inside ``limits``.

    Parameters
    ----------
    points : array_like, shape (m, 2)
        P0 … Pn, m >= 2.
    hand_tangents : array_like, shape (m, 2)
        The tangents chosen by hand, one per point.
    tangents : {"natural", "Catmull-Rom", "by hand"}
        Which tangents the curve has.
    scale : float
        The comb's tooth length per unit of curvature, in [-1, 1].

    Attributes
    ----------
    points, hand_tangents, tangents, scale
        Synced with the figure: read them after a drag or a choice, set them and it
        follows. Setting ``points`` of another length needs ``hand_tangents`` of that length
        too: set both inside ``with app.hold_trait_notifications():``.
    point : int
        The point the sliders move (the one last dragged or focused).
    limits : tuple of float
        The drawn area ``(xmin, xmax, ymin, ymax)``: the points with a margin, at least
        ``(-1, 7, -1, 5)``; it widens when points set from Python leave it.
    spline : HermiteSpline
        The curve through the points with the chosen tangents.
    tangent_vectors : ndarray, shape (m, 2)
        Its tangents: `cubic_curves.numeric.natural_tangents`, `catmull_rom_tangents` or
        ``hand_tangents``.
    curvature : ndarray, shape (m − 2, 2)
        κ just before and at each joint P1 … P(n−1) (`cubic_curves.numeric.curvature`; the
        left limit at the float below the knot, as `joint_jumps` takes it), NaN where Q' = 0.
    jumps : dict of (float, float)
        For ``"Q'"``, ``"Q''"`` and ``"curvature"``: the largest jump at a joint
        (`cubic_curves.numeric.joint_jumps`; |Δκ| for κ) and the largest size there (|Q'|,
        |Q''|, |κ| on either side), so that a jump can be read against what jumps: about
        1e-16 of it is rounding, no jump. 0 and 0 without joints; NaN values are skipped.

    Raises
    ------
    ValueError, TypeError
        For points that are not an (m, 2) array of finite numbers (m >= 2), hand tangents
        whose shape differs from the points', ``tangents`` that is not one of the three
        kinds, a ``scale`` outside [-1, 1] (or not a number), a ``point`` outside 0 … m−1,
        or limits that do not increase (each named).

    Examples
    --------
    >>> app = CurvatureApp()
    >>> app.tangents = "by hand"
    >>> np.array_equal(app.tangent_vectors, app.hand_tangents)
    True
    >>> jump, size = app.jumps["Q''"]
    >>> bool(jump > 0.1 * size)                  # hand-chosen tangents: Q'' jumps
    True
    >>> app.tangents = "natural"
    >>> jump, size = app.jumps["Q''"]
    >>> bool(jump < 1e-12 * size)                # the natural spline is C2
    True
    >>> app.scale = 2
    Traceback (most recent call last):
    ValueError: scale must be a number in [-1, 1], got 2.0
    """

    topic = "curvature"
    strings = STRINGS
    computed = ("tangent_vectors", "curvature", "jumps")
    shared = {"tangents": TANGENTS, "scale_range": SCALE_RANGE, "jumps": JUMPS}

    hand_tangents = Checked(plane_points).tag(sync=True, state=True, **ARRAY_JSON)
    tangents = Checked(tangent_kind, default_value="natural").tag(sync=True, state=True)
    scale = Checked(comb_scale, default_value=-0.25).tag(sync=True, state=True)

    def __init__(
        self,
        points: Any = DEFAULT_POINTS,
        hand_tangents: Any = DEFAULT_HAND_TANGENTS,
        tangents: str = "natural",
        scale: float = -0.25,
        **state: Any,
    ) -> None:
        points = plane_points(points, "points")
        hand_tangents = plane_points(hand_tangents, "hand_tangents")  # named first, as below
        self._same_shape(hand_tangents, points)
        tangents = tangent_kind(tangents, "tangents")
        named = "points and hand_tangents" if tangents == "by hand" else "points"
        bends_within_the_floats(named, points, tangents, hand_tangents)
        super().__init__(
            points, hand_tangents=hand_tangents, tangents=tangents, scale=scale, **state
        )

    @staticmethod
    def _same_shape(tangents: np.ndarray, points: np.ndarray) -> None:
        if tangents.shape != points.shape:
            raise ValueError(
                f"hand_tangents must have the shape of points {points.shape}, "
                f"got shape {tangents.shape}"
            )

    # Each change is checked against the other traits as they are (in __init__ traitlets checks
    # them once all are set).

    def _check_points(self, points: np.ndarray) -> None:
        if self.hand_tangents.shape != points.shape:
            raise ValueError(
                f"points must have the shape of hand_tangents {self.hand_tangents.shape}, got "
                f"shape {points.shape} (set both at once, inside app.hold_trait_notifications())"
            )
        bends_within_the_floats("points", points, self.tangents, self.hand_tangents)

    @traitlets.validate("hand_tangents")
    def _hand_fits_the_points(self, proposal: Any) -> np.ndarray:
        self._same_shape(proposal["value"], self.points)
        bends_within_the_floats("hand_tangents", self.points, self.tangents, proposal["value"])
        return proposal["value"]

    @traitlets.validate("tangents")
    def _kind_bends_within_the_floats(self, proposal: Any) -> str:
        bends_within_the_floats("tangents", self.points, proposal["value"], self.hand_tangents)
        return proposal["value"]

    @property
    def spline(self) -> numeric.HermiteSpline:
        """The curve through the points with the chosen tangents."""
        return spline_of(self.points, self.tangents, self.hand_tangents)

    @property
    def tangent_vectors(self) -> np.ndarray:
        """The tangents of the chosen kind at the points, by `cubic_curves.numeric`."""
        return self.spline.tangents

    @property
    def curvature(self) -> np.ndarray:
        """κ just before and at each joint (see the class's Attributes)."""
        return joint_curvature(self.spline)

    @property
    def jumps(self) -> dict[str, tuple[float, float]]:
        """The largest jump of Q', Q'' and κ at a joint, and the size of each there."""
        return jumps_at_joints(self.spline)

    @classmethod
    def draw(cls, state: dict[str, Any]) -> Any:
        """The figure of a state with matplotlib: the comb, then Q', Q'' and κ across the joints."""
        from .. import plotting

        words = cls.texts(state["language"])
        points = np.asarray(state["points"], dtype=float)
        spline = spline_of(points, state["tangents"], state["hand_tangents"])
        fig, axes = plotting.figure(
            [["curve", "Q'"], ["curve", "Q''"], ["curve", "κ"]], width=6.0, height=8.0
        )
        ax = axes["curve"]
        plotting.curve_axes(ax, state["limits"], words["curve panel"])
        plotting.axis_labels(ax, words["x"], words["y"])
        comb = plotting.curvature_comb(ax, spline, state["scale"])
        drawn = plotting.curve_with_tangents(ax, spline, tangent_scale=TANGENT_SCALE)
        drawn.curve.set_label(words["curve"])
        drawn.points.set_label(words["points"])
        drawn.tangents.set_label(
            words["tangent arrows"].format(scale=written(TANGENT_SCALE, words))
        )
        comb.teeth.set_label(words["comb"].format(scale=written(state["scale"], words)))
        label_points(ax, points, [f"{words['point prefix']}{i}" for i in range(len(points))])
        plotting.legend(ax)
        jumps = jumps_at_joints(spline)
        panels = (
            ("Q'", "velocity panel", ("x'", "y'"), "Q' jump"),
            ("Q''", "acceleration panel", ("x''", "y''"), "Q'' jump"),
            ("κ", "curvature panel", ("kappa",), "curvature jump"),
        )
        for (name, title, labels, note), key in zip(panels, JUMPS, strict=True):
            second = axes[name]
            if name == "κ":
                lines = plotting.curvature_plot(second, spline).lines
            else:
                lines = plotting.derivative_plot(second, spline, nu=len(name) - 1).lines
            for line, label in zip(lines, labels, strict=True):
                line.set_label(words[label])
            plotting.title(second, words[title])
            second.set_xlabel(words["t"], fontsize=plotting.FONT_SIZE, loc="right")
            plotting.note(second).set_text(f"{words[note]} {written(jumps[key][0], words, 'e')}")
            plotting.legend(second)
        return fig


def written(value: float, words: dict[str, str], form: str = "g") -> str:
    """A number as the picture writes it: ``form`` "g" (shortest) or "e" (one decimal, exponent),
    the language's decimal mark, a real minus sign."""
    text = f"{value:.1e}" if form == "e" else f"{value:g}"
    return text.replace(".", words["decimal"]).replace("-", "\u2212")


def bends_within_the_floats(name: str, points: Any, tangents: str, hand_tangents: Any) -> None:
    """A ValueError naming ``name`` if the curve's κ at a joint is beyond the float range."""
    try:
        joint_curvature(spline_of(points, tangents, hand_tangents))
    except ValueError:  # numeric's: the curve is so small that it bends beyond 1.8e308
        raise ValueError(
            f"{name} give a curve that bends by more than 1.8e308 per unit of length at a "
            f"joint, beyond the float range (its points or tangents are that small); scale "
            f"them up"
        ) from None


def spline_of(points: Any, tangents: str, hand_tangents: Any) -> numeric.HermiteSpline:
    """The curve through ``points`` with tangents of the kind ``tangents`` names."""
    if tangents == "natural":
        return numeric.natural_spline(points)
    if tangents == "Catmull-Rom":
        return numeric.catmull_rom_spline(points)
    return numeric.HermiteSpline(points, hand_tangents)


def joint_curvature(spline: numeric.HermiteSpline) -> np.ndarray:
    """κ just before and at each joint, shape (n − 1, 2)."""
    after = spline.knots[1:-1]
    before = np.nextafter(after, -np.inf)  # the left limit, as numeric.joint_jumps takes it
    return np.column_stack([numeric.curvature(spline, before), numeric.curvature(spline, after)])


def jumps_at_joints(spline: numeric.HermiteSpline) -> dict[str, tuple[float, float]]:
    """What the figure tells of the joints: for Q', Q'' (numeric.joint_jumps) and κ, the
    largest jump at a joint and the largest size there, to judge the jump against."""
    after = spline.knots[1:-1]
    before = np.nextafter(after, -np.inf)
    found = {}
    for key, nu in zip(JUMPS[:2], (1, 2), strict=True):
        sizes = np.linalg.norm(np.concatenate([spline(before, nu), spline(after, nu)]), axis=1)
        jumps = numeric.joint_jumps(spline, nu)
        found[key] = (float(np.max(jumps, initial=0.0)), float(np.max(sizes, initial=0.0)))
    kappa = joint_curvature(spline)
    jumps = np.abs(kappa[:, 1] - kappa[:, 0])
    found[JUMPS[2]] = (
        float(np.nanmax(jumps, initial=0.0)),
        float(np.nanmax(np.abs(kappa), initial=0.0)),
    )
    return found
