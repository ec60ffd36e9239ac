#!/usr/bin/env python3
"""index.html of a run and of an ensemble, opened in headless Chromium.

Makes a short run, a run without figures or analysis, a small ensemble and a small sweep with the
granpipe given (and resumes and analyses again, which must rewrite the pages), then for
each page checks in the DOM Chromium built: every <img>
decoded (the page's script marks <body data-images-loaded="N/M">) and one per figure
file; every number and verdict of the claims table as the results file holds it (each
cell names its JSON pointer: the rendered value and uncertainty must round from the
file's, the verdict must be the words of the file's value); a row for every section
of analysis.json; no URL that would reach the network. Keeps phone-sized (390 x 844)
and desktop screenshots in the output directory. Exits 77 (ctest: skipped) when there
is no chromium.

    report_browser_test.py --granpipe BIN --out DIR [--steps N]
"""

import argparse
import html.parser
import json
import math
import os
import pathlib
import re
import shutil
import subprocess
import sys

SKIP = 77
SECTIONS = ["flow", "transition", "plugs", "spatial_spectrum", "velocity_profile",
            "distances", "time_spectrum"]

# The words of each verdict, by what the file holds at the verdict's pointer.
BOOL_VERDICTS = {
    "/flow/jammed": {True: "jammed", False: "flowing"},
    "/transition/departed": {True: "departs from free fall", False: "no departure"},
    "/transition/has_plateau": {False: "no plateau"},
    "/spatial_spectrum/dominant": {True: "dominant wavelength",
                                   False: "no dominant wavelength"},
    "/velocity_profile/flat": {True: "flat", False: "not flat"},
}
FOUR_THIRDS = {True: "consistent with 4/3", False: "differs from 4/3"}


class Failures:
    def __init__(self):
        self.messages = []

    def check(self, condition, message):
        if not condition:
            self.messages.append(message)
        return condition


def find_chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return "/usr/bin/chromium" if os.access("/usr/bin/chromium", os.X_OK) else None


def chromium(browser, profile, *args):
    """Runs headless Chromium; its stderr (dbus and GPU warnings) is not a failure."""
    command = [browser, "--headless", "--no-sandbox", "--disable-gpu",
               "--disable-dev-shm-usage", "--no-first-run", "--hide-scrollbars",
               f"--user-data-dir={profile}", "--virtual-time-budget=20000", *args]
    result = subprocess.run(command, capture_output=True, text=True, timeout=300)
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} exited {result.returncode}:\n{result.stderr}")
    return result.stdout


def granpipe(binary, *args):
    result = subprocess.run([binary, *args], capture_output=True, text=True, timeout=3000)
    if result.returncode != 0:
        raise RuntimeError(f"granpipe {' '.join(args)} exited {result.returncode}:\n"
                           f"{result.stdout}\n{result.stderr}")


class Page(html.parser.HTMLParser):
    """The body's attributes, the images, the links and the claims table's cells."""

    def __init__(self):
        super().__init__()
        self.body = {}
        self.images = []
        self.urls = []
        self.cells = []  # (attributes, text) of every td with a data-key
        self._cell = None
        self._depth = 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "body":
            self.body = a
        if tag == "img":
            self.images.append(a.get("src", ""))
        for key in ("src", "href"):
            if key in a:
                self.urls.append(a[key] or "")
        if self._cell is not None:
            self._depth += tag == "td"
        elif tag == "td" and ("data-key" in a):
            self._cell = [a, ""]
            self._depth = 1

    def handle_endtag(self, tag):
        if self._cell is not None and tag == "td":
            self._depth -= 1
            if self._depth == 0:
                self.cells.append((self._cell[0], self._cell[1].strip()))
                self._cell = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell[1] += data


class TableRows(html.parser.HTMLParser):
    """The text of every cell, row by row, of every table of a page."""

    def __init__(self):
        super().__init__()
        self.rows = []
        self._cell = None

    def handle_starttag(self, tag, attrs):
        if tag == "tr":
            self.rows.append([])
        elif tag in ("td", "th") and self.rows:
            self._cell = ""

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._cell is not None:
            self.rows[-1].append(" ".join(self._cell.split()))
            self._cell = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell += data


def rows_of(text):
    parser = TableRows()
    parser.feed(text)
    return parser.rows


def at(document, pointer):
    node = document
    for token in pointer.split("/")[1:]:
        token = token.replace("~1", "/").replace("~0", "~")
        node = node[int(token)] if isinstance(node, list) else node[token]
    return node


NUMBER = r"[-+]?\d+(?:\.\d+)?"


def parse_measured(text):
    """'(1.739 ± 0.007) ×10−3' -> (value, uncertainty, decimals, exponent)."""
    text = text.replace("\u2212", "-").replace("\u00a0", " ")
    m = re.fullmatch(rf"\(?\s*({NUMBER})(?:\s*\u00b1\s*({NUMBER}))?\s*\)?"
                     rf"(?:\s*\u00d7\s*10\s*({NUMBER}))?", text)
    if not m:
        return None
    value, error, exponent = m.group(1), m.group(2), int(m.group(3) or 0)
    decimals = len(value.split(".")[1]) if "." in value else 0
    return float(value), (float(error) if error else None), decimals, exponent


