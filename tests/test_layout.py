"""The layout of the package, as rules (DESIGN.md, "Layout"), each checked on the source tree.

1. The layers point one way. `symbolic` derives and `numeric` computes: neither knows of
   plotting, widgets, figures, the notebook helpers or the command line, neither when it is
   imported nor anywhere in its source. `numeric` never imports SymPy. `plotting` draws
   what `numeric` computes and knows nothing of widgets or figures.
2. A topic is the unit. Every module of a layer is named for a topic (the same name in
   every layer) or is one of that layer's few named helpers; `symbolic` and `numeric` have
   the same topics, each derivation its numbers. Their tests are `tests/<layer>/test_<topic>.py`.
3. Lecture order lives in the notebooks' numbers, never in a module's name.
4. An underscore name never crosses a module: shared internals live in internal modules
   (`_x.py`) under plain names.
"""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "cubic_curves"
TESTS = ROOT / "tests"

TOPICS = {
    "hermite",  # one segment, the matrix M
    "piecewise",  # segments through points: HermiteSpline, the one evaluator
    "natural",  # the automatic generation, its end conditions
    "knots",  # the parameter at the points
    "bernstein",
    "bezier",
    "de_casteljau",
    "catmull_rom",  # Kochanek–Bartels included
    "curvature",
    "export",
    "arc_length",
}
# What a layer holds besides its topics (modules named _x are internal and not listed).
HELPERS = {
    "symbolic": {"display"},  # show a derivation step by step
    "numeric": set(),
    "plotting": {"style", "artists"},  # palette, figure and legend; the shared artists
    "figures": {"base", "library"},  # the live figure's Python side; the browser code's files
}
# Tests of a layer that check more than one topic, named for what they check.
CROSS_TOPIC_TESTS = {
    "numeric": {"errors", "hostile", "scipy_cubic_spline", "against_symbolic"},
    "symbolic": {"api", "display"},
}
# What the computing layers may import from the package: themselves (and numeric the palette,
# the plain constants of the SVG it writes).
MAY_IMPORT = {
    "numeric": {"cubic_curves.numeric", "cubic_curves.palette", "cubic_curves.conditions"},
    "symbolic": {"cubic_curves.symbolic", "cubic_curves.conditions"},
}
DRAWING = ("cubic_curves.figures", "cubic_curves.notebook")
CURRICULUM_WORDS = ("beyond", "lecture", "slides")


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


SOURCES = {module_name(path): path for path in sorted(PACKAGE.rglob("*.py"))}


def imported_modules(name: str) -> set[str]:
    """Every module that ``name``'s source imports, anywhere in it, relative ones resolved.

    ``from . import x`` counts as importing the package and its submodule x.
    """
    path = SOURCES[name]
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = ".".join(package.split(".")[: len(package.split(".")) - node.level + 1])
                target = f"{base}.{node.module}" if node.module else base
            else:
                target = node.module
            found.add(target)
            found |= {f"{target}.{alias.name}" for alias in node.names}
    return found


def within(module: str, packages) -> bool:
    return any(module == p or module.startswith(p + ".") for p in packages)


def layer_modules(layer: str) -> list[str]:
    return [name for name in SOURCES if within(name, [f"cubic_curves.{layer}"])]


# --- 1. the layers point one way ------------------------------------------------------------


