"""A class at once on the local hub: N students log in and run notebook 03 together.

For N = 5, 10 and 20 a fresh hub is started as ``make hub`` starts it (127.0.0.1, the
course repository pulled by nbgitpuller into a home per student) and all N students start
at the same moment. Two of them are real browsers (Chromium, a context each); the others
drive the same steps over JupyterHub's HTTP API and the kernel's websocket, because twenty
Chromiums on two cores would measure the browsers, not the hub.

Per student, measured how:

- **first figure** (s): from the student's login request to notebook 03's live figure.
  Over HTTP: log in with the form, start the server, pull, open a kernel as JupyterLab does
  (a session), run the code cells in order; the figure is there when the kernel's display
  of it (its MIME bundle) arrives. In Chromium: open the link, log in, JupyterLab shows
  notebook 01; open notebook 03, Run All; the figure is there when its points are in the
  page (a MutationObserver notes the time).
- **server, kernel RSS** (MB): of the student's single-user server and of their kernels
  (JupyterLab in the browser opens one for notebook 01 too), after the run.
- **start CPU** (s): user + system time the server and kernels used up to then.
- **drag CPU** (ms): the kernel's CPU time over one drag of a point. Over HTTP: the 60
  updates of ``points`` the figure sends during one second of dragging (one per animation
  frame); in Chromium: the mouse drags the first point over 30 steps.

Per class: p50/p90 of the first figure, failures (any step that raised or timed out; a
class with one fails its row), and the peak of the summed RSS of the hub, the proxy and
every server and kernel, sampled every half second.
"""

from __future__ import annotations

import shutil
import statistics
import sys
import tempfile
import threading
import time
import traceback
from pathlib import Path

import numpy as np
import psutil

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "hub"))
sys.path.insert(0, str(HERE.parent))  # the project: tests.support.servers
from classroom import (  # noqa: E402
    FIGURE,
    NOTEBOOK_03,
    TARGET,
    BrowserStudent,
    Hub,
    Student,
    code_cells,
    course_repo,
    shows_figure,
)

from tests.support.servers import chromium  # noqa: E402

CLASSES = (5, 10, 20)
IN_BROWSER = 2  # students per class in Chromium; the others over HTTP
DRAG_FRAMES = 60  # one second of dragging at one update per animation frame
CLASS_TIMEOUT = 600.0  # seconds for a whole class to reach its figures
MB = 2**20
# Notes when the figure's points first appear in the page (the clock of this machine).
FIGURE_CLOCK = f"""
new MutationObserver((_, observer) => {{
    if (document.querySelector('{FIGURE} [data-point]')) {{
        window.figureAt = Date.now();
        observer.disconnect();
    }}
}}).observe(document, {{ childList: true, subtree: true }});
"""


def cpu_seconds(processes: list[psutil.Process]) -> float:
    total = 0.0
    for process in processes:
        times = process.cpu_times()
        total += times.user + times.system
    return total


def resources(hub: Hub, name: str) -> dict:
    server = hub.server_process(name)
    kernels = hub.kernel_processes(name)
    return {
        "server_rss_mb": server.memory_info().rss / MB,
        "kernel_rss_mb": sum(k.memory_info().rss for k in kernels) / MB,
        "kernels": len(kernels),
        "start_cpu_s": cpu_seconds([server, *kernels]),
    }


