"""A live figure in JupyterLab (headless Chromium): the notebook runs, a point is dragged in the
figure, keys pressed in it trigger no JupyterLab shortcut, a cell run afterwards finds the
figure's state in the kernel, and a language set from a cell relabels the figure; on one
notebook axe-core finds nothing serious inside the figure (JupyterLab's own are printed: they
are upstream's). Each row of `LIVE` names a notebook, the variable that holds its app and which
figure of the page shows it: add a row to drive another notebook's figure.

The JupyterLab server is tests/support/lab.py's `lab` fixture (127.0.0.1, a free port, a
token, a copy of the notebooks); the browser is the figures' session one (see conftest.py).
"""

from __future__ import annotations

import json

import pytest

from cubic_curves.figures import Figure
from tests.figures.pages import MOVABLE, drag
from tests.support.axe import SERIOUS, axe_violations, by_place
from tests.support.lab import ERRORS, RUN_ALL

pytestmark = pytest.mark.browser

LIVE = [  # notebook, variable, index of its figure
    ("01_hermite_segment.ipynb", "app", 0),
    ("02_piecewise_hermite.ipynb", "app", 0),
    ("03_natural_spline.ipynb", "app", 0),
    ("04_bernstein.ipynb", "app", 0),
]
AUDITED = "03_natural_spline.ipynb"  # axe-core runs on this notebook's page in JupyterLab
FOCUSABLE = f"{MOVABLE}, select, input"
RUN_NEW_CELL = """async (source) => {
    const app = window.jupyterapp;
    const notebook = app.shell.currentWidget.content;
    notebook.model.sharedModel.insertCell(notebook.model.cells.length, {cell_type: "code", source});
    notebook.activeCellIndex = notebook.model.cells.length - 1;
    await app.commands.execute("notebook:run-cell");
}"""


@pytest.mark.parametrize(("notebook", "variable", "index"), LIVE, ids=[row[0] for row in LIVE])
def test_what_is_dragged_in_a_figure_is_in_the_kernel(
    lab, chromium_session, notebook, variable, index
):
    url, token = lab
    page = chromium_session.new_page(viewport={"width": 1280, "height": 900})
    failures = []
    page.on("pageerror", lambda error: failures.append(str(error)))
    try:
        page.goto(
            # A workspace per notebook: one shared would reopen the notebook before as well,
            # and Run All could run that one while this one's tab comes to the front.
            f"{url}/lab/workspaces/figures-{notebook[:2]}/tree/{notebook}?token={token}",
            wait_until="domcontentloaded",
        )
        page.wait_for_function("() => window.jupyterapp !== undefined", timeout=60000)
        cells = page.locator(f"#{page.evaluate(RUN_ALL)}")
        figure = cells.locator("[data-cubic-figure]").nth(index)
        target = figure.locator(MOVABLE).first
        target.wait_for(state="attached", timeout=60000)
        assert cells.locator(ERRORS).count() == 0
        assert figure.get_attribute("data-lm-suppress-shortcuts") == "true"
        before = json.loads(figure.get_attribute("data-state"))

        drag(page, target, 40, -30, steps=6)
        assert json.loads(figure.get_attribute("data-state")) != before
        if notebook == AUDITED:
            ours, upstream = by_place(
                page, [v for v in axe_violations(page) if v["impact"] in SERIOUS]
            )
            # JupyterLab's own (its toolbars, its file browser) are upstream's to fix: listed.
            print(f"JupyterLab's own serious or critical axe violations: {upstream}")
            assert ours == []

        # Keys pressed in the figure move or change it and trigger no JupyterLab shortcut (in
        # command mode "a" inserts a cell above, "j" moves to the next cell).
        count = cells.locator(".jp-Cell").count()
        parts = figure.locator(FOCUSABLE)
        for k in range(parts.count()):
            part = parts.nth(k)
            if not part.is_visible() or part.is_disabled():  # a disabled control takes no focus
                continue
            part.focus()
            for key in ("a", "j", "ArrowUp"):
                page.keyboard.press(key)
            assert part.evaluate("e => e === document.activeElement")
        assert cells.locator(".jp-Cell").count() == count
        app_class = Figure.apps[figure.get_attribute("data-app")]
        shown = json.loads(figure.get_attribute("data-state"))
        shown = {trait: shown[trait] for trait in app_class.class_traits(state=True)}

        traits = f"{{k: {variable}.state[k] for k in {variable}.class_traits(state=True)}}"
        page.evaluate(RUN_NEW_CELL, f"import json; print(json.dumps({traits}))")
        output = cells.locator(".jp-Cell").last.locator(".jp-OutputArea-output")
        output.wait_for(timeout=30000)
        assert json.loads(output.inner_text()) == shown

        # A new language set from a cell rebuilds the figure in it, the state kept.
        page.evaluate(RUN_NEW_CELL, f"{variable}.language = 'da'")
        page.wait_for_function("(e) => e.lang === 'da'", arg=figure.element_handle(), timeout=30000)
        danish = json.loads(figure.get_attribute("data-state"))
        assert danish["language"] == "da"
        assert {k: v for k, v in danish.items() if k in shown and k != "language"} == {
            k: v for k, v in shown.items() if k != "language"
        }
        assert figure.get_attribute("aria-label") == app_class.texts("da")["title"]
        assert not failures, failures
    finally:
        page.close()
