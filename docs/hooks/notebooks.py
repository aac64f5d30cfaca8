"""MkDocs hook: the site's lecture pages are the notebooks, executed, never a copy of their text.

* ``nav``: the entry ``notebooks/*.ipynb`` becomes every notebook in ``notebooks/``, in
  lecture order (their numbered names), so a new notebook appears without editing anything.
* Files: each notebook is executed headless and handed to mkdocs-jupyter as
  ``notebooks/<name>.ipynb``, the path the docstrings link to. Any widget other than a live
  figure fails the build: a page cannot run it, so it would be a dead control.
* Live figures: an output of a `cubic_curves.figures` app carries, beside its widget view,
  a small bundle (app, topic, state, alt text). It becomes the figure's element,
  ``<div data-cubic-figure=… lang=… data-app=… data-state=…>``, with a ``<noscript>``
  picture drawn from that state (its alt text in the figure's language); the widget view is
  dropped. The page's ``site.js`` (copied with
  the rest of the figures' browser code from the package into ``assets/figures/``, the one
  source of truth) mounts the same live figure as JupyterLab shows, without a kernel.
* Cache: an executed notebook is kept in ``.cache/site-notebooks/`` under a key hashed
  from the notebook, every source file of ``cubic_curves`` and the versions of the
  libraries that draw and compute; only a changed key executes again (several at once, and
  never the same one twice at once). Beside it is the copy its page is built from.
  Executions unused for an hour are removed. The notebook tests read their outputs from the
  same cache (tests/support/notebooks.py), so a notebook runs once for the tests and the site.
* Pages: a stray copy of the code-cell CSS that mkdocs-jupyter leaves at the end of each
  notebook page is removed.

``extra.notebooks`` in the config (the Danish edition's ``notebooks/da``) or else
``CUBIC_CURVES_SITE_NOTEBOOKS`` points the hook at another folder of notebooks (the site
tests use it); ``CUBIC_CURVES_SITE_CACHE`` at another cache folder.

The execution is also a pre-build step of its own, for any generator (``make site`` runs it
first; a generator after MkDocs would read the executed copies from the cache)::

    python docs/hooks/notebooks.py [FOLDER ...] [--cache DIR]
"""

from __future__ import annotations

import argparse
import asyncio
import base64
import concurrent.futures
import contextlib
import copy
import fcntl
import fnmatch
import hashlib
import html
import importlib.metadata
import importlib.util
import json
import os
import platform
import re
import tempfile
import time
from pathlib import Path

import nbformat
from jupyter_client.manager import AsyncKernelManager
from mkdocs.exceptions import PluginError
from mkdocs.plugins import event_priority
from mkdocs.structure.files import File
from nbclient import NotebookClient

MOUNT = "notebooks"  # where the notebooks live from MkDocs' point of view
FIGURES = "assets/figures"  # where the figures' browser code lives on the site
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
# Their versions change what an executed notebook shows.
LIBRARIES = ("numpy", "scipy", "sympy", "matplotlib", "ipywidgets", "ipykernel", "nbclient")
CACHE_FORMAT = b"site-notebooks-v3"
CELL_TIMEOUT = 300  # seconds
STARTUP_TIMEOUT = 180  # seconds for a kernel to answer: several start at once on a busy machine
# mkdocs-jupyter 0.27 appends its code-cell CSS a second time (it is already at the top of
# the page) as an indented `<style>['…']</style>`, which the Markdown pass turns into a
# visible code block at the end of every notebook page.
STRAY_STYLE = re.compile(
    r'<div class="highlight"><pre><span></span><code>\s*&lt;style&gt;\s*\[.*?&lt;/style&gt;\s*'
    r"</code></pre></div>",
    re.S,
)
CACHE = Path(".cache") / "site-notebooks"  # from the project's root
KEEP_UNUSED = 3600  # seconds an unused execution stays in the cache (concurrent builds)


def _root(config) -> Path:
    return Path(config.config_file_path).resolve().parent


def _notebooks_dir(config) -> Path:
    # An edition's config may name its own folder (mkdocs.da.yml: `extra.notebooks: notebooks/da`).
    folder = config.extra.get("notebooks") or os.environ.get("CUBIC_CURVES_SITE_NOTEBOOKS")
    return _root(config) / folder if folder else _root(config) / "notebooks"


def cache_dir(root: Path) -> Path:
    """Where executed notebooks are kept for the project at ``root`` (its builds and tests)."""
    return Path(os.environ.get("CUBIC_CURVES_SITE_CACHE") or root / CACHE)


def discover(folder: Path) -> list[Path]:
    """The notebooks in ``folder``, sorted by name (numbered names = lecture order)."""
    return sorted(p for p in folder.glob("*.ipynb") if not p.name.startswith("."))