def shown_as(number, shown, decimals, exponent):
    """Whether `shown` (scaled by 10^exponent, with `decimals` places) rounds from `number`."""
    if number is None:
        return False
    scaled = number / 10 ** exponent
    step = 10 ** -decimals
    return abs(scaled - shown) <= step / 2 * (1 + 1e-9) + 1e-12 * abs(scaled)


def check_claims(page, document, name, failures, sections=()):
    keys = set()
    for attrs, text in page.cells:
        key = attrs["data-key"]
        keys.add(key)
        where = f"{name}: cell {key} ({text!r})"
        try:
            value = at(document, key)
        except (KeyError, IndexError, ValueError, TypeError):
            failures.check(False, f"{where}: no such key in the file")
            continue
        if "verdict" in attrs.get("class", ""):
            if key.endswith("/available"):
                expected = "not available" if value is False else None
            elif key in BOOL_VERDICTS:
                expected = BOOL_VERDICTS[key].get(value)
            elif key.endswith("/vs_four_thirds/consistent_2sigma"):
                expected = FOUR_THIRDS[value]
            elif key.endswith("/vs_four_thirds/tested"):
                expected = "not tested" if value is False else None
            elif key.startswith("/summary/") and key.endswith("/n"):
                expected = "no seed has it" if value == 0 else None
            elif key.endswith("/fit/verdict"):
                expected = value.replace("_", " ")
            else:
                expected = None
            failures.check(expected is not None and text == expected,
                           f"{where}: verdict should read {expected!r} for {value!r}")
            continue
        parsed = parse_measured(text)
        if not failures.check(parsed is not None, f"{where}: not a number as shown"):
            continue
        shown, shown_error, decimals, exponent = parsed
        if not failures.check(isinstance(value, (int, float)) and not isinstance(value, bool),
                              f"{where}: the file holds {value!r}, not a number"):
            continue
        if shown_error is None:
            # Four significant digits, or a count in full.
            ok = (value == shown if isinstance(value, int) else
                  math.isclose(value / 10 ** exponent, shown,
                               rel_tol=6e-4, abs_tol=10 ** -decimals / 2 * 1.000001))
            failures.check(ok, f"{where}: shows {shown}e{exponent}, the file {value}")
        else:
            failures.check(shown_as(value, shown, decimals, exponent),
                           f"{where}: value {shown}e{exponent} does not round from {value}")
            error_key = attrs.get("data-uncertainty-key")
            if failures.check(error_key is not None, f"{where}: an uncertainty without a key"):
                error = at(document, error_key)
                failures.check(shown_as(error, shown_error, decimals, exponent),
                               f"{where}: uncertainty {shown_error}e{exponent} does not round "
                               f"from {error_key} = {error}")
    for section in sections:
        if document[section].get("available"):
            has_row = any(k.startswith(f"/{section}/") and k != f"/{section}/available"
                          for k in keys)
        else:
            has_row = f"/{section}/available" in keys
        failures.check(has_row, f"{name}: no row of the section {section}")
    return keys


