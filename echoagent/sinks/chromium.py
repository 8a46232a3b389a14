"""A headless Chromium driven over the DevTools protocol (the `websockets` package only).

For `echoagent render` (and the browser tests): Debian's ``chromium`` with software
WebGL (SwiftShader), no browser download.

    with HeadlessChromium(width=1280, height=720) as browser:
        browser.goto(Path("replay.html").as_uri() + "?render")
        browser.evaluate("1 + 1")
        jpeg = browser.screenshot("jpeg")
"""

from __future__ import annotations

import base64
import json
import re
import shutil
import subprocess
import tempfile
import time
import urllib.request
from types import TracebackType
from typing import Any, Self

from websockets.sync.client import ClientConnection, connect

from echoagent.errors import EchoAgentError


class BrowserError(EchoAgentError):
    """Chromium is missing, did not start, or a page script failed."""


def chromium_path() -> str | None:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


class HeadlessChromium:
    """One headless browser with one page; a context manager that always cleans up."""

    def __init__(self, width: int = 1280, height: int = 720, extra_args: tuple[str, ...] = ()) -> None:
        self.width, self.height = width, height
        self.extra_args = extra_args
        self.console: list[tuple[str, str]] = []  # (level, text)
        self.exceptions: list[str] = []
        self._proc: subprocess.Popen[str] | None = None
        self._ws: ClientConnection | None = None
        self._profile: str | None = None
        self._id = 0

    def __enter__(self) -> Self:
        path = chromium_path()
        if path is None:
            raise BrowserError("chromium is not installed (Debian: apt-get install chromium)")
        self._profile = tempfile.mkdtemp(prefix="echoagent-chromium-")
        self._proc = subprocess.Popen(
            [path, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
             "--no-first-run", "--disable-background-networking", "--disable-component-update",
             "--disable-sync", "--autoplay-policy=no-user-gesture-required", "--mute-audio",
             "--hide-scrollbars", f"--user-data-dir={self._profile}", "--remote-debugging-port=0",
             f"--window-size={self.width},{self.height}", *self.extra_args, "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
        )
        try:
            self._attach()
        except BaseException:
            self.close()
            raise
        return self

    def _attach(self) -> None:
        assert self._proc is not None and self._proc.stderr is not None
        url = None
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            line = self._proc.stderr.readline()
            m = re.search(r"DevTools listening on (ws://\S+)", line)
            if m:
                url = m.group(1)
                break
            if not line and self._proc.poll() is not None:
                break
        if url is None:
            raise BrowserError("chromium did not start its DevTools endpoint")
        port = url.split(":")[2].split("/")[0]
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json", timeout=10) as res:
            targets = json.loads(res.read())
        page = next(t for t in targets if t.get("type") == "page")
        # Entered like a context manager (websockets warns about bare connections); `close`
        # ends it.
        self._ws = connect(page["webSocketDebuggerUrl"], max_size=256 * 1024 * 1024).__enter__()
        for domain in ("Runtime", "Log", "Page"):
            self.call(f"{domain}.enable")
        self.call("Emulation.setDeviceMetricsOverride", width=self.width, height=self.height,
                  deviceScaleFactor=1, mobile=False)

    def __exit__(self, kind: type[BaseException] | None, err: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()

    def close(self) -> None:
        if self._ws is not None:
            self._ws.close()
            self._ws = None
        if self._proc is not None:
            self._proc.terminate()
            try:
                self._proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self._proc.kill()
                self._proc.wait(timeout=10)
            if self._proc.stderr is not None:
                self._proc.stderr.close()
            self._proc = None
        if self._profile is not None:
            shutil.rmtree(self._profile, ignore_errors=True)
            self._profile = None

    # -- DevTools protocol ---------------------------------------------------------------
    def call(self, method: str, timeout: float = 60.0, **params: Any) -> dict[str, Any]:
        if self._ws is None:
            raise BrowserError("the browser is closed")
        self._id += 1
        my_id = self._id
        self._ws.send(json.dumps({"id": my_id, "method": method, "params": params}))
        deadline = time.monotonic() + timeout
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                raise BrowserError(f"{method}: no answer in {timeout:.0f} s")
            msg = json.loads(self._ws.recv(timeout=left))
            if msg.get("id") == my_id:
                if "error" in msg:
                    raise BrowserError(f"{method}: {msg['error']}")
                result: dict[str, Any] = msg.get("result", {})
                return result
            self._event(msg)

    def _event(self, msg: dict[str, Any]) -> None:
        method = msg.get("method")
        params = msg.get("params", {})
        if method == "Runtime.consoleAPICalled":
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in params.get("args", []))
            self.console.append((params.get("type", ""), text))
        elif method == "Runtime.exceptionThrown":
            d = params.get("exceptionDetails", {})
            self.exceptions.append(d.get("exception", {}).get("description") or d.get("text", ""))
        elif method == "Log.entryAdded":
            e = params.get("entry", {})
            if e.get("level") == "error":
                self.console.append(("error", e.get("text", "")))

    def pump(self, seconds: float) -> None:
        """Let the page run for a while, collecting its console output."""
        if self._ws is None:
            return
        deadline = time.monotonic() + seconds
        while (left := deadline - time.monotonic()) > 0:
            try:
                self._event(json.loads(self._ws.recv(timeout=left)))
            except TimeoutError:
                return

    def goto(self, url: str) -> None:
        self.call("Page.navigate", url=url)
        self.pump(0.3)

    def evaluate(self, expression: str, timeout: float = 60.0) -> Any:
        """The value of a JS expression (promises awaited)."""
        out = self.call("Runtime.evaluate", timeout=timeout, expression=expression,
                        returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in out:
            d = out["exceptionDetails"]
            raise BrowserError(d.get("exception", {}).get("description") or d.get("text", str(d)))
        return out["result"].get("value")

    def wait_for(self, expression: str, timeout: float = 60.0) -> Any:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            value = self.evaluate(expression)
            if value:
                return value
            self.pump(0.1)
        raise BrowserError(f"the page did not get to `{expression}` in {timeout:.0f} s")

    def screenshot(self, fmt: str = "png", quality: int = 92) -> bytes:
        # optimizeForSpeed: a faster encoder at the same quality (bigger files)
        params: dict[str, Any] = {"format": fmt, "optimizeForSpeed": True}
        if fmt == "jpeg":
            params["quality"] = quality
        return base64.b64decode(self.call("Page.captureScreenshot", **params)["data"])

    def errors(self) -> list[str]:
        return self.exceptions + [t for level, t in self.console if level in ("error", "assert")]


__all__ = ["BrowserError", "HeadlessChromium", "chromium_path"]
