"""Rehearsal of a class on the local hub (`make hub`), and the faults a class meets there.

The hub is started as ``make hub`` starts it (``hub/launch.py``, 127.0.0.1, a free port,
one shared password) with its homes in a temporary folder; the course is a small git
repository made here from the notebooks, so that a test can commit an update to it. Three
students, each in a Chromium context of their own, follow the nbgitpuller link at once, log
in, run notebook 03 and move its figure with the keyboard (its DOM contract: the root
``[data-cubic-figure]`` publishes ``data-state``, its points are focusable).

Then the faults, on the same hub: a kernel killed mid-session comes back with a clear
message and the notebook intact; a link opened twice at once makes one copy; Ctrl-C stops
every server and kernel, and the hub started again has lost no saved work (last: it
restarts the hub under the other tests' students). The hub and everything it started are
stopped at the end, also when a test failed, and no process of it may be left.
"""

from __future__ import annotations

import contextlib
import signal
import sys
import time
from pathlib import Path

import nbformat
import pytest
from playwright.sync_api import Error as PlaywrightError

sys.path.insert(0, str(Path(__file__).parents[1] / "hub"))
from classroom import (  # noqa: E402
    NOTEBOOK_03,
    TARGET,
    BrowserStudent,
    Hub,
    Student,
    commit,
    course_repo,
    git,
    running_hub,
)

from tests.support.servers import chromium  # noqa: E402

pytestmark = [pytest.mark.browser, pytest.mark.xdist_group("hub")]

NAMES = ("ada", "bea", "cyd")
OUTPUTS = ".jp-OutputArea-output"
DIALOG = ".jp-Dialog"
# nbgitpuller's progress bar; the tab that finds another pull running says "Error: …" there.
PROGRESS = "#status-panel-title"
ERRORS = f'{OUTPUTS}[data-mime-type*="error"]'
EXERCISE = "answer = None"


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    return course_repo(tmp_path_factory.mktemp("course") / "course-repo")


@pytest.fixture(scope="module")
def hub(tmp_path_factory, course):
    with running_hub(tmp_path_factory.mktemp("hub"), course.as_uri()) as hub:
        for name in NAMES:
            hub.prepare_home(name)
        yield hub
    assert hub.process.returncode == 0, hub.tail()
    assert not hub.strays(), f"left running: {[p.cmdline() for p in hub.strays()]}"


@pytest.fixture(scope="module")
def browser():
    with chromium() as browser:
        yield browser


@pytest.fixture(scope="module")
def students(hub, browser):
    """The three at once: through the link into notebook 01, notebook 03 run, figure moved."""
    students = {name: BrowserStudent(hub, browser, name) for name in NAMES}
    try:
        for student in students.values():
            student.open_link()
        for student in students.values():
            student.wait_for_lab("01_hermite_segment.ipynb")
            student.start_notebook_03()
        runs = {}
        for name, student in students.items():
            student.wait_for_figure()
            runs[name] = {
                "outputs": " ".join(student.notebook.locator(OUTPUTS).all_inner_texts()),
                "errors": student.notebook.locator(ERRORS).count(),
                "move": student.move_figure(),
            }
        yield students, runs
    finally:
        for student in students.values():
            student.close()


def ready_student(hub: Hub, name: str) -> Student:
    """Logged in with the form, server started, the course pulled."""
    student = Student(hub, name)
    student.log_in()
    student.start_server()
    assert student.pull()[-1]["phase"] == "finished"
    return student


def test_each_student_gets_a_copy_of_the_course_in_a_home_of_their_own(hub, course, students):
    head = git(course, "rev-parse", "HEAD").strip()
    copies = [hub.home(name) / TARGET for name in NAMES]
    assert len({copy.resolve() for copy in copies}) == len(NAMES)
    for copy in copies:
        assert git(copy, "rev-parse", "HEAD").strip() == head
        assert (copy / NOTEBOOK_03).is_file()
        assert (copy / "notebooks" / "01_hermite_segment.ipynb").is_file()


