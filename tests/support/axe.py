"""axe-core in the browser tests (bundled with ``axe-playwright-python``, offline): a page's
violations (code's colour contrast checked by style), the serious ones as lines, and which of
them lie inside a live figure (this project's to fix) rather than around it (the page's, or
JupyterLab's)."""

from __future__ import annotations

SERIOUS = ("serious", "critical")
INSIDE_A_FIGURE = """(selectors) => selectors.map(
    selector => !!selector && !!document.querySelector(selector)?.closest('[data-cubic-figure]'))"""


# Colour contrast in code by style, not token by token: two tokens of one colour, size and
# weight on one background have one contrast, and checking each of the thousands of tokens on
# a notebook page took axe half of its time there (3.3 of 6.3 s on page 05). One token of
# each style is marked for axe's color-contrast rule; every other rule sees all of the code.
MARK_CODE_STYLES = """() => {
    for (const marked of document.querySelectorAll("[data-axe-style]")) {
        marked.removeAttribute("data-axe-style");
    }
    const seen = new Set();
    const shows = (node) => node.nodeType === Node.TEXT_NODE && node.textContent.trim();
    for (const token of document.querySelectorAll("pre *")) {
        if (![...token.childNodes].some(shows)) continue;
        let behind = token;  // the box that paints behind the token
        while (behind && getComputedStyle(behind).backgroundColor === "rgba(0, 0, 0, 0)") {
            behind = behind.parentElement;
        }
        const style = getComputedStyle(token);
        const key = [style.color, style.fontSize, style.fontWeight, style.opacity,
                     behind ? getComputedStyle(behind).backgroundColor : ""].join(" ");
        if (!seen.has(key)) token.setAttribute("data-axe-style", "");
        seen.add(key);
    }
}"""
CONTRAST_BY_STYLE = """() => axe.configure({rules: [
    {id: "color-contrast", selector: "*:not(pre *), pre [data-axe-style]"}]})"""


def axe_violations(page) -> list[dict]:
    """axe-core's violations on the page as it is, of every impact (code's contrast checked
    once for each of its styles)."""
    from axe_playwright_python.base import AXE_SCRIPT

    page.evaluate(AXE_SCRIPT)
    page.evaluate(MARK_CODE_STYLES)
    page.evaluate(CONTRAST_BY_STYLE)
    return page.evaluate("axe.run(document, {resultTypes: ['violations']})")["violations"]


def serious(violations: list[dict]) -> list[str]:
    """The serious and critical ones: rule, then the nodes."""
    return [
        f"{v['id']} ({v['impact']}): {v['help']} — "
        + "; ".join(" ".join(node["target"]) for node in v["nodes"][:5])
        + (f" … and {len(v['nodes']) - 5} more" if len(v["nodes"]) > 5 else "")
        for v in violations
        if v["impact"] in SERIOUS
    ]


def by_place(page, violations: list[dict]) -> tuple[list[str], list[str]]:
    """Each violating node as "rule: selector": those inside a live figure, and the others.
    (A node inside a frame has a list as its selector: it is never in a figure of the page.)"""
    found = [(v["id"], node["target"][0]) for v in violations for node in v["nodes"]]
    selectors = [target if isinstance(target, str) else "" for _, target in found]
    inside = page.evaluate(INSIDE_A_FIGURE, selectors) if found else []
    places = ([], [])
    for (rule, target), yes in zip(found, inside, strict=True):
        places[0 if yes else 1].append(f"{rule}: {target}")
    return places
