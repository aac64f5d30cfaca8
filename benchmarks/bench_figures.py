"""Live figures in Chromium: from an input event to the pixels, on the site and in JupyterLab.

What a student feels is measured, not the Python side: the natural spline with 10 points (and,
reported, 100 and 1000) in headless Chromium (Debian's; every request to another host aborted)
driven by Playwright with real input — a mouse drag of the middle point in 4-pixel steps,
arrow keys on that point when focused, and a continuous drag at 60 events per second.

**One sample.** A listener on the window, in the capture phase (before the figure's own
handlers), notes the event's ``event.timeStamp`` (when the browser made the event from the
input) and the figure's ``data-state``. The figure handles the event synchronously, so the
listener's ``requestAnimationFrame`` callback sees the new state (a sample whose state did not
change is counted as ``unchanged``: the 10-point row must have none), and a message posted from
that callback is delivered after the frame has been drawn. The sample is the time from the
event to that message, ``performance.now() - event.timeStamp``: input to pixels, including the
wait for the frame that shows it. Pointer moves are dispatched at the start of a frame, keys at
once; either waits for the next frame to be painted.

**The steps.** The 30 measured drag steps and key presses are 40 ms apart plus a random part of
one frame (uniform, seeded): a hand's input arrives at any moment of a frame, while a fixed
pause would put every event at the same phase, a whole frame's wait or none. The continuous
drag sends 60 moves at 60 per second, each off the point's position (the first one too); its
``stop_ms`` is the last move's latency: how far behind the figure is when the pointer stops.

**Targets** (the 10-point row): median <= 16 ms and p90 <= 33 ms for drag steps and keys, no
unchanged sample, and the continuous drag at most two frames (33 ms) behind when it stops.

**Bounded.** Each row runs in a process of its own with a time budget (`ROW_BUDGET_S`, page
load, mount and measurement included); a row that does not finish reports that, with its
budget, instead of hanging the run. The load average of the machine is written beside each
row (``load_1min`` when it started): latencies on a busy machine are not a quiet one's.

**Where.** The site: notebook 03's page built by mkdocs (Material, MathJax, the figure's
scripts: the real page), its figure replaced by one of n points. JupyterLab: a local server
(loopback, token) and one notebook per size holding one figure of n points, run with Run All.
Page weights are the gzip sizes of what the site page loads and of the figure library.
"""

from __future__ import annotations

import gzip
import json
import math
import os
import random
import re
import secrets
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import nbformat
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # the project: tests.support.servers
sys.path.insert(0, str(ROOT / "docs" / "hooks"))

from tests.support.servers import chromium, free_port, running  # noqa: E402

SIZES = (10, 100, 1000)
STEPS = 30  # measured events per kind
FRAME_MS = 1000 / 60
PAUSE_MS = 40  # between measured steps, plus a random part of a frame
TARGETS = {"median_ms": 16.0, "p90_ms": 33.0, "stop_ms": 2 * FRAME_MS}
ROW_BUDGET_S = {"site": 150, "JupyterLab": 300}  # one row: load, mount, measure
FIGURE = '[data-cubic-figure="natural"]'
ERROR_LINE = re.compile(r"^[\w.]+(Error|Exception|Exit)\b")  # "playwright…TimeoutError: …"
PAGE = "notebooks/03_natural_spline"

HARNESS = """(selector) => {
  const root = document.querySelector(selector);
  window.latency = [];
  for (const type of ["pointermove", "keydown"]) {
    window.addEventListener(type, (event) => {
      if (type === "pointermove" && event.buttons === 0) return;  // only moves that drag
      const before = root.dataset.state;
      const start = event.timeStamp;
      requestAnimationFrame(() => {
        const changed = root.dataset.state !== before;
        const channel = new MessageChannel();
        channel.port1.onmessage = () =>
          window.latency.push({ type, ms: performance.now() - start, changed });
        channel.port2.postMessage(null);
      });
    }, true);
  }
}"""


def points(n: int) -> np.ndarray:
    """n points along a wave across the drawn area (0 … 6 wide, as the lecture's)."""
    x = np.linspace(0.0, 6.0, n)
    return np.column_stack([x, 2.0 + 1.5 * np.sin(2.0 * x)])


