"""What every live figure shares on the Python side: the widget, its checked traits, its outputs.

A figure is an `anywidget.AnyWidget` whose state is synced traits under the lecture's
names (``points``, ``compare_tangents``, …). The browser computes and draws every change
itself (``static/<topic>.js``); the kernel only receives the new values, after the frame that
shows them, at most ten times a second during a drag and at once when a move ends. Reading
``app.points`` after a drag gives the dragged points; setting
``app.points = …`` from a cell is checked here and the figure follows.

Every trait and constructor argument passes one check (`Checked`) that reuses
`cubic_curves.numeric`'s validators, so a bad value gets the same clear ValueError or
TypeError naming the argument as the library's functions give. What the state determines
(e.g. a natural spline's ``tangents``) is a property computed by `cubic_curves.numeric` on
access: Python is the reference the browser's mirror is tested against.

Displayed, a figure carries, beside the widget view, a small MIME bundle of its own
(`FIGURE_MIME`: app, topic, state, alt text): the site's build turns it into the same live
figure without a kernel, and a ``<noscript>`` picture drawn by `png`.

Every word a figure shows comes from Python: the app's table ``strings`` (in its own module,
an English and a Danish column, see `cubic_curves.language`) and the shared `FIGURE_STRINGS`.
The ``language`` trait (by default the process-wide `cubic_curves.language.current`) picks
the column, in the browser and in the static picture alike.
"""

from __future__ import annotations

import io
from collections.abc import Callable
from typing import Any, ClassVar

import anywidget
import numpy as np
import traitlets

from .. import language as languages
from ..numeric._validate import as_index, as_points, as_real_array
from .library import LOADER, STATIC, library

FIGURE_MIME = "application/vnd.cubic-curves.figure+json"
BASE_LIMITS = (-1.0, 7.0, -1.0, 5.0)  # the drawn area of a figure of points, at least
MARGIN = 1.0  # around the outermost points

FIGURE_STRINGS: languages.Table = {
    # what the shared parts say (figure.js): names and roles of what moves, numbers, alt text
    "point name": ("{name}, x {x}, y {y}", "{name}, x {x}, y {y}"),
    "movable point": ("movable point", "flytbart punkt"),
    "movable handle": ("movable handle", "flytbart håndtag"),
    "decimal": (".", ","),
    "alt": ("{title}: the figure at its initial values", "{title}: figuren med startværdierne"),
}
"""The words every figure shares, English and Danish (`cubic_curves.language`)."""


# ------------------------------------------------------------------------------- checks


def plane_points(value: Any, name: str, *, low: int = 2) -> np.ndarray:
    """Points in the plane: a float array of shape (m, 2), m >= ``low``, not writable.

    Numbers, finiteness and raggedness are checked by numeric's own helper; read-only,
    so that ``app.points[1] = …`` fails loudly instead of changing nothing on screen.

    Examples
    --------
    >>> plane_points([[0, 0], [1, 2]], "points")
    array([[0., 0.],
           [1., 2.]])
    >>> plane_points([[0, 0, 0], [1, 2, 3]], "points")
    Traceback (most recent call last):
    ValueError: points must have shape (m, 2) (points in the plane), got shape (2, 3)
    """
    array = as_points(value, name, min_count=low)
    if array.shape[1] != 2:
        raise ValueError(
            f"{name} must have shape (m, 2) (points in the plane), got shape {array.shape}"
        )
    array = array.copy()
    array.setflags(write=False)
    return array


def flag(value: Any, name: str) -> bool:
    """True or False (numpy's bool too), nothing else.

    Examples
    --------
    >>> flag("yes", "show_comparison")
    Traceback (most recent call last):
    TypeError: show_comparison must be True or False, got 'yes' (str)
    """
    if isinstance(value, bool | np.bool_):
        return bool(value)
    raise TypeError(f"{name} must be True or False, got {value!r} ({type(value).__name__})")


