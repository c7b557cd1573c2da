#!/usr/bin/env python3
"""Checks a coral-report bundle (report.html, report.md, summary.json, tables/, figures/) for the CLI tests.

Usage (from a tests/cli/*.sh script):
  python3 tests/support/report_check.py BUNDLE [--study STUDY.yaml] [--allow-missing-values]
          [--numbers N | --min-numbers N] [--chromium] [--screenshot FILE] [--window WxH] [--timeout S]

Checks, each printed as "ok: ..." or "FAIL: ..." (exit 1 if any fails):
  - report.html is self-contained (every <img> is an embedded PNG, no external link or script);
  - the figures of summary.json (generic and section ones) are the embedded images, one each, and have
    non-empty PNG and SVG files; with --study, every figure the study names is among them and the only
    others are the ones a report section (summary.json "sections") adds;
  - every figure SVG (what gnuplot drew: the PNG comes from the same script) has the title of summary.json,
    and every plot frame in it a y-axis label and an x-axis label, each with a unit in [..] or (..)
    (an x axis whose tic labels are names, e.g. the variants of a bar chart, needs no unit); with --study
    the title, xlabel and ylabel the study gives are drawn as written;
  - every number of every table of summary.json equals the cell of report.html and of tables/<name>.csv
    (row names too); a missing value (json null) fails unless --allow-missing-values, which then wants an
    empty CSV cell and "—" or "n/a" in the HTML; section tables (summary.json "sections"): same header in
    the CSV, every text and number of HTML, CSV and JSON equal, a flagged cell (data-below-one) is < 1;
  - --numbers N: exactly N generic table numbers compared; --min-numbers N: at least N (default 1);
  - --chromium: headless Chromium renders the page (--dump-dom: body data-images = number of figures,
    data-broken-images = 0) and takes a screenshot (a PNG of the window size with more than a blank page in
    it, kept at --screenshot or copied to $CORAL_KEEP_SCREENSHOT); without chromium on PATH this prints SKIP.
Used as a module, parse_report(page) gives the tables ({name: rows of (text, flagged)}) and images.
"""
import argparse, csv, html, html.parser, json, os, re, shutil, struct, subprocess, sys, tempfile, zlib

NUMBER = re.compile(r"^\s*[-+−]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*$")


def has_unit(label):
    """A unit in [..] or (..) with something in it (the rule of report::has_unit)."""
    return re.search(r"\[\s*[^\]\s][^\]]*\]|\(\s*[^)\s][^)]*\)", label) is not None


class ReportParser(html.parser.HTMLParser):
    """Tables with data-table (rows of (cell text, data-below-one flag)), images, external resources."""

    def __init__(self):
        super().__init__()
        self.tables, self.imgs, self.external = {}, [], []
        self.cur = self.row = self.cell = None
        self.flag = False

    def handle_starttag(self, tag, a):
        a = dict(a)
        if tag == "table" and "data-table" in a:
            self.cur = a["data-table"]
            self.tables[self.cur] = []
        elif tag == "tr" and self.cur is not None:
            self.row = []
        elif tag == "td" and self.row is not None:
            self.cell, self.flag = "", a.get("data-below-one") == "1"
        elif tag == "img":
            self.imgs.append(a.get("data-figure"))
            if not a.get("src", "").startswith("data:image/png;base64,"):
                self.external.append(a.get("src"))
        elif tag in ("link", "script") and (a.get("href") or a.get("src")):
            self.external.append(a.get("href") or a.get("src"))

    def handle_endtag(self, tag):
        if tag == "td" and self.cell is not None:
            self.row.append((self.cell.strip(), self.flag))
            self.cell = None
        elif tag == "tr" and self.row is not None:
            if self.row:
                self.tables[self.cur].append(self.row)
            self.row = None
        elif tag == "table":
            self.cur = None

    def handle_data(self, data):
        if self.cell is not None:
            self.cell += data


def parse_report(page):
    p = ReportParser()
    p.feed(page)
    return p


class Checker:
    def __init__(self):
        self.failures = 0

    def expect(self, ok, what, detail=""):
        print(("ok: " if ok else "FAIL: ") + what + ("" if ok or not detail else ": " + detail))
        self.failures += 0 if ok else 1
        return ok


