"""The Bernstein polynomials, live: change the degree, move u, read the weights and their sum.

The browser half is ``static/bernstein.js``; it evaluates J_{n,i} with the mirror of
`cubic_curves.numeric`, so the degree and u follow the sliders at once.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import numeric
from ..language import Table
from ..numeric._validate import as_index
from .base import Checked, Figure, unit

MAX_DEGREE = 20
"""The highest degree shown: `cubic_curves.numeric.bernstein` takes any, 21 curves stay readable."""
SUBSCRIPTS = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")

STRINGS: Table = {  # English, Danish (the slides' terms); math symbols stay as they are
    "title": ("Bernstein polynomials", "Bernstein-polynomier"),
    "degree": ("degree n", "grad n"),
    "u": ("u", "u"),
    "panel": ("Bernstein polynomials of degree n = {n}", "Bernstein-polynomier af grad n = {n}"),
    "weight": ("weight", "vægt"),
    "function": ("J{n},{i}", "J{n},{i}"),  # the subscripts are written by the figure
    "sum": ("sum", "sum"),
    "total": ("sum of the weights at u:", "summen af vægtene i u:"),
    "largest": ("largest weight at u:", "største vægt i u:"),
}
"""Every word the Bernstein figure shows, in the browser and in its picture."""


def degree(value: Any, name: str) -> int:
    """A degree n, an integer in 1 … `MAX_DEGREE`.

    Examples
    --------
    >>> degree(2.5, "n")
    Traceback (most recent call last):
    TypeError: n must be an integer, got 2.5 (float)
    >>> degree(100, "n")
    Traceback (most recent call last):
    ValueError: n must be an integer in 1..20 (the figure's highest degree), got 100
    """
    return as_index(value, name, 1, MAX_DEGREE, " (the figure's highest degree)")


def function_name(template: str, n: int, i: int) -> str:
    """J_{n,i} with its subscripts as characters: ``J₃,₁``."""
    return template.format(n=str(n).translate(SUBSCRIPTS), i=str(i).translate(SUBSCRIPTS))


class BernsteinApp(Figure):
    """The Bernstein polynomials J_{n,0} … J_{n,n} of degree n and their values at u.

    Notebook: [04 · Bernstein](../notebooks/04_bernstein.ipynb).

    Each J_{n,i}(u) = C(n, i) (1 − u)^(n−i) u^i is drawn on [0, 1] with its value at u as a
    dot; the dotted line is their sum, 1 for every u (the partition of unity), and every
    function stays at or above 0. Below, the sum of the weights at u and the largest weight.
    The degree and u have sliders (keys: arrows; Home and End for the ends).

    Parameters
    ----------
    n : int
        The degree, an integer in 1 … 20 (`MAX_DEGREE`: more curves are no longer readable;
        `cubic_curves.numeric.bernstein` itself takes any degree).
    u : float
        The parameter of the dots, in [0, 1].

    Attributes
    ----------
    n, u
        Synced with the figure: read them after moving a slider, set them and it follows.
    values : ndarray, shape (n + 1,)
        J_{n,0}(u) … J_{n,n}(u), by `cubic_curves.numeric.bernstein`.
    total : float
        Their sum (1 up to rounding).

    Raises
    ------
    TypeError, ValueError
        For an n that is not an integer (2.5, "3", True) or not in 1 … 20, or a u that is not a
        number in [0, 1] (NaN too); each named.

    Examples
    --------
    >>> app = BernsteinApp(n=2, u=0.5)
    >>> app.values, app.total
    (array([0.25, 0.5 , 0.25]), 1.0)
    >>> app.n = 100
    Traceback (most recent call last):
    ValueError: n must be an integer in 1..20 (the figure's highest degree), got 100
    """

    topic = "bernstein"
    strings = STRINGS
    computed = ("values", "total")
    shared = {"max_degree": MAX_DEGREE}

    n = Checked(degree).tag(sync=True, state=True)
    u = Checked(unit).tag(sync=True, state=True)

    def __init__(self, n: Any = 3, u: Any = 0.3, **state: Any) -> None:
        super().__init__(n=n, u=u, **state)

    @property
    def values(self) -> np.ndarray:
        """J_{n,i}(u) for i = 0 … n, by `cubic_curves.numeric.bernstein`."""
        return np.array([numeric.bernstein(self.n, i, self.u) for i in range(self.n + 1)])

    @property
    def total(self) -> float:
        """The sum of the weights at u: 1, the partition of unity (up to rounding)."""
        return float(np.sum(self.values))

    @classmethod
    def draw(cls, state: dict[str, Any]) -> Any:
        """The figure of a state with matplotlib: the polynomials, their dots at u, the sum."""
        from .. import plotting

        words = cls.texts(state["language"])
        n, u = state["n"], state["u"]

        def functions(samples: np.ndarray) -> np.ndarray:
            return np.column_stack([numeric.bernstein(n, i, samples) for i in range(n + 1)])

        fig, axes = plotting.figure(("basis",), width=7.0)
        ax = axes["basis"]
        labels = [function_name(words["function"], n, i) for i in range(n + 1)]
        artists = plotting.basis_functions(ax, functions, u, labels, show_sum=True)
        artists.total.set_label(words["sum"])
        plotting.legend(ax, columns=6)
        plotting.title(ax, words["panel"].format(n=n))
        plotting.axis_labels(ax, words["u"], words["weight"])
        total = f"{float(np.sum(functions(np.array([u])))):.3f}"
        text = f"{words['u']} = {u:.2f}   {words['total']} {total}"
        artists.total_text.set_text(text.replace(".", words["decimal"]))
        return fig