def summary(samples: list[dict]) -> dict:
    times = sorted(sample["ms"] for sample in samples)
    return {
        "median_ms": statistics.median(times),
        "p90_ms": times[math.ceil(0.9 * len(times)) - 1],
        "max_ms": times[-1],
        "samples": len(times),
        "unchanged": sum(not sample["changed"] for sample in samples),
    }


def drain(page, count: int, timeout: float = 10.0) -> list[dict]:
    deadline = time.monotonic() + timeout
    while page.evaluate("window.latency.length") < count and time.monotonic() < deadline:
        page.wait_for_timeout(20)
    return page.evaluate("window.latency.splice(0)")


def measure(page, root, rng: random.Random) -> dict:
    """Drag, keys and a continuous drag on the figure's middle point: one row of results."""
    page.evaluate(HARNESS, FIGURE)
    middle = root.locator("[data-point]").count() // 2
    target = root.locator(f'[data-point="{middle}"]')
    target.scroll_into_view_if_needed()
    box = target.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    pause = lambda: page.wait_for_timeout(PAUSE_MS + rng.uniform(0, FRAME_MS))  # noqa: E731
    page.mouse.move(x, y)
    page.mouse.down()
    for step in range(STEPS):  # 4-px steps, each measured alone
        page.mouse.move(x + 4 * (step % 2 + 1), y - 4 * (step % 2 + 1))
        pause()
    page.mouse.up()
    drag = drain(page, STEPS)
    target.focus()
    for step in range(STEPS):
        page.keyboard.press("ArrowUp" if step % 2 else "ArrowDown")
        pause()
    keys = drain(page, STEPS)
    box = target.bounding_box()  # where the keys left it
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    start = time.perf_counter()
    for step in range(2 * STEPS):  # 60 events/s, as fast as a hand moves; never onto the point
        page.mouse.move(x + 2 * (step % 20 + 1), y - 2 * (step % 20 + 1))
        wait = start + (step + 1) / 60 - time.perf_counter()
        if wait > 0:
            time.sleep(wait)
    page.mouse.up()
    continuous = drain(page, 2 * STEPS)
    return {
        "drag": summary(drag),
        "key": summary(keys),
        "continuous": {**summary(continuous), "stop_ms": continuous[-1]["ms"]},
    }


def flatten(where: str, n: int, measured: dict) -> dict:
    flat = {"where": where, "n": n}
    for kind in ("drag", "key", "continuous"):
        for key, value in measured[kind].items():
            flat[f"{kind}_{key}"] = round(value, 2) if isinstance(value, float) else value
    return flat


def within_target(row: dict) -> bool:
    kinds = ("drag", "key")
    return (
        "error" not in row
        and all(row[f"{k}_median_ms"] <= TARGETS["median_ms"] for k in kinds)
        and all(row[f"{k}_p90_ms"] <= TARGETS["p90_ms"] for k in kinds)
        and row["continuous_stop_ms"] <= TARGETS["stop_ms"]
        and all(row[f"{k}_unchanged"] == 0 for k in (*kinds, "continuous"))
    )


# ------------------------------------------------------------ one row, in its own process


def local_only(context, base: str) -> None:
    context.route("**/*", lambda r: r.continue_() if r.request.url.startswith(base) else r.abort())


def site_row(n: int, base: str) -> dict:
    with chromium() as browser:
        context = browser.new_context(viewport={"width": 1280, "height": 900})
        local_only(context, base)
        page = context.new_page()
        page.goto(f"{base}{PAGE}/bench-{n}.html", wait_until="load")
        page.evaluate("globalThis.cubicFigures.then(() => true)")
        page.wait_for_timeout(1000)  # MathJax's fonts and the rest of the page
        return flatten("site", n, measure(page, page.locator(FIGURE), random.Random(n)))


def lab_row(n: int, url: str) -> dict:
    from support.lab import RUN_ALL

    base = url.split("/lab/")[0]
    with chromium() as browser:
        context = browser.new_context(viewport={"width": 1280, "height": 900})
        local_only(context, base)
        page = context.new_page()
        page.goto(url, wait_until="domcontentloaded")
        page.wait_for_function("() => window.jupyterapp !== undefined", timeout=0)
        notebook = page.locator(f"#{page.evaluate(RUN_ALL)}")
        root = notebook.locator(FIGURE)
        root.locator(f'[data-point="{n - 1}"]').wait_for(state="attached", timeout=0)
        return flatten("JupyterLab", n, measure(page, root, random.Random(n)))