def test_each_student_runs_notebook_03_and_moves_its_figure(students):
    students, runs = students
    for name, run in runs.items():
        assert run["errors"] == 0, f"{name}: a cell of notebook 03 shows an error"
        assert "Traceback" not in run["outputs"], name
        before, after = run["move"]
        assert after["points"][0][0] > before["points"][0][0], f"{name}: the point did not move"
        assert after["points"][1:] == before["points"][1:], name
        assert not students[name].errors, f"{name}: {students[name].errors}"


def test_one_students_edit_stays_out_of_another_students_notebook(hub, students):
    students, _ = students
    ada, bea = students["ada"], students["bea"]
    ada.edit_and_save(EXERCISE, "answer = [1.0, 2.0]  # ada's answer")
    mine = (hub.home("ada") / TARGET / NOTEBOOK_03).read_text()
    theirs = (hub.home("bea") / TARGET / NOTEBOOK_03).read_text()
    assert "ada's answer" in mine
    assert "ada's answer" not in theirs and EXERCISE in theirs
    assert not any("ada's answer" in source for source in bea.sources())


def test_a_second_click_merges_an_update_and_keeps_the_students_change(hub, course, students):
    students, _ = students
    cyd = students["cyd"]
    cyd.edit_and_save(EXERCISE, "answer = [3.0, 4.0]  # cyd's answer")
    # The instructor fixes a title in notebook 03 and adds a notebook; a new commit upstream.
    path = course / NOTEBOOK_03
    notebook = nbformat.read(path, as_version=4)
    title, rest = notebook.cells[0].source.split("\n", 1)
    notebook.cells[0].source = "# 03 · The natural spline (updated)\n" + rest
    nbformat.write(notebook, path)
    (course / "notebooks" / "13_update.ipynb").write_text(
        (course / "notebooks" / "01_hermite_segment.ipynb").read_text()
    )
    commit(course, "an update during the term")

    cyd.follow_link()  # the second click on the same link

    copy = hub.home("cyd") / TARGET
    merged = (copy / NOTEBOOK_03).read_text()
    assert "cyd's answer" in merged, "the update overwrote the student's change"
    assert "The natural spline (updated)" in merged, "the update was not merged"
    assert (copy / "notebooks" / "13_update.ipynb").is_file()
    # Merged and committed: no conflict left, nothing of the course's files uncommitted.
    assert git(copy, "status", "--porcelain", "--untracked-files=no").strip() == ""
    assert not cyd.errors, cyd.errors


# ------------------------------------------------------------------------------ faults


def test_a_killed_kernel_comes_back_with_a_message_and_the_notebook_intact(hub, students):
    students, _ = students
    bea = students["bea"]  # notebook 03 open and run, its figure moved
    bea.edit_and_save(EXERCISE, "answer = [1.0, 1.0]  # bea's answer")
    copy = hub.home("bea") / TARGET / NOTEBOOK_03
    saved, sources, kernel_id = copy.read_bytes(), bea.sources(), bea.kernel_id()
    dead = hub.kernel_process("bea", kernel_id)

    dead.send_signal(signal.SIGKILL)  # what the out-of-memory killer does

    dialog = bea.page.locator(DIALOG, has_text="appears to have died")
    dialog.wait_for(timeout=60000)
    message = dialog.inner_text()
    assert "Kernel Restarting" in message and "It will restart automatically" in message
    assert f"{TARGET}/{NOTEBOOK_03}" in message, "the message does not say which notebook"
    dialog.get_by_role("button", name="Ok").click()
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        with contextlib.suppress(LookupError):
            if hub.kernel_process("bea", kernel_id).pid != dead.pid:
                break
        time.sleep(0.5)
    else:
        pytest.fail("no new kernel started for notebook 03")
    assert bea.sources() == sources, "the notebook changed when its kernel died"
    assert copy.read_bytes() == saved, "the saved notebook changed when its kernel died"

    bea.start_notebook_03()  # the same notebook runs again on the new kernel
    bea.wait_for_figure()
    assert bea.notebook.locator(ERRORS).count() == 0
    assert not bea.errors, bea.errors