def box(value: Any, name: str) -> tuple[float, float, float, float]:
    """Limits ``(xmin, xmax, ymin, ymax)`` of a drawn area, each pair increasing.

    Examples
    --------
    >>> box([0, 1, 2, 2], "limits")
    Traceback (most recent call last):
    ValueError: limits must have ymin < ymax, got ymin = 2.0, ymax = 2.0
    """
    array = as_real_array(value, name)
    if array.shape != (4,):
        raise ValueError(f"{name} must be (xmin, xmax, ymin, ymax), got shape {array.shape}")
    xmin, xmax, ymin, ymax = (float(v) for v in array)
    for axis, low, high in (("x", xmin, xmax), ("y", ymin, ymax)):
        if not low < high:
            raise ValueError(
                f"{name} must have {axis}min < {axis}max, got {axis}min = {low!r}, "
                f"{axis}max = {high!r}"
            )
    return xmin, xmax, ymin, ymax


def index(value: Any, name: str) -> int:
    """An integer >= 0 (its upper bound is checked against the points by the app)."""
    return as_index(value, name, 0)


def point_index(value: Any, name: str, count: int) -> int:
    """The index of one of ``count`` points.

    Examples
    --------
    >>> point_index(3, "point", 3)
    Traceback (most recent call last):
    ValueError: point must be an integer in 0..2 (the index of one of 3 points), got 3
    """
    return as_index(value, name, 0, count - 1, f" (the index of one of {count} points)")


def real(value: Any, name: str, low: float, high: float | None = None) -> float:
    """One real number in ``[low, high]`` (u, an angle, a length), or >= ``low`` without ``high``.

    Not NaN or inf, a bool, a string or a sequence; a value outside is refused, never clamped.

    Examples
    --------
    >>> real(200, "angle", -180, 180)
    Traceback (most recent call last):
    ValueError: angle must be a number in [-180, 180], got 200.0
    >>> real(float("inf"), "length", 0)
    Traceback (most recent call last):
    ValueError: length must be a number >= 0, got inf
    >>> real("1", "length", 0)
    Traceback (most recent call last):
    TypeError: length must contain real numbers, got '1' (str)
    """
    array = as_real_array(value, name, check_finite=False)
    if array.ndim != 0:
        raise ValueError(f"{name} must be a single number, got shape {array.shape}")
    number = float(array)
    top = np.inf if high is None else high
    if not (low <= number <= top and np.isfinite(number)):  # NaN fails too
        expected = f">= {low:g}" if high is None else f"in [{low:g}, {high:g}]"
        raise ValueError(f"{name} must be a number {expected}, got {number!r}")
    return number


def unit(value: Any, name: str) -> float:
    """A parameter u in [0, 1].

    Examples
    --------
    >>> unit(float("nan"), "u")
    Traceback (most recent call last):
    ValueError: u must be a number in [0, 1], got nan
    """
    return real(value, name, 0.0, 1.0)


def option(value: Any, name: str, options: tuple[str, ...]) -> str:
    """One of a few named ``options`` (knots, ends, a kind of tangents), nothing else.

    Examples
    --------
    >>> option("even", "knots", ("uniform", "chord"))
    Traceback (most recent call last):
    ValueError: knots must be one of 'uniform', 'chord', got 'even'
    >>> option(1, "knots", ("uniform", "chord"))
    Traceback (most recent call last):
    TypeError: knots must be a string, one of 'uniform', 'chord', got 1 (int)
    """
    choices = ", ".join(map(repr, options))
    if not isinstance(value, str):
        raise TypeError(
            f"{name} must be a string, one of {choices}, got {value!r} ({type(value).__name__})"
        )
    if value not in options:
        raise ValueError(f"{name} must be one of {choices}, got {value!r}")
    return value


