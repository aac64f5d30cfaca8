"""Lecture mode in JupyterLab (headless Chromium): notebook 03 as slides with its figure live.

The notebook runs, jupyterlab-slideshow's slide view starts at the title and the arrow keys walk
it to the Explore slide, where the live figure is shown with its sentence and nothing else. A
drag and an arrow key on a point move the point (the key moves no slide), the kernel's
``app`` holds what the figure shows, and what a room reads is large: the figure's controls, titles
and legends at least `CONTROL_PX`, its boards' text at least `BOARD_TEXT_PX` (the presentation
block of figures.css), the notebook's text at least `MARKDOWN_PX` and its code `CODE_PX`
(.jupyter/lab/settings/overrides.d/cubic-curves.json, installed by `make env`). JupyterLab's
Presentation Mode gives the figure the same sizes. Every request to another host is refused.
"""

from __future__ import annotations

import json
import time
from urllib.parse import urlsplit

import pytest

from cubic_curves.figures import Figure
from tests.figures.pages import drag
from tests.support.lab import ERRORS, RUN_ALL, lab  # noqa: F401 - the JupyterLab fixture
from tests.support.servers import chromium

pytestmark = pytest.mark.browser

NOTEBOOK = "03_natural_spline.ipynb"
CONTROL_PX = 24  # control labels, panel titles, legends, readouts (1.5 rem)
BOARD_TEXT_PX = 28  # tick labels, axis labels, point names: 1.5x the pictures' 18.67 px
MARKDOWN_PX = 24
CODE_PX = 20
OVERRIDES = "share/jupyter/lab/settings/overrides.d/cubic-curves.json"  # under the venv
DEADLINE = 60  # seconds for the walk through the slides (Run All has a minute of its own)
FIGURE = "[data-cubic-figure]"
# Whether the slide view is on, which cells (by index) its slide shows now, which is selected.
SLIDE = """() => ({
    presenting: document.body.dataset.jpDeckMode === "presenting",
    onscreen: [...document.querySelectorAll(".jp-Cell")].flatMap(
        (cell, index) => (cell.classList.contains("jp-deck-mod-onscreen") ? [index] : [])),
    active: window.jupyterapp.shell.currentWidget.content.activeCellIndex,
})"""
# What `code` prints in the notebook's kernel, asked aside: no cell is added to the slides.
KERNEL = """async (code) => {
    const kernel = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
    let printed = "";
    const future = kernel.requestExecute({code, store_history: false});
    future.onIOPub = (message) => {
        if (message.header.msg_type === "stream") printed += message.content.text;
        if (message.header.msg_type === "error") printed += message.content.evalue;
    };
    await future.done;
    return printed;
}"""
SIZES = """(figure) => {
    const px = (element) => parseFloat(getComputedStyle(element).fontSize);
    const all = (selector) => [...figure.querySelectorAll(selector)];
    return {
        controls: all(".cubic-figure__control, .cubic-figure__title, .cubic-figure__legend")
            .map(px),
        board: all(".cubic-figure__board text").filter((t) => t.textContent.trim()).map(px),
    };
}"""


def local_only(route):
    """Loopback only: the lecture needs no network."""
    if urlsplit(route.request.url).hostname in ("127.0.0.1", "localhost"):
        route.continue_()
    else:
        route.abort()


def paths(figure) -> list[str]:
    return figure.locator(".cubic-figure__board path").evaluate_all(
        "(paths) => paths.map((p) => p.getAttribute('d'))"
    )


def changed(figure, before: str) -> str:
    """The figure's state (its ``data-state``) once it is not ``before``: written at a frame."""
    figure.page.wait_for_function(
        "([figure, before]) => figure.getAttribute('data-state') !== before",
        arg=[figure.element_handle(), before],
    )
    return figure.get_attribute("data-state")