def study_figures(path):
    """The figures a study file names: list of dicts (name, title, xlabel, ylabel, type when PyYAML is there)."""
    try:
        import yaml
        with open(path, encoding="utf-8") as fh:
            doc = yaml.safe_load(fh)
        return [dict(f) for f in doc.get("figures", []) or []]
    except ImportError:  # fall back to the one-line flow style of the shipped studies: names only
        named, in_fig = [], False
        for ln in open(path, encoding="utf-8"):
            if ln.startswith("figures:"):
                in_fig = True
                continue
            if in_fig and re.match(r"^\S", ln):
                in_fig = False
            m = re.match(r"^  - \{name: ([\w.-]+),", ln)
            if in_fig and m:
                named.append({"name": m.group(1)})
        return named


SVG_TEXT = re.compile(r'<g transform="translate\(([-\d.]+),([-\d.]+)\)\s*(?:rotate\(([-\d.]+)\))?"[^>]*>\s*'
                      r"<text>(.*?)</text>", re.S)
SVG_FRAME = re.compile(r"d='M([\d.]+),([\d.]+) L\1,([\d.]+) L([\d.]+),\3 L\4,\2 L\1,\2 Z")


def svg_labels(svg):
    """Texts of a gnuplot SVG as (x, y, rotation, text) and its plot frames (x0, y0, x1, y1)."""
    texts = []
    for x, y, rot, t in SVG_TEXT.findall(svg):
        t = html.unescape(re.sub(r"<[^>]+>", "", t)).strip()
        if t:
            texts.append((float(x), float(y), float(rot or 0) % 360, t))
    rects = {(float(a), float(b), float(d), float(c)) for a, b, c, d in SVG_FRAME.findall(svg)}
    # the plot borders are the rectangles inside no other one (bars and key boxes lie inside a border)
    inside = lambda r, o: r != o and o[0] <= r[0] and o[1] <= r[1] and r[2] <= o[2] and r[3] <= o[3]
    frames = sorted(r for r in rects if not any(inside(r, o) for o in rects))
    return texts, frames


def check_figure_labels(c, name, svg_path, title, spec):
    """Title drawn; per plot frame a y label (rotated, left of it) and an x label (lowest text below it) with units."""
    texts, frames = svg_labels(open(svg_path, encoding="utf-8").read())
    drawn = {t for _, _, _, t in texts}
    bad, found = [], []
    if title not in drawn:
        bad.append("title %r not drawn" % title)
    if not frames:
        bad.append("no plot frame in the SVG")
    for k, (x0, y0, x1, y1) in enumerate(frames):
        where = "" if len(frames) == 1 else "panel %d " % (k + 1)
        side = lambda lo, hi: [t for x, y, r, t in texts
                               if r in (90.0, 270.0) and lo < x < hi and y0 <= y <= y1 and not NUMBER.match(t)]
        ylab, y2 = side(x0 - 100, x0), side(x1, x1 + 100)
        below = [(y, r, t) for x, y, r, t in texts if y > y1 and x0 - 5 <= x <= x1 + 5]
        flat = sorted((y, t) for y, r, t in below if r == 0.0 and not NUMBER.match(t))
        xlab = flat[-1][1] if flat else None
        tics = [t for y, r, t in below if t != xlab]
        categorical = any(not NUMBER.match(t) for t in tics)
        if not ylab or not all(has_unit(t) for t in ylab):
            bad.append("%sy-axis label with a unit: found %s" % (where, ylab))
        if xlab is None or not (categorical or has_unit(xlab)):
            bad.append("%sx-axis label with a unit: found %r (tic labels %s)" % (where, xlab, tics[:6]))
        if not all(has_unit(t) for t in y2):
            bad.append("%sy2-axis label with a unit: found %s" % (where, y2))
        found.append("%s%r / %r%s" % (where, xlab, " | ".join(ylab), " | y2 %r" % " | ".join(y2) if y2 else ""))
    for key in ("title", "xlabel", "ylabel"):
        if spec and spec.get(key) and spec[key] not in drawn:
            bad.append("the study's %s %r is not drawn" % (key, spec[key]))
    c.expect(not bad, "figure %s: PNG + SVG, title, axis labels with units (x / y: %s)" % (name, "; ".join(found)),
             "; ".join(bad))