def test_numeric_never_imports_sympy():
    script = "import sys, cubic_curves.numeric; print('sympy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_importing_symbolic_and_numeric_loads_nothing_of_the_drawing_layers():
    script = (
        "import sys, cubic_curves.numeric, cubic_curves.symbolic\n"
        "print(*sorted(m for m in sys.modules if m.startswith('cubic_curves')))\n"
        "print(*sorted(m for m in ('matplotlib', 'ipywidgets', 'anywidget') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True)
    ours, others = out.stdout.split("\n")[:2]
    layers = MAY_IMPORT["numeric"] | MAY_IMPORT["symbolic"]
    assert [m for m in ours.split() if m != "cubic_curves" and not within(m, layers)] == []
    assert others == ""


@pytest.mark.parametrize("layer", sorted(MAY_IMPORT))
def test_symbolic_and_numeric_import_only_themselves_in_all_of_their_source(layer):
    """Imports inside functions too: what is not imported at import time may be later."""
    strays = {
        name: sorted(
            m
            for m in imported_modules(name)
            if within(m, ["cubic_curves"]) and not within(m, MAY_IMPORT[layer])
        )
        for name in layer_modules(layer)
    }
    assert {name: found for name, found in strays.items() if found} == {}


def test_numeric_source_never_imports_sympy_not_even_late():
    late = {
        name: sorted(m for m in imported_modules(name) if within(m, ["sympy"]))
        for name in layer_modules("numeric")
    }
    assert {name: found for name, found in late.items() if found} == {}


def test_plotting_never_imports_the_figures_or_the_notebook_helpers():
    plotting = [name for name in SOURCES if name.startswith("cubic_curves.plotting")]
    assert plotting, "the plotting layer is where it was"
    strays = {
        name: sorted(m for m in imported_modules(name) if within(m, DRAWING)) for name in plotting
    }
    assert {name: found for name, found in strays.items() if found} == {}


# --- 2. a topic is the unit -------------------------------------------------------------------


def public_modules(layer: str) -> set[str]:
    folder = PACKAGE / layer
    return {path.stem for path in folder.glob("*.py") if not path.stem.startswith("_")}


@pytest.mark.parametrize("layer", sorted(HELPERS))
def test_every_module_of_a_layer_is_a_topic_or_one_of_its_helpers(layer):
    assert public_modules(layer) - TOPICS - HELPERS[layer] == set()


def test_symbolic_and_numeric_have_the_same_topics():
    assert public_modules("symbolic") - HELPERS["symbolic"] == public_modules("numeric") == TOPICS


@pytest.mark.parametrize("layer", sorted(CROSS_TOPIC_TESTS))
def test_each_topic_of_a_layer_has_its_test_file_and_nothing_else_does(layer):
    tests = {path.stem.removeprefix("test_") for path in (TESTS / layer).glob("test_*.py")}
    assert tests - CROSS_TOPIC_TESTS[layer] == public_modules(layer) - HELPERS[layer]


# --- 3. no module is named after the curriculum -----------------------------------------------


def test_no_module_is_named_after_the_curriculum():
    named = {
        part
        for name in SOURCES
        for part in name.split(".")
        if any(word in part for word in CURRICULUM_WORDS)
    }
    assert named == set()


# --- 4. an underscore name never crosses a module ---------------------------------------------


def private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def crossings(path: Path) -> list[str]:
    """Underscore names this file takes from another module: imported, or an import's attribute."""
    tree = ast.parse(path.read_text(), str(path))
    imported, found = set(), []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module != "__future__":
            for alias in node.names:
                if private(alias.name):
                    module = "." * node.level + (node.module or "")
                    found.append(f"line {node.lineno}: from {module} import {alias.name}")
                imported.add(alias.asname or alias.name)
        elif isinstance(node, ast.Import):
            imported |= {(alias.asname or alias.name).split(".")[0] for alias in node.names}
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and private(node.attr):
            value = node.value
            while isinstance(value, ast.Attribute) and not private(value.attr):
                value = value.value  # cubic_curves.numeric._x: a module's attribute chain
            if isinstance(value, ast.Name) and value.id in imported:
                found.append(f"line {node.lineno}: {ast.unparse(node)}")
    return found


def test_no_underscore_name_is_imported_across_modules():
    """``from .x import _y``, ``x._y`` and ``Imported._y`` all take a name private to x."""
    found = {name: crossings(path) for name, path in SOURCES.items()}
    assert {name: lines for name, lines in found.items() if lines} == {}


def test_the_crossing_check_sees_every_way_across(tmp_path):
    source = tmp_path / "example.py"
    source.write_text(
        "import numpy as np\n"
        "from . import hermite\n"
        "from ._segments import geometry\n"
        "from .piecewise import HermiteSpline, _owned\n"
        "x = hermite._UNIT_KNOTS\n"
        "y = HermiteSpline._setup\n"
        "z = np.__version__, geometry.__doc__\n"
        "def f(self):\n"
        "    return self._grid\n"
    )
    assert crossings(source) == [
        "line 4: from .piecewise import _owned",
        "line 5: hermite._UNIT_KNOTS",
        "line 6: HermiteSpline._setup",
    ]
