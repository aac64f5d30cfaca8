"""A notebook run headless, once: what the notebook tests read (structure, checks, exercises).

They run it as the site does, through the site's hook (docs/hooks/notebooks.py, the project's
one runner), into the same cache: a notebook with its package unchanged runs once for the
tests and the site's build, whichever asks first (the other waits for it).
"""

from __future__ import annotations

import functools
from pathlib import Path

import nbformat

from tests.support.hooks import load

ROOT = Path(__file__).parents[2]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
SOLUTIONS = ROOT / "solutions"


HOOK = load("notebooks")


@functools.cache
def executed(path: Path) -> nbformat.NotebookNode:
    """``path`` executed top to bottom in a fresh kernel (a cell that raises raises here)."""
    (run,) = HOOK.executed([path], HOOK.cache_dir(ROOT)).values()
    return nbformat.read(run, as_version=4)


def stream_text(cell: nbformat.NotebookNode) -> str:
    """What a code cell printed."""
    return "".join(o.get("text", "") for o in cell.get("outputs", []) if o.output_type == "stream")


def shown_text(cell: nbformat.NotebookNode) -> str:
    """What a reader of a code cell's outputs sees as text (printed, plain, Markdown, LaTeX)."""
    parts = [stream_text(cell)]
    for output in cell.get("outputs", []):
        data = output.get("data", {})
        parts += [data.get(kind, "") for kind in ("text/plain", "text/markdown", "text/latex")]
        if output.output_type == "error":
            parts.append("\n".join(output.get("traceback", [])))
    return "\n".join(parts)
