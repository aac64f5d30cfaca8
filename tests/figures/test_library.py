"""The figure library: one per kernel, the browser code from the package, constants from Python."""

from __future__ import annotations

import json
import re

import numpy as np
from ipywidgets.widgets.widget import _remove_buffers

from cubic_curves import palette
from cubic_curves.conditions import END_CONDITIONS
from cubic_curves.figures import Figure, NaturalSplineApp
from cubic_curves.figures import library as lib
from cubic_curves.numeric import HERMITE_MATRIX
from cubic_curves.numeric._segments import BEZIER_TO_HERMITE
from cubic_curves.numeric.knots import KNOT_KINDS

MEGABYTE = 1 << 20


def constants() -> dict:
    """What constants.js exports, read back as JSON."""
    text = lib.library_sources()["constants.js"].decode()
    return {
        name: json.loads(value)
        for name, value in re.findall(r"^export const (\w+) = (.*);$", text, re.MULTILINE)
    }


def test_the_browser_gets_the_python_definitions_not_copies():
    exported = constants()
    assert np.array_equal(exported["HERMITE_MATRIX"], HERMITE_MATRIX)
    assert np.array_equal(exported["BEZIER_TO_HERMITE"], BEZIER_TO_HERMITE)
    assert exported["KNOT_KINDS"] == list(KNOT_KINDS)
    assert exported["END_CONDITIONS"] == list(END_CONDITIONS)
    style = exported["STYLE"]
    assert {k: style["palette"][k] for k in palette.PALETTE} == palette.PALETTE
    assert style["basis_colours"] == list(palette.BASIS_COLOURS)
    assert style["line_width"] == palette.LINE_WIDTH_PX


def test_no_browser_module_types_a_colour_or_the_hermite_matrix():
    modules = {n: d.decode() for n, d in lib.static_files().items() if n.endswith(".js")}
    for name, text in modules.items():
        if name.startswith("vendor/") or name == "constants.js":
            continue
        assert not re.search(r"#[0-9A-Fa-f]{6}\b", text), f"{name} has a colour of its own"
        assert "[2, -2, 1, 1]" not in text.replace(".0", ""), f"{name} copies M"


def test_each_apps_shared_numbers_come_to_its_browser_code_from_python():
    """An app's ranges, scales and option orders (``shared``) are defined in Python once: the
    browser module that draws the app reads them from constants.js, and spells none of them."""
    exported = constants()
    assert exported["STYLE"]["tangent_scale"] == palette.TANGENT_SCALE
    modules = {n: d.decode() for n, d in lib.static_files().items() if n.endswith(".js")}
    for name, app in Figure.apps.items():
        assert exported["APPS"][name]["shared"] == json.loads(json.dumps(app.shared)), name
        if not app.shared:
            continue
        (module,) = [text for text in modules.values() if f'super(root, model, "{name}")' in text]
        assert f"APPS.{name}.shared" in module, f"{name}'s browser code does not read its shared"
        for key, value in app.shared.items():
            if isinstance(value, tuple) and all(isinstance(v, str) for v in value):
                spelled = ", ".join(json.dumps(v) for v in value)
                assert f"[{spelled}]" not in module, f"{name}'s browser code copies {key}"


def test_the_library_holds_jsxgraph_and_our_modules_but_not_the_entry_points():
    sources = lib.library_sources()
    assert {"math.js", "figure.js", "natural.js", "constants.js"} <= set(sources)
    assert "vendor/jsxgraphcore.mjs" in sources and "vendor/jsxgraph.css" in sources
    assert lib.LOADER not in sources and lib.SITE not in sources
    assert b"JSXGraph 1.13.3" in sources["vendor/jsxgraph.css"]
    # The site gets everything, licences included.
    files = lib.static_files()
    assert {lib.LOADER, lib.SITE, "vendor/LICENSE.MIT", "vendor/LICENSE.LGPL"} <= set(files)


def test_the_version_is_a_digest_of_the_sources(monkeypatch):
    before = lib.version()
    assert lib.version() == before
    changed = {**lib.library_sources(), "math.js": b"// changed"}
    monkeypatch.setattr(lib, "library_sources", lambda: changed)
    assert lib.version() != before


def test_one_library_per_kernel_and_a_new_one_after_it_was_closed():
    first, second = NaturalSplineApp(), NaturalSplineApp()
    assert first._library is second._library is lib.library()
    first._library.close()
    third = NaturalSplineApp()
    assert third._library is not first._library and third._library.comm is not None
    for app in (first, second, third):
        app.close()


def wire_bytes(widget) -> tuple[int, int]:
    """JSON bytes and binary-buffer bytes of a widget's comm_open state."""
    state, _, buffers = _remove_buffers(widget.get_state())
    return len(json.dumps(state).encode()), sum(len(buffer) for buffer in buffers)


def test_an_instance_sends_a_few_kilobytes_and_the_library_the_megabyte_once():
    app = NaturalSplineApp(np.column_stack([np.arange(10.0), np.sin(np.arange(10.0))]))
    json_bytes, binary = wire_bytes(app)
    assert binary == 0 and json_bytes < 4096
    assert app.get_state()["_library"] == f"anywidget:{lib.library().model_id}"
    library_json, library_binary = wire_bytes(lib.library())
    assert library_json < 1024 and MEGABYTE * 0.9 < library_binary < MEGABYTE * 1.2
    app.close()
