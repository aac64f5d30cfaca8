"""The figures' browser code as one library: sent once per kernel to JupyterLab, served by the site.

The browser code is plain ES modules in ``static/`` (no build step): ``math.js`` mirrors
`cubic_curves.numeric`, ``figure.js`` holds what every figure shares, one module per topic
(``natural.js``, …) builds its apps, ``vendor/`` holds JSXGraph. One module is made here from
Python, ``constants.js``: the palette and sizes of `cubic_curves.palette`, the matrices and
option names of `cubic_curves.numeric`, and each app's traits and words in every language
(`APPS`, `FIGURE_STRINGS`) — defined once, in Python, and never copied into JS.

In JupyterLab a :class:`FigureLibrary` widget carries these files to the browser, once per
kernel: every figure refers to it, and its small loader (``widget.js``) links the modules
and imports them once per page. On the site the hook copies `static_files` next to the pages.

Examples
--------
>>> shared = {"constants.js", "dom.js", "figure.js", "figures.css", "math.js", "panel.js"}
>>> shared | {"points.js", "natural.js"} <= set(library_sources())  # and every topic's module
True
>>> b"HERMITE_MATRIX" in library_sources()["constants.js"]
True
"""

from __future__ import annotations

import hashlib
import inspect
import json
from functools import cache
from pathlib import Path

import ipywidgets
import matplotlib
import traitlets
from numpy.polynomial.legendre import leggauss

from .. import palette, plotting
from ..conditions import EACH_END, END_CONDITIONS, SPLINE_END_CONDITIONS
from ..language import LANGUAGES, column
from ..numeric import HERMITE_MATRIX
from ..numeric._segments import BEZIER_TO_HERMITE
from ..numeric.knots import KNOT_KINDS
from ..plotting import PROJECTOR_STYLE, SAMPLES_PER_SEGMENT, STEPS, TICKS

STATIC = Path(__file__).parent / "static"
LOADER = "widget.js"  # each figure's own module in JupyterLab: fetches the library, mounts
SITE = "site.js"  # the static site's: mounts every figure on the page
ARC_LENGTH_NODES = 16  # numeric.arc_length's Gauss–Legendre rule (its tests check the mirror)
FONT_FAMILY = '"DejaVu Sans", "Bitstream Vera Sans", Verdana, Arial, sans-serif'  # matplotlib's


def browser_style() -> dict:
    """The course's look in CSS pixels, as the browser's figures read it (plain JSON data).

    Examples
    --------
    >>> style = browser_style()
    >>> style["palette"]["curve"] == palette.PALETTE["curve"], style["line_width"]
    (True, 4.67)
    """
    defaults = matplotlib.rcParamsDefault  # what plotting's figures do not change
    grid = matplotlib.colors.to_rgba(defaults["grid.color"], PROJECTOR_STYLE["grid.alpha"])
    frame = {
        "frame": matplotlib.colors.to_hex(defaults["axes.edgecolor"]),
        "text": matplotlib.colors.to_hex(defaults["text.color"]),
        "background": matplotlib.colors.to_hex(defaults["axes.facecolor"]),
        "grid": f"rgba({', '.join(str(round(255 * c)) for c in grid[:3])}, {grid[3]})",
    }
    # One panel of plotting's figures in pixels: the width at which the browser's fonts and
    # lines are as large as the pictures' (narrower columns shrink them a little).
    panel_inches = inspect.signature(plotting.figure).parameters["width"].default
    return {
        "palette": {**palette.PALETTE, **frame},
        "basis_colours": list(palette.BASIS_COLOURS),
        "level_colours": list(plotting.LEVEL_COLOURS),  # de Casteljau's levels between 0 and n
        "line_width": palette.LINE_WIDTH_PX,
        "font_size": palette.FONT_SIZE_PX,
        "tick_font_size": round(PROJECTOR_STYLE["xtick.labelsize"] * palette.PIXELS_PER_POINT, 2),
        "panel_width": panel_inches * PROJECTOR_STYLE["figure.dpi"],
        "marker_size": round(palette.MARKER_SIZE * palette.PIXELS_PER_POINT, 2),
        "font_family": FONT_FAMILY,
        "dash": list(defaults["lines.dashed_pattern"]),  # per unit of line width, as "--"
        "ticks": TICKS,
        "tick_steps": list(STEPS),
        "samples_per_segment": SAMPLES_PER_SEGMENT,
        "tangent_scale": palette.TANGENT_SCALE,
        "basis_samples": palette.BASIS_SAMPLES,
    }


