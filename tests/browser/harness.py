"""A real JupyterLab on a loopback port and Debian's Chromium driven by Playwright.

Each test starts its own server in a folder of its own and stops it afterwards. Chromium is the
system one (``/usr/bin/chromium``); Playwright never downloads a browser here.
"""

from __future__ import annotations

import contextlib
import os
import secrets
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from dataclasses import dataclass
from pathlib import Path

CHROMIUM = Path("/usr/bin/chromium")
SCREENSHOTS = Path(__file__).resolve().parents[2] / "build" / "screenshots"
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listens on right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@dataclass
class JupyterLab:
    """A running JupyterLab server: its folder, base URL and token."""

    root: Path
    url: str
    token: str
    process: subprocess.Popen
    log: Path

    def lab_url(self, path: str = "") -> str:
        """The URL that opens ``path`` (relative to ``root``) in JupyterLab."""
        suffix = f"/tree/{path}" if path else ""
        return f"{self.url}lab{suffix}?token={self.token}"

    def url_for(self, path: str) -> str:
        sep = "&" if "?" in path else "?"
        return f"{self.url}{path.lstrip('/')}{sep}token={self.token}"


@contextlib.contextmanager
def running_jupyterlab(root: Path, *, app: str = "lab", extra_args: tuple[str, ...] = (),
                       env: dict[str, str] | None = None):
    """Start ``jupyter lab`` in ``root`` on a free loopback port; stop it on exit.

    Parameters
    ----------
    root : Path
        The server's root folder (the file browser's top); its log and settings go in it too.
    app : str
        The ``jupyter`` subcommand (``lab``).
    extra_args : tuple of str
        More command-line options for the server.
    env : dict, optional
        Variables added to the server's environment, and so to its kernels' (``PYTHONPATH`` for
        a student bundle that is not installed).
    """
    port = free_port()
    token = secrets.token_hex(16)
    log = root / ".jupyter-server.log"
    extra_env = dict(env or {})
    env = dict(os.environ)
    env.update(
        MPLBACKEND="module://matplotlib_inline.backend_inline",
        VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow",
        JUPYTER_CONFIG_DIR=str(root / ".jupyter-config"),
        JUPYTER_RUNTIME_DIR=str(root / ".jupyter-runtime"),
        JUPYTERLAB_SETTINGS_DIR=str(_settings_dir(root)),
        JUPYTERLAB_WORKSPACES_DIR=str(root / ".jupyter-workspaces"),
    )
    env.update(extra_env)
    command = [
        str(Path(sys.executable).with_name("jupyter")),
        app,
        "--no-browser",
        "--ServerApp.ip=127.0.0.1",
        f"--ServerApp.port={port}",
        "--ServerApp.port_retries=0",
        f"--IdentityProvider.token={token}",
        f"--ServerApp.root_dir={root}",
        "--ServerApp.disable_check_xsrf=False",
        "--LabApp.news_url=",
        "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
        "--allow-root",
        *extra_args,
    ]
    with open(log, "wb") as log_file:
        process = subprocess.Popen(
            command, cwd=root, env=env, stdout=log_file, stderr=subprocess.STDOUT,
            start_new_session=True,
        )
    url = f"http://127.0.0.1:{port}/"
    try:
        _wait_for(url + f"api/status?token={token}", process, log)
        yield JupyterLab(root=root, url=url, token=token, process=process, log=log)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGTERM)
        try:
            process.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()


#: User settings, by plugin: no news pop-up and no update check (quiet), and every cell of a
#: notebook kept in the page (no windowing), so that a cell is found by its position.
LAB_SETTINGS = {
    "@jupyterlab/apputils-extension/notification":
        '{"fetchNews": "false", "checkForUpdates": false}',
    "@jupyterlab/notebook-extension/tracker": '{"windowingMode": "none"}',
}


def _settings_dir(root: Path) -> Path:
    """The user settings folder of :data:`LAB_SETTINGS`."""
    settings = root / ".jupyter-settings"
    for plugin, text in LAB_SETTINGS.items():
        package, name = plugin.rsplit("/", 1)
        path = settings / package / f"{name}.jupyterlab-settings"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return settings


def wait_for_kernel_idle(page, timeout_ms: int = 60000) -> None:
    """Wait until the notebook's kernel has started and is idle (the status bar says so)."""
    page.wait_for_selector(".jp-Notebook", timeout=timeout_ms)
    page.wait_for_function(
        """() => {
            const el = document.querySelector('.jp-Notebook-ExecutionIndicator');
            return el && el.getAttribute('data-status') === 'idle'
                && document.body.innerText.includes('| Idle');
        }""",
        timeout=timeout_ms,
    )


def _wait_for(url: str, process: subprocess.Popen, log: Path, timeout: float = 60.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise RuntimeError(f"JupyterLab exited early:\n{log.read_text(errors='replace')[-3000:]}")
        try:
            with urllib.request.urlopen(url, timeout=2) as response:
                if response.status == 200:
                    return
        except OSError:
            time.sleep(0.25)
    raise TimeoutError(f"JupyterLab did not answer within {timeout} s:\n{log.read_text()[-3000:]}")


@contextlib.contextmanager
def chromium_page(profile_dir: Path, *, width: int = 1400, height: int = 1000):
    """A Playwright page in headless Debian Chromium; console errors collect in ``page.console_errors``."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        context = playwright.chromium.launch_persistent_context(
            str(profile_dir),
            executable_path=str(CHROMIUM),
            headless=True,
            args=CHROMIUM_ARGS,
            viewport={"width": width, "height": height},
        )
        try:
            page = context.pages[0] if context.pages else context.new_page()
            page.console_errors = []
            page.on(
                "console",
                lambda msg: page.console_errors.append(msg.text) if msg.type == "error" else None,
            )
            page.on("pageerror", lambda exc: page.console_errors.append(str(exc)))
            yield page
        finally:
            context.close()


def screenshot(page, name: str) -> Path:
    """Save the page's current state as ``build/screenshots/<name>.png``."""
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    path = SCREENSHOTS / f"{name}.png"
    page.screenshot(path=str(path), full_page=False)
    return path


#: Console errors that come from third-party code and say nothing about the kit. Each entry is a
#: piece of the message, as narrow as still matches, with a comment saying why it is harmless
#: here. JupyterLab 4.6, nbgrader 0.9.6 and anywidget 0.11 log none in these tests, so it is empty:
#: every console error fails a test.
KNOWN_THIRD_PARTY_ERRORS: tuple[str, ...] = ()


def kit_console_errors(page) -> list[str]:
    """The console errors and uncaught exceptions of ``page``, less the known third-party noise."""
    return [error for error in page.console_errors
            if not any(known in error for known in KNOWN_THIRD_PARTY_ERRORS)]
