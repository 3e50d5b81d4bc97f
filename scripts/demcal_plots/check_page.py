"""Checks a report page: every <img src> and local <a href> target exists, every PNG decodes
(matplotlib's reader) with a non-empty size, every SVG parses as XML with an <svg> root.

Given the DOM a browser produced (chromium --headless --dump-dom), the check runs on that DOM
too, so what the browser actually loaded and laid out is checked, not only the file on disk;
and the browser's DOM must hold as many images as the file."""
import os
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from urllib.parse import unquote, urlparse


class _Links(HTMLParser):
    def __init__(self):
        super().__init__()
        self.images, self.links = [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img":
            self.images.append(a.get("src") or "")
        elif tag == "a" and "href" in a:
            self.links.append(a["href"])


def _parse(path):
    p = _Links()
    with open(path, encoding="utf-8") as f:
        p.feed(f.read())
    return p


def _local(base_dir, ref):
    u = urlparse(ref)
    if u.scheme in ("http", "https", "mailto") or ref.startswith("#"):
        return None
    if u.scheme == "file":
        return unquote(u.path)
    return os.path.join(base_dir, unquote(u.path))


def _decodes(path):
    if path.endswith(".png"):
        import matplotlib.image

        img = matplotlib.image.imread(path)
        return img.shape[0] > 0 and img.shape[1] > 0
    if path.endswith(".svg"):
        root = ET.parse(path).getroot()
        return root.tag.endswith("svg")
    return os.path.getsize(path) > 0


def _check_refs(parsed, base_dir, label):
    problems = []
    if not parsed.images:
        problems.append(f"{label}: no <img> at all")
    for ref in parsed.images + parsed.links:
        path = _local(base_dir, ref)
        if path is None:
            continue
        if not os.path.isfile(path):
            problems.append(f"{label}: broken reference {ref!r} ({path} does not exist)")
            continue
        try:
            if (ref in parsed.images or path.endswith((".png", ".svg"))) and not _decodes(path):
                problems.append(f"{label}: {ref!r} does not decode")
        except Exception as e:  # any decoder error is the finding itself
            problems.append(f"{label}: {ref!r} does not decode ({e})")
    return problems


def check(index_html, dom_html=None):
    """The list of problems found (empty when the page is good)."""
    base = os.path.dirname(os.path.abspath(index_html))
    page = _parse(index_html)
    problems = _check_refs(page, base, index_html)
    if dom_html:
        dom = _parse(dom_html)
        if not dom.images and not page.images:
            problems.append(f"{dom_html}: the browser's DOM is empty")
        problems += _check_refs(dom, base, f"{dom_html} (browser DOM)")
        if len(dom.images) != len(page.images):
            problems.append(f"{dom_html}: the browser's DOM has {len(dom.images)} images, the "
                            f"page {len(page.images)}")
    return problems
