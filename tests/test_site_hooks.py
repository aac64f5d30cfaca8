"""The site's two MkDocs hooks, one function at a time (the whole build is in test_site.py)."""

from __future__ import annotations

import concurrent.futures
import importlib.util
import io
import os
from pathlib import Path

import nbformat
import pytest
from mkdocs.exceptions import PluginError

from tests.support.hooks import load

notebooks = load("notebooks")
performance = load("performance")


def write(path: Path, *cells) -> Path:
    nb = nbformat.v4.new_notebook()
    nb.cells = [
        nbformat.v4.new_code_cell(c) if not c.startswith("#") else nbformat.v4.new_markdown_cell(c)
        for c in cells
    ]
    nbformat.write(nb, path)
    return path


# ------------------------------------------------------------------------ notebooks hook


def test_nav_glob_becomes_the_notebooks_in_lecture_order():
    names = ["01_a.ipynb", "02_b.ipynb", "10_c.ipynb"]
    nav = [
        {"Home": "index.md"},
        {"Lectures": "notebooks/*.ipynb"},
        {"More": [{"Later": "notebooks/1*.ipynb"}, "errata.md"]},
        {"Two globs": ["notebooks/0[1-1]_*.ipynb", "notebooks/[1-9][0-9]_*.ipynb"]},
    ]
    assert notebooks.expand_nav(nav, names) == [
        {"Home": "index.md"},
        {"Lectures": ["notebooks/01_a.ipynb", "notebooks/02_b.ipynb", "notebooks/10_c.ipynb"]},
        {"More": [{"Later": ["notebooks/10_c.ipynb"]}, "errata.md"]},
        {"Two globs": ["notebooks/01_a.ipynb", "notebooks/10_c.ipynb"]},
    ]


def test_discover_sorts_by_name_and_skips_hidden_files(tmp_path):
    for name in ("02_b.ipynb", "01_a.ipynb", ".hidden.ipynb", "notes.md"):
        (tmp_path / name).write_text("{}")
    assert [p.name for p in notebooks.discover(tmp_path)] == ["01_a.ipynb", "02_b.ipynb"]


def test_cache_key_follows_the_notebook_and_the_package(tmp_path):
    nb = write(tmp_path / "a.ipynb", "1 + 1")
    fingerprint = notebooks.package_fingerprint()
    key = notebooks.cache_key(nb, fingerprint)
    assert notebooks.cache_key(nb, fingerprint) == key
    assert notebooks.cache_key(nb, fingerprint + b"changed source") != key
    write(nb, "1 + 2")
    assert notebooks.cache_key(nb, fingerprint) != key


def test_package_fingerprint_reads_every_source_file(monkeypatch, tmp_path):
    package = tmp_path / "cubic_curves"
    package.mkdir()
    (package / "__init__.py").write_text("x = 1\n")
    spec = importlib.util.spec_from_file_location(
        "cubic_curves", package / "__init__.py", submodule_search_locations=[str(package)]
    )
    monkeypatch.setattr(notebooks.importlib.util, "find_spec", lambda name: spec)
    before = notebooks.package_fingerprint()
    (package / "numeric.py").write_text("y = 2\n")
    assert notebooks.package_fingerprint() != before


def test_widget_views_finds_a_displayed_widget():
    nb = nbformat.v4.new_notebook()
    view = {"application/vnd.jupyter.widget-view+json": {"model_id": "x"}, "text/plain": "w"}
    nb.cells = [
        nbformat.v4.new_code_cell("1", outputs=[nbformat.v4.new_output("execute_result", {})]),
        nbformat.v4.new_code_cell("w", outputs=[nbformat.v4.new_output("display_data", view)]),
    ]
    assert notebooks.widget_views(nb) == [1]


def test_executes_once_and_then_reuses_the_cache(tmp_path, monkeypatch):
    nb = write(tmp_path / "01_sum.ipynb", "print(2 + 2)")
    cache = tmp_path / "cache"
    (run,) = notebooks.executed([nb], cache).values()
    outputs = nbformat.read(run, as_version=4).cells[0].outputs
    assert [o.get("text") for o in outputs] == ["4\n"]

    async def must_not_run(*args):
        raise AssertionError("executed again although nothing changed")

    monkeypatch.setattr(notebooks, "_execute", must_not_run)
    assert list(notebooks.executed([nb], cache).values()) == [run]


def test_two_asking_at_once_for_one_notebook_run_it_once(tmp_path):
    # The site's build and a notebook test, on two workers, want the same notebook.
    runs = tmp_path / "runs.txt"
    nb = write(tmp_path / "05_once.ipynb", f"open({str(runs)!r}, 'a').write('ran\\n')")
    cache = tmp_path / "cache"
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        asked = [pool.submit(notebooks.executed, [nb], cache) for _ in range(2)]
        copies = [future.result() for future in asked]
    assert copies[0] == copies[1]
    assert runs.read_text() == "ran\n"


