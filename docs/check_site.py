"""Open the built docs in headless Chromium and fail on any console error.

    python docs/check_site.py docs/_build/html [--chromium /usr/bin/chromium]

Serves the built site from a local ``http.server`` on 127.0.0.1 (a free port), starts
Chromium headless with its DevTools protocol on another free port, and loads three
pages: the landing page, a study page and the API page. For each it collects, over the
DevTools websocket (``websocket-client``), every console message of level error, every
uncaught exception, every failed or HTTP >= 400 request and every browser log entry of
level error, and waits until the page has loaded and the network has been quiet for
half a second. It prints one line per page (``<page>: OK`` or its errors) and exits 1 if
any page had an error. No browser is downloaded: Chromium comes from Debian
(``apt-get install chromium``).
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import http.server
import json
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request
from collections.abc import Iterator
from pathlib import Path

import websocket

PAGES = ["index.html", "studies/masani-simulation.html", "api/index.html"]
"""The landing page, a study page and the API page."""
TIMEOUT_S = 30.0
QUIET_S = 0.5


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format: str, *args: object) -> None:  # noqa: A002 - the base's name
        pass


@contextlib.contextmanager
def serve(site: Path) -> Iterator[str]:
    """Serve ``site`` on 127.0.0.1; yield its base URL."""
    handler = functools.partial(_QuietHandler, directory=str(site))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()
        server.server_close()


@contextlib.contextmanager
def chromium(executable: str) -> Iterator[str]:
    """Start headless Chromium; yield the websocket URL of a fresh page target."""
    port = _free_port()
    profile = tempfile.mkdtemp(prefix="qs-chromium-")
    proc = subprocess.Popen(
        [
            executable,
            "--headless=new",
            "--no-sandbox",  # root in a container has no user namespace sandbox
            "--disable-gpu",
            "--disable-dev-shm-usage",
            "--no-first-run",
            "--no-default-browser-check",
            "--disable-extensions",
            "--disable-background-networking",
            "--disable-component-update",
            f"--user-data-dir={profile}",
            f"--remote-debugging-port={port}",
            "--remote-debugging-address=127.0.0.1",
            "about:blank",
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        deadline = time.monotonic() + TIMEOUT_S
        targets = None
        while time.monotonic() < deadline:
            if proc.poll() is not None:
                raise RuntimeError(f"{executable} exited with code {proc.returncode}")
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=2) as r:
                    targets = [t for t in json.load(r) if t.get("type") == "page"]
                if targets:
                    break
            except OSError:
                pass
            time.sleep(0.2)
        if not targets:
            raise RuntimeError("Chromium's DevTools endpoint did not come up")
        yield targets[0]["webSocketDebuggerUrl"]
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        shutil.rmtree(profile, ignore_errors=True)


class DevTools:
    """A minimal DevTools-protocol client: commands, and the events between them."""

    def __init__(self, url: str) -> None:
        self.ws = websocket.create_connection(url, timeout=TIMEOUT_S, suppress_origin=True)
        self.next_id = 0
        self.events: list[dict] = []

    def send(self, method: str, **params: object) -> dict:
        """Send a command; return its result (events that arrive first are kept)."""
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.ws.recv())
            if message.get("id") == self.next_id:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error']}")
                return message.get("result", {})
            self.events.append(message)

    def drain(self, seconds: float) -> None:
        """Collect events for ``seconds``."""
        self.ws.settimeout(seconds)
        try:
            while True:
                self.events.append(json.loads(self.ws.recv()))
        except websocket.WebSocketTimeoutException:
            pass
        finally:
            self.ws.settimeout(TIMEOUT_S)

    def close(self) -> None:
        """Close the websocket."""
        self.ws.close()


def _errors(events: list[dict], requests: dict[str, str]) -> list[str]:
    """Return the errors among a page's events."""
    out = []
    for event in events:
        method, params = event.get("method"), event.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in params["args"])
            out.append(f"console.{params['type']}: {text}")
        elif method == "Runtime.exceptionThrown":
            details = params.get("exceptionDetails", {})
            text = details.get("exception", {}).get("description") or details.get("text")
            out.append(f"uncaught exception: {text}")
        elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
            entry = params["entry"]
            out.append(f"log ({entry.get('source')}): {entry.get('text')} {entry.get('url', '')}")
        elif method == "Network.loadingFailed" and not params.get("canceled"):
            url = requests.get(params.get("requestId"), "?")
            out.append(f"request failed: {url} ({params.get('errorText')})")
        elif method == "Network.responseReceived" and params["response"].get("status", 0) >= 400:
            response = params["response"]
            out.append(f"HTTP {response['status']}: {response['url']}")
    return out


def check_page(tools: DevTools, url: str) -> list[str]:
    """Load ``url``; return its errors (empty when the page is clean)."""
    tools.events.clear()
    tools.send("Page.navigate", url=url)
    deadline = time.monotonic() + TIMEOUT_S
    loaded = False
    while time.monotonic() < deadline:
        before = len(tools.events)
        tools.drain(QUIET_S)
        loaded = loaded or any(e.get("method") == "Page.loadEventFired" for e in tools.events)
        if loaded and len(tools.events) == before:
            break  # loaded, and half a second without an event
    if not loaded:
        return [f"the page did not load within {TIMEOUT_S:.0f} s"]
    ready = tools.send("Runtime.evaluate", expression="document.readyState", returnByValue=True)
    if ready.get("result", {}).get("value") != "complete":
        return [f"document.readyState is {ready.get('result')}"]
    requests = {
        e["params"]["requestId"]: e["params"]["request"]["url"]
        for e in tools.events
        if e.get("method") == "Network.requestWillBeSent"
    }
    return _errors(tools.events, requests)


def check_site(site: Path, executable: str, pages: list[str] = PAGES) -> dict[str, list[str]]:
    """Open each page of the built ``site``; return each page's errors."""
    missing = [p for p in pages if not (site / p).is_file()]
    if missing:
        raise FileNotFoundError(f"{site}: no {missing} (build the docs first)")
    results = {}
    with serve(site) as base, chromium(executable) as ws_url:
        tools = DevTools(ws_url)
        try:
            for domain in ("Page", "Runtime", "Log", "Network"):
                tools.send(f"{domain}.enable")
            for page in pages:
                results[page] = check_page(tools, base + page)
        finally:
            tools.close()
    return results


def main(argv: list[str] | None = None) -> int:
    """Check the site; print one line per page; 1 if any page had an error."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("site", type=Path, help="the built HTML folder (docs/_build/html)")
    found = (shutil.which(n) for n in ("chromium", "chromium-browser", "google-chrome"))
    parser.add_argument("--chromium", default=next(filter(None, found), "/usr/bin/chromium"))
    args = parser.parse_args(argv)
    results = check_site(args.site, args.chromium)
    for page, errors in results.items():
        print(f"{page}: OK" if not errors else f"{page}: {len(errors)} error(s)")
        for error in errors:
            print(f"  {error}")
    return 1 if any(results.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
