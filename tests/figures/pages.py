"""Pages of live figures for the browser tests: a folder on a local server, a page opened with
every request to another host aborted, a figure's element and a page that mounts it, and every
figure of a page moved as a reader moves it."""

from __future__ import annotations

import contextlib
import html
import json
import sys
from collections.abc import Iterator
from pathlib import Path

from playwright.sync_api import Error as PlaywrightError

from tests.support.servers import free_port, running
from tests.test_site import SETTLED, visit


@contextlib.contextmanager
def serving(folder: Path) -> Iterator[str]:
    """``folder`` on a local HTTP server: its base URL."""
    port = free_port()
    base = f"http://127.0.0.1:{port}/"
    command = [sys.executable, "-m", "http.server", str(port), "--bind", "127.0.0.1"]
    with running([*command, "--directory", str(folder)], base):
        yield base


def open_page(browser, url: str, width: int = 1280):
    """`visit` ``url`` (every request to another host aborted) and wait until its math is
    typeset: a point found before may move before it is pressed. (context, page, log)"""
    context, page, log = visit(browser, url, width)
    page.evaluate(SETTLED)
    return context, page, log


def figure_element(bundle: dict) -> str:
    """A figure's element as the site's hook writes it (without the noscript picture)."""
    state = html.escape(json.dumps(bundle["state"]), quote=True)
    return (
        f'<div class="cubic-figure" data-cubic-figure="{bundle["topic"]}" '
        f'data-app="{bundle["app"]}" data-state="{state}"></div>'
    )


def page_html(*elements: str, lang: str = "en", styles: bool = False) -> str:
    """A page holding ``elements`` and the site's script that mounts every figure on it (which
    loads the figures' styles when there is one; ``styles`` links them from the start)."""
    links = "".join(
        f'<link rel="stylesheet" href="{name}">' for name in ("vendor/jsxgraph.css", "figures.css")
    )
    return (
        f'<!doctype html><html lang="{lang}"><head><meta charset="utf-8"><title>figures</title>'
        '<link rel="icon" href="data:,"><meta name="viewport" content="width=device-width">'
        f"{links if styles else ''}</head><body><main>{''.join(elements)}</main>"
        '<script type="module" src="site.js"></script></body></html>'
    )


def centre(target) -> tuple[float, float]:
    """The centre of ``target`` (a locator) in the viewport, scrolled into view."""
    target.scroll_into_view_if_needed()
    box = target.bounding_box()
    return box["x"] + box["width"] / 2, box["y"] + box["height"] / 2


def drag(page, target, dx: float, dy: float, steps: int = 5) -> None:
    """Press ``target``, move the pointer by (dx, dy) pixels in ``steps`` and let go."""
    x, y = centre(target)
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + dx, y + dy, steps=steps)
    page.mouse.up()


MOVABLE = '[data-point][tabindex="0"], [data-handle][tabindex="0"]'
# What a figure tells a reader: its text and its controls' names.
SHOWN = """e => e.textContent + ' ' + [...e.querySelectorAll('[aria-label]')]
  .map(n => n.getAttribute('aria-label')).join(' ')"""
FITS = """(root) => {
    const box = root.getBoundingClientRect();
    return { right: box.right, left: box.left, width: innerWidth,
             overflow: root.scrollWidth - root.clientWidth };
}"""


def state(root) -> dict:
    return json.loads(root.get_attribute("data-state"))


def figures_moved(page) -> list[dict]:
    """Every live figure on the page, moved as a reader moves one: its app, language, whether
    it replaced its picture, what it shows, and its state as mounted, after an arrow key on its
    first point and after a drag of that point; ``fits`` is for `figure_fits`. A figure that
    cannot be moved gets ``error`` (its test fails, not the visit of every page)."""
    page.evaluate("globalThis.cubicFigures ? globalThis.cubicFigures.then(() => true) : true")
    roots = page.locator("[data-cubic-figure]")
    found = []
    for index in range(roots.count()):
        root = roots.nth(index)
        figure = {
            "app": root.get_attribute("data-app"),
            "lang": root.get_attribute("lang"),
            "mounted": root.locator("noscript").count() == 0,
            "shown": root.evaluate(SHOWN),
            "states": [state(root)],
            "fits": {},
        }
        try:
            point = root.locator(MOVABLE).first
            point.focus()
            page.keyboard.press("ArrowRight")
            figure["states"].append(state(root))
            drag(page, point, 25, -25)
            figure["states"].append(state(root))
        except PlaywrightError as error:
            figure["error"] = str(error)
        found.append(figure)
    return found


def figure_fits(page, figures: list[dict]) -> None:
    """Each figure's box against the viewport at its present width, into ``fits[width]``."""
    width = page.viewport_size["width"]
    roots = page.locator("[data-cubic-figure]")
    for index, figure in enumerate(figures):
        figure["fits"][width] = roots.nth(index).evaluate(FITS)
