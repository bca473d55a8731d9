#!/usr/bin/env python3
"""Writes the site's pages (web.sh runs it): one page per demo from web/demo.html (or, for a demo
WebGL2 cannot run, web/unsupported.html with the reason), and index.html with the gallery's
pictures as links. Input: the program's own list (`node abinitio.js --list`: id, chapter, section,
title, variants, why-not, tab-separated), so the reasons are written once, in web/WebMain.cpp."""
import html
import os
import sys


def read_demos(path):
    """The demos as dicts, in book order, from the --list output."""
    demos = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            fields = line.rstrip("\n").split("\t")
            if len(fields) != 6:
                sys.exit(f"make_pages.py: {path}:{number}: expected 6 tab-separated fields, got {len(fields)}")
            id_, chapter, section, title, variants, why = fields
            variants = [v.split("=", 1) for v in variants.split("|") if v]
            demos.append(dict(id=id_, chapter=int(chapter), section=section, title=title,
                              variants=variants, why=why))
    if not demos:
        sys.exit(f"make_pages.py: {path}: no demos listed")
    return demos


def fill(template, values):
    """template with each @KEY@ replaced by its (already escaped) value."""
    for key, value in values.items():
        template = template.replace("@" + key + "@", value)
    return template


def main():
    if len(sys.argv) != 5:
        sys.exit("usage: make_pages.py DEMOS.tsv DEMO_TEMPLATE.html UNSUPPORTED_TEMPLATE.html SITE_DIR")
    demos = read_demos(sys.argv[1])
    with open(sys.argv[2], encoding="utf-8") as f:
        page = f.read()
    with open(sys.argv[3], encoding="utf-8") as f:
        unsupported = f.read()
    site = sys.argv[4]
    os.makedirs(site, exist_ok=True)
    e = html.escape
    for i, d in enumerate(demos):
        previous, following = demos[i - 1], demos[(i + 1) % len(demos)]
        nav = (f'<a href="index.html">all demos</a> &middot; <a href="{e(previous["id"])}.html">&larr; '
               f'{e(previous["id"])}</a> &middot; <a href="{e(following["id"])}.html">{e(following["id"])} &rarr;</a>')
        if d["variants"]:
            nav += " &middot; variants: " + ", ".join(
                f'<a href="{e(d["id"])}.html?variant={e(name)}" title="{e(text)}">{e(name)}</a>'
                for name, text in d["variants"])
        values = dict(ID=e(d["id"]), TITLE=e(d["title"]), SECTION=e(d["section"]), NAV=nav, WHY=e(d["why"]))
        with open(os.path.join(site, d["id"] + ".html"), "w", encoding="utf-8") as f:
            f.write(fill(unsupported if d["why"] else page, values))
    runs = sum(1 for d in demos if not d["why"])
    cells = []
    for d in demos:
        note = f'<br><small class="why">not in the browser: {e(d["why"])}</small>' if d["why"] else ""
        cells.append(f'<figure><a href="{e(d["id"])}.html"><img src="gallery/{e(d["id"])}.png" width="160" '
                     f'height="160" alt="{e(d["id"])}"></a><figcaption><b>{e(d["id"])}</b><br>{e(d["title"])}'
                     f'<br><small>chapter {d["chapter"]}, section {e(d["section"])}</small>{note}</figcaption></figure>')
    index = f"""<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>abinitio in the browser</title>
<style>
  body {{ font-family: sans-serif; background: #222; color: #ddd; margin: 16px; }}
  figure {{ display: inline-block; margin: 8px; width: 160px; vertical-align: top; }}
  img {{ border: 1px solid #555; }} figcaption {{ font-size: 13px; }} small {{ color: #999; }}
  .why {{ color: #f86; }} a {{ color: #9cf; }}
</style>
</head>
<body>
<h1>abinitio &mdash; the demos of <i>Computer Graphics: Implementation and Explanation</i>, in the browser</h1>
<p>{runs} of {len(demos)} demos run here (WebGL2); each picture opens its demo. In a demo: drag and
keys as on the desktop, Tab for the variants, H for the help, PageUp/PageDown for the other demos.</p>
{chr(10).join(cells)}
</body>
</html>
"""
    with open(os.path.join(site, "index.html"), "w", encoding="utf-8") as f:
        f.write(index)
    print(f"make_pages.py: {len(demos)} pages ({runs} run in the browser) and index.html in {site}")


if __name__ == "__main__":
    main()
