"""Bézier curves, live: a curve of any degree in its convex hull, and the cubic one as Hermite.

`BezierApp` draws the curve of degree n from the first n + 1 of its control points with its
control polygon, convex hull and the point Q(u), and on request the hodograph's direction
Q'(u) and the control polygon of the same curve with its degree elevated; `BezierAsHermiteApp`
draws a cubic Bézier curve and its Hermite twin G = [B0, B3, 3(B1 − B0), 3(B3 − B2)] on top.
The browser half is ``static/bezier.js``; what it computes is `cubic_curves.numeric`'s, mirrored
by ``static/math.js``. `ControlFigure` (control points that move) serves de Casteljau too.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np
import traitlets
from scipy.spatial import ConvexHull, QhullError

from .. import numeric
from ..language import Table
from ..numeric._validate import as_index
from .base import (
    ARRAY_JSON,
    Checked,
    Figure,
    box,
    drawn_area,
    flag,
    index,
    plane_points,
    point_index,
    unit,
)

DEFAULT_CONTROL = (
    (0.0, 0.0), (1.0, 3.5), (3.0, 4.0), (4.0, 0.5),
    (6.0, 1.0), (6.5, 4.0), (4.5, 4.5), (2.0, 2.0),
)  # fmt: skip
CUBIC_CONTROL = ((0.0, 0.5), (1.0, 4.0), (4.5, 4.5), (5.5, 2.5))
ELEVATE_MAX = 30
"""The most degrees `BezierApp` adds to its elevated control polygon (its slider's end)."""
TANGENT_SCALE = 1 / 3  # the twin's arrows at a third: the one at B0 ends at B1
DISTANCE_STEPS = 100  # the twin is compared with the curve at u = k / 100, k = 0 … 100
FIGURE_WIDTH = 7.0  # inches, as the old apps' figures

BEZIER_STRINGS: Table = {  # English, Danish (the slides' terms); math symbols stay as they are
    "title": ("Bézier curve", "Bézierkurve"),
    "point": ("control point", "kontrolpunkt"),
    "point prefix": ("P", "P"),
    "x": ("x", "x"),
    "y": ("y", "y"),
    "degree": ("degree n", "grad n"),
    "u": ("u", "u"),
    "tangent": ("show Q'(u), the hodograph's direction", "vis Q'(u), hodografens retning"),
    "elevate": ("elevate the degree by", "hæv graden med"),
    "curve panel": ("Bézier curve of degree n = {n}", "Bézierkurve af grad n = {n}"),
    "curve": ("Q", "Q"),
    "control polygon": ("control polygon", "kontrolpolygon"),
    "control points": ("control points", "kontrolpunkter"),
    "convex hull": ("convex hull", "konvekst hylster"),
    "position": ("Q(u)", "Q(u)"),
    "derivative": ("tangent Q'(u) (× 1/{n})", "tangentvektor Q'(u) (× 1/{n})"),
    "derivative name": ("Q'(u)", "Q'(u)"),
    "elevated": ("control polygon, degree elevated to {m}", "kontrolpolygon, graden hævet til {m}"),
}
"""Every word the Bézier curve's figure shows, in the browser and in its picture."""

HERMITE_STRINGS: Table = {
    "title": ("Bézier curve as Hermite segment", "Bézierkurven som Hermite-segment"),
    "point": ("control point", "kontrolpunkt"),
    "point prefix": ("B", "B"),  # not P: the Hermite end points are P0 and P1 here
    "x": ("x", "x"),
    "y": ("y", "y"),
    "curve panel": ("Bézier curve = Hermite segment", "Bézierkurve = Hermite-segment"),
    "curve": ("Q, the Bézier curve", "Q, Bézierkurven"),
    "control polygon": ("control polygon", "kontrolpolygon"),
    "control points": ("control points", "kontrolpunkter"),
    "twin": ("Hermite twin", "Hermite-tvilling"),
    "tangents": ("tangents P0', P1' (× {scale})", "tangentvektorer P0', P1' (× {scale})"),
    "start": ("P0", "P0"),
    "end": ("P1", "P1"),
    "start tangent": ("P0'", "P0'"),
    "end tangent": ("P1'", "P1'"),
    "same point": ("{bezier} = {hermite}", "{bezier} = {hermite}"),
    "distance": ("largest distance between the two:", "største afstand mellem de to:"),
    "geometry": ("G = [P0, P1, P0', P1']:", "G = [P0, P1, P0', P1']:"),
    "pair": ("({x}, {y})", "({x}; {y})"),  # Danish decimal commas: a semicolon between
    "separator": (", ", "; "),
}
"""Every word of the Bézier-as-Hermite figure, in the browser and in its picture."""


# ------------------------------------------------------------------------------- checks


def degree_value(value: Any, name: str) -> int:
    """A degree n >= 1 (its upper bound, the control points there are, is the app's check)."""
    return as_index(value, name, 1)


def fitting_degree(degree: int, control: np.ndarray) -> int:
    """A degree n that has its n + 1 control points among ``control``."""
    what = f" (the curve uses the first n + 1 of the {len(control)} control points)"
    return as_index(degree, "degree", 1, len(control) - 1, what)


def elevation(value: Any, name: str) -> int:
    """How many degrees to elevate by: an integer in 0 … `ELEVATE_MAX`."""
    return as_index(value, name, 0, ELEVATE_MAX, " (the slider's range)")


def convex_hull(points: Any) -> np.ndarray:
    """The corners of the convex hull of 2-D points, counter-clockwise from the lowest-left.

    Qhull (`scipy.spatial.ConvexHull`) finds them; the first corner is the smallest point in
    (x, y) order, so the browser's hull can be compared corner by corner. Points on one line
    (a flat hull) give the line's two ends, points all in one place that one point.

    Examples
    --------
    >>> convex_hull([[1, 1], [0, 0], [2, 0], [1, 3], [1, 0]])
    array([[0., 0.],
           [2., 0.],
           [1., 3.]])
    >>> convex_hull([[2, 2], [0, 0], [1, 1]])
    array([[0., 0.],
           [2., 2.]])
    """
    unique = np.unique(np.asarray(points, dtype=float), axis=0)  # sorted by x, then y
    if len(unique) >= 3:
        try:
            corners = unique[ConvexHull(unique).vertices]  # counter-clockwise in 2-D
        except QhullError:  # flat: every point on one line
            pass
        else:
            first = np.lexsort((corners[:, 1], corners[:, 0]))[0]
            return np.roll(corners, -first, axis=0)
    return unique[[0, -1]] if len(unique) > 1 else unique


# ------------------------------------------------------------------------------ figures


class ControlFigure(Figure):
    """A figure of control points that move: dragged, moved by keys, or by the x/y sliders.

    ``control`` (m, 2), ``point`` (the one the sliders move) and ``limits`` (the drawn area:
    the control points with a margin, at least ``base.BASE_LIMITS``; it widens when control
    points set from Python leave it). A subclass says how many of the points move
    (`movable`) and checks more about new control points in `_check_control`.
    """

    control = Checked(plane_points).tag(sync=True, state=True, **ARRAY_JSON)
    point = Checked(index, default_value=0).tag(sync=True, state=True)
    limits = Checked(box).tag(sync=True, state=True)

    def __init__(self, control: Any, **state: Any) -> None:
        control = plane_points(control, "control")
        state.setdefault("limits", drawn_area(control))
        super().__init__(control=control, **state)

    @property
    def movable(self) -> int:
        """How many control points are shown and move (all of them, unless a subclass says)."""
        return len(self.control)

    def _check_control(self, control: np.ndarray) -> None:
        """Hook: refuse control points that do not fit the rest of the state."""

    @traitlets.validate("control")
    def _control_fits(self, proposal: Any) -> np.ndarray:
        self._check_control(proposal["value"])
        return proposal["value"]

    @traitlets.validate("point")
    def _point_exists(self, proposal: Any) -> int:
        return point_index(proposal["value"], "point", self.movable)

    @traitlets.observe("control")
    def _follow_the_control(self, change: Any) -> None:
        """The drawn area widens for control points set outside it; the chosen one exists."""
        control = change["new"]
        xmin, xmax, ymin, ymax = self.limits
        if not np.all((control >= (xmin, ymin)) & (control <= (xmax, ymax))):
            self.limits = drawn_area(control, self.limits)
        self.point = min(self.point, self.movable - 1)


def label_points(ax: Any, points: np.ndarray, names: list[str]) -> None:
    """Each point's name beside it, as the browser writes it (issue 11: figures name points)."""
    from .. import plotting

    for (x, y), name in zip(points, names, strict=True):
        ax.annotate(
            name, (x, y), xytext=(6, 8), textcoords="offset points",
            fontsize=plotting.FONT_SIZE - 2, zorder=9,
        )  # fmt: skip


class BezierApp(ControlFigure):
    """A Bézier curve of degree n inside the convex hull of its control points.

    Notebook: [05 · Bézier](../notebooks/05_bezier.ipynb).

    The curve uses the first n + 1 of the given control points (the degree slider chooses
    n); pick a control point and move it with the x and y sliders, drag it, or focus it
    (Tab) and move it with the arrow keys (Shift: steps of 1); u moves the point Q(u). The
    checkbox shows the hodograph's direction at Q(u), the tangent Q'(u) of
    `cubic_curves.numeric.bezier_derivative`, drawn at 1/n of its length (at u = 0 it ends at
    P1). "Elevate the degree by" draws the control polygon of the same curve with its degree
    raised (`cubic_curves.numeric.elevate_bezier`): more control points, closing in on it.

    Parameters
    ----------
    control : array_like, shape (m, 2)
        The control points P0 … P(m−1), m >= 2.
    degree : int
        n, in 1 … m − 1.
    u : float
        In [0, 1].
    show_tangent : bool
        Draw Q'(u).
    elevate : int
        How many degrees the dashed control polygon adds, 0 … 30 (0: none drawn).

    Attributes
    ----------
    control, degree, u, show_tangent, elevate
        Synced with the figure: read them after a drag, set them and it follows. Setting
        ``control`` with fewer than ``degree + 1`` points needs a lower ``degree`` first (or
        both inside ``with app.hold_trait_notifications():``).
    point : int
        The control point the sliders move (the one last dragged or focused), 0 … n.
    limits : tuple of float
        The drawn area ``(xmin, xmax, ymin, ymax)``: every control point with a margin, at
        least ``(-1, 7, -1, 5)``; it widens when control points set from Python leave it.
    position, derivative : ndarray, shape (2,)
        Q(u) and Q'(u) (computed on access, as the rest below).
    hull : ndarray, shape (k, 2)
        The corners of the convex hull of P0 … Pn (`convex_hull`).
    elevated : ndarray, shape (n + 1 + elevate, 2)
        The control points of the curve with its degree elevated.

    Raises
    ------
    ValueError, TypeError
        For control points that are not an (m, 2) array of finite numbers (m >= 2), a degree
        that is not an integer in 1 … m − 1, a u outside [0, 1], an ``elevate`` outside
        0 … 30, a ``point`` outside 0 … n, a ``show_tangent`` that is not a bool, or limits
        that do not increase.

    Examples
    --------
    >>> app = BezierApp(degree=2, u=0.5)
    >>> app.position  # Q(1/2) = (P0 + 2 P1 + P2) / 4
    array([1.25, 2.75])
    >>> app.degree = 4
    >>> len(app.elevated), app.hull[0]
    (5, array([0., 0.]))
    >>> BezierApp(u=-1)
    Traceback (most recent call last):
    ValueError: u must be a number in [0, 1], got -1.0
    """

    topic = "bezier"
    strings = BEZIER_STRINGS
    computed = ("position", "hull", "derivative", "elevated")
    shared = {"elevate_max": ELEVATE_MAX}

    degree = Checked(degree_value, default_value=3).tag(sync=True, state=True)
    u = Checked(unit, default_value=0.5).tag(sync=True, state=True)
    show_tangent = Checked(flag, default_value=False).tag(sync=True, state=True)
    elevate = Checked(elevation, default_value=0).tag(sync=True, state=True)

    def __init__(
        self, control: Any = DEFAULT_CONTROL, degree: int = 3, u: float = 0.5, **state: Any
    ) -> None:
        control = plane_points(control, "control")
        degree = fitting_degree(degree_value(degree, "degree"), control)  # named first: the
        super().__init__(control, degree=degree, u=u, **state)  # traits' checks run in any order

    @property
    def movable(self) -> int:
        return self.degree + 1

    def _check_control(self, control: np.ndarray) -> None:
        if len(control) < self.degree + 1:
            raise ValueError(
                f"control must hold at least degree + 1 = {self.degree + 1} points, got "
                f"{len(control)} (lower degree first, or set both at once)"
            )

    @traitlets.validate("degree")
    def _degree_fits(self, proposal: Any) -> int:
        return fitting_degree(proposal["value"], self.control)

    @traitlets.observe("degree")
    def _point_of_the_curve(self, change: Any) -> None:
        self.point = min(self.point, change["new"])

    @property
    def curve_control(self) -> np.ndarray:
        """P0 … Pn: the control points of the curve of degree n."""
        return self.control[: self.degree + 1]

    @property
    def position(self) -> np.ndarray:
        """Q(u), by `cubic_curves.numeric.bezier`."""
        return numeric.bezier(self.curve_control, self.u)

    @property
    def derivative(self) -> np.ndarray:
        """Q'(u): the hodograph (`cubic_curves.numeric.bezier_derivative`) at u."""
        return hodograph_at(self.curve_control, self.u)

    @property
    def hull(self) -> np.ndarray:
        """The corners of the convex hull of P0 … Pn, counter-clockwise (`convex_hull`)."""
        return convex_hull(self.curve_control)

    @property
    def elevated(self) -> np.ndarray:
        """The control points of the same curve of degree n + elevate."""
        return numeric.elevate_bezier(self.curve_control, self.elevate)

    @classmethod
    def draw(cls, state: dict[str, Any]) -> Any:
        """The figure of a state with matplotlib: curve, polygon, hull, Q(u) and what is asked."""
        from .. import plotting

        words = cls.texts(state["language"])
        n = state["degree"]
        control = np.array(state["control"], dtype=float)[: n + 1]
        fig, axes = plotting.figure(("curve",), width=FIGURE_WIDTH)
        ax = axes["curve"]
        plotting.curve_axes(ax, state["limits"], words["curve panel"].format(n=n))
        plotting.axis_labels(ax, words["x"], words["y"])
        drawn = plotting.bezier_with_hull(ax, control, at=state["u"])
        for artist, key in (
            (drawn.hull, "convex hull"), (drawn.polygon, "control polygon"),
            (drawn.curve, "curve"), (drawn.points, "control points"), (drawn.moving, "position"),
        ):  # fmt: skip
            artist.set_label(words[key])
        label_points(ax, control, [f"{words['point prefix']}{i}" for i in range(n + 1)])
        if state["show_tangent"]:
            start, arrow = np.array(state["position"]), np.array(state["derivative"]) / n
            ax.quiver(
                *start, *arrow, angles="xy", scale_units="xy", scale=1, width=0.008, zorder=4,
                color=plotting.PALETTE["tangent"], label=words["derivative"].format(n=n),
            )  # fmt: skip
        if state["elevate"]:
            elevated = np.array(state["elevated"])
            ax.plot(
                *elevated.T, "o--", color=plotting.PALETTE["comparison"], ms=5, zorder=2,
                lw=plotting.LINE_WIDTH - 1.5, label=words["elevated"].format(m=len(elevated) - 1),
            )  # fmt: skip
        plotting.legend(ax)
        return fig


def hodograph_at(control: np.ndarray, u: float) -> np.ndarray:
    """Q'(u) of the Bézier curve of ``control``: its hodograph's control points at u.

    Degree 1 leaves one hodograph point, the constant Q'; a curve needs two, so it is repeated
    (as `cubic_curves.numeric.bezier_derivative` says).
    """
    hodograph = numeric.bezier_derivative(control)
    return numeric.bezier(np.repeat(hodograph, 2, axis=0) if len(hodograph) == 1 else hodograph, u)


class BezierAsHermiteApp(ControlFigure):
    """A cubic Bézier curve and its Hermite twin, G = [B0, B3, 3(B1 − B0), 3(B3 − B2)].

    Notebook: [06 · Bézier as Hermite](../notebooks/06_bezier_as_hermite.ipynb).

    The Bézier control points are B0 … B3 (the Hermite end points are P0 = B0 and P1 = B3,
    with tangents P0' and P1'). The Hermite segment of G is drawn dashed on top of the Bézier
    curve; its tangent arrows are drawn at a third of their length, so the arrow at P0 ends at
    B1 and the one at P1 points away from B2 by B3 − B2. The readout gives the largest
    distance between the two at 101 values of u: rounding only. Drag a control point, focus
    it (Tab) and move it with the arrow keys, or choose it and move the x and y sliders.

    Parameters
    ----------
    control : array_like, shape (4, 2)
        B0 … B3.

    Attributes
    ----------
    control : ndarray, shape (4, 2)
        Synced with the figure: read it after a drag, set it and the figure follows.
    point : int
        The control point the sliders move, 0 … 3.
    limits : tuple of float
        The drawn area ``(xmin, xmax, ymin, ymax)``, as `BezierApp`'s.
    geometry : ndarray, shape (4, 2)
        G: the rows P0, P1, P0', P1' (`cubic_curves.numeric.bezier_to_hermite`).
    distance : float
        The largest distance between the Bézier curve and the Hermite segment of G.

    Raises
    ------
    ValueError, TypeError
        For control points that are not 4 points in the plane (finite numbers), a ``point``
        outside 0 … 3, or limits that do not increase.

    Examples
    --------
    >>> app = BezierAsHermiteApp()
    >>> app.geometry[2]  # P0' = 3 (B1 − B0)
    array([ 3. , 10.5])
    >>> bool(app.distance < 1e-12)
    True
    >>> BezierAsHermiteApp([[0, 0]] * 5)
    Traceback (most recent call last):
    ValueError: control must hold 4 points (a cubic Bézier curve), got 5
    """

    topic = "bezier"
    strings = HERMITE_STRINGS
    computed = ("geometry", "distance")
    shared = {"tangent_scale": TANGENT_SCALE, "distance_steps": DISTANCE_STEPS}
    measured_against: ClassVar[dict[str, str]] = {"distance": "control"}
    """The distance of two equal curves is rounding: the browser's and numpy's differ in it by
    parts of an ulp of the control points, not of the distance itself."""

    def __init__(self, control: Any = CUBIC_CONTROL, **state: Any) -> None:
        control = plane_points(control, "control")
        self._check_control(control)  # named first: the traits' checks run in any order
        super().__init__(control, **state)

    def _check_control(self, control: np.ndarray) -> None:
        if len(control) != 4:
            raise ValueError(
                f"control must hold 4 points (a cubic Bézier curve), got {len(control)}"
            )

    @property
    def geometry(self) -> np.ndarray:
        """G = [P0, P1, P0', P1'] of the Hermite twin, by `numeric.bezier_to_hermite`."""
        return np.stack(numeric.bezier_to_hermite(self.control))

    @property
    def distance(self) -> float:
        """The largest distance between the curve and its twin at u = k / 100, k = 0 … 100."""
        u = np.arange(DISTANCE_STEPS + 1) / DISTANCE_STEPS
        twin = numeric.hermite_segment(*self.geometry, u)
        return float(np.max(np.hypot(*(numeric.bezier(self.control, u) - twin).T)))

    @classmethod
    def draw(cls, state: dict[str, Any]) -> Any:
        """The figure of a state with matplotlib: the curve, its twin dashed, the tangents."""
        from .. import plotting

        words = cls.texts(state["language"])
        control = np.array(state["control"], dtype=float)
        p0, p1, t0, t1 = np.array(state["geometry"])
        fig, axes = plotting.figure(("curve",), width=FIGURE_WIDTH)
        ax = axes["curve"]
        plotting.curve_axes(ax, state["limits"], words["curve panel"])
        plotting.axis_labels(ax, words["x"], words["y"])
        drawn = plotting.bezier_with_hull(ax, control, hull=False)
        for artist, key in (
            (drawn.polygon, "control polygon"), (drawn.curve, "curve"),
            (drawn.points, "control points"),
        ):  # fmt: skip
            artist.set_label(words[key])
        twin = plotting.curve_with_tangents(
            ax, numeric.HermiteSpline([p0, p1], [t0, t1]), tangent_scale=TANGENT_SCALE,
            kind="comparison", label=words["twin"], points=False,
        )  # fmt: skip
        twin.tangents.set_label(words["tangents"].format(scale="1/3"))
        names = [f"{words['point prefix']}{i}" for i in range(4)]
        names[0] = words["same point"].format(bezier=names[0], hermite=words["start"])
        names[3] = words["same point"].format(bezier=names[3], hermite=words["end"])
        label_points(ax, control, names)
        middles = np.array([p0 + TANGENT_SCALE * t0 / 2, p1 + TANGENT_SCALE * t1 / 2])
        label_points(ax, middles, [words["start tangent"], words["end tangent"]])
        number = f"{state['distance']:.1e}".replace(".", words["decimal"])
        ax.text(
            0.02, 0.02, f"{words['distance']} {number}", transform=ax.transAxes,
            fontsize=plotting.FONT_SIZE - 2,
        )  # fmt: skip
        plotting.legend(ax)
        return fig
