# SPDX-License-Identifier: BSD-3-Clause
"""Checks every internal link and anchor of a built HTML site, offline.

    python scripts/check_links.py docs/_build/html

For every .html file: each href and src that is not an external URL (http, https, mailto, data,
javascript) must name a file of the site, and each #fragment must be an id (or a legacy <a name>)
of the page it points to. Prints each broken link with the page it is on; exits 1 if there is any.
"""
from __future__ import annotations

import os
import sys
from html.parser import HTMLParser
from urllib.parse import unquote, urlsplit

EXTERNAL = ("http", "https", "mailto", "data", "javascript", "ftp", "tel")


class _Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.ids: set[str] = set()
        self.links: list[tuple[str, str]] = []  # (attribute, value)

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if value is None:
                continue
            if name == "id" or (tag == "a" and name == "name"):
                self.ids.add(value)
            elif name in ("href", "src") and tag not in ("base",):
                self.links.append((name, value))


def parse(path: str) -> _Page:
    p = _Page()
    with open(path, encoding="utf-8") as f:
        p.feed(f.read())
    return p


def check(site: str) -> list[str]:
    site = os.path.abspath(site)
    pages: dict[str, _Page] = {}
    for d, _, files in os.walk(site):
        for name in files:
            if name.endswith(".html"):
                path = os.path.join(d, name)
                pages[path] = parse(path)
    if not pages:
        return [f"{site}: no HTML pages"]
    broken = []
    for path, page in sorted(pages.items()):
        rel = os.path.relpath(path, site)
        for attr, value in page.links:
            url = urlsplit(value)
            if url.scheme in EXTERNAL or value.startswith("//"):
                continue
            if url.scheme:  # an unknown scheme is no internal link either
                continue
            target = path if not url.path else os.path.normpath(os.path.join(os.path.dirname(path), unquote(url.path)))
            if os.path.isdir(target):
                target = os.path.join(target, "index.html")
            if not target.startswith(site):
                broken.append(f"{rel}: {attr}={value!r} leaves the site")
                continue
            if not os.path.exists(target):
                broken.append(f"{rel}: {attr}={value!r}: no file {os.path.relpath(target, site)}")
                continue
            frag = unquote(url.fragment)
            if frag and target.endswith(".html"):
                ids = pages[target].ids if target in pages else parse(target).ids
                if frag not in ids:
                    broken.append(f"{rel}: {attr}={value!r}: no anchor #{frag} in {os.path.relpath(target, site)}")
    return broken


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        print("usage: check_links.py SITE_DIR", file=sys.stderr)
        return 2
    broken = check(argv[1])
    for b in broken:
        print("broken link:", b, file=sys.stderr)
    print(f"check_links: {'FAILED, ' + str(len(broken)) + ' broken' if broken else 'every internal link and anchor resolves'}")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
