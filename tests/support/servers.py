"""Shared by the browser tests: free ports, local servers that stop, headless Chromium.

Chromium is Debian's (``/usr/bin/chromium``); Playwright drives it but never downloads a
browser of its own. The flags keep Chromium from calling home, which on this closed
network would only produce refused connections.
"""

from __future__ import annotations

import atexit
import contextlib
import functools
import os
import signal
import socket
import subprocess
import time
import urllib.error
import urllib.request
from collections.abc import Iterator
from pathlib import Path

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-quic",
]


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nobody listens on right now."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def wait_for_http(url: str, timeout: float = 60.0, process: subprocess.Popen | None = None) -> None:
    """Poll ``url`` until it answers (any HTTP status) or ``timeout`` seconds pass."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if process is not None and process.poll() is not None:
            raise RuntimeError(
                f"server exited with code {process.returncode} before {url} answered"
            )
        try:
            urllib.request.urlopen(url, timeout=2)
            return
        except urllib.error.HTTPError:
            return
        except OSError:
            time.sleep(0.2)
    raise TimeoutError(f"{url} did not answer within {timeout:g} s")


@contextlib.contextmanager
def running(
    command: list[str],
    url: str,
    *,
    cwd: Path | None = None,
    log: Path | None = None,
    timeout: float = 60.0,
    env: dict[str, str] | None = None,
) -> Iterator[subprocess.Popen]:
    """Start ``command`` in its own process group, wait for ``url``, and always stop it."""
    out = open(log, "w") if log else subprocess.DEVNULL  # noqa: SIM115 - closed below
    process = subprocess.Popen(
        command,
        cwd=cwd,
        stdout=out,
        stderr=subprocess.STDOUT,
        start_new_session=True,
        env={**os.environ, **(env or {})},
    )
    try:
        wait_for_http(url, timeout, process)
        yield process
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGTERM)
        try:
            process.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()
        if log:
            out.close()


@functools.cache
def playwright():
    """The test process's one Playwright, stopped when the process ends. One per process: the
    sync API refuses a second while the first is running, and a session's browser (the figures'
    tests) and a module's (the site's) live at the same time in one worker."""
    from playwright.sync_api import sync_playwright

    instance = sync_playwright().start()
    atexit.register(instance.stop)
    return instance


@contextlib.contextmanager
def chromium() -> Iterator[object]:
    """A Playwright Browser on Debian's Chromium with a fresh, empty profile."""
    browser = playwright().chromium.launch(
        executable_path=CHROMIUM,
        args=CHROMIUM_FLAGS,  # Playwright gives every launch a fresh temporary profile
    )
    try:
        yield browser
    finally:
        browser.close()