def over_http(hub: Hub, name: str, start: threading.Barrier) -> dict:
    """One student over HTTP: login to first figure, resources, one drag's kernel CPU."""
    student = Student(hub, name)
    path = f"{TARGET}/{NOTEBOOK_03}"
    start.wait()
    begun = time.perf_counter()
    student.log_in()
    student.start_server()
    if student.pull()[-1]["phase"] != "finished":
        raise RuntimeError(f"{name}: nbgitpuller did not finish")
    kernel = student.open_kernel(path)
    try:
        figure_at = None
        for code in code_cells(student.contents(path)["content"]):
            outputs = kernel.execute(code)
            if figure_at is None and shows_figure(outputs):
                figure_at = min(m["received"] for m in outputs)
        if figure_at is None:
            raise RuntimeError(f"{name}: notebook 03 showed no figure")
        row = {"student": name, "via": "HTTP", "first_figure_s": figure_at - begun}
        row.update(resources(hub, name))
        model = kernel.model_with("points")
        points = [list(point) for point in kernel.comms[model]["points"]]
        process = hub.kernel_process(name, kernel.id)
        before = cpu_seconds([process])
        for frame in range(DRAG_FRAMES):
            points[1][0] += 0.01 if frame % 2 == 0 else -0.005
            kernel.update(model, {"points": points})
        kernel.wait_idle()
        row["drag_cpu_ms"] = 1e3 * (cpu_seconds([process]) - before)
        return row
    finally:
        kernel.close()


def in_browsers(hub: Hub, browser, names: list[str], start: threading.Barrier) -> list[dict]:
    """Students in Chromium, side by side in this thread (Playwright's sync API is one)."""
    students = [BrowserStudent(hub, browser, name) for name in names]
    try:
        for student in students:
            student.context.add_init_script(FIGURE_CLOCK)
        start.wait()
        begun = {}
        for student in students:
            begun[student.name] = time.time()
            student.open_link()
        for student in students:
            student.wait_for_lab("01_hermite_segment.ipynb")
            student.start_notebook_03()
        rows = []
        for student in students:
            student.wait_for_figure()
            shown = student.page.evaluate("() => window.figureAt") / 1e3
            row = {"student": student.name, "via": "Chromium"}
            row["first_figure_s"] = shown - begun[student.name]
            row.update(resources(hub, student.name))
            row["drag_cpu_ms"] = 1e3 * drag_in_browser(hub, student)
            if student.errors:
                raise RuntimeError(f"{student.name}: errors in the page: {student.errors}")
            rows.append(row)
        return rows
    finally:
        for student in students:
            student.close()


def drag_in_browser(hub: Hub, student: BrowserStudent) -> float:
    """Drag the figure's first point with the mouse; the kernel CPU seconds it cost."""
    process = hub.kernel_process(student.name, student.kernel_id())
    point = student.page.locator(f"{FIGURE} [data-point]").first
    point.scroll_into_view_if_needed()
    box = point.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    before_state = student.figure_state()
    before = cpu_seconds([process])
    student.page.mouse.move(x, y)
    student.page.mouse.down()
    student.page.mouse.move(x + 60, y - 30, steps=30)
    student.page.mouse.up()
    student.page.wait_for_timeout(1000)  # the last updates reach the kernel
    cost = cpu_seconds([process]) - before
    if student.figure_state() == before_state:
        raise RuntimeError(f"{student.name}: the drag left the figure as it was")
    return cost


class Sampler(threading.Thread):
    """The summed RSS of everything the hub runs, every half second; its peak."""

    def __init__(self, hub: Hub):
        super().__init__(daemon=True)
        self.hub, self.peak, self.done = hub, 0.0, threading.Event()

    def run(self) -> None:
        while not self.done.wait(0.5):
            total = 0
            try:
                for process in self.hub.processes():
                    total += process.memory_info().rss
            except psutil.Error:  # a process ended while it was read: the next sample counts
                continue
            self.peak = max(self.peak, total / MB)


