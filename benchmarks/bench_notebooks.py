"""Notebook execution: how long each lecture notebook takes to run top to bottom, live.

Measured as a student's "Run All" costs it: a fresh kernel, every cell, the live figures
built (their browser code is sent once per kernel). The target is 15 s a notebook on this machine.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import nbformat

ROOT = Path(__file__).parents[1]
sys.path.insert(0, str(ROOT / "docs" / "hooks"))
import notebooks as hook  # noqa: E402  (docs/hooks/notebooks.py: the project's one runner)

NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
TARGET_S = 15.0


def run_seconds(path: Path, folder: str) -> float:
    notebook = nbformat.read(path, as_version=4)
    start = time.perf_counter()
    hook.run_to_end(hook.execute(notebook, Path(folder)))
    return time.perf_counter() - start


def main() -> list[dict]:
    """Run every notebook once; print one line each; return one row per notebook."""
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for path in NOTEBOOKS:
            seconds = run_seconds(path, folder)
            rows.append(
                {
                    "notebook": path.stem,
                    "seconds": seconds,
                    "target_s": TARGET_S,
                    "within_target": seconds <= TARGET_S,
                }
            )
            print(f"  {path.stem:24s} {seconds:5.1f} s")
    slowest = max(row["seconds"] for row in rows)
    print(f"notebooks: slowest {slowest:.1f} s (target <= {TARGET_S:g} s each)")
    return rows
