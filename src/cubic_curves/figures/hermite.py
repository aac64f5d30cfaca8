"""One Hermite segment, live: turn and stretch its end tangents, move u, watch Q(u) = U M G.

The browser half is ``static/hermite.js``: it evaluates the segment and the four basis
functions with the mirror of `cubic_curves.numeric` and draws at once, so nothing a student
drags waits for the kernel.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import numeric
from ..language import Table
from ..numeric._validate import as_real_array
from ..palette import TANGENT_SCALE
from .base import Checked, PointsFigure, drawn_area, plane_points, real, unit

DEFAULT_POINTS = ((0.0, 0.0), (4.0, 0.0))
LIMITS = (-2.0, 6.0, -3.5, 3.5)  # the drawn area, at least (the old app's)
MAX_ANGLE = 180.0  # degrees: an angle is in [-180, 180]
MAX_LENGTH = 12.0  # the longest tangent, as the old app's slider
TIP_MARGIN = 0.5  # around an arrow's tip in the drawn area: it can be grabbed
LABEL_OFFSET = (8, 10)  # points: a name beside its point, as the browser writes it

STRINGS: Table = {  # English, Danish (the slides' terms); math symbols stay as they are
    "title": ("One Hermite segment", "Ét Hermite-segment"),
    "point prefix": ("P", "P"),
    "angle": ("angle of {name} (°)", "vinkel for {name} (°)"),
    "length": ("length of {name}", "længde af {name}"),
    "u": ("u", "u"),
    "x": ("x", "x"),
    "y": ("y", "y"),
    "curve panel": ("Q(u) = U M G", "Q(u) = U M G"),
    "curve": ("Q", "Q"),
    "points": ("points", "punkter"),
    "tangents": ("tangents (× {scale})", "tangentvektorer (× {scale})"),
    "position": ("Q(u)", "Q(u)"),
    "basis panel": ("the entries of U M", "elementerne i U M"),
    "weight": ("weight", "vægt"),
    "weight of": ("weight of {name}", "vægt af {name}"),
    "sum": ("Q(u) as a weighted sum:", "Q(u) som vægtet sum:"),
}
"""Every word the Hermite segment's figure shows, in the browser and in its picture."""


def angle_pair(value: Any, name: str) -> tuple[float, float]:
    """The angles of P0' and P1' in degrees, each in [-180, 180].

    Examples
    --------
    >>> angle_pair([60, 200], "angles")
    Traceback (most recent call last):
    ValueError: angles[1] must be a number in [-180, 180], got 200.0
    """
    return _pair(value, name, -MAX_ANGLE, MAX_ANGLE)


def length_pair(value: Any, name: str) -> tuple[float, float]:
    """The lengths of P0' and P1', each in [0, 12].

    Examples
    --------
    >>> length_pair([6, -1], "lengths")
    Traceback (most recent call last):
    ValueError: lengths[1] must be a number in [0, 12], got -1.0
    """
    return _pair(value, name, 0.0, MAX_LENGTH)


def _pair(value: Any, name: str, low: float, high: float) -> tuple[float, float]:
    array = as_real_array(value, name, check_finite=False)
    if array.shape != (2,):
        raise ValueError(f"{name} must be two numbers, for P0' and P1', got shape {array.shape}")
    first, second = (real(v, f"{name}[{k}]", low, high) for k, v in enumerate(array))
    return first, second


def polar_tangents(angles: Any, lengths: Any) -> np.ndarray:
    """Tangent vectors of the given angles (degrees) and lengths, shape (2, 2).

    Examples
    --------
    >>> polar_tangents([0, 90], [2, 3]).round(12)
    array([[2., 0.],
           [0., 3.]])
    """
    radians = np.radians(np.asarray(angles, dtype=float))
    return np.asarray(lengths, dtype=float)[:, None] * np.column_stack(
        [np.cos(radians), np.sin(radians)]
    )