def check_page(browser, directory, name, out, failures, results_file=None, sections=(),
               expect_figures=True, no_figures_text=None, local_links=("seed-",)):
    index = directory / "index.html"
    if not failures.check(index.is_file(), f"{name}: no index.html in {directory}"):
        return
    raw = index.read_text(encoding="utf-8")
    for bad in ("http:", "https:", "src=\"//", "href=\"//", "url(", "@import"):
        failures.check(bad not in raw, f"{name}: index.html holds {bad!r}")
    profile = out / f"chromium-profile-{name}"
    dom = chromium(browser, profile, "--dump-dom", index.resolve().as_uri())
    page = Page()
    page.feed(dom)
    figures = sorted(p.name for p in (directory / "figures").glob("*.png")) \
        if (directory / "figures").is_dir() else []
    loaded = page.body.get("data-images-loaded")
    failures.check(loaded == f"{len(figures)}/{len(figures)}",
                   f"{name}: data-images-loaded={loaded!r}, {len(figures)} PNG figures on disk")
    failures.check(len(page.images) == len(figures),
                   f"{name}: {len(page.images)} images for {len(figures)} figures")
    if expect_figures:
        failures.check(len(figures) > 0, f"{name}: no figures drawn")
    elif no_figures_text:
        failures.check(no_figures_text in dom, f"{name}: does not say {no_figures_text!r}")
    for url in page.urls:
        failures.check(url.startswith(("data:", "#", "figures/") + tuple(local_links)),
                       f"{name}: a link or source that leaves the page: {url[:80]!r}")
    for src in page.images:
        failures.check(src.startswith("data:image/"), f"{name}: an image not embedded")
    failures.check('name="viewport"' in raw, f"{name}: no viewport meta")
    if results_file is not None:
        document = json.loads((directory / results_file).read_text())
        keys = check_claims(page, document, name, failures, sections)
        failures.check(len(keys) >= 5, f"{name}: only {len(keys)} cells of {results_file}")
    shot = out / f"{name}-phone.png"
    chromium(browser, profile, f"--screenshot={shot}", "--window-size=390,844",
             index.resolve().as_uri())
    failures.check(shot.is_file() and shot.stat().st_size > 5000, f"{name}: no phone screenshot")
    desktop = out / f"{name}-desktop.png"
    chromium(browser, profile, f"--screenshot={desktop}", "--window-size=1280,1600",
             index.resolve().as_uri())
    print(f"{name}: {index} ({index.stat().st_size} bytes), images {loaded}, "
          f"screenshots {shot.name}, {desktop.name}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--granpipe", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--steps", type=int, default=40000)
    args = parser.parse_args()
    browser = find_chromium()
    if browser is None:
        print("SKIP: no chromium on PATH or at /usr/bin/chromium: the report's browser test "
              "needs Debian's chromium (make deps installs it)")
        return SKIP
    out = pathlib.Path(args.out).resolve()
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    failures = Failures()

    run = out / "run"
    granpipe(args.granpipe, "run", "poschel1992", "--steps", str(args.steps), "--out", str(run),
             "-q")
    check_page(browser, run, "run", out, failures, "analysis.json", SECTIONS)

    bare = out / "bare"
    granpipe(args.granpipe, "run", "poschel1992", "--steps", "2000", "--no-figures",
             "--no-analysis", "--out", str(bare), "-q")
    check_page(browser, bare, "bare", out, failures, expect_figures=False,
               no_figures_text="No figures")
    dom = (bare / "index.html").read_text()
    failures.check("No analysis" in dom, "bare: does not say it has no analysis")

    # Rewritten by the commands that change a directory: a resume to completion, an analysis.
    granpipe(args.granpipe, "run", "--resume", str(bare), "--steps", "3000", "--no-figures",
             "--no-analysis", "-q")
    failures.check("3000 of 3000 steps" in (bare / "index.html").read_text(),
                   "bare: index.html not rewritten by the resume to 3000 steps")
    granpipe(args.granpipe, "analyze", str(run), "--no-figures", "--bootstrap", "7")
    page = Page()
    page.feed((run / "index.html").read_text())
    document = json.loads((run / "analysis.json").read_text())
    failures.check(document["options"]["n_bootstrap"] == 7, "run: analyze --bootstrap 7 not used")
    check_claims(page, document, "run analysed again", failures, SECTIONS)

    ensemble = out / "ensemble"
    granpipe(args.granpipe, "ensemble", "poschel1992", "--seeds", "2", "--jobs", "2", "--steps",
             str(args.steps // 4), "--seed-bootstrap", "1", "--bootstrap", "1", "--out",
             str(ensemble), "-q")
    check_page(browser, ensemble, "ensemble", out, failures, "ensemble.json",
               expect_figures=False)
    for seed in ("seed-0001", "seed-0002"):
        failures.check(f'href="{seed}/index.html"' in (ensemble / "index.html").read_text(),
                       f"ensemble: no link to {seed}/index.html")

    # A sweep's page: per grid point the numbers of sweep.json, every member linked.
    sweep = out / "sweep"
    granpipe(args.granpipe, "sweep", "poschel1992", "--vary", "contact.mu=0.2,0.6", "--seeds",
             "2", "--steps", "3000", "--bootstrap", "1", "--out", str(sweep), "--quiet")
    members = sorted(p.name for p in sweep.iterdir() if (p / "run.json").is_file())
    check_page(browser, sweep, "sweep", out, failures, local_links=("contact.mu=",))
    html = (sweep / "index.html").read_text()
    failures.check(len(members) == 4, f"sweep: {len(members)} member directories, not 4")
    for member in members:
        failures.check(f'href="{member}/index.html"' in html, f"sweep: no link to {member}")
    document = json.loads((sweep / "sweep.json").read_text())
    rows = rows_of(html)
    for point in document["points"]:
        mu = point["values"]["contact.mu"]
        row = next((r for r in rows if r and r[0] == mu), None)
        if not failures.check(row is not None, f"sweep: no row for contact.mu = {mu}"):
            continue
        flux = point["measures"]["mass_flux_kg_s"]
        failures.check(any(float(c.split(" ")[0]) == float(f"{flux['mean']:.4g}")
                           for c in row if c[:1].isdigit()),
                       f"sweep: contact.mu = {mu}: mean flux {flux['mean']} not in {row}")
        failures.check(f"{point['members']}" in row, f"sweep: members of {mu} not shown")

    for message in failures.messages:
        print("FAIL:", message)
    return 1 if failures.messages else 0


if __name__ == "__main__":
    sys.exit(main())