def test_the_pre_build_step_executes_a_folder_into_the_cache_the_build_reads(
    tmp_path, capsys, monkeypatch
):
    folder = tmp_path / "notebooks"
    folder.mkdir()
    nb = write(folder / "01_sum.ipynb", "print(3 * 3)")
    cache = tmp_path / "cache"
    assert notebooks.main([str(folder), "--cache", str(cache)]) == 0
    (page,) = cache.glob("01_sum-*.page.ipynb")
    assert capsys.readouterr().out == f"{nb} -> {page}\n"
    assert nbformat.read(page, as_version=4).cells[0].outputs[0]["text"] == "9\n"

    async def must_not_run(*args):
        raise AssertionError("the build executed again what the pre-build step had cached")

    monkeypatch.setattr(notebooks, "_execute", must_not_run)
    assert notebooks.pages([nb], cache) == {nb: page}


def test_a_failing_cell_fails_the_build(tmp_path):
    nb = write(tmp_path / "02_error.ipynb", "1 / 0")
    with pytest.raises(PluginError, match="02_error.ipynb failed to execute"):
        notebooks.executed([nb], tmp_path / "cache")
    assert not list((tmp_path / "cache").glob("*.ipynb"))


def test_a_live_widget_fails_the_build(tmp_path):
    nb = write(tmp_path / "03_slider.ipynb", "import ipywidgets\nipywidgets.IntSlider()")
    dead = r"03_slider.ipynb: cells \[0\] display interactive widgets that are not live figures"
    with pytest.raises(PluginError, match=dead):
        notebooks.pages([nb], tmp_path / "cache")


def test_unused_executions_are_removed_after_an_hour(tmp_path):
    cache = tmp_path / "cache"
    nb = write(tmp_path / "04_old.ipynb", "2 + 2")
    (current,) = notebooks.executed([nb], cache).values()
    old, recent = cache / "04_old-0000.ipynb", cache / "04_old-1111.ipynb"
    old.write_text("{}")
    recent.write_text("{}")
    os.utime(old, (0, 0))
    notebooks.executed([nb], cache)
    assert sorted(cache.glob("*.ipynb")) == sorted([current, recent])


# ---------------------------------------------------------------------- performance hook

RESULTS = {
    "date": "2026-01-01",
    "python": "3.12.0",
    "tangents": [
        {"n": 10000, "ours_s": 3.0e-4, "scipy_s": 1.5e-3, "ratio": 0.2},
        {"n": 1000, "ours_s": 4.0e-5, "scipy_s": 2.0e-4, "ratio": 0.2},
    ],
    "slider": {"app": "NaturalSplineApp", "median_ms": 12.5, "samples": 50},
    "memory": [{"n": 1000, "megabytes": 1.5}],
}


def test_every_section_becomes_a_table_and_run_facts_are_not_a_section():
    sections = performance.sections(RESULTS)
    assert list(sections) == ["tangents", "slider", "memory"]
    text = performance.markdown(RESULTS)
    assert "date 2026-01-01, python 3.12.0" in text
    assert "| n | cubic-curves | SciPy | ratio (ours / SciPy) |" in text
    assert "| 10 000 | 300 µs | 1.5 ms | 0.20× |" in text
    assert "| `NaturalSplineApp` | 12.5 ms | 50 |" in text
    assert "## Memory" in text and "| 1 000 | 1.5 |" in text
    # Only the section with times over n gets a figure.
    assert text.count("![") == 1 and "(assets/benchmarks/tangents.png)" in text


@pytest.mark.parametrize(
    ("seconds", "text"), [(2.5, "2.5 s"), (0.0425, "42.5 ms"), (3.7e-5, "37 µs"), (5e-9, "5 ns")]
)
def test_times_get_a_readable_unit(seconds, text):
    assert performance.seconds(seconds) == text


def test_figures_are_pngs_with_one_line_per_timed_column():
    import matplotlib.image

    assert performance.series(RESULTS["tangents"]) == {
        "ours_s": ([1000, 10000], [4.0e-5, 3.0e-4]),
        "scipy_s": ([1000, 10000], [2.0e-4, 1.5e-3]),
    }
    (path, png), *rest = performance.figures(RESULTS).items()
    assert path == "assets/benchmarks/tangents.png" and rest == []
    height, width, _ = matplotlib.image.imread(io.BytesIO(png), format="png").shape
    assert width > 600 and height > 300
