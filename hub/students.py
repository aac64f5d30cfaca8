"""`make students`: the course without its worked solutions, as a branch for nbgitpuller links.

Writes the branch ``students`` (``--branch``) of the repository in the current folder: the
tree of the current commit without ``solutions/``, committed with git's plumbing
(``ls-tree``, ``mktree``, ``commit-tree``, ``update-ref``), so no checkout, index or work tree
is touched and uncommitted changes are not in it. Every run adds one commit on top of the
branch's last one (none when nothing changed), so the branch only moves forward and
nbgitpuller merges each update into the students' homes. Its history is its own: it never
contains the course's commits, so nothing fetched from it holds a solution.

``--release 01`` (``make students RELEASE=01``) puts ``solutions/01_*`` into the branch too,
after that exercise set's deadline; a solution once released stays in the branch on later
runs, as it stays in the students' homes.

Then push the branch where the students' link pulls from (``git push origin students``) and
hand out the link with ``HUB_BRANCH=students`` (``hub/launch.py link``).
"""

from __future__ import annotations

import argparse
import subprocess
import sys

BRANCH = "students"
SOLUTIONS = "solutions"


def git(*args: str, stdin: str | None = None, check: bool = True) -> str:
    """Run git in the current folder; its output without the final newline."""
    result = subprocess.run(
        ["git", *args], input=stdin, capture_output=True, text=True, check=False
    )
    if check and result.returncode:
        raise SystemExit(f"error: git {' '.join(args)}: {result.stderr.strip()}")
    return result.stdout.rstrip("\n")


def commit_of(name: str) -> str | None:
    return git("rev-parse", "--verify", "--quiet", f"{name}^{{commit}}", check=False) or None


def entries(tree: str, check: bool = True) -> dict[str, str]:
    """The entries of ``tree`` (``commit:path``), one level deep: name, ``ls-tree`` line."""
    lines = git("ls-tree", "-z", tree, check=check).split("\0")
    return {line.split("\t", 1)[1]: line for line in lines if line}


def make_tree(lines: list[str]) -> str:
    return git("mktree", "-z", stdin="".join(f"{line}\0" for line in lines))


def publish(
    source: str = "HEAD", branch: str = BRANCH, release: tuple[str, ...] = ()
) -> tuple[str, bool]:
    """Commit ``source`` without ``solutions/`` (but the released ones) onto ``branch``.

    Returns the branch's commit and whether it is new.
    """
    if git("symbolic-ref", "--quiet", "--short", "HEAD", check=False) == branch:
        raise SystemExit(f"error: {branch} is checked out; run this from the course's branch")
    head = commit_of(source)
    if head is None:
        raise SystemExit(f"error: {source} is not a commit")
    previous = commit_of(f"refs/heads/{branch}")
    # No solutions/ (in the course, or released yet in the branch): no entries.
    solutions = entries(f"{head}:{SOLUTIONS}", check=False)
    released = entries(f"{previous}:{SOLUTIONS}", check=False) if previous else {}
    keep = set(released) & set(solutions)
    for prefix in release:
        found = {name for name in solutions if name.startswith(prefix)}
        if not found:
            raise SystemExit(f"error: no solution in {SOLUTIONS}/ starts with {prefix!r}")
        keep |= found
    top = [line for name, line in entries(head).items() if name != SOLUTIONS]
    if keep:
        subtree = make_tree([solutions[name] for name in sorted(keep)])
        top.append(f"040000 tree {subtree}\t{SOLUTIONS}")
    tree = make_tree(top)
    if previous and git("rev-parse", f"{previous}^{{tree}}") == tree:
        return previous, False
    message = (
        f"The course without its worked solutions, from {head[:12]}\n\n"
        f"Released solutions: {', '.join(sorted(keep)) or 'none'}\n"
    )
    commit = git("commit-tree", tree, *(["-p", previous] if previous else []), stdin=message)
    # Compare and swap: moved by someone else since it was read, the branch is left alone.
    git("update-ref", "-m", "make students", f"refs/heads/{branch}", commit, previous or "")
    return commit, True


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--branch", default=BRANCH, help="the branch to write (students)")
    parser.add_argument("--source", default="HEAD", help="the commit to publish (HEAD)")
    parser.add_argument(
        "--release", nargs="*", default=[], help="solutions to include: 01 is solutions/01_*"
    )
    args = parser.parse_args(argv)
    commit, new = publish(args.source, args.branch, tuple(args.release))
    head = git("rev-parse", "--short=12", args.source)
    released = ", ".join(entries(f"{commit}:{SOLUTIONS}", check=False)) or "none"
    print(
        f"{args.branch} is {commit[:12]}: {head} without {SOLUTIONS}/ (released: {released})"
        + ("" if new else ", unchanged: no new commit")
    )
    if git("status", "--porcelain", "--untracked-files=no"):
        print("  uncommitted changes are not in it: commit them and run this again")
    print(
        f"  next: git push origin {args.branch}\n"
        f"  the link: HUB_BRANCH={args.branch} .venv/bin/python hub/launch.py link https://HUB"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