def package_fingerprint() -> bytes:
    """Every source file of ``cubic_curves`` and the drawing/computing libraries' versions."""
    spec = importlib.util.find_spec("cubic_curves")
    if spec is None or not spec.submodule_search_locations:
        raise PluginError("cubic_curves is not importable: install the project (make env)")
    package = Path(next(iter(spec.submodule_search_locations)))
    digest = hashlib.sha256(CACHE_FORMAT)
    digest.update(platform.python_version().encode())
    for name in LIBRARIES:
        digest.update(f"{name}={importlib.metadata.version(name)}".encode())
    for path in sorted(package.rglob("*.py")):
        digest.update(path.relative_to(package).as_posix().encode() + b"\0")
        digest.update(path.read_bytes() + b"\0")
    return digest.digest()


def cache_key(notebook: Path, fingerprint: bytes) -> str:
    """Key of one executed notebook: its bytes and the package's fingerprint."""
    digest = hashlib.sha256(fingerprint)
    digest.update(notebook.read_bytes())
    return digest.hexdigest()[:20]


def figure_html(bundle: dict) -> str:
    """The live figure's element for a figure bundle, with its picture for readers without JS."""
    from cubic_curves.figures.base import png_of

    picture = base64.b64encode(png_of(bundle)).decode("ascii")
    state = html.escape(json.dumps(bundle["state"], separators=(",", ":")), quote=True)
    return (
        f'<div class="cubic-figure" data-cubic-figure="{html.escape(bundle["topic"])}" '
        f'lang="{html.escape(bundle["state"]["language"])}" '
        f'data-app="{html.escape(bundle["app"])}" data-state="{state}">'
        f'<noscript><img alt="{html.escape(bundle["alt"], quote=True)}" '
        f'src="data:image/png;base64,{picture}"></noscript></div>'
    )


def live_figures(nb) -> int:
    """Turn every figure output into its element (the widget view goes); return how many."""
    from cubic_curves.figures import FIGURE_MIME

    count = 0
    for cell in nb.cells:
        for output in cell.get("outputs", []) if cell.cell_type == "code" else []:
            if FIGURE_MIME in output.get("data", {}):
                output["data"] = {"text/html": figure_html(output["data"][FIGURE_MIME])}
                output["metadata"] = {}
                count += 1
    return count


def widget_views(nb) -> list[int]:
    """Indices of code cells whose outputs display an interactive widget."""
    return [
        index
        for index, cell in enumerate(nb.cells)
        if cell.cell_type == "code"
        and any(WIDGET_VIEW in output.get("data", {}) for output in cell.get("outputs", []))
    ]


async def execute(nb: nbformat.NotebookNode, folder: Path) -> None:
    """Run ``nb`` top to bottom in a fresh kernel working in ``folder``: the project's one
    runner (the site, the notebook tests and `make bench` all run notebooks through it).
    A cell that raises raises here, with its traceback."""
    with tempfile.TemporaryDirectory() as sockets:
        # Local sockets, not TCP on loopback: no port to find, nothing sent in the clear.
        kernel = AsyncKernelManager(
            kernel_name="python3", transport="ipc", ip=str(Path(sockets) / "kernel")
        )
        client = NotebookClient(
            nb,
            km=kernel,
            timeout=CELL_TIMEOUT,
            startup_timeout=STARTUP_TIMEOUT,
            allow_errors=False,
            resources={"metadata": {"path": str(folder)}},
        )
        try:
            await client.async_execute()
        finally:  # nbclient stops only the kernels it started itself
            if kernel.has_kernel:
                await kernel.shutdown_kernel(now=True)


