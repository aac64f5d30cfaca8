"""axe-core in the browser tests (bundled with ``axe-playwright-python``, offline): a page's
violations, the serious ones as lines, and which of them lie inside a live figure (this
project's to fix) rather than around it (the page's, or JupyterLab's)."""

from __future__ import annotations

SERIOUS = ("serious", "critical")
INSIDE_A_FIGURE = """(selectors) => selectors.map(
    selector => !!selector && !!document.querySelector(selector)?.closest('[data-cubic-figure]'))"""


def axe_violations(page) -> list[dict]:
    """axe-core's violations on the page as it is, of every impact."""
    from axe_playwright_python.sync_playwright import Axe

    return Axe().run(page).response["violations"]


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