def run_row(where: str, n: int, url: str) -> dict:
    """One row in a process of its own, stopped at its budget (then the row says so)."""
    budget = ROW_BUDGET_S[where]
    load = round(os.getloadavg()[0], 2)
    command = [sys.executable, __file__, "--row", where, str(n), url]
    # Its own process group: at the budget the row goes with its browser and driver.
    process = subprocess.Popen(
        command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )
    try:
        out, err = process.communicate(timeout=budget)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.communicate()
        row = {"where": where, "n": n, "error": f"did not finish within its {budget} s budget"}
    else:
        lines = out.strip().splitlines()
        if process.returncode == 0 and lines:
            row = json.loads(lines[-1])
        else:  # the exception's own line says what went wrong (a table cell holds one line)
            said = [line for line in (err or out).splitlines() if ERROR_LINE.match(line)]
            row = {"where": where, "n": n, "error": (said or ["no output"])[-1][:300]}
    row["load_1min"] = load
    if n == SIZES[0]:
        row["within_target"] = within_target(row)
    print(f"  {row}", flush=True)
    return row


# --------------------------------------------------------------------------- the site


def build_page(folder: Path) -> Path:
    """Notebook 03's page, built by mkdocs as for the site (other notebooks left out)."""
    notebooks = folder / "notebooks"
    notebooks.mkdir()
    shutil.copy(ROOT / "notebooks" / "03_natural_spline.ipynb", notebooks)
    site = folder / "site"
    env = {**os.environ, "CUBIC_CURVES_SITE_NOTEBOOKS": str(notebooks), "NO_MKDOCS_2_WARNING": "1"}
    subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--no-strict", "-q", "-d", str(site)],
        cwd=ROOT, env=env, check=True, capture_output=True,
    )  # fmt: skip
    return site


def figure_pages(site: Path) -> None:
    """The page once per size, its figure replaced by one of n points (the hook's element)."""
    import notebooks as hook  # docs/hooks/notebooks.py
    from cubic_curves.figures import NaturalSplineApp

    page = (site / PAGE / "index.html").read_text(encoding="utf-8")
    element = re.compile(r'<div class="cubic-figure".*?</noscript></div>', re.S)
    assert len(element.findall(page)) == 1, "notebook 03's page has one live figure"
    for n in SIZES:
        app = NaturalSplineApp(points(n))
        html = element.sub(lambda _: hook.figure_html(app.bundle()), page)  # noqa: B023
        (site / PAGE / f"bench-{n}.html").write_text(html, encoding="utf-8")
        app.close()


def gzip_kb(data: bytes) -> float:
    return len(gzip.compress(data, 9)) / 1024


def page_weight(base: str) -> float:
    """KB (gzip) of what the site's 10-point page loads (every response's body)."""
    with chromium() as browser:
        page = browser.new_page()
        loaded: list = []
        page.on("response", loaded.append)
        page.goto(f"{base}{PAGE}/bench-{SIZES[0]}.html", wait_until="load")
        page.evaluate("globalThis.cubicFigures.then(() => true)")
        page.wait_for_timeout(1000)

        def body(response) -> bytes:
            try:
                return response.body()
            except Exception:  # noqa: BLE001 - Playwright has no body for redirects
                return b""

        return round(sum(gzip_kb(body(r)) for r in loaded), 1)


def bench_site(folder: Path) -> tuple[list[dict], float]:
    site = build_page(folder)
    figure_pages(site)
    port = free_port()
    base = f"http://127.0.0.1:{port}/"
    server = [sys.executable, "-m", "http.server", str(port), "--bind", "127.0.0.1"]
    with running([*server, "--directory", str(site)], base):
        weight = page_weight(base)
        rows = [run_row("site", n, base) for n in SIZES]
    return rows, weight


# ------------------------------------------------------------------------- JupyterLab


