"""A piecewise Hermite curve, live: tangents chosen by hand, and what each joint keeps.

Every point P_i has the tangent P_i' that the segment arriving there ends with; an interior
point may have another one leaving it (``outgoing``, as `cubic_curves.numeric.HermiteSpline`
takes it). The same tangent on both sides makes the joint C1; the leaving one scaled (same
direction, other speed) makes it G1 but not C1; turned, only C0: a corner. The browser half
is ``static/piecewise.js``.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np
import traitlets

from .. import numeric
from ..language import Table
from ..palette import TANGENT_SCALE
from .base import ARRAY_JSON, Checked, PointsFigure, plane_points
from .hermite import area_with_tips, label_points

DEFAULT_POINTS = ((0.0, 0.0), (2.0, 3.0), (4.0, 1.0), (6.0, 3.0))
DEFAULT_TANGENTS = ((2.0, 2.0), (2.0, 0.0), (2.0, 0.0), (2.0, 2.0))
LIMITS = (-1.0, 7.0, -1.5, 4.5)  # the drawn area, at least (the old app's)
SAME = 1e-9  # relative: a jump or a turn this small (against the curve's size) is none

STRINGS: Table = {  # English, Danish (the slides' terms); math symbols stay as they are
    "title": ("Piecewise Hermite curve", "Stykkevis Hermite-kurve"),
    "point prefix": ("P", "P"),
    "leaving mark": ("⁺", "⁺"),  # P1'⁺: the tangent leaving P1 (P1' arrives there)
    "tangent": ("tangent", "tangent"),
    "angle": ("angle (°)", "vinkel (°)"),
    "length": ("length", "længde"),
    "scale": ("scale the leaving tangent (k)", "skalér den udgående tangent (k)"),
    "turn": ("turn the leaving tangent (°)", "drej den udgående tangent (°)"),
    "x": ("x", "x"),
    "y": ("y", "y"),
    "t": ("t", "t"),
    "curve panel": ("tangents chosen by hand", "tangenter valgt i hånden"),
    "curve": ("Q", "Q"),
    "points": ("points", "punkter"),
    "tangents": ("tangents (× {scale})", "tangentvektorer (× {scale})"),
    "velocity panel": ("Q'(t) across the joints", "Q'(t) hen over samlingerne"),
    "acceleration panel": ("Q''(t) across the joints", "Q''(t) hen over samlingerne"),
    "x'": ("x'(t)", "x'(t)"),
    "y'": ("y'(t)", "y'(t)"),
    "x''": ("x''(t)", "x''(t)"),
    "y''": ("y''(t)", "y''(t)"),
    "continuity": ("continuity at the joints:", "kontinuitet i samlingerne:"),
    "C1": ("{name}: C1", "{name}: C1"),
    "C1 stop": (
        "{name}: C1, but Q' = 0 there, so the curve may turn a corner",
        "{name}: C1, men Q' = 0 dér, så kurven kan have et knæk",
    ),
    "G1": ("{name}: G1 but not C1", "{name}: G1, men ikke C1"),
    "C0": ("{name}: C0 only, a corner", "{name}: kun C0, et knæk"),
    "no joints": ("none (one segment)", "ingen (ét segment)"),
}
"""Every word the piecewise Hermite figure shows, in the browser and in its picture."""


def same_direction(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row by row: do the vectors a and b point the same way (both non-zero)? G1 at a joint.

    In the plane: a × b is 0 (to ``SAME`` relative to |a| |b|) and a · b > 0.

    Examples
    --------
    >>> same_direction(np.array([[1.0, 1.0], [1.0, 0.0], [0.0, 0.0]]),
    ...                np.array([[3.0, 3.0], [0.0, 1.0], [0.0, 0.0]]))
    array([ True, False, False])
    """
    cross = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    dot = np.sum(a * b, axis=1)
    sizes = np.hypot(*a.T) * np.hypot(*b.T)
    return (sizes > 0) & (np.abs(cross) <= SAME * sizes) & (dot > 0)


