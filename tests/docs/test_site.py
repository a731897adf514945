# SPDX-License-Identifier: BSD-3-Clause
"""The built documentation site in a real browser: headless Chromium (Debian's `chromium`) opens
docs/_build/html from a local HTTP server on 127.0.0.1 (started and stopped here) and, driven over
the DevTools protocol, checks that the index, a C++ reference page and a Python reference page
render (screenshots in docs/_build/screenshots), that every image on them loads, and that the
search page finds `Nanfsmc` and `run_closed_loop`.

Run by scripts/docs.sh after the build; skipped, with the reason, when the built site, Chromium
or websocket-client is absent. NANFSMC_DOCS_SITE names another built site.
"""
from __future__ import annotations

import base64
import functools
import http.server
import json
import os
import pathlib
import shutil
import subprocess
import threading
import time
import urllib.request

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SITE = pathlib.Path(os.environ.get("NANFSMC_DOCS_SITE", ROOT / "docs" / "_build" / "html"))
SHOTS = ROOT / "docs" / "_build" / "screenshots"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
websocket = pytest.importorskip("websocket", reason="websocket-client is not installed (python/requirements-docs.txt)")

PAGES = {
    "index": ("index.html", "nanfsmc"),
    "cpp_reference": ("reference/cpp/core.html", "AdaptiveNeuralSmc"),
    "python_reference": ("reference/python_api.html", "Nanfsmc"),
}

pytestmark = [
    pytest.mark.skipif(not (SITE / "index.html").is_file(),
                       reason=f"no built site at {SITE} (build it with: bash scripts/docs.sh)"),
    pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (bash scripts/setup.sh docs)"),
]


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):  # keep pytest's output clean
        pass


@pytest.fixture(scope="module")
def server():
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_QuietHandler, directory=str(SITE)))
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}"
    finally:
        httpd.shutdown()
        httpd.server_close()
        thread.join(10)


class Browser:
    """One headless Chromium and one page target, driven over the DevTools protocol."""

    def __init__(self, profile: pathlib.Path):
        self.proc = subprocess.Popen(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--disable-dev-shm-usage", f"--user-data-dir={profile}", "--remote-debugging-port=0",
             "--window-size=1280,1024", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = profile / "DevToolsActivePort"
        deadline = time.monotonic() + 60
        while not port_file.exists() or not port_file.read_text().strip():
            if self.proc.poll() is not None:
                raise RuntimeError(f"chromium exited with code {self.proc.returncode} before it listened")
            if time.monotonic() > deadline:
                raise RuntimeError("chromium did not open its DevTools port within 60 s")
            time.sleep(0.1)
        port = int(port_file.read_text().split()[0])
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=10) as r:
            targets = [t for t in json.load(r) if t.get("type") == "page"]
        self.ws = websocket.create_connection(targets[0]["webSocketDebuggerUrl"], timeout=60, suppress_origin=True)
        self.next_id = 0
        self.call("Page.enable")
        self.call("Runtime.enable")

    def call(self, method: str, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == self.next_id:
                if "error" in msg:
                    raise RuntimeError(f"{method}: {msg['error']}")
                return msg.get("result", {})

    def eval(self, expression: str):
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise RuntimeError(f"{expression!r}: {r['exceptionDetails']}")
        return r["result"].get("value")

    def wait_for(self, expression: str, timeout_s: float = 30.0):
        deadline = time.monotonic() + timeout_s
        while True:
            value = self.eval(expression)
            if value:
                return value
            if time.monotonic() > deadline:
                return value
            time.sleep(0.1)

    def open(self, url: str) -> None:
        self.call("Page.navigate", url=url)
        time.sleep(0.2)
        assert self.wait_for("document.readyState === 'complete' && location.href !== 'about:blank'"), url

    def screenshot(self, path: pathlib.Path) -> bytes:
        self.eval("window.scrollTo(0, 0)")
        data = base64.b64decode(self.call("Page.captureScreenshot", format="png")["data"])
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)
        return data

    def close(self) -> None:
        try:
            self.ws.close()
        finally:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(10)


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    b = Browser(tmp_path_factory.mktemp("chromium-profile"))
    try:
        yield b
    finally:
        b.close()


IMAGES = """Promise.all(Array.from(document.images).map(img => img.decode().then(() => true, () => false)
  .then(decoded => ({src: img.currentSrc || img.src, ok: decoded && img.complete && img.naturalWidth > 0}))))"""


@pytest.mark.parametrize("name", list(PAGES))
def test_page_renders_and_its_images_load(browser, server, name):
    path, expected = PAGES[name]
    browser.open(f"{server}/{path}")
    title = browser.eval("document.title")
    assert "nanfsmc" in title, title
    text = browser.eval("document.body.innerText")
    assert expected in text, f"{path}: '{expected}' not on the page"
    height = browser.eval("document.querySelector('article') ? document.querySelector('article').scrollHeight : 0")
    assert height > 300, f"{path}: the article is {height} px high: not rendered"
    images = browser.eval(IMAGES)
    broken = [i["src"] for i in images if not i["ok"]]
    assert not broken, f"{path}: images that did not load: {broken}"
    if name == "index":
        assert any("fig12_benchmark2" in i["src"] for i in images), images
    if name == "cpp_reference":
        assert browser.eval("document.querySelectorAll('dl.cpp').length") > 20
    if name == "python_reference":
        assert browser.eval("document.querySelectorAll('dl.py').length") > 20
    png = browser.screenshot(SHOTS / f"{name}.png")
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000, f"{name}: screenshot of {len(png)} bytes"


@pytest.mark.parametrize("query", ["Nanfsmc", "run_closed_loop"])
def test_search_finds(browser, server, query):
    browser.open(f"{server}/search.html?q={query}")
    # results appear while Sphinx's search script works through the index (pages one by one)
    found = browser.wait_for(
        "(() => { const s = document.querySelector('#search-results');"
        f" return !!s && s.querySelectorAll('li').length > 0 && s.innerText.toLowerCase().includes({json.dumps(query.lower())}); }})()",
        120)
    results = browser.eval("(document.querySelector('#search-results') || document.body).innerText")
    assert found, f"the search for {query!r} found nothing that names it: {results[:500]}"
    browser.screenshot(SHOTS / f"search_{query}.png")
