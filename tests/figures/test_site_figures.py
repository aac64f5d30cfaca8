"""Every live figure on every notebook page of the built site, both editions, in Chromium with
every request to another host aborted: it mounts in place of its picture, a key and a drag move
it, what it computes for each state is what its Python class computes, axe finds nothing in it
(of any impact), and it fits a phone's and a laptop's width. A new app is checked here as soon
as a notebook shows it.

The pages are those of the session's one visit of every page (conftest's `every_page`, which
moves each figure after its audit); its log (console errors, failed and external requests) is
test_site's check.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from cubic_curves.figures import Figure
from tests.test_site import built, site  # noqa: F401 - the site, built once per session

pytestmark = [pytest.mark.browser, pytest.mark.xdist_group("site")]

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
NOTEBOOKS += sorted((ROOT / "notebooks" / "da").glob("[0-9][0-9]_*.ipynb"))
LIVE = [path for path in NOTEBOOKS if "cubic_curves.figures" in path.read_text("utf-8")]
RELATIVE = 1e-9


def page_of(notebook: Path) -> str:
    edition = "da/" if notebook.parent.name == "da" else ""
    return f"{edition}notebooks/{notebook.stem}/"


def flat(value) -> list[float]:
    """Every number of a nested list (ragged ones too, as de Casteljau's levels), None as NaN;
    a dict's values by key (tangents per end condition)."""
    if isinstance(value, dict):
        return [number for key in sorted(value) for number in flat(value[key])]
    if isinstance(value, list | tuple):
        return [number for item in value for number in flat(item)]
    return [np.nan if value is None else float(value)]


def assert_computed_as_in_python(current: dict, name: str) -> None:
    """The browser's state, given to the Python class, gives the same state and computed values."""
    app_class = Figure.apps[name]
    traits = {trait: current[trait] for trait in app_class.class_traits(state=True)}
    app = app_class(**traits)
    expected = json.loads(json.dumps(app.state))
    app.close()
    assert set(current) == set(expected), name
    assert {k: current[k] for k in traits} == {k: expected[k] for k in traits}
    for key in app_class.computed:
        if isinstance(expected[key], str):  # text (SVG path data): the same, letter for letter
            assert current[key] == expected[key], key
            continue
        got, want = np.array(flat(current[key])), np.array(flat(expected[key]))
        assert got.shape == want.shape, key
        scale = np.nanmax(np.abs(want), initial=1e-300)
        # A value that is rounding only (the distance between two equal curves) is measured
        # against the trait it is computed from, which its app names (`measured_against`).
        against = getattr(app_class, "measured_against", {}).get(key)
        if against is not None:
            scale = max(scale, np.nanmax(np.abs(flat(expected[against]))))
        assert np.allclose(got, want, rtol=0, atol=RELATIVE * scale, equal_nan=True), key


@pytest.mark.parametrize("notebook", LIVE, ids=[page_of(path) for path in LIVE])
def test_every_figure_mounts_moves_computes_as_python_passes_axe_and_fits(every_page, notebook):
    seen = every_page[page_of(notebook)]
    assert seen["figures"], f"{notebook.name} shows no live figure"
    assert seen["figure_axe"] == []
    for figure in seen["figures"]:
        name = figure["app"]
        assert "error" not in figure, (name, figure.get("error"))
        assert figure["mounted"], f"{name}: the live figure did not replace its picture"
        mounted, keyed, dragged = figure["states"]
        assert keyed != mounted, f"{name}: a key moved nothing"
        assert dragged != keyed, f"{name}: a drag moved nothing"
        for current in figure["states"]:
            assert_computed_as_in_python(current, name)
        assert sorted(figure["fits"]) == [390, 1280]
        for width, fits in figure["fits"].items():
            assert fits["left"] >= 0 and fits["right"] <= fits["width"] + 0.5, (width, fits)
            assert fits["overflow"] <= 0, (width, fits)
