#!/usr/bin/env python3
"""The browser build's tests (ctest label web): every demo page that WebGL2 can run is loaded by
headless Chromium from a server on 127.0.0.1, in its default picture and in each of its variants
(?variant=), its canvas screenshotted and compared with the headless desktop render of the same demo
and variant (`abinitio render`, same size and time) within tolerances
for a different rasterizer (SwiftShader against llvmpipe); pages of the demos that cannot run must
say why. Then a key (Tab: the next variant) and a drag sent to a page as DOM events (through
emscripten's GLFW, as a user's would be) must change the picture as the same input changes the
desktop's. Exits 77 (ctest: skipped) with the reason when chromium or the site is missing.

  tests/web/web_test.py --site build-web/site --tool build/abinitio [--only ID,ID] [--out DIR]
"""
import argparse
import functools
import html
import http.server
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import threading
import zlib

SKIP = 77
SIZE = 256
# A different rasterizer (coverage, multisample pattern, texture filtering and precision differ):
# the mean of |difference| over all channels, and the share of pixels with any channel more than 64
# apart, each under its bound. Measured on the passing demos here: see README, In a browser.
MEAN_LIMIT = 3.0
FAR_LIMIT = 0.02
# Demos whose pictures alias by design, differently on each rasterizer: compared after averaging
# 8 x 8 blocks, the mean under COARSE_MEAN_LIMIT and no more than FAR_LIMIT of the blocks more than
# 64 apart, so that what they show is checked, not where the aliases fall (mipmap: 7.9, 0% here).
COARSE = {"mipmap": "its GL_NEAREST and GL_LINEAR panels alias by design"}
COARSE_MEAN_LIMIT = 12.0


