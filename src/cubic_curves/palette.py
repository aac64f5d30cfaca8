"""The course's colours and sizes: plain data, defined once for every figure that draws.

Every object of the lecture has one colour, the same in matplotlib's figures
(`cubic_curves.plotting`), the command line's SVG (`cubic_curves.cli`), the site's
benchmark figures and the browser's live figures: the points P0 … Pn, the curve Q,
the tangent arrows, the control polygon, the convex hull, each basis function, the
second derivative, the moving point Q(u). The colours are the Okabe–Ito palette,
which stays distinguishable for colour-blind readers; lines are thick and fonts large
so that a figure reads on a lecture-hall projector; every segment is drawn with
the same number of samples and every axis with few, round ticks.

Sizes come in the unit each consumer takes: points (pt, 1/72 inch) for matplotlib,
CSS pixels (px, 1/96 inch) for SVG and the browser. This module imports nothing, so
the command line and the docs hooks use it without matplotlib, and every value is a
string, a number, a tuple or a dict of those, so ``json.dumps`` sends it to a browser
as it is.

Examples
--------
>>> PALETTE["curve"] == OKABE_ITO["blue"]
True
>>> LINE_WIDTH, LINE_WIDTH_PX  # the same line for matplotlib and for SVG
(3.5, 4.67)
"""

__all__ = [
    "BASIS_COLOURS",
    "FIGURE_DPI",
    "FONT_SIZE",
    "FONT_SIZE_PX",
    "GRID_ALPHA",
    "LEVEL_COLOURS",
    "LINE_WIDTH",
    "LINE_WIDTH_PX",
    "MARKER_SIZE",
    "OKABE_ITO",
    "PALETTE",
    "PANEL_WIDTH",
    "PIXELS_PER_POINT",
    "SAMPLES_PER_SEGMENT",
    "TICKS",
    "TICK_FONT_SIZE",
    "TICK_STEPS",
]

# Okabe & Ito, "Color Universal Design" (2008), with the grey that R's palette adds.
OKABE_ITO = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky blue": "#56B4E9",
    "bluish green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "reddish purple": "#CC79A7",
    "grey": "#999999",
}
"""The nine colours by their names in the paper, as ``#RRGGBB``."""

PALETTE = {
    "points": OKABE_ITO["black"],
    "curve": OKABE_ITO["blue"],
    "tangent": OKABE_ITO["vermillion"],
    "control polygon": OKABE_ITO["orange"],
    "convex hull": OKABE_ITO["sky blue"],
    "second derivative": OKABE_ITO["bluish green"],
    "moving point": OKABE_ITO["reddish purple"],
    "comparison": OKABE_ITO["grey"],
    "joint": OKABE_ITO["grey"],
    "selected point": OKABE_ITO["black"],
}
"""The colour of each object kind, the same in every figure."""

BASIS_COLOURS = tuple(
    OKABE_ITO[name]
    for name in ("blue", "orange", "bluish green", "vermillion", "reddish purple", "sky blue")
) + (OKABE_ITO["black"], OKABE_ITO["grey"])
"""Basis function i is drawn in ``BASIS_COLOURS[i % len(BASIS_COLOURS)]``."""

LEVEL_COLOURS = (OKABE_ITO["sky blue"], OKABE_ITO["bluish green"], OKABE_ITO["vermillion"])
"""The levels between the control polygon and Q(u), in turn: no other object in that figure."""

PIXELS_PER_POINT = 96 / 72  # a CSS pixel is 1/96 inch, a point 1/72

LINE_WIDTH = 3.5  # pt: at least 3 px at any dpi from 62 on
LINE_WIDTH_PX = round(LINE_WIDTH * PIXELS_PER_POINT, 2)
FONT_SIZE = 16  # pt
FONT_SIZE_PX = round(FONT_SIZE * PIXELS_PER_POINT, 2)
MARKER_SIZE = 12  # pt
TICK_FONT_SIZE = FONT_SIZE - 2  # pt
GRID_ALPHA = 0.3  # a faint grid: the curves are what matters
PANEL_WIDTH = 5.5  # inches: one panel of a figure, as wide as it is high
FIGURE_DPI = 100  # so that a panel is PANEL_WIDTH * FIGURE_DPI pixels wide

# How a figure draws, the same in matplotlib and in the browser.
SAMPLES_PER_SEGMENT = 64  # points on a drawn segment: smooth at a projector's size
TANGENT_SCALE = 0.5  # tangent arrows at half their length: long tangents stay on screen
BASIS_SAMPLES = 201  # points on a drawn basis function over [0, 1]
TICKS = 6  # at most this many intervals between ticks on an axis
TICK_STEPS = (1, 2, 5, 10)  # tick spacings: 1, 2 or 5 times a power of ten