def same_number(v, *cells):
    """True when every cell text reads as exactly the number v."""
    try:
        return all(float(x) == v for x in cells)
    except ValueError:
        return False


def check_tables(c, d, s, p, allow_missing):
    n = 0
    for t in s["tables"]:
        rows = p.tables.get(t["name"])
        if not c.expect(rows is not None and len(rows) == len(t["rows"]), "table %s: %d rows in report.html" %
                        (t["name"], len(t["rows"])), "html rows %s" % rows):
            continue
        with open(os.path.join(d, t["csv"]), newline="", encoding="utf-8") as fh:
            crow = list(csv.reader(fh))[1:]
        c.expect(len(crow) == len(t["rows"]), "table %s: %d rows in %s" % (t["name"], len(t["rows"]), t["csv"]),
                 "%d csv rows" % len(crow))
        off = 2 if t["reference"] else 1
        bad = []
        for hr, cr, jr in zip(rows, crow, t["rows"]):
            hr = [x[0] for x in hr]
            if hr[0] != jr["variant"] or cr[0] != jr["variant"]:
                bad.append("row name %s/%s/%s" % (hr[0], cr[0], jr["variant"]))
            for k, v in enumerate(jr["values"]):
                h, cc = hr[off + k], cr[off + k]
                if v is None:
                    if not allow_missing or cc != "" or h not in ("—", "n/a"):
                        bad.append("%s col %d: no value (html %r csv %r)" % (jr["variant"], k, h, cc))
                    continue
                n += 1
                if not same_number(v, h, cc):
                    bad.append("%s col %d: html %s csv %s json %r" % (jr["variant"], k, h, cc, v))
        c.expect(not bad, "table %s: html = csv = summary.json" % t["name"], "; ".join(bad[:8]))
    return n


def check_sections(c, d, s, p):
    for sname, sec in (s.get("sections") or {}).items():
        c.expect(not sec.get("problems"), "section %s: no problems" % sname, str(sec.get("problems")))
        m = 0
        for t in sec.get("tables", []):
            rows = p.tables.get(t["name"])
            with open(os.path.join(d, t["csv"]), newline="", encoding="utf-8") as fh:
                crow = list(csv.reader(fh))
            c.expect(crow and crow[0] == t["header"], "section table %s: csv header" % t["name"],
                     "%s vs %s" % (crow[0] if crow else None, t["header"]))
            if not c.expect(rows is not None and len(rows) == len(t["rows"]) == len(crow) - 1,
                            "section table %s: %d rows in html and csv" % (t["name"], len(t["rows"])),
                            "html %s csv %d" % (None if rows is None else len(rows), len(crow) - 1)):
                continue
            bad = []
            for hr, cr, jr in zip(rows, crow[1:], t["rows"]):
                if len(hr) != len(jr) or len(cr) != len(jr):
                    bad.append("row lengths %d/%d/%d" % (len(hr), len(cr), len(jr)))
                    continue
                for (h, fl), cc, v in zip(hr, cr, jr):
                    if isinstance(v, str):
                        if h != v.strip() or cc != v:
                            bad.append("text html %r csv %r json %r" % (h, cc, v))
                        continue
                    m += 1
                    if not same_number(v, h, cc):
                        bad.append("html %s csv %s json %r" % (h, cc, v))
                    if fl and not v < 1:
                        bad.append("flagged %s >= 1" % h)
            c.expect(not bad, "section table %s: html = csv = summary.json" % t["name"], "; ".join(bad[:8]))
        print("section %s: %d tables, %d numbers compared" % (sname, len(sec.get("tables", [])), m))


def png_info(path):
    """(width, height, distinct byte values of the decoded rows) of a PNG, or None if it is not one."""
    with open(path, "rb") as fh:
        data = fh.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    w, h = struct.unpack(">II", data[16:24])
    idat, pos = b"", 8
    while pos < len(data):
        ln, kind = struct.unpack(">I4s", data[pos:pos + 8])
        if kind == b"IDAT":
            idat += data[pos + 8:pos + 8 + ln]
        pos += 12 + ln
    try:
        return w, h, len(set(zlib.decompress(idat)))
    except zlib.error:
        return w, h, 0


