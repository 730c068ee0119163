"""An animation page in headless Chromium (Debian's /usr/bin/chromium, driven by Playwright;
Playwright's own browsers are never downloaded) with the network off: what the README's
pictures and the browser tests use.

    with offline_page("run.html") as shown:
        shown.page.evaluate("spacerobotAnimation.setFrame(100)")
        shown.page.screenshot(path="run.png")
        assert not shown.errors

May import: playwright, the standard library.
"""

from __future__ import annotations

import tempfile
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]
VIEWPORT = {"width": 1000, "height": 700}
LOAD_TIMEOUT_MS = 60_000


@dataclass
class ShownPage:
    """The open page, the console errors and uncaught exceptions it reported, and every
    request that would have left the machine (refused)."""

    page: object
    errors: list[str] = field(default_factory=list)
    network_requests: list[str] = field(default_factory=list)


@contextmanager
def offline_page(html: str | Path, viewport: dict | None = None):
    """Opens html from file:// in a fresh Chromium profile with the network off, waits until
    the animation is ready and yields a ShownPage."""
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory(prefix="spacerobot-chromium-") as profile, sync_playwright() as playwright:
        context = playwright.chromium.launch_persistent_context(
            profile, executable_path=CHROMIUM, args=CHROMIUM_FLAGS, headless=True, offline=True,
            viewport=viewport or VIEWPORT)
        try:
            page = context.pages[0] if context.pages else context.new_page()
            shown = ShownPage(page)

            def refuse(route):
                shown.network_requests.append(route.request.url)
                route.abort()

            context.route(lambda url: not url.startswith(("file:", "data:")), refuse)
            page.on("console", lambda m: m.type == "error" and shown.errors.append(m.text))
            page.on("pageerror", lambda e: shown.errors.append(str(e)))
            page.goto(Path(html).resolve().as_uri())
            page.wait_for_function("window.spacerobotAnimation !== undefined", timeout=LOAD_TIMEOUT_MS)
            yield shown
        finally:
            context.close()


def screenshot(html: str | Path, png: str | Path, time: float) -> Path:
    """A PNG of the page at the last frame at or before `time` (s)."""
    with offline_page(html) as shown:
        shown.page.evaluate(
            "t => { const a = spacerobotAnimation; let i = 0;"
            " while (i + 1 < a.frameCount && a.times[i + 1] <= t) i++; a.setFrame(i); }", time)
        shown.page.screenshot(path=str(png))
        if shown.errors:
            raise RuntimeError(f"{html}: the page reported {shown.errors}")
    return Path(png)