def one_class(n: int, folder: Path, repo: Path, browser) -> tuple[dict, list[dict]]:
    hub = Hub(folder / f"hub-{n}", repo.as_uri())
    names = [f"student{i:02d}" for i in range(n)]
    browser_names, http_names = names[:IN_BROWSER], names[IN_BROWSER:]
    rows, failures = [], []
    start = threading.Barrier(len(http_names) + 1, timeout=300)  # everyone at once
    try:
        hub.start()
        for name in browser_names:
            hub.prepare_home(name)
        hub_rss = sum(p.memory_info().rss for p in hub.processes()) / MB
        sampler = Sampler(hub)
        sampler.start()

        def work(name: str) -> None:
            try:
                rows.append(over_http(hub, name, start))
            except Exception as error:  # a failure of the class, reported, not raised
                failures.append(f"{name}: {short(error)}")

        threads = [threading.Thread(target=work, args=(name,), daemon=True) for name in http_names]
        for thread in threads:
            thread.start()
        try:
            rows.extend(in_browsers(hub, browser, browser_names, start))
        except Exception as error:
            failures.append(f"students in Chromium: {short(error)}")
        deadline = time.monotonic() + CLASS_TIMEOUT
        for thread in threads:
            thread.join(timeout=max(0.0, deadline - time.monotonic()))
        late = [thread.name for thread in threads if thread.is_alive()]
        failures += [f"{name}: still running after {CLASS_TIMEOUT:g} s" for name in late]
        sampler.done.set()
        sampler.join()
    finally:
        hub.stop()
    if failures:  # the hub's log (its servers' too) says why; the class's folder goes
        kept = Path(tempfile.gettempdir()) / f"cubic-curves-bench-hub-{n}-{int(time.time())}.log"
        shutil.copy(hub.log, kept)
        print(f"  the hub's log, with its servers' and proxy's, is kept: {kept}")
    firsts = [row["first_figure_s"] for row in rows] or [float("nan")]
    students = [row["server_rss_mb"] + row["kernel_rss_mb"] for row in rows] or [float("nan")]
    summary = {
        "n": n,
        "in_browser": len(browser_names),
        "first_figure_p50_s": float(np.percentile(firsts, 50)),
        "first_figure_p90_s": float(np.percentile(firsts, 90)),
        "first_figure_max_s": max(firsts),
        "failures": len(failures),
        "server_rss_mb": median(rows, "server_rss_mb"),
        "kernel_rss_mb": median(rows, "kernel_rss_mb"),
        "student_rss_max_mb": max(students),
        "start_cpu_s": median(rows, "start_cpu_s"),
        "drag_cpu_ms": median(rows, "drag_cpu_ms"),
        "drag_cpu_max_ms": max((row["drag_cpu_ms"] for row in rows), default=float("nan")),
        "hub_rss_mb": hub_rss,
        "peak_rss_mb": sampler.peak,
        "within_target": not failures,
    }
    for failure in failures:
        print(f"  FAILED {failure}")
    return summary, rows


def short(error: Exception) -> str:
    """The error and where it was raised, in one line (a message can hold a whole file)."""
    where = traceback.extract_tb(error.__traceback__)[-1]
    place = f"{Path(where.filename).name}:{where.lineno}"
    return f"{type(error).__name__} at {place}: {str(error)[:300]}"


def median(rows: list[dict], key: str) -> float:
    return statistics.median(row[key] for row in rows) if rows else float("nan")


def main(classes: tuple[int, ...] = CLASSES) -> list[dict]:
    """Every class size in turn; print each student and each class; return a row per class."""
    summaries = []
    with tempfile.TemporaryDirectory() as folder, chromium() as browser:
        repo = course_repo(Path(folder) / "course")
        for n in classes:
            summary, rows = one_class(n, Path(folder), repo, browser)
            for row in sorted(rows, key=lambda row: row["student"]):
                print(
                    f"  N={n:<3d} {row['student']} ({row['via']:8s}) first figure "
                    f"{row['first_figure_s']:5.1f} s, server {row['server_rss_mb']:4.0f} MB, "
                    f"kernels {row['kernel_rss_mb']:4.0f} MB ({row['kernels']}), start CPU "
                    f"{row['start_cpu_s']:4.1f} s, drag CPU {row['drag_cpu_ms']:4.0f} ms"
                )
            print(
                f"hub: {n} students at once: first figure p50 "
                f"{summary['first_figure_p50_s']:.1f} s, "
                f"p90 {summary['first_figure_p90_s']:.1f} s; {summary['failures']} failures; "
                f"peak {summary['peak_rss_mb']:.0f} MB for the hub, proxy, servers and kernels"
            )
            summaries.append(summary)
    return summaries


if __name__ == "__main__":
    main(tuple(int(n) for n in sys.argv[1:]) or CLASSES)  # e.g. `bench_hub.py 3`: one small class