class PiecewiseHermiteApp(PointsFigure):
    """A piecewise Hermite curve through P0 … Pn with tangents chosen by hand.

    Notebook: [02 · Piecewise Hermite](../notebooks/02_piecewise_hermite.ipynb).

    Pick a tangent and set its angle and length, or drag the tip of its arrow (drawn at half
    length); points and tips also move by the arrow keys once focused (Tab; Shift: steps of 1),
    and the points can be dragged too. Neighbouring segments share the tangent at their joint,
    so Q' is continuous (C1) and Q'' usually jumps there (the right-hand plots, joints dotted).

    At an interior point the leaving tangent can differ from the arriving one (``outgoing``):
    "scale the leaving tangent" multiplies it by k > 0 (k ≠ 1: the same direction, another
    speed, so G1 but not C1), "turn the leaving tangent" turns it (≠ 0: a corner, only C0).
    Where it differs its arrow is drawn too (P_i'⁺), its tip can be dragged, Q' jumps at the
    joint, and the line below says which continuity each joint has. Changing the arriving
    tangent keeps the leaving one's k and turn.

    Parameters
    ----------
    points : array_like, shape (m, 2)
        P0 … Pn, m >= 2.
    tangents : array_like, shape (m, 2)
        P0' … Pn': at each point the tangent the curve arrives with (and leaves with, unless
        ``outgoing`` says otherwise).
    outgoing : None or array_like, shape (m, 2)
        The tangents leaving each point (`cubic_curves.numeric.HermiteSpline`'s
        ``outgoing``); None: the same as ``tangents``, the curve is C1. An end point has one
        tangent only: ``outgoing`` must equal ``tangents`` at P0 and Pn.

    Attributes
    ----------
    points, tangents, outgoing
        Synced with the figure: read them after a drag, set them and it follows. Points,
        tangents and outgoing of another length are set together (inside
        ``with app.hold_trait_notifications():``), or outgoing is None.
    point : int
        The point whose tangent the sliders set (the one last chosen, dragged or focused).
    limits : tuple of float
        The drawn area ``(xmin, xmax, ymin, ymax)``: the points with a margin, at least
        ``(-1, 7, -1.5, 4.5)``; it widens when points set from Python leave it.
    jumps : ndarray, shape (m − 2,)
        |Q'(t_i+) − Q'(t_i−)| at each joint P1 … P(n−1), by `cubic_curves.numeric.joint_jumps`.
    c1 : list of bool
        Per joint: no jump in Q' (to 1e-9 relative to the curve's tangents and chords).
    g1 : list of bool
        Per joint: the arriving and leaving tangents point the same way (both non-zero).

    Raises
    ------
    ValueError, TypeError
        For points or tangents that are not (m, 2) arrays of finite numbers (m >= 2), tangents
        or outgoing whose shape differs from the points', outgoing that differs from the
        tangents at an end point, or a ``point`` outside 0 … m−1 (each named).

    Examples
    --------
    >>> app = PiecewiseHermiteApp()
    >>> app.c1, app.g1
    ([True, True], [True, True])
    >>> app.outgoing = [[2, 2], [4, 0], [0, 2], [2, 2]]  # P1: twice as fast; P2: turned
    >>> app.c1, app.g1, app.jumps.round(12)
    ([False, False], [True, False], array([2.        , 2.82842712]))
    >>> app.outgoing = [[0, 0], [4, 0], [0, 2], [2, 2]]
    Traceback (most recent call last):
    ValueError: outgoing must equal tangents at P0, an end point, got [0.0, 0.0] and [2.0, 2.0]
    """

    topic = "piecewise"
    strings = STRINGS
    computed = ("jumps", "c1", "g1")
    shared = {"same": SAME}
    # A C1 joint's jump is rounding only: the site's test measures it against the tangents.
    measured_against: ClassVar[dict[str, str]] = {"jumps": "tangents"}

    tangents = Checked(plane_points).tag(sync=True, state=True, **ARRAY_JSON)
    outgoing = Checked(plane_points, allow_none=True, default_value=None).tag(
        sync=True, state=True, **ARRAY_JSON
    )

    def __init__(
        self,
        points: Any = DEFAULT_POINTS,
        tangents: Any = DEFAULT_TANGENTS,
        outgoing: Any = None,
        **state: Any,
    ) -> None:
        points = plane_points(points, "points")
        tangents = plane_points(tangents, "tangents")  # checked first: in any order below
        _same_shape("tangents", tangents, "points", points)
        if outgoing is not None:
            outgoing = plane_points(outgoing, "outgoing")
            _same_shape("outgoing", outgoing, "points", points)
            _same_ends(outgoing, tangents)
        leaving = tangents if outgoing is None else outgoing
        tips = np.vstack([points + TANGENT_SCALE * tangents, points + TANGENT_SCALE * leaving])
        state.setdefault("limits", area_with_tips(points, tips, LIMITS))
        super().__init__(points, tangents=tangents, outgoing=outgoing, **state)

    def _check_points(self, points: np.ndarray) -> None:
        for name in ("tangents", "outgoing"):
            given = getattr(self, name)
            if given is not None and given.shape != points.shape:
                raise ValueError(
                    f"points must have the shape of {name} {given.shape}, got shape "
                    f"{points.shape} (set points, tangents and outgoing at once)"
                )

    @traitlets.validate("tangents")
    def _tangents_fit(self, proposal: Any) -> np.ndarray:
        tangents = proposal["value"]
        _same_shape("tangents", tangents, "points", self.points)
        if self.outgoing is not None:
            _same_ends(self.outgoing, tangents, "tangents")
        return tangents

    @traitlets.validate("outgoing")
    def _outgoing_fits(self, proposal: Any) -> np.ndarray | None:
        outgoing = proposal["value"]
        if outgoing is not None:
            _same_shape("outgoing", outgoing, "points", self.points)
            _same_ends(outgoing, self.tangents)
        return outgoing

    @property
    def spline(self) -> numeric.HermiteSpline:
        """The curve: `cubic_curves.numeric.HermiteSpline` of the points and tangents."""
        return numeric.HermiteSpline(self.points, self.tangents, outgoing=self.outgoing)

    @property
    def leaving(self) -> np.ndarray:
        """The tangents leaving each point: ``outgoing``, or the tangents if it is None."""
        return self.tangents if self.outgoing is None else self.outgoing

    @property
    def jumps(self) -> np.ndarray:
        """|Q'(t_i+) − Q'(t_i−)| at each joint, by `cubic_curves.numeric.joint_jumps`."""
        return numeric.joint_jumps(self.spline, 1)

    @property
    def c1(self) -> list[bool]:
        """Per joint: Q' has no jump there (to ``SAME`` relative to the curve's size)."""
        chords = np.diff(self.points, axis=0)
        rows = np.concatenate([self.tangents, self.leaving, chords])
        size = float(np.max(np.hypot(*rows.T)))
        return [bool(jump <= SAME * size) for jump in self.jumps]

    @property
    def g1(self) -> list[bool]:
        """Per joint: the tangents arriving and leaving point the same way (both non-zero)."""
        return same_direction(self.tangents[1:-1], self.leaving[1:-1]).tolist()

    @classmethod
    def draw(cls, state: dict[str, Any]) -> Any:
        """The figure of a state with matplotlib: curve and tangents, Q'(t), Q''(t)."""
        from .. import plotting

        words = cls.texts(state["language"])
        points = np.asarray(state["points"], dtype=float)
        tangents = np.asarray(state["tangents"], dtype=float)
        outgoing = state["outgoing"]
        spline = numeric.HermiteSpline(points, tangents, outgoing=outgoing)
        fig, axes = plotting.figure((("curve", "Q'"), ("curve", "Q''")))
        ax = axes["curve"]
        plotting.curve_axes(ax, state["limits"], words["curve panel"])
        plotting.axis_labels(ax, words["x"], words["y"])
        drawn = plotting.curve_with_tangents(ax, spline, tangent_scale=TANGENT_SCALE)
        scale = f"{TANGENT_SCALE:g}".replace(".", words["decimal"])
        drawn.curve.set_label(words["curve"])
        drawn.points.set_label(words["points"])
        drawn.tangents.set_label(words["tangents"].format(scale=scale))
        names = [f"{words['point prefix']}{i}" for i in range(len(points))]
        label_points(ax, points, names)
        label_points(ax, points + TANGENT_SCALE * tangents, [f"{name}'" for name in names])
        if outgoing is not None:
            leaving = np.asarray(outgoing, dtype=float)
            differs = np.flatnonzero(np.any(leaving != tangents, axis=1))
            tips = points[differs] + TANGENT_SCALE * leaving[differs]
            arrows = TANGENT_SCALE * leaving[differs]
            ax.quiver(
                *points[differs].T, *arrows.T, angles="xy", scale_units="xy", scale=1,
                color=plotting.PALETTE["tangent"], width=0.008, zorder=4, label="_leaving",
            )  # fmt: skip
            mark = words["leaving mark"]
            label_points(ax, tips, [f"{names[i]}'{mark}" for i in differs])
        plotting.legend(ax)
        for nu, key in ((1, "velocity panel"), (2, "acceleration panel")):
            second = axes["Q" + "'" * nu]
            lines = plotting.derivative_plot(second, spline, nu=nu).lines
            for line, axis in zip(lines, "xy", strict=True):
                line.set_label(words[axis + "'" * nu])
            plotting.title(second, words[key])
            second.set_xlabel(words["t"], fontsize=plotting.FONT_SIZE, loc="right")
            plotting.legend(second)
        return fig


def _same_shape(name: str, array: np.ndarray, other: str, like: np.ndarray) -> None:
    if array.shape != like.shape:
        raise ValueError(
            f"{name} must have the shape of {other} {like.shape}, got shape {array.shape}"
        )


def _same_ends(outgoing: np.ndarray, tangents: np.ndarray, name: str = "outgoing") -> None:
    """An end point has one tangent: outgoing equals the tangents at P0 and Pn."""
    for end, label in ((0, "P0"), (-1, f"P{len(tangents) - 1}")):
        if np.any(outgoing[end] != tangents[end]):
            mine, theirs = (outgoing, tangents) if name == "outgoing" else (tangents, outgoing)
            other = "tangents" if name == "outgoing" else "outgoing"
            raise ValueError(
                f"{name} must equal {other} at {label}, an end point, got "
                f"{mine[end].tolist()} and {theirs[end].tolist()}"
            )