def drawn_area(points: np.ndarray, limits: tuple[float, ...] = BASE_LIMITS) -> tuple:
    """``limits`` widened to hold every point with a margin, so no point is drawn clipped.

    Examples
    --------
    >>> drawn_area(np.array([[0.0, 0.0], [9.0, 1.0]]))
    (-1.0, 10.0, -1.0, 5.0)
    """
    low, high = points.min(axis=0) - MARGIN, points.max(axis=0) + MARGIN
    xmin, xmax, ymin, ymax = limits
    return (
        float(min(xmin, low[0])),
        float(max(xmax, high[0])),
        float(min(ymin, low[1])),
        float(max(ymax, high[1])),
    )


def _array_to_json(value: Any, widget: Any) -> Any:
    if isinstance(value, dict):  # a value per name (tangents per end condition): each on its own
        return {key: _array_to_json(item, widget) for key, item in value.items()}
    if isinstance(value, list):  # ragged, as de Casteljau's levels: each item on its own
        return [_array_to_json(item, widget) for item in value]
    return None if value is None else np.asarray(value).tolist()


def _from_json(value: Any, widget: Any) -> Any:
    return value  # the trait's check turns lists into arrays


ARRAY_JSON = {"to_json": _array_to_json, "from_json": _from_json}


class Checked(traitlets.TraitType):
    """A trait whose every value passes ``check(value, name)``, numeric's way: clear errors.

    Examples
    --------
    >>> class Example(traitlets.HasTraits):
    ...     show = Checked(flag, default_value=True)
    >>> Example(show=1)
    Traceback (most recent call last):
    TypeError: show must be True or False, got 1 (int)
    """

    def __init__(
        self, check: Callable[[Any, str], Any], default_value: Any = traitlets.Undefined, **kw
    ) -> None:
        self.check = check
        super().__init__(default_value=default_value, **kw)

    def validate(self, obj: Any, value: Any) -> Any:
        return self.check(value, self.name)


# ------------------------------------------------------------------------------ figures


class Figure(anywidget.AnyWidget):
    """A live figure: synced traits in the lecture's words, drawn by the browser.

    A subclass sets ``topic`` (its module, ``static/<topic>.js``, exports a function of the
    class's name), ``strings`` (its table of words, with a ``"title"``), marks its state
    traits with ``.tag(sync=True, state=True)``, lists in ``computed`` the properties
    published beside them, and draws its static picture in `draw` (matplotlib, for
    ``<noscript>`` and print-outs without scripts) with the words of `texts`.
    """

    topic: ClassVar[str] = ""
    strings: ClassVar[languages.Table] = {}
    computed: ClassVar[tuple[str, ...]] = ()
    # Numbers and option lists the app's browser code uses as well (ranges, scales, orders):
    # defined here once, read there from constants.js (``APPS[name].shared``).
    shared: ClassVar[dict[str, Any]] = {}
    apps: ClassVar[dict[str, type[Figure]]] = {}  # every figure class by its name

    _esm = (STATIC / LOADER).read_text(encoding="utf-8")
    _topic = traitlets.Unicode().tag(sync=True)
    _app = traitlets.Unicode().tag(sync=True)
    _library = anywidget.WidgetTrait().tag(sync=True)
    language = Checked(languages.check).tag(sync=True, state=True)

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        # An app names its topic; shared intermediate classes do not, nor the per-instance
        # subclasses that traitlets' add_traits makes (anywidget adds _esm that way).
        if "topic" in cls.__dict__:
            languages.check_table(cls.strings, f"{cls.__name__}.strings")
            if "title" not in cls.strings:
                raise ValueError(f"{cls.__name__}.strings must have a 'title'")
            Figure.apps[cls.__name__] = cls

    def __init__(self, **state: Any) -> None:
        state.setdefault("language", languages.current())
        super().__init__(_topic=self.topic, _app=type(self).__name__, _library=library(), **state)

    @classmethod
    def texts(cls, language: str) -> dict[str, str]:
        """Every word of this figure in ``language``: the shared ones and the app's own."""
        return languages.column({**FIGURE_STRINGS, **cls.strings}, language)

    def text(self, key: str, **fields: Any) -> str:
        """The figure's word ``key`` in its language, its template's fields filled in."""
        return self.texts(self.language)[key].format(**fields)

    @property
    def state(self) -> dict[str, Any]:
        """The state as ``data-state`` shows it: the traits under their names, JSON-ready,
        and what they compute (``computed``)."""
        values = {}
        for name, trait in self.traits(state=True).items():
            to_json = trait.metadata.get("to_json")
            value = getattr(self, name)
            values[name] = to_json(value, self) if to_json else value
        for name in self.computed:
            values[name] = _array_to_json(getattr(self, name), self)
        return values

    def alt_text(self) -> str:
        """What the figure shows, in words (the picture's alt text where no script runs)."""
        return self.text("alt", title=self.text("title"))

    def bundle(self) -> dict[str, Any]:
        """The figure's own MIME bundle: enough for the site to draw it without a kernel."""
        return {
            "app": type(self).__name__,
            "topic": self.topic,
            "state": self.state,
            "alt": self.alt_text(),
        }

    def _repr_mimebundle_(self, **kwargs: Any) -> tuple[dict, dict]:
        data, metadata = super()._repr_mimebundle_(**kwargs)
        data[FIGURE_MIME] = self.bundle()
        return data, metadata

    @classmethod
    def draw(cls, state: dict[str, Any]) -> Any:
        """The matplotlib figure of a state (as `state` gives it): the static picture."""
        raise NotImplementedError

    def png(self) -> bytes:
        """The figure as it stands, drawn by matplotlib, as PNG bytes."""
        return png_of(self.bundle())


