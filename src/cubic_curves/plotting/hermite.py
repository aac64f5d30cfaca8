"""One Hermite segment's figure: the basis functions U M, weights of the geometry G.

`basis_functions` draws any basis on [0, 1] with a marker at u — the four Hermite
functions here, the Bernstein polynomials of any degree just as well — and the sum of
the weights, which is 1 everywhere for a partition of unity.

Notebooks: [01 · Hermite segment](../notebooks/01_hermite_segment.ipynb),
[04 · Bernstein](../notebooks/04_bernstein.ipynb).

Examples
--------
>>> from cubic_curves.plotting import figure
>>> artists = basis_functions(figure()[1]["curve"], hermite_basis_functions, 0.0, "ABCD")
>>> [float(dot.get_ydata()[0]) for dot in artists.dots]   # at u = 0 only P0 weighs
[1.0, 0.0, 0.0, 0.0]
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from matplotlib.artist import Artist
from matplotlib.axes import Axes
from matplotlib.lines import Line2D
from matplotlib.text import Text

from .. import numeric
from ..palette import BASIS_COLOURS, BASIS_SAMPLES, FONT_SIZE, LINE_WIDTH, MARKER_SIZE, PALETTE
from .style import axis_labels, legend, title


def hermite_basis_functions(u: Any) -> np.ndarray:
    """The four Hermite basis functions U M at ``u``, shape (len(u), 4), from numeric.

    Q(u) = U M G with G the 4×4 identity (four "points" in 4-D, one per basis
    function) gives U M itself: no second copy of M.

    Examples
    --------
    >>> hermite_basis_functions([0.0, 1.0])
    array([[1., 0., 0., 0.],
           [0., 1., 0., 0.]])
    """
    return numeric.hermite_segment(*np.eye(4), u)


@dataclass
class BasisArtists:
    """Basis functions over u in [0, 1] with a marker at u: one line and one dot each."""

    ax: Axes
    lines: list[Line2D]
    dots: list[Line2D]
    marker: Line2D
    total: Line2D
    total_text: Text
    basis: Callable[[np.ndarray], np.ndarray] | None = field(default=None, repr=False)

    @property
    def changing(self) -> list[Artist]:
        """The artists that ``update`` and ``move`` change."""
        return [*self.lines, *self.dots, self.marker, self.total, self.total_text]

    def update(
        self,
        basis: Callable[[np.ndarray], np.ndarray],
        u: float,
        labels: Sequence[str] | None = None,
    ) -> None:
        """New functions (``basis(u)`` has shape (len(u), k)), marker at ``u``."""
        self.basis = basis
        samples = np.linspace(0.0, 1.0, BASIS_SAMPLES)
        values = basis(samples)
        count = values.shape[1]
        labels = list(labels) if labels is not None else [line.get_label() for line in self.lines]
        while len(self.lines) > count:
            self.lines.pop().remove()
            self.dots.pop().remove()
        while len(self.lines) < count:
            colour = BASIS_COLOURS[len(self.lines) % len(BASIS_COLOURS)]
            (line,) = self.ax.plot([], [], color=colour, lw=LINE_WIDTH)
            (dot,) = self.ax.plot([], [], "o", color=colour, ms=MARKER_SIZE, mec="black", zorder=5)
            self.lines.append(line)
            self.dots.append(dot)
        for line, column, label in zip(self.lines, values.T, labels, strict=False):
            line.set_data(samples, column)
            line.set_label(label)
        self.total.set_data(samples, values.sum(axis=1))
        low, high = min(values.min(), 0.0), max(values.max(), 1.0)
        self.ax.set_ylim(low - 0.05 * (high - low), high + 0.15 * (high - low))
        self.move(u)
        long_labels = any(len(line.get_label()) > 12 for line in self.lines)
        legend(self.ax, columns=2 if long_labels else 6)

    def move(self, u: float) -> None:
        """Put the marker and the dots at ``u``; the text shows the sum of the weights."""
        weights = self.basis(np.array([float(u)]))[0]
        self.marker.set_xdata([u, u])
        for dot, weight in zip(self.dots, weights, strict=True):
            dot.set_data([u], [weight])
        text = f"u = {u:.2f}"
        if self.total.get_visible():
            text += f"   sum of the weights = {weights.sum():.3f}"
        self.total_text.set_text(text)


def basis_functions(
    ax: Axes,
    basis: Callable[[np.ndarray], np.ndarray],
    u: float,
    labels: Sequence[str],
    *,
    heading: str = "",
    show_sum: bool = False,
) -> BasisArtists:
    """Draw basis functions on [0, 1] (``basis(u)`` → (len(u), k)) with a marker at ``u``.

    ``show_sum`` adds their sum as a dotted line (1 everywhere for a partition of unity).

    Examples
    --------
    >>> from cubic_curves.plotting import figure
    >>> ax = figure()[1]["curve"]
    >>> artists = basis_functions(ax, hermite_basis_functions, 0.5, ["H0", "H1", "H2", "H3"])
    >>> [float(dot.get_ydata()[0]) for dot in artists.dots]
    [0.5, 0.5, 0.125, -0.125]
    """
    ax.set_xlim(-0.02, 1.02)
    axis_labels(ax, "u", "weight")
    if heading:
        title(ax, heading)
    ax.axhline(0.0, color="black", lw=1)
    marker = ax.axvline(u, color=PALETTE["moving point"], lw=LINE_WIDTH - 1, zorder=4)
    (total,) = ax.plot(
        [], [], color=PALETTE["comparison"], lw=LINE_WIDTH, ls=":",
        label="sum" if show_sum else "_sum", visible=show_sum,
    )  # fmt: skip
    total_text = ax.text(0.02, 0.97, "", transform=ax.transAxes, va="top", fontsize=FONT_SIZE)
    artists = BasisArtists(ax, [], [], marker, total, total_text)
    artists.update(basis, u, labels)
    return artists