def run_to_end(coroutine):
    """Run ``coroutine`` from synchronous code, in a thread of its own: the caller may already
    run an event loop (a test worker that drives Chromium through Playwright does), and
    asyncio.run refuses to nest in one."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=1) as thread:
        return thread.submit(lambda: asyncio.run(coroutine)).result()


def _write(nb: nbformat.NotebookNode, target: Path) -> None:
    partial = target.with_suffix(f".{os.getpid()}.tmp")
    nbformat.write(nb, partial)
    partial.replace(target)  # atomic: a concurrent reader never reads half a notebook


async def _execute(source: Path, target: Path, limit: asyncio.Semaphore) -> None:
    """Execute ``source`` into the cache as ``target``, unless another process just did."""
    async with limit:
        target.parent.mkdir(parents=True, exist_ok=True)
        with open(target.with_suffix(".lock"), "w") as lock:
            # One process runs a notebook at a time (the site's build and a notebook test,
            # each on its own worker); the other waits and reads what the first wrote.
            await asyncio.to_thread(fcntl.flock, lock, fcntl.LOCK_EX)
            if target.exists():
                return
            nb = nbformat.read(source, as_version=4)
            try:
                await execute(nb, source.parent)
            except Exception as error:  # the cell's traceback is in the message
                raise PluginError(f"{source.name} failed to execute:\n{error}") from error
            _write(nb, target)


def executed(notebooks: list[Path], cache: Path) -> dict[Path, Path]:
    """Map each notebook to its executed copy in ``cache``, executing only what changed."""
    fingerprint = package_fingerprint()
    result = {nb: cache / f"{nb.stem}-{cache_key(nb, fingerprint)}.ipynb" for nb in notebooks}
    stale = [(nb, out) for nb, out in result.items() if not out.exists()]
    if stale:

        async def run_all() -> None:
            limit = asyncio.Semaphore(max(1, min(len(stale), os.cpu_count() or 1)))
            await asyncio.gather(*(_execute(nb, out, limit) for nb, out in stale))

        run_to_end(run_all())
    now = time.time()
    for nb, out in result.items():
        os.utime(out)  # in use: a concurrent build's clean-up below leaves it alone
        for old in cache.glob(f"{nb.stem}-*"):
            # A run's page copy and lock go with it (name-key.ipynb, .page.ipynb, .lock).
            with contextlib.suppress(FileNotFoundError):  # another build removed it first
                if old.name.split(".")[0] != out.stem and now - old.stat().st_mtime > KEEP_UNUSED:
                    old.unlink()
    return result


def page_copy(source: Path, run: Path) -> Path:
    """The executed notebook ``run`` as its page shows it: each live figure its element, no
    widget state. Any other widget fails the build: a page cannot run it."""
    page = run.with_suffix(".page.ipynb")
    if not page.exists():
        nb = nbformat.read(run, as_version=4)
        live_figures(nb)
        cells = widget_views(nb)
        if cells:
            raise PluginError(
                f"{source.name}: cells {cells} display interactive widgets that are not live "
                "figures; a page cannot run them (use a cubic_curves.figures app or a picture)"
            )
        nb.metadata.pop("widgets", None)  # widget state would pull in a widget manager script
        _write(nb, page)
    os.utime(page)
    return page


def pages(notebooks: list[Path], cache: Path) -> dict[Path, Path]:
    """Map each notebook to the copy its page is built from, executing only what changed."""
    return {nb: page_copy(nb, run) for nb, run in executed(notebooks, cache).items()}


def expand_nav(items, names: list[str]):
    """Replace each ``notebooks/<glob>`` string in the nav by the matching notebook pages."""
    expanded = []
    for item in items:
        if isinstance(item, str) and item.startswith(f"{MOUNT}/") and "*" in item:
            expanded.extend(f"{MOUNT}/{n}" for n in names if fnmatch.fnmatch(f"{MOUNT}/{n}", item))
        elif isinstance(item, dict):
            expanded.append({key: _expand_value(value, names) for key, value in item.items()})
        else:
            expanded.append(item)
    return expanded


def _expand_value(value, names):
    if isinstance(value, list):
        return expand_nav(value, names)
    if isinstance(value, str) and value.startswith(f"{MOUNT}/") and "*" in value:
        return expand_nav([value], names)
    return value


def on_config(config):
    names = [p.name for p in discover(_notebooks_dir(config))]
    if config.nav:
        config.nav = expand_nav(copy.deepcopy(config.nav), names)
    return config


@event_priority(100)  # before mkdocs-jupyter's on_files, which turns .ipynb files into pages
def on_files(files, config):
    notebooks = discover(_notebooks_dir(config))
    for source, run in pages(notebooks, cache_dir(_root(config))).items():
        src_uri = f"{MOUNT}/{source.name}"
        if files.get_file_from_path(src_uri) is not None:
            raise PluginError(f"docs/{src_uri} would hide notebooks/{source.name}")
        files.append(File.generated(config, src_uri, abs_src_path=str(run)))
    from cubic_curves.figures.library import static_files

    for name, data in static_files().items():
        files.append(File.generated(config, f"{FIGURES}/{name}", content=data))
    return files


def on_page_content(html, page, config, files):
    if page.file.src_uri.startswith(f"{MOUNT}/") and page.file.src_uri.endswith(".ipynb"):
        return STRAY_STYLE.sub("", html)
    return html


def main(argv: list[str] | None = None) -> int:
    """The pre-build step: execute and cache each folder's notebooks as the build does."""
    root = Path(__file__).resolve().parents[2]
    parser = argparse.ArgumentParser(description=main.__doc__)
    parser.add_argument("folders", nargs="*", type=Path, default=[root / MOUNT])
    parser.add_argument("--cache", type=Path, default=cache_dir(root))
    args = parser.parse_args(argv)
    for folder in args.folders:
        for source, run in pages(discover(folder), args.cache).items():
            print(f"{source} -> {run}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