class PointsFigure(Figure):
    """A figure of points P0 … Pn that move: dragged, moved by keys, or by the x/y sliders.

    ``points`` (m, 2), ``point`` (the one the sliders move) and ``limits`` (the drawn area:
    the points with a margin, at least `BASE_LIMITS`; it widens when points set from
    Python leave it, with a margin again). A subclass checks more about new points in
    `_check_points`.
    """

    points = Checked(plane_points).tag(sync=True, state=True, **ARRAY_JSON)
    point = Checked(index, default_value=0).tag(sync=True, state=True)
    limits = Checked(box).tag(sync=True, state=True)

    def __init__(self, points: Any, **state: Any) -> None:
        points = plane_points(points, "points")
        state.setdefault("limits", drawn_area(points))
        super().__init__(points=points, **state)

    def _check_points(self, points: np.ndarray) -> None:
        """Hook: refuse points that do not fit the rest of the state (e.g. their count)."""

    @traitlets.validate("points")
    def _points_fit(self, proposal: Any) -> np.ndarray:
        self._check_points(proposal["value"])
        return proposal["value"]

    @traitlets.validate("point")
    def _point_exists(self, proposal: Any) -> int:
        return point_index(proposal["value"], "point", len(self.points))

    @traitlets.observe("points")
    def _follow_the_points(self, change: Any) -> None:
        """The drawn area widens for points set outside it; the chosen point still exists.

        Points dragged in the browser stay inside the area (near its edge too), so a drag never
        changes the area in JupyterLab either.
        """
        points = change["new"]
        xmin, xmax, ymin, ymax = self.limits
        if not np.all((points >= (xmin, ymin)) & (points <= (xmax, ymax))):
            self.limits = drawn_area(points, self.limits)
        self.point = min(self.point, len(points) - 1)


def png_of(bundle: dict[str, Any]) -> bytes:
    """The PNG of a figure's MIME bundle (`Figure.bundle`), drawn by its class's `draw`."""
    import matplotlib.pyplot as plt

    picture = Figure.apps[bundle["app"]].draw(bundle["state"])
    buffer = io.BytesIO()
    try:
        picture.savefig(buffer, format="png")
    finally:
        plt.close(picture)
    return buffer.getvalue()