def check_chromium(c, d, nfig, shot, window, timeout):
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if not browser:
        print("SKIP: chromium not installed: headless render check not run (apt-get install chromium)")
        return
    prof = tempfile.mkdtemp(prefix="coral_chrome_")
    try:
        flags = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--no-first-run",
                 "--hide-scrollbars", "--virtual-time-budget=5000", "--user-data-dir=" + prof]
        url = "file://" + os.path.abspath(os.path.join(d, "report.html"))
        try:
            dom = subprocess.run(flags + ["--dump-dom", url], capture_output=True, text=True, timeout=timeout).stdout
        except subprocess.TimeoutExpired:
            dom = ""
        m = re.search(r'data-images="(\d+)" data-broken-images="(\d+)"', dom)
        c.expect(m is not None and int(m.group(1)) == nfig and m.group(2) == "0",
                 "chromium: %d images, none broken" % nfig,
                 "body attributes %s" % (m.group(0) if m else "not set (page script did not run)"))
        w, h = window
        shot = shot or os.path.join(prof, "shot.png")
        try:
            subprocess.run(flags + ["--window-size=%d,%d" % (w, h), "--screenshot=" + shot, url], capture_output=True,
                           timeout=timeout)
        except subprocess.TimeoutExpired:
            pass
        info = png_info(shot) if os.path.exists(shot) else None
        c.expect(info is not None and info[:2] == (w, h) and info[2] > 16, "chromium screenshot %dx%d with content" %
                 (w, h), "got %s" % (info,))
        keep = os.environ.get("CORAL_KEEP_SCREENSHOT")
        if keep and info:
            shutil.copy(shot, keep)
    finally:
        shutil.rmtree(prof, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bundle")
    ap.add_argument("--study")
    ap.add_argument("--allow-missing-values", action="store_true")
    ap.add_argument("--numbers", type=int)
    ap.add_argument("--min-numbers", type=int, default=1)
    ap.add_argument("--chromium", action="store_true")
    ap.add_argument("--screenshot")
    ap.add_argument("--window", default="1200x3000")
    ap.add_argument("--timeout", type=float, default=30)
    a = ap.parse_args()
    d, c = a.bundle, Checker()
    s = json.load(open(os.path.join(d, "summary.json"), encoding="utf-8"))
    p = parse_report(open(os.path.join(d, "report.html"), encoding="utf-8").read())
    c.expect(os.path.getsize(os.path.join(d, "report.md")) > 0, "report.md written")
    c.expect(not p.external, "report.html is self-contained", "external: %s" % p.external)
    figs = [f["name"] for f in s["figures"]]
    c.expect(sorted(figs) == sorted(x for x in p.imgs if x) and len(p.imgs) == len(figs),
             "%d figures of summary.json embedded in report.html" % len(figs), "images %s" % p.imgs)
    specs = {}
    if a.study:
        specs = {f["name"]: f for f in study_figures(a.study)}
        sect = {n for sec in (s.get("sections") or {}).values() for n in sec.get("figures", [])}
        c.expect(set(specs) <= set(figs), "every figure the study names is drawn (%d)" % len(specs),
                 "missing %s" % sorted(set(specs) - set(figs)))
        c.expect(set(figs) <= set(specs) | sect, "no figure drawn that the study does not name",
                 str(sorted(set(figs) - set(specs) - sect)))
    for f in s["figures"]:
        files = [os.path.join(d, f[k]) for k in ("png", "svg")]
        if all(os.path.exists(x) and os.path.getsize(x) > 0 for x in files):
            check_figure_labels(c, f["name"], files[1], f["title"], specs.get(f["name"]))
        else:
            c.expect(False, "figure %s: PNG and SVG written" % f["name"], "missing or empty: %s" % files)
    n = check_tables(c, d, s, p, a.allow_missing_values)
    print("compared %d table numbers" % n)
    if a.numbers is not None:
        c.expect(n == a.numbers, "%d table numbers (expected %d)" % (n, a.numbers))
    else:
        c.expect(n >= a.min_numbers, "at least %d table numbers (%d)" % (a.min_numbers, n))
    check_sections(c, d, s, p)
    if a.chromium:
        check_chromium(c, d, len(figs), a.screenshot, tuple(int(x) for x in a.window.split("x")), a.timeout)
    print("report_check: %s" % ("all checks passed" if c.failures == 0 else "%d check(s) failed" % c.failures))
    return 1 if c.failures else 0


if __name__ == "__main__":
    sys.exit(main())