def read_png(path):
    """(width, height, rows of RGB tuples) of an 8-bit RGB or RGBA, non-interlaced PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    at, idat, header = 8, b"", None
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        raise ValueError(f"{path}: only 8-bit RGB/RGBA non-interlaced PNGs are read here")
    n = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * n
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - n] if i >= n else 0
            up = previous[i]
            corner = previous[i - n] if i >= n else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append(bytes(line))
        previous = line
    pixels = [[tuple(row[x * n:x * n + 3]) for x in range(width)] for row in rows]
    return width, height, pixels


def block_average(picture, n=8):
    """picture with each n x n block replaced by one pixel, its mean."""
    width, height, pixels = picture
    rows = []
    for by in range(0, height - n + 1, n):
        row = []
        for bx in range(0, width - n + 1, n):
            block = [pixels[y][x] for y in range(by, by + n) for x in range(bx, bx + n)]
            row.append(tuple(sum(p[c] for p in block) // len(block) for c in range(3)))
        rows.append(row)
    return width // n, height // n, rows


def difference(a, b):
    """(mean |difference| per channel, share of pixels more than 64 apart) of two equal-sized pictures."""
    total, far, count = 0, 0, 0
    for row_a, row_b in zip(a[2], b[2]):
        for pa, pb in zip(row_a, row_b):
            d = [abs(x - y) for x, y in zip(pa, pb)]
            total += sum(d)
            far += max(d) > 64
            count += 1
    return total / (3 * count), far / count


class Server:
    """The site on 127.0.0.1, on a free port, in a thread."""

    def __init__(self, site):
        handler = functools.partial(Quiet, directory=site)
        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
        self.port = self.httpd.server_address[1]
        threading.Thread(target=self.httpd.serve_forever, daemon=True).start()

    def url(self, page):
        return f"http://127.0.0.1:{self.port}/{page}"


class Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def chromium_command(chromium, profile, extra, url):
    return [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
            "--disable-background-networking", "--disable-component-update", "--disable-sync",
            f"--user-data-dir={profile}", "--hide-scrollbars", f"--window-size={SIZE},{SIZE}",
            "--virtual-time-budget=6000"] + extra + [url]


def screenshot(chromium, url, out):
    """The page's picture (canvas alone at the top left) into out; the page's text on failure."""
    with tempfile.TemporaryDirectory() as profile:
        r = subprocess.run(chromium_command(chromium, profile, [f"--screenshot={out}"], url),
                           capture_output=True, text=True, timeout=120)
    return r.returncode == 0 and os.path.exists(out)


def page_text(chromium, url):
    """The page's DOM after it ran, and the console's lines (to say why a picture is wrong)."""
    with tempfile.TemporaryDirectory() as profile:
        r = subprocess.run(chromium_command(chromium, profile, ["--dump-dom", "--enable-logging=stderr"], url),
                           capture_output=True, text=True, timeout=120)
    console = [l.split('"', 1)[-1] for l in r.stderr.splitlines() if "CONSOLE" in l]
    return r.stdout, console


def render(tool, out, demo, variant="", events=""):
    command = [tool, "render", demo, "--out", out, "--size", f"{SIZE}x{SIZE}", "--time", "1"]
    if variant:
        command += ["--variant", variant]
    if events:
        command += ["--events", events]
    r = subprocess.run(command, capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        raise RuntimeError(f"abinitio render {demo} failed: {r.stderr.strip()}")


def DragEvents(x0, y0, x1, y1):
    """The events script of the page's drag (web/demo.html sendInput: a move, the press, 8 moves, the
    release), in framebuffer pixels from the lower left, all at t = 1 s as the page's fixed clock."""
    fb = lambda x, y: f"{x:g} {SIZE - y:g}"
    steps = [f"1 move {fb(x0, y0)}", f"1 down {fb(x0, y0)}"]
    steps += [f"1 move {fb(x0 + (x1 - x0) * i / 8, y0 + (y1 - y0) * i / 8)}" for i in range(1, 9)]
    return "; ".join(steps + [f"1 up {fb(x1, y1)}"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--site", required=True)
    parser.add_argument("--tool", required=True)
    parser.add_argument("--only", default="")
    parser.add_argument("--out", default="")
    args = parser.parse_args()
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        print("SKIP: chromium is not installed (apt install chromium)")
        return SKIP
    listing = os.path.join(args.site, "demos.tsv")
    if not os.path.exists(listing):
        print(f"SKIP: no site in {args.site} (./web.sh builds it; it needs emscripten)")
        return SKIP
    out = args.out or tempfile.mkdtemp(prefix="abinitio-web-")
    os.makedirs(out, exist_ok=True)
    demos = []
    with open(listing, encoding="utf-8") as f:
        for line in f:
            id_, _, _, _, variants, why = line.rstrip("\n").split("\t")
            demos.append((id_, [v.split("=", 1)[0] for v in variants.split("|") if v], why))
    only = set(filter(None, args.only.split(",")))
    server = Server(args.site)
    failures = []

    def check(name, ok, detail):
        print(f"{'ok  ' if ok else 'FAIL'} {name}: {detail}", flush=True)
        if not ok:
            failures.append(name)

    def web(demo, query, tag):
        shot = os.path.join(out, f"{tag}-web.png")
        url = server.url(f"{demo}.html?bare=1&time=1&size={SIZE}x{SIZE}{query}")
        if not screenshot(chromium, url, shot):
            raise RuntimeError(f"chromium made no screenshot of {url}")
        return read_png(shot), url

    def explain(url):
        dom, console = page_text(chromium, url)
        failed = [l for l in dom.splitlines() if '<pre id="text" class="failed">' in l]
        return " | ".join((failed + console)[-6:])

    for demo, variants, why in demos:
        if only and demo not in only:
            continue
        if why:
            with open(os.path.join(args.site, demo + ".html"), encoding="utf-8") as f:
                text = f.read()
                check(f"{demo} (not in the browser)", html.escape(why) in text and "cannot run" in text,
                      f"its page says why: {why}")
            continue
        for variant in [""] + variants:
            name = f"{demo}:{variant}" if variant else demo
            tag = f"{demo}-{variant}" if variant else demo
            try:
                ref = os.path.join(out, f"{tag}-desktop.png")
                render(args.tool, ref, demo, variant=variant)
                picture, url = web(demo, f"&variant={variant}" if variant else "", tag)
                desktop = read_png(ref)
                coarse = demo in COARSE
                if coarse:
                    picture, desktop = block_average(picture), block_average(desktop)
                mean, far = difference(picture, desktop)
                limit = COARSE_MEAN_LIMIT if coarse else MEAN_LIMIT
                ok = mean < limit and far < FAR_LIMIT
                check(name, ok, ("8x8 blocks (" + COARSE[demo] + "): " if coarse else "") +
                      f"mean |diff| {mean:.2f} (< {limit}), pixels far apart {100 * far:.2f}% "
                      f"(< {100 * FAR_LIMIT:.0f}%)" + ("" if ok else " -- " + explain(url)))
            except (RuntimeError, ValueError, subprocess.TimeoutExpired) as e:
                check(name, False, str(e))

    # Input: a key and a drag sent to the page as DOM events change the picture as on the desktop.
    interactions = [
        ("chessboard", "Tab", "key:Tab", "", "checker"),
        ("cube-camera", "drag", "drag:128,128,200,150", DragEvents(128, 128, 200, 150), ""),
    ]
    for demo, label, spec, events, variant in interactions:
        if only and demo not in only:
            continue
        name = f"{demo} ({label} in the page)"
        try:
            before, _ = web(demo, "", f"{demo}-before")
            after, url = web(demo, "&input=" + spec, f"{demo}-{label}")
            ref = os.path.join(out, f"{demo}-{label}-desktop.png")
            render(args.tool, ref, demo, variant=variant, events=events)
            changed, _ = difference(after, before)
            mean, far = difference(after, read_png(ref))
            ok = changed > 1 and mean < MEAN_LIMIT and far < FAR_LIMIT
            check(name, ok, f"changed by {changed:.2f} (> 1); against the desktop's after the same input: "
                            f"mean {mean:.2f}, far {100 * far:.2f}%")
        except (RuntimeError, ValueError, subprocess.TimeoutExpired) as e:
            check(name, False, str(e))
    print(f"pictures in {out}")
    if failures:
        print(f"{len(failures)} failed: {' '.join(failures)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