def test_a_lecture_shows_notebook_03_as_slides_with_its_figure_live_and_large(lab):  # noqa: F811
    url, token = lab
    with chromium() as browser:
        context = browser.new_context(viewport={"width": 1280, "height": 720})
        context.route("**/*", local_only)
        page = context.new_page()
        failures = []
        page.on("pageerror", lambda error: failures.append(str(error)))
        page.goto(
            f"{url}/lab/workspaces/lecture/tree/{NOTEBOOK}?token={token}",
            wait_until="domcontentloaded",
        )
        page.wait_for_function("() => window.jupyterapp !== undefined", timeout=60000)
        cells = page.locator(f"#{page.evaluate(RUN_ALL)}").locator(".jp-Cell")
        figure = cells.locator(FIGURE).first
        point = figure.locator('[data-point][tabindex="0"]').first
        point.wait_for(state="attached", timeout=60000)
        assert cells.locator(ERRORS).count() == 0

        # The slide view from the title; → goes on to the next section, as the lecturer does.
        started = time.monotonic()
        page.evaluate("() => { window.jupyterapp.shell.currentWidget.content.activeCellIndex = 0 }")
        page.evaluate("() => window.jupyterapp.commands.execute('deck:start')")
        page.wait_for_function(f"() => ({SLIDE})().onscreen.length > 0", timeout=10000)
        assert page.evaluate(SLIDE)["presenting"]
        explore = cells.filter(has=page.locator(FIGURE))
        for _ in range(20):
            if explore.first.evaluate("(cell) => cell.matches('.jp-deck-mod-onscreen')"):
                break
            # A press selects the slide's next cell (its SymPy cell), or goes on to the next
            # section.
            before = page.evaluate(SLIDE)["active"]
            page.keyboard.press("ArrowRight")
            page.wait_for_function(f"(before) => ({SLIDE})().active !== before", arg=before)
        onscreen = [cells.nth(index) for index in page.evaluate(SLIDE)["onscreen"]]
        assert [cell.inner_text().split("\n")[0] for cell in onscreen][:1] == ["Explore"]
        assert len(onscreen) == 2 and onscreen[1].locator(FIGURE).count() == 1
        assert cells.first.is_hidden(), "the title slide is gone"

        # A drag, then an arrow key on a point: the figure changes, the slide stays.
        figure.scroll_into_view_if_needed()
        drawn, state = paths(figure), figure.get_attribute("data-state")
        drag(page, point, 40, -30, steps=6)
        dragged = changed(figure, state)
        assert json.loads(dragged) != json.loads(state)
        slide = page.evaluate(SLIDE)["onscreen"]
        point.focus()
        page.keyboard.press("ArrowUp")
        moved = json.loads(changed(figure, dragged))
        assert moved != json.loads(dragged), "the arrow key moved the point"
        assert page.evaluate(SLIDE)["onscreen"] == slide, "and no slide"
        assert paths(figure) != drawn

        # The kernel's app holds what the figure shows.
        traits = Figure.apps[figure.get_attribute("data-app")].class_traits(state=True)
        asked = f"import json; print(json.dumps({{k: app.state[k] for k in {sorted(traits)}}}))"
        shown = {k: moved[k] for k in traits}
        for _ in range(20):  # the last change reaches the kernel within a few frames
            kernel = json.loads(page.evaluate(KERNEL, asked))
            if kernel == shown:
                break
            page.wait_for_timeout(100)
        assert kernel == shown

        # Readable from the back: the figure's text and the notebook's.
        sizes = figure.evaluate(SIZES)
        assert sizes["controls"] and min(sizes["controls"]) >= CONTROL_PX, sizes
        assert sizes["board"] and min(sizes["board"]) >= BOARD_TEXT_PX, sizes
        text = onscreen[0].locator(".jp-RenderedMarkdown p").first
        code = onscreen[1].locator(".cm-content").first
        text_px, code_px = (
            part.evaluate("(e) => parseFloat(getComputedStyle(e).fontSize)")
            for part in (text, code)
        )
        assert text_px >= MARKDOWN_PX and code_px >= CODE_PX, (
            f"text {text_px} px, code {code_px} px: is the venv's {OVERRIDES} there (make env)?"
        )

        # Presentation Mode instead of the slide view: the figure's sizes are the same.
        page.evaluate("() => window.jupyterapp.commands.execute('deck:stop')")
        page.wait_for_function(f"() => !({SLIDE})().presenting", timeout=10000)
        assert min(figure.evaluate(SIZES)["controls"]) < CONTROL_PX, "the page's own sizes"
        page.evaluate(
            "() => window.jupyterapp.commands.execute('application:toggle-presentation-mode')"
        )
        page.wait_for_function("() => document.querySelector('.jp-mod-presentationMode')")
        sizes = figure.evaluate(SIZES)
        assert min(sizes["controls"]) >= CONTROL_PX and min(sizes["board"]) >= BOARD_TEXT_PX
        assert not failures, failures
        assert time.monotonic() - started < DEADLINE
        context.close()
