"""The site after MkDocs: ProperDocs (the maintained MkDocs 1.x fork) builds the same
configurations unchanged (both editions), with the same hooks and plugins, into the same set of
pages.

It reuses the MkDocs build's notebooks, benchmark results and executed-notebook cache, so
only the rendering runs twice.
"""

from __future__ import annotations

import importlib.metadata
import os
import re
import sys
from pathlib import Path

import pytest

from tests.test_site import ROOT, build_editions, built, pages, site  # noqa: F401 (fixtures)

pytestmark = pytest.mark.xdist_group("properdocs")

TITLE = re.compile(r"<title>(.*?)</title>", re.S)


def titles(folder: Path) -> dict[str, str]:
    """Each page of a built site, by its path in the site: its <title>."""
    return {
        page.relative_to(folder).as_posix(): TITLE.search(page.read_text(encoding="utf-8"))[1]
        for page in pages(folder)
    }


@pytest.fixture(scope="module")
def properdocs_site(built, tmp_path_factory) -> Path:  # noqa: F811
    out = tmp_path_factory.mktemp("properdocs") / "site"
    env = {
        **os.environ,
        "CUBIC_CURVES_SITE_NOTEBOOKS": built["notebooks"],
        "CUBIC_CURVES_SITE_BENCHMARKS": str(Path(built["notebooks"]).parent / "results.json"),
        "DISABLE_MKDOCS_2_WARNING": "true",
    }
    returncode, log = build_editions([sys.executable, "-m", "properdocs"], out, env)
    assert returncode == 0, f"properdocs build --strict failed:\n{log}"
    return out


def test_properdocs_builds_the_same_pages_with_the_same_titles(site, properdocs_site):  # noqa: F811
    assert titles(properdocs_site) == titles(site)


GENERATORS = ("mkdocs", "properdocs", "mkdocs-material", "mkdocs-jupyter", "mkdocstrings")


@pytest.mark.parametrize("name", GENERATORS)
def test_the_instructors_page_names_the_generator_versions_it_builds_with(name):
    """So that whoever moves the site to another generator knows what it was built with."""
    page = (ROOT / "docs" / "instructors.md").read_text(encoding="utf-8")
    assert f"{name} {importlib.metadata.version(name)}" in page
