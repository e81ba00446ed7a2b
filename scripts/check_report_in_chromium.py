"""Render a phugoid HTML report in headless Chromium and check that it displays whole.

Usage (from the repository root)::

    python scripts/check_report_in_chromium.py report.html [--screenshot shot.png] [--fragment responses]
    python scripts/check_report_in_chromium.py --aircraft cessna-182 --screenshot shot.png

With ``--aircraft`` the report is generated first (into a temporary directory). Chromium
(Debian package ``chromium``) loads the file with no network use and a fresh profile; its
DOM after the load (``--dump-dom``) is checked for every section id of
``phugoid.report.SECTION_IDS``, for the ``data-images-decoded`` count that the page's
inline script writes once loaded (every ``<img>`` with ``naturalWidth > 0``), and for no
section marked "unavailable". ``--screenshot`` also saves a PNG of the window (of the
``--fragment`` section when given). Prints a JSON summary; exit status 0 when every check
passes, 1 when one fails, 2 when Chromium cannot be found or run.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
from html.parser import HTMLParser
from pathlib import Path

#: Flags for a quiet, isolated headless run (no GPU, no network services, no first-run UI).
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run", "--hide-scrollbars",
         "--mute-audio", "--disable-extensions", "--disable-default-apps")
CANDIDATES = ("/usr/bin/chromium", "chromium", "chromium-browser", "google-chrome")


def find_chromium(explicit: str | None = None) -> str | None:
    """Path of a Chromium executable, or None."""
    for name in ((explicit,) if explicit else CANDIDATES):
        path = shutil.which(name) if name else None
        if path:
            return path
    return None


class _Dom(HTMLParser):
    """Collects section ids and statuses, <img> count and the <body> data attributes."""

    def __init__(self):
        super().__init__()
        self.sections: dict[str, str] = {}
        self.images = 0
        self.body: dict[str, str] = {}

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "section" and a.get("id"):
            self.sections[a["id"]] = a.get("data-status", "")
        elif tag == "img":
            self.images += 1
        elif tag == "body":
            self.body = {k: v or "" for k, v in a.items()}


def _run(chromium: str, args: list[str], timeout: float) -> subprocess.CompletedProcess:
    with tempfile.TemporaryDirectory(prefix="phugoid-chromium-") as profile:
        cmd = [chromium, *FLAGS, f"--user-data-dir={profile}", *args]
        return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


def check(report: Path, *, chromium: str, expected: tuple[str, ...], screenshot: Path | None = None,
          fragment: str | None = None, width: int = 1280, height: int = 1600, timeout: float = 120.0) -> dict:
    """Load ``report`` in Chromium and return the findings (``ok`` True when every check passed)."""
    url = report.resolve().as_uri()
    done = _run(chromium, ["--virtual-time-budget=15000", "--dump-dom", url], timeout)
    dom = _Dom()
    dom.feed(done.stdout)
    decoded, _, total = dom.body.get("data-images-decoded", "").partition("/")
    found = {
        "chromium": chromium, "report": str(report), "returncode": done.returncode,
        "sections_found": list(dom.sections), "missing_sections": [s for s in expected if s not in dom.sections],
        "sections_unavailable": [s for s, st in dom.sections.items() if st == "unavailable"],
        "images": dom.images, "images_expected": int(dom.body.get("data-images", "-1") or -1),
        "images_decoded": int(decoded) if decoded.isdigit() else None,
    }
    failures = []
    if done.returncode != 0 or not done.stdout.strip():
        failures.append(f"chromium exited {done.returncode}: {done.stderr.strip()[-500:]}")
    if found["missing_sections"]:
        failures.append(f"sections missing: {found['missing_sections']}")
    if found["sections_unavailable"]:
        failures.append(f"sections not available: {found['sections_unavailable']}")
    if found["images_decoded"] is None:
        failures.append("the page's load script did not run (no data-images-decoded on <body>)")
    elif found["images_decoded"] != dom.images or (total.isdigit() and int(total) != dom.images):
        failures.append(f"only {found['images_decoded']} of {dom.images} images decoded")
    if found["images_expected"] >= 0 and found["images_expected"] != dom.images:
        failures.append(f"{dom.images} <img> in the DOM, the report says {found['images_expected']}")
    if screenshot is not None:
        with tempfile.TemporaryDirectory(prefix="phugoid-shot-") as tmp:
            target = url
            if fragment:
                # headless Chromium paints nothing after scrolling to a #fragment of a long page, so
                # the screenshot is of a copy that shows the header, the navigation and that section
                page = report.read_text(encoding="utf-8").replace(
                    "</head>", f"<style>main > section:not(#{fragment}) {{ display: none; }}</style></head>", 1)
                copy = Path(tmp) / report.name
                copy.write_text(page, encoding="utf-8")
                target = copy.resolve().as_uri()
            shot = _run(chromium, [f"--window-size={width},{height}", "--virtual-time-budget=15000",
                                   f"--screenshot={screenshot.resolve()}", target], timeout)
        found["screenshot"] = str(screenshot)
        if shot.returncode != 0 or not screenshot.exists() or screenshot.stat().st_size == 0:
            failures.append(f"screenshot failed (exit {shot.returncode}): {shot.stderr.strip()[-500:]}")
    found["failures"] = failures
    found["ok"] = not failures
    return found


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("report", nargs="?", type=Path, help="the HTML report to check")
    parser.add_argument("--aircraft", help="generate the report of this aircraft first (built-in id or file)")
    parser.add_argument("--condition", help="with --aircraft: the reference condition")
    parser.add_argument("--screenshot", type=Path, help="save a PNG screenshot here")
    parser.add_argument("--fragment", help="section id to scroll to for the screenshot (e.g. responses)")
    parser.add_argument("--window-size", default="1280,1600", help="screenshot window WIDTH,HEIGHT [px]")
    parser.add_argument("--chromium", help="Chromium executable (default: /usr/bin/chromium or on PATH)")
    args = parser.parse_args(argv)
    if (args.report is None) == (args.aircraft is None):
        parser.error("give a REPORT file or --aircraft (one of them)")
    chromium = find_chromium(args.chromium)
    if chromium is None:
        print("chromium not found (Debian: apt-get install chromium); nothing checked", file=sys.stderr)
        return 2
    from phugoid.report import SECTION_IDS, write_report

    width, height = (int(v) for v in args.window_size.split(","))
    with tempfile.TemporaryDirectory(prefix="phugoid-report-") as tmp:
        report = args.report
        if report is None:
            report = Path(tmp) / "report.html"
            write_report(args.aircraft, report, args.condition)
        try:
            found = check(report, chromium=chromium, expected=SECTION_IDS, screenshot=args.screenshot,
                          fragment=args.fragment, width=width, height=height)
        except (OSError, subprocess.TimeoutExpired) as exc:
            print(f"could not run {chromium}: {exc}", file=sys.stderr)
            return 2
    print(json.dumps(found, indent=2))
    return 0 if found["ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