def bench_notebook(n: int) -> nbformat.NotebookNode:
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3"}
    x = f"np.linspace(0.0, 6.0, {n})"
    imports = "import numpy as np\nfrom cubic_curves.figures import NaturalSplineApp"
    nb.cells = [
        nbformat.v4.new_code_cell(imports),
        nbformat.v4.new_code_cell(
            f"NaturalSplineApp(np.column_stack([{x}, 2.0 + 1.5 * np.sin(2.0 * {x})]))"
        ),
    ]  # fmt: skip
    return nb


def stop_kernels(base: str, token: str) -> None:
    """Shut down every kernel of the bench's server (a row stopped at its budget leaves one)."""
    headers = {"Authorization": f"token {token}"}
    with urllib.request.urlopen(
        urllib.request.Request(f"{base}/api/kernels", headers=headers)
    ) as r:
        kernels = json.load(r)
    for kernel in kernels:
        request = urllib.request.Request(
            f"{base}/api/kernels/{kernel['id']}", method="DELETE", headers=headers
        )
        urllib.request.urlopen(request).close()


def bench_lab(folder: Path) -> list[dict]:
    from support.lab import JUPYTER, SETTINGS

    root = folder / "lab"
    root.mkdir()
    for n in SIZES:
        nbformat.write(bench_notebook(n), root / f"bench-{n}.ipynb")
    settings = folder / "settings"
    for name, values in SETTINGS.items():
        (settings / name).parent.mkdir(parents=True, exist_ok=True)
        (settings / name).write_text(json.dumps(values))
    port, token = free_port(), secrets.token_hex(16)
    command = [
        str(JUPYTER), "lab", "--no-browser", "--ip=127.0.0.1", f"--port={port}",
        f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={root}",
        "--LabApp.expose_app_in_browser=True", "--ServerApp.open_browser=False",
    ]  # fmt: skip
    if os.geteuid() == 0:
        command.append("--allow-root")
    env = {
        "JUPYTERLAB_SETTINGS_DIR": str(settings),
        "JUPYTERLAB_WORKSPACES_DIR": str(folder / "workspaces"),
        "JUPYTER_RUNTIME_DIR": str(folder / "runtime"),
    }
    base = f"http://127.0.0.1:{port}"
    rows = []
    with running(command, f"{base}/api/status", env=env, log=folder / "lab.log", timeout=90):
        for n in SIZES:
            url = f"{base}/lab/workspaces/bench-{n}/tree/bench-{n}.ipynb?token={token}"
            rows.append(run_row("JupyterLab", n, url))
            stop_kernels(base, token)
    return rows


def main() -> list[dict]:
    """Measure on notebook 03's built page and in JupyterLab; print; one row per place and n."""
    from cubic_curves.figures.library import library_sources

    library_kb = round(sum(gzip_kb(data) for data in library_sources().values()), 1)
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        rows, weight = bench_site(folder)
        rows += bench_lab(folder)
    print(f"figures: library {library_kb} KB gzip, notebook 03's page {weight} KB")
    print(
        "  where        n  load   drag median/p90   key median/p90   continuous p90, at stop [ms]"
    )
    for r in rows:
        if "error" in r:
            print(f"  {r['where']:10s} {r['n']:5d}  {r['load_1min']:4.2f}   {r['error']}")
            continue
        print(
            f"  {r['where']:10s} {r['n']:5d}  {r['load_1min']:4.2f}"
            f"   {r['drag_median_ms']:5.1f} / {r['drag_p90_ms']:5.1f}"
            f"    {r['key_median_ms']:5.1f} / {r['key_p90_ms']:5.1f}"
            f"    {r['continuous_p90_ms']:6.1f}, {r['continuous_stop_ms']:6.1f}"
        )
    for r in rows:  # the weights beside each row: a page of n points, the library it loads
        r["library_kb_gzip"] = library_kb
        r["page_kb_gzip"] = weight if r["where"] == "site" else None
    return rows


if __name__ == "__main__":
    if sys.argv[1:2] == ["--row"]:  # one row, in the process run_row started
        where, n, url = sys.argv[2], int(sys.argv[3]), sys.argv[4]
        print(json.dumps((site_row if where == "site" else lab_row)(n, url)))
    else:
        main()