def area_with_tips(points: np.ndarray, tips: np.ndarray, limits: tuple[float, ...]) -> tuple:
    """`drawn_area` of the points, widened to hold the arrows' tips too (half a margin around).

    Examples
    --------
    >>> area_with_tips(np.zeros((1, 2)), np.array([[7.0, -1.0]]), (-1.0, 7.0, -1.0, 5.0))
    (-1.0, 7.5, -1.5, 5.0)
    """
    xmin, xmax, ymin, ymax = drawn_area(points, limits)
    low, high = tips.min(axis=0) - TIP_MARGIN, tips.max(axis=0) + TIP_MARGIN
    return (
        float(min(xmin, low[0])),
        float(max(xmax, high[0])),
        float(min(ymin, low[1])),
        float(max(ymax, high[1])),
    )


def label_points(ax: Any, points: Any, names: list[str]) -> None:
    """Write each name beside its point, as the browser does (P0, P1' at an arrow's tip)."""
    from .. import plotting

    for (x, y), name in zip(np.asarray(points)[:, :2], names, strict=True):
        ax.annotate(
            name,
            (x, y),
            xytext=LABEL_OFFSET,
            textcoords="offset points",
            fontsize=plotting.FONT_SIZE - 2,
            zorder=7,
        )


class HermiteSegmentApp(PointsFigure):
    """One Hermite segment Q(u) = U M G: the end tangents by angle and length, u moves.

    Notebook: [01 · Hermite segment](../notebooks/01_hermite_segment.ipynb).

    The left plot shows the curve from P0 to P1 with the tangents P0', P1' (drawn at half
    their length) and the point Q(u); the right plot the four basis functions, the entries
    of U M, with their values at u: the weights of P0, P1, P0', P1' in Q(u). Below, Q(u) is
    written as that weighted sum.

    Drag P0 or P1, or focus one (Tab) and move it with the arrow keys (Shift: steps of 1).
    Set each tangent by its angle and length sliders, or drag the tip of its arrow (or focus
    the tip and use the arrow keys); move u with its slider. P0, P1 and the tips stay inside
    ``limits``; a dragged tangent is at most 12 long.

    Parameters
    ----------
    points : array_like, shape (2, 2)
        P0 and P1: exactly two points.
    angles : pair of float
        The directions of P0' and P1' in degrees, each in [-180, 180].
    lengths : pair of float
        The lengths of P0' and P1', each in [0, 12].
    u : float
        The parameter of the point Q(u), in [0, 1].

    Attributes
    ----------
    points, angles, lengths, u
        Synced with the figure: read them after a drag, set them and it follows.
    point : int
        The point last dragged or focused (0 or 1).
    limits : tuple of float
        The drawn area ``(xmin, xmax, ymin, ymax)``: the points with a margin, at least
        ``(-2, 6, -3.5, 3.5)``; it widens when points set from Python leave it.
    tangents : ndarray, shape (2, 2)
        P0' and P1' as vectors, from the angles and lengths.
    position : ndarray, shape (2,)
        Q(u), by `cubic_curves.numeric.hermite_segment`.
    weights : ndarray, shape (4,)
        The entries of U M at u: the weights of P0, P1, P0' and P1' in Q(u).

    Raises
    ------
    ValueError, TypeError
        For points that are not two finite points in the plane, an angle outside
        [-180, 180], a length outside [0, 12], a u outside [0, 1] (NaN too), or any of them
        not a number (each named).

    Examples
    --------
    >>> app = HermiteSegmentApp(angles=(90, -90), lengths=(4, 4), u=0.5)
    >>> app.tangents.round(12)
    array([[ 0.,  4.],
           [ 0., -4.]])
    >>> app.position.round(12), app.weights
    (array([2., 1.]), array([ 0.5  ,  0.5  ,  0.125, -0.125]))
    >>> app.u = 2.0
    Traceback (most recent call last):
    ValueError: u must be a number in [0, 1], got 2.0
    >>> HermiteSegmentApp([[0, 0], [2, 1], [4, 0]])
    Traceback (most recent call last):
    ValueError: points must hold exactly 2 points, P0 and P1, got 3
    """

    topic = "hermite"
    strings = STRINGS
    computed = ("tangents", "position", "weights")
    shared = {"max_angle": MAX_ANGLE, "max_length": MAX_LENGTH}

    angles = Checked(angle_pair).tag(sync=True, state=True)
    lengths = Checked(length_pair).tag(sync=True, state=True)
    u = Checked(unit).tag(sync=True, state=True)

    def __init__(
        self,
        points: Any = DEFAULT_POINTS,
        angles: Any = (60.0, -60.0),
        lengths: Any = (6.0, 6.0),
        u: Any = 0.3,
        **state: Any,
    ) -> None:
        points = plane_points(points, "points")
        self._check_points(points)
        if "limits" not in state:
            tangents = polar_tangents(angle_pair(angles, "angles"), length_pair(lengths, "lengths"))
            state["limits"] = area_with_tips(points, points + TANGENT_SCALE * tangents, LIMITS)
        super().__init__(points, angles=angles, lengths=lengths, u=u, **state)

    def _check_points(self, points: np.ndarray) -> None:
        if len(points) != 2:
            raise ValueError(f"points must hold exactly 2 points, P0 and P1, got {len(points)}")

    @property
    def tangents(self) -> np.ndarray:
        """P0' and P1', shape (2, 2): each its length times (cos, sin) of its angle."""
        return polar_tangents(self.angles, self.lengths)

    @property
    def position(self) -> np.ndarray:
        """Q(u) = U M G, shape (2,), by `cubic_curves.numeric.hermite_segment`."""
        p0, p1 = self.points
        t0, t1 = self.tangents
        return numeric.hermite_segment(p0, p1, t0, t1, self.u)

    @property
    def weights(self) -> np.ndarray:
        """U M at u, shape (4,): Q(u) = U M G with G the identity gives the basis itself."""
        return numeric.hermite_segment(*np.eye(4), self.u)

    @classmethod
    def draw(cls, state: dict[str, Any]) -> Any:
        """The figure of a state with matplotlib: the segment and Q(u), the basis at u."""
        from .. import plotting

        words = cls.texts(state["language"])
        points = np.asarray(state["points"], dtype=float)
        tangents = polar_tangents(state["angles"], state["lengths"])
        spline = numeric.HermiteSpline(points, tangents)
        fig, axes = plotting.figure(("curve", "basis"))
        ax, basis = axes["curve"], axes["basis"]
        plotting.curve_axes(ax, state["limits"], words["curve panel"])
        plotting.axis_labels(ax, words["x"], words["y"])
        drawn = plotting.curve_with_tangents(ax, spline, at=state["u"], tangent_scale=TANGENT_SCALE)
        scale = f"{TANGENT_SCALE:g}".replace(".", words["decimal"])
        drawn.curve.set_label(words["curve"])
        drawn.points.set_label(words["points"])
        drawn.tangents.set_label(words["tangents"].format(scale=scale))
        drawn.moving.set_label(words["position"])
        names = [f"{words['point prefix']}{i}" for i in range(2)]
        label_points(ax, points, names)
        label_points(ax, points + TANGENT_SCALE * tangents, [f"{name}'" for name in names])
        plotting.legend(ax)
        labels = [
            words["weight of"].format(name=name) for name in (*names, *(n + "'" for n in names))
        ]
        artists = plotting.basis_functions(
            basis,
            plotting.hermite_basis_functions,
            state["u"],
            labels,
            heading=words["basis panel"],
        )
        plotting.axis_labels(basis, words["u"], words["weight"])
        artists.total_text.set_text(
            f"{words['u']} = {state['u']:.2f}".replace(".", words["decimal"])
        )
        return fig
