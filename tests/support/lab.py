"""A JupyterLab for the browser tests: on loopback, a free port, a random token, a temporary
copy of ``notebooks/``, no news or update toasts, every cell rendered (also out of view).

`lab` is a module-scoped fixture: (base URL, token). `RUN_ALL` (for ``page.evaluate``) waits
for the notebook in front to be ready, runs all its cells and returns its panel's id;
`ERRORS` finds an error output.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import sys
from pathlib import Path

import pytest

from tests.support.servers import free_port, running

ROOT = Path(__file__).parents[2]
JUPYTER = Path(sys.executable).parent / "jupyter"
ERRORS = '.jp-OutputArea-output[data-mime-type*="error"]'
SETTINGS = {
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
        "fetchNews": "false",
        "checkForUpdates": False,
    },
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
}
RUN_ALL = """
async () => {
    const app = window.jupyterapp;
    const deadline = Date.now() + 60000;
    while (!(app.shell.currentWidget && app.shell.currentWidget.sessionContext)) {
        if (Date.now() > deadline) throw new Error("no notebook opened");
        await new Promise((resolve) => setTimeout(resolve, 100));
    }
    const panel = app.shell.currentWidget;
    await panel.context.ready;
    await panel.sessionContext.ready;
    if (!(await app.commands.execute("notebook:run-all-cells"))) throw new Error("run all failed");
    return panel.id;
}
"""


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """A JupyterLab on loopback serving a copy of the notebooks: (base URL, token)."""
    base = tmp_path_factory.mktemp("lab")
    root = base / "notebooks"
    shutil.copytree(ROOT / "notebooks", root, ignore=shutil.ignore_patterns(".*"))
    settings = base / "settings"
    for name, values in SETTINGS.items():
        target = settings / name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(json.dumps(values))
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
        "JUPYTERLAB_WORKSPACES_DIR": str(base / "workspaces"),
        "JUPYTER_RUNTIME_DIR": str(base / "runtime"),
    }
    url = f"http://127.0.0.1:{port}"
    with running(command, f"{url}/api/status", env=env, log=base / "lab.log", timeout=90):
        yield url, token