def apps() -> dict:
    """Each app's topic, state traits, computed values and words by language, for the browser.

    Examples
    --------
    >>> apps()["NaturalSplineApp"]["strings"]["da"]["title"]
    'Naturlig spline'
    """
    from .base import Figure  # base imports this module: the apps exist once it has loaded

    def words(table: dict) -> dict:
        return {language: column(table, language) for language in LANGUAGES}

    return {
        name: {
            "topic": app.topic,
            "traits": list(app.class_traits(state=True)),
            "computed": list(app.computed),
            "strings": words(app.strings),
            "shared": json.loads(json.dumps(app.shared)),  # tuples as lists
        }
        for name, app in Figure.apps.items()
    }


def constants_module() -> str:
    """``constants.js``: what Python defines once and the browser code imports."""
    from .base import FIGURE_STRINGS

    values = {
        "HERMITE_MATRIX": HERMITE_MATRIX.tolist(),
        "BEZIER_TO_HERMITE": BEZIER_TO_HERMITE.tolist(),
        "KNOT_KINDS": list(KNOT_KINDS),
        "END_CONDITIONS": list(END_CONDITIONS),
        "SPLINE_END_CONDITIONS": list(SPLINE_END_CONDITIONS),
        "EACH_END": list(EACH_END),
        "STYLE": browser_style(),
        "FIGURE_STRINGS": {language: column(FIGURE_STRINGS, language) for language in LANGUAGES},
        "GAUSS_LEGENDRE": [values.tolist() for values in leggauss(ARC_LENGTH_NODES)],
        "APPS": apps(),
    }
    lines = [
        f"export const {name} = {json.dumps(value, ensure_ascii=False)};"
        for name, value in values.items()
    ]
    header = "// Made by cubic_curves.figures.library from the Python definitions: do not edit."
    return "\n".join([header, *lines, ""])


@cache
def static_files() -> dict[str, bytes]:
    """Every file the browser may load, by its path under ``static/``, and ``constants.js``."""
    files = {
        path.relative_to(STATIC).as_posix(): path.read_bytes()
        for path in sorted(STATIC.rglob("*"))
        if path.is_file()
    }
    files["constants.js"] = constants_module().encode()
    return files


def write_static(folder: Path) -> list[Path]:
    """Write `static_files` under ``folder`` (the site's copy); return the paths written."""
    written = []
    for name, data in static_files().items():
        path = Path(folder) / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)
        written.append(path)
    return written


def library_sources() -> dict[str, bytes]:
    """The modules and styles the figures run on in JupyterLab (not the two entry points)."""
    return {
        name: data
        for name, data in static_files().items()
        if name.endswith((".js", ".mjs", ".css")) and name not in (LOADER, SITE)
    }


def version() -> str:
    """A digest of the library: a page links each version once, however many kernels send it."""
    digest = hashlib.sha256()
    for name, data in sorted(library_sources().items()):
        digest.update(name.encode() + b"\0" + data + b"\0")
    return digest.hexdigest()[:16]


class FigureLibrary(ipywidgets.Widget):
    """The browser code of every figure, sent to the front end once per kernel.

    A model without a view: each figure holds a reference to it (``_library``), and the
    figure's loader reads ``sources`` from it (binary buffers, not JSON strings).
    """

    version = traitlets.Unicode().tag(sync=True)
    sources = traitlets.Dict().tag(sync=True)

    def __init__(self) -> None:
        super().__init__(version=version(), sources=library_sources())


_shared: list[FigureLibrary] = []  # this kernel's library, made on first use


def library() -> FigureLibrary:
    """This kernel's one `FigureLibrary` (a new one if the old was closed)."""
    if not _shared or _shared[0].comm is None:
        _shared[:] = [FigureLibrary()]
    return _shared[0]
