"""The site on a phone (390 px) and a laptop (1280 px): nothing wider than the screen, wide math
and code scrolling inside a box that shows it scrolls and takes focus, no copy button over code,
no "In [n]:" prompts on a phone, API parameter tables stacked on a phone.

Every page at 390 px comes from test_site's one visit of each page (narrowed after its audit at
1280 px); the laptop sample is loaded here, in one context.
"""

from __future__ import annotations

import pytest

from tests import test_site
from tests.test_site import SETTLED, local_context

# test_site.py's fixtures: the session's one build (`served` and `every_page` are conftest's).
built, site = test_site.built, test_site.site
pytestmark = [pytest.mark.xdist_group("site"), pytest.mark.browser]

WIDTHS = (390, 1280)
SAMPLE = ("", "notebooks/03_natural_spline/", "notebooks/11_curvature/", "api/numeric/")

# What a page shows a reader at this width, measured once it has typeset its math.
LAYOUT = r"""async () => {
  await (SETTLED)();
  const name = e => e.tagName.toLowerCase() + '.' + [...e.classList].join('.');
  const scrolls = e => e.scrollWidth > e.clientWidth + 1;
  // A box that scrolls sideways: it must say so (a scrollbar not hidden or transparent), take
  // focus and have a name; its content must not be cut off vertically.
  const boxes = [...document.querySelectorAll(
      '.md-typeset div.arithmatex, .md-typeset .jp-RenderedLatex,'
      + ' .jupyter-wrapper .highlight-ipynb, .md-typeset pre > code')].filter(scrolls);
  const badBoxes = boxes.filter(box => {
    const style = getComputedStyle(box);
    const thumb = style.scrollbarColor.split(/ (?![^(]*\))/)[0];
    const shown = style.scrollbarWidth !== 'none' && !/^(transparent|rgba\(.*, 0\))$/.test(thumb);
    const named = box.getAttribute('aria-label') || box.closest('pre');  // Material's code
    return !/auto|scroll/.test(style.overflowX) || !shown || box.tabIndex < 0 || !named
      || box.scrollHeight > box.clientHeight + 1;
  }).map(name);
  // Copy buttons: none may lie over a line of the code it copies, wherever that is scrolled.
  const covered = [];
  for (const button of document.querySelectorAll('.md-code__button, .md-clipboard')) {
    const code = button.closest('pre')?.querySelector('code');
    if (!code || !button.checkVisibility()) continue;
    const b = button.getBoundingClientRect();
    for (const left of [0, code.scrollWidth]) {
      code.scrollLeft = left;
      const range = document.createRange();
      range.selectNodeContents(code);
      const box = code.getBoundingClientRect();
      const hit = [...range.getClientRects()].some(r => r.width > 0
        && r.right > Math.max(b.left, box.left) && r.left < Math.min(b.right, box.right)
        && r.bottom > b.top && r.top < b.bottom);
      if (hit) { covered.push(code.textContent.slice(0, 40)); break; }
    }
    code.scrollLeft = 0;
  }
  const prompts = [...document.querySelectorAll('.jp-InputPrompt, .jp-OutputPrompt')];
  const cells = [...document.querySelectorAll('.doc-contents td')];
  return {
    overflow: document.documentElement.scrollWidth - innerWidth,
    boxes: boxes.length,
    badBoxes,
    covered,
    prompts: prompts.length,
    promptsShown: prompts.filter(p => p.checkVisibility()).length,
    cells: cells.length,
    cellsOffScreen: cells.filter(c => c.getBoundingClientRect().right > innerWidth + 1).length,
    unlabelled: cells.filter(c => !c.dataset.label).length,
  };
}""".replace("SETTLED", SETTLED)


def layouts(browser, base: str, width: int, paths: list[str]) -> dict[str, dict]:
    context = local_context(browser, viewport={"width": width, "height": 800})
    try:
        page = context.new_page()
        found = {}
        for path in paths:
            page.goto(base + path, wait_until="load")
            found[path or "/"] = page.evaluate(LAYOUT)
        return found
    finally:
        context.close()


@pytest.fixture(scope="module")
def measured(served, every_page):
    """Width -> page -> layout: every page at phone width (test_site's one visit of each page,
    narrowed to 390 px), the sample loaded on a laptop; once each."""
    base, browser = served
    cache = {390: {path or "/": seen["phone"] for path, seen in every_page.items()}}

    def at(width: int) -> dict[str, dict]:
        if width not in cache:
            cache[width] = layouts(browser, base, width, list(SAMPLE))
        return cache[width]

    return at


def test_no_page_is_wider_than_a_phone(measured):
    found = measured(390)
    assert len(found) > 20
    assert {path: r["overflow"] for path, r in found.items() if r["overflow"] > 0} == {}


@pytest.mark.parametrize("width", WIDTHS)
def test_wide_math_and_code_scroll_visibly_in_a_box(measured, width):
    found = {path: r for path, r in measured(width).items() if path in SAMPLE or path == "/"}
    assert {path: r["badBoxes"] for path, r in found.items() if r["badBoxes"]} == {}
    assert {path: r["covered"] for path, r in found.items() if r["covered"]} == {}
    if width == 390:  # the phone has something to scroll: the check is not empty
        assert found["notebooks/03_natural_spline/"]["boxes"] > 5


@pytest.mark.parametrize("width", WIDTHS)
def test_prompts_only_on_a_wide_screen(measured, width):
    report = measured(width)["notebooks/03_natural_spline/"]
    assert report["prompts"] > 10
    if width > 390:
        assert report["promptsShown"] > 10
    else:
        assert report["promptsShown"] == 0


@pytest.mark.parametrize("width", WIDTHS)
def test_api_tables_fit_the_screen_with_every_value_named(measured, width):
    report = measured(width)["api/numeric/"]
    assert report["cells"] > 50
    assert report["cellsOffScreen"] == 0
    assert report["unlabelled"] == 0