def ending(tab, timeout: float = 120.0) -> str:
    """Where a tab that followed the link ends: in JupyterLab, or refused by nbgitpuller."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if "/lab/" in tab.url:
            return "lab"
        with contextlib.suppress(PlaywrightError):  # a page navigating away meanwhile
            if any(text.startswith("Error") for text in tab.locator(PROGRESS).all_inner_texts()):
                return "refused"
        tab.wait_for_timeout(250)
    return f"neither, at {tab.url}"


def test_a_link_opened_twice_at_once_makes_one_copy(hub, course, browser):
    twice = BrowserStudent(hub, browser, "tom")
    try:
        # Logged in, the server running and JupyterLab open: the two clicks reach nbgitpuller
        # together. (Twice at once before any page of the server was open, both tabs can end
        # in JupyterHub's "403: oauth state does not match": two logins racing for one state
        # cookie, a known limit of JupyterHub's OAuth, jupyterhub/jupyterhub#1438.)
        twice.log_in()
        twice.page.goto(f"{hub.url}/hub/spawn", wait_until="commit")
        twice.page.wait_for_url("**/user/tom/lab**", timeout=120000)
        second = twice.context.new_page()
        twice.page.goto(hub.link(), wait_until="commit")
        second.goto(hub.link(), wait_until="commit")
        ends = {tab: ending(tab) for tab in (twice.page, second)}
        assert sorted(ends.values()) in (["lab", "lab"], ["lab", "refused"]), ends

        homes = hub.home("tom")
        copies = [path.parent for path in homes.glob("**/.git")]
        assert copies == [homes / TARGET], f"copies of the course: {copies}"
        copy = homes / TARGET
        assert git(copy, "rev-parse", "HEAD") == git(course, "rev-parse", "HEAD")
        assert git(copy, "status", "--porcelain", "--untracked-files=no") == ""
        git(copy, "fsck", "--strict")
        assert not (copy / ".git" / "index.lock").exists()
        for notebook in (course / "notebooks").glob("*.ipynb"):
            assert (copy / "notebooks" / notebook.name).read_bytes() == notebook.read_bytes()
        if "refused" in ends.values():  # the refused tab: following the link again works
            refused = next(tab for tab, end in ends.items() if end == "refused")
            refused.goto(hub.link(), wait_until="commit")
            refused.wait_for_url("**/lab/**", timeout=120000)
    finally:
        twice.close()


def test_ctrl_c_stops_every_server_and_kernel_and_a_restart_loses_no_saved_work(hub, students):
    students, _ = students
    wes = ready_student(hub, "wes")
    path = f"{TARGET}/{NOTEBOOK_03}"
    notebook = wes.contents(path)["content"]
    cell = next(c for c in notebook["cells"] if c["source"].startswith(EXERCISE))
    cell["source"] = "answer = [2.0, 0.5]  # wes's answer"
    wes.save(path, notebook)
    wes.save(f"{TARGET}/my_notes.ipynb", nbformat.v4.new_notebook())
    wes.open_kernel(path).execute("import cubic_curves")
    students["ada"].edit_and_save("answer = ", "answer = [0.0, 1.0]  # ada, before the restart")
    saved = (hub.home("ada") / TARGET / NOTEBOOK_03).read_bytes()
    started = hub.processes()
    commands = [" ".join(process.cmdline()) for process in started]
    assert sum("jupyterhub-singleuser" in command for command in commands) >= 4
    assert sum("ipykernel_launcher" in command for command in commands) >= 4
    assert any("configurable-http-proxy" in command for command in commands)

    assert hub.interrupt() == 0  # Ctrl-C
    assert [process for process in started if process.is_running()] == []
    assert hub.strays() == []
    assert "0 process(es) it left" in hub.tail(), "the launcher had to stop what the hub left"

    hub.start()  # the same state folder: the database, the cookie secret, the homes
    home = students["ada"].context.request.get(f"{hub.url}/hub/home")
    assert home.ok and "/hub/login" not in home.url, "ada's login was lost in the restart"
    assert (hub.home("ada") / TARGET / NOTEBOOK_03).read_bytes() == saved
    wes.start_server()
    assert wes.pull()[-1]["phase"] == "finished"  # the link again: a merge, nothing lost
    kept = wes.contents(path)["content"]
    assert any(c["source"] == "answer = [2.0, 0.5]  # wes's answer" for c in kept["cells"])
    assert wes.contents(f"{TARGET}/my_notes.ipynb")["type"] == "notebook"
