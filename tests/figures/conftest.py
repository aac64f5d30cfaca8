"""The figures' browser tests share one Chromium per session, the site tests/test_site.py builds
once per session (its `site` fixture), tests/support/lab.py's JupyterLab (`lab`), and
pages of the figures' own browser code served from a folder (`static_pages`)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from cubic_curves.figures.library import write_static
from tests.figures.pages import serving
from tests.support.lab import lab  # noqa: F401 - a JupyterLab on loopback, per module
from tests.support.servers import chromium
from tests.test_site import built, site  # noqa: F401 - the site, built once per session

HERE = Path(__file__).parent


@pytest.fixture(scope="session")
def chromium_session():
    """One headless Chromium for every browser test of the figures."""
    with chromium() as browser:
        yield browser


@pytest.fixture(scope="session")
def site_served(site, chromium_session):  # noqa: F811 - test_site's fixture
    """The built site on a local server: (base URL, browser)."""
    with serving(site) as base:
        yield base, chromium_session


@pytest.fixture(scope="session")
def static_pages(tmp_path_factory, chromium_session):
    """The figures' browser code (and tests/figures/helpers.mjs) served from a folder that a test
    writes its pages into: (base URL, folder, browser)."""
    folder = tmp_path_factory.mktemp("figure-pages")
    write_static(folder)
    shutil.copy(HERE / "helpers.mjs", folder / "helpers.mjs")
    with serving(folder) as base:
        yield base, folder, chromium_session
