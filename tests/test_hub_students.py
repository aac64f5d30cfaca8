"""`make students` (``hub/students.py``) on a small course in a temporary git repository.

The branch it writes has the notebooks and no worked solutions, leaves the checkout alone,
only moves forward, and nbgitpuller (its own ``GitPuller``, as the hub's link runs it) clones
it into a home and merges the next update there, keeping the student's edits.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from nbgitpuller.pull import GitPuller

sys.path.insert(0, str(Path(__file__).parents[1] / "hub"))
import students  # noqa: E402

SCRIPT = Path(students.__file__)
COURSE = {
    "README.md": "the course\n",
    "notebooks/01_segment.ipynb": "notebook 01\n",
    "notebooks/02_spline.ipynb": "notebook 02\n",
    "solutions/01_segment.ipynb": "worked solution 01\n",
    "solutions/02_spline.ipynb": "worked solution 02\n",
    "src/exercises.py": "checks\n",
}


def git(repo: Path, *args: str) -> str:
    return subprocess.run(
        ["git", "-C", str(repo), *args], capture_output=True, text=True, check=True
    ).stdout.strip()


def commit(repo: Path, files: dict[str, str], message: str) -> str:
    for name, text in files.items():
        (repo / name).parent.mkdir(parents=True, exist_ok=True)
        (repo / name).write_text(text, encoding="utf-8")
    git(repo, "add", "--all")
    git(repo, "commit", "--quiet", "-m", message)
    return git(repo, "rev-parse", "HEAD")


def files(repo: Path, ref: str) -> set[str]:
    return set(git(repo, "ls-tree", "-r", "--name-only", ref).splitlines())


@pytest.fixture
def course(tmp_path, monkeypatch) -> Path:
    """A course repository on main, the current folder; git without anyone's own settings."""
    for name, value in {
        "GIT_CONFIG_GLOBAL": str(tmp_path / "gitconfig"),
        "GIT_CONFIG_NOSYSTEM": "1",
        "GIT_AUTHOR_NAME": "Instructor",
        "GIT_AUTHOR_EMAIL": "instructor@example.edu",
        "GIT_COMMITTER_NAME": "Instructor",
        "GIT_COMMITTER_EMAIL": "instructor@example.edu",
    }.items():
        monkeypatch.setenv(name, value)
    repo = tmp_path / "course"
    repo.mkdir()
    git(repo, "init", "--quiet", "--initial-branch=main")
    commit(repo, COURSE, "the course")
    monkeypatch.chdir(repo)
    return repo


def test_the_branch_has_the_course_without_its_solutions_and_the_checkout_is_untouched(course):
    head = git(course, "rev-parse", "HEAD")
    (course / "notebooks/01_segment.ipynb").write_text("an edit not committed\n")
    branch, new = students.publish()
    assert new and git(course, "rev-parse", "students") == branch
    assert files(course, "students") == {n for n in COURSE if not n.startswith("solutions/")}
    assert git(course, "show", "students:notebooks/01_segment.ipynb") == "notebook 01"
    # The checkout: the same branch and commit, solutions/ on disk, the edit still uncommitted.
    assert git(course, "branch", "--show-current") == "main"
    assert git(course, "rev-parse", "HEAD") == head
    assert (course / "solutions/01_segment.ipynb").read_text() == "worked solution 01\n"
    assert git(course, "status", "--porcelain") == "M notebooks/01_segment.ipynb"
    # Its history is its own: no object of a solution is reachable from it.
    solution = git(course, "rev-parse", "main:solutions/01_segment.ipynb")
    assert solution not in git(course, "rev-list", "--objects", "students")
    assert git(course, "rev-list", "--count", "students") == "1"


def test_a_new_commit_moves_the_branch_forward_and_nbgitpuller_merges_it_into_a_home(
    course, tmp_path
):
    first, _ = students.publish()
    home = tmp_path / "home" / "cubic-curves"
    url = course.as_uri()
    for _ in GitPuller(url, str(home), branch="students").pull():
        pass
    assert not (home / "solutions").exists() and (home / "notebooks/02_spline.ipynb").exists()
    (home / "notebooks/01_segment.ipynb").write_text("the student's work\n")

    commit(course, {"notebooks/02_spline.ipynb": "notebook 02, corrected\n"}, "erratum")
    second, new = students.publish()
    assert new and second != first
    assert git(course, "merge-base", "--is-ancestor", first, second) == ""  # fast-forward
    assert git(course, "rev-list", "--count", "students") == "2"

    for _ in GitPuller(url, str(home), branch="students").pull():
        pass
    assert (home / "notebooks/02_spline.ipynb").read_text() == "notebook 02, corrected\n"
    assert (home / "notebooks/01_segment.ipynb").read_text() == "the student's work\n"
    assert not (home / "solutions").exists()


def test_nothing_new_makes_no_commit_and_a_change_in_solutions_only_is_nothing_new(course):
    first, _ = students.publish()
    assert students.publish() == (first, False)
    commit(course, {"solutions/02_spline.ipynb": "worked solution 02, shorter\n"}, "solutions")
    assert students.publish() == (first, False)


def test_a_released_solution_is_in_the_branch_from_then_on(course):
    students.publish()
    students.publish(release=("01",))
    assert "solutions/01_segment.ipynb" in files(course, "students")
    assert "solutions/02_spline.ipynb" not in files(course, "students")
    commit(course, {"solutions/01_segment.ipynb": "worked solution 01, clearer\n"}, "clearer")
    students.publish()
    assert git(course, "show", "students:solutions/01_segment.ipynb") == (
        "worked solution 01, clearer"
    )
    assert "solutions/02_spline.ipynb" not in files(course, "students")
    with pytest.raises(SystemExit, match="no solution"):
        students.publish(release=("14",))


def test_the_checked_out_branch_is_never_rewritten(course):
    students.publish()
    git(course, "switch", "--quiet", "students")
    with pytest.raises(SystemExit, match="checked out"):
        students.publish()


def test_the_command_line_writes_the_branch_it_is_given_and_says_what_next(course):
    done = subprocess.run(
        [sys.executable, str(SCRIPT), "--branch", "term-2", "--release", "02"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert "git push origin term-2" in done.stdout and "HUB_BRANCH=term-2" in done.stdout
    assert files(course, "term-2") == {n for n in COURSE if n != "solutions/01_segment.ipynb"}
