"""The site's MkDocs hooks (docs/hooks/*.py) as modules, for the tests that call them."""

from __future__ import annotations

import importlib.util
from pathlib import Path

HOOKS = Path(__file__).resolve().parents[2] / "docs" / "hooks"


def load(name: str):
    """docs/hooks/<name>.py, imported (a hook is a file MkDocs loads, not a package module)."""
    spec = importlib.util.spec_from_file_location(f"site_hook_{name}", HOOKS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
