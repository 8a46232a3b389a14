"""Browser tests' fixture: the headless Chromium `echoagent render` drives
(`echoagent.sinks.chromium`, DevTools protocol over websockets), with test helpers.

Browser tests skip when Debian's `chromium` is missing, except in CI (CI=true), where
`.ci/run` installs it and a missing browser is a failure.
"""

from __future__ import annotations

import os
import re
import struct
import zlib
from collections.abc import Iterator
from typing import Any

import pytest

from echoagent.sinks.chromium import BrowserError, HeadlessChromium, chromium_path


class Browser(HeadlessChromium):
    """The shipped DevTools client (`echoagent.sinks.chromium`) plus what tests look at."""

    def pixels(self) -> tuple[int, int, list[bytes]]:
        """(width, height, RGB rows) of the page as it is now."""
        return decode_png(self.screenshot("png"))

    def wait_ready(self, what: str = "window.echoagentReplay", timeout: float = 60.0) -> None:
        """Until the page's state object says ready (its avatars are loaded)."""
        try:
            self.wait_for(f"!!({what} && {what}.ready)", timeout=timeout)
        except BrowserError:
            raise AssertionError(f"{what} never got ready; errors: {self.errors()}") from None

    def avatar_rows(self) -> list[int]:
        """Per image row (top first), how many pixels of the upper two thirds differ from
        the background colour (sampled in the top-left corner): the avatar, not the floor."""
        width, height, rows = self.pixels()
        bg = rows[4][12:15]
        out = []
        for y in range(height):
            row = rows[y]
            n = 0
            if y < 2 * height // 3:
                for x in range(0, width, 2):
                    if max(abs(row[3 * x + c] - bg[c]) for c in range(3)) > 40:
                        n += 1
            out.append(n)
        return out


@pytest.fixture
def browser() -> Iterator[Browser]:
    if chromium_path() is None:
        if os.environ.get("CI"):
            pytest.fail("chromium is not installed (.ci/run installs Debian's chromium)")
        pytest.skip("chromium is not installed")
    with Browser(1100, 700) as b:
        yield b


# URLs the bundled three.js / three-vrm carry as inert strings: an XML namespace, a
# shader comment, the VRM licence identifier. A page may contain these and no other.
INERT_URLS = {
    "http://www.w3.org/1999/xhtml",
    "http://hacksoflife.blogspot.ch/2009/11/per-pixel-tangent-space-normal-mapping.html",
    "https://vrm.dev/licenses/1.0/",
}


def network_urls(page: str) -> list[str]:
    """Every http(s) URL in a page except the bundle's inert ones."""
    return [u for u in re.findall(r"https?://[^\s\"'`)<>]*", page) if u not in INERT_URLS]


@pytest.fixture
def page_urls() -> Any:
    """`network_urls`, for tests (conftest modules are not importable by name here)."""
    return network_urls


def decode_png(data: bytes) -> tuple[int, int, list[bytes]]:
    """Minimal PNG decoder (8-bit RGB/RGBA, non-interlaced): returns width, height, rows."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, width = 8, b"", 0
    height = color = 0
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and color in (2, 6)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    bpp = 4 if color == 6 else 3
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows: list[bytes] = []
    prev = bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    # normalise to RGB rows
    if bpp == 4:
        rows = [bytes(b for i, b in enumerate(r) if i % 4 != 3) for r in rows]
    return width, height, rows
