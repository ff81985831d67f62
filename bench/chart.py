#!/usr/bin/env python3
"""Draws the medians table of a `bench/compare.sh` run as a bar chart.

    python3 bench/chart.py bench/results/2026-12-13.txt docs/images/speed.png

For each scene and thread count: baft's and llvmpipe's frames/s as bars,
scaled to the faster of the two, and the ratio baft / llvmpipe.
Needs Pillow (python3-pil).
"""
import re
import sys

from PIL import Image, ImageDraw, ImageFont


def medians(path):
    """(scene, threads, baft, llvmpipe, ratio) rows of the last table."""
    rows, inside = [], False
    for line in open(path, encoding="utf-8"):
        if line.startswith("== frames/s at"):
            inside, rows = True, []
            continue
        if inside:
            m = re.match(r"(\S+)\s+(\d+)\s+(\d+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)", line)
            if m:
                s, t, _, b, g, r = m.groups()
                rows.append((s, int(t), float(b), float(g), float(r)))
            elif line.strip() and not line.startswith("scene"):
                inside = False
    if not rows:
        sys.exit(f"chart.py: no medians table in {path}")
    return rows


def font(size, bold=False):
    name = "DejaVuSans-Bold.ttf" if bold else "DejaVuSans.ttf"
    try:
        return ImageFont.truetype(f"/usr/share/fonts/truetype/dejavu/{name}", size)
    except OSError:
        return ImageFont.load_default()


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = medians(sys.argv[1])
    bar_w, label_w, row_h = 420, 190, 46
    width, height = label_w + bar_w + 150, 70 + row_h * len(rows) + 30
    img = Image.new("RGB", (width, height), "white")
    d = ImageDraw.Draw(img)
    d.text((16, 14), "frames/s at 1920x1080, baft vs llvmpipe (medians of 5)", "black", font(17, True))
    baft_c, gl_c = (52, 110, 200), (170, 170, 170)
    d.rectangle((label_w, 44, label_w + 14, 56), baft_c)
    d.text((label_w + 20, 42), "baft", "black", font(13))
    d.rectangle((label_w + 80, 44, label_w + 94, 56), gl_c)
    d.text((label_w + 100, 42), "llvmpipe", "black", font(13))
    y = 70
    for scene, threads, b, g, r in rows:
        top = max(b, g)
        d.text((16, y + 8), f"{scene}, {threads} thread{'s' if threads > 1 else ''}", "black", font(14))
        for k, (v, c) in enumerate(((b, baft_c), (g, gl_c))):
            y0 = y + 4 + k * 18
            d.rectangle((label_w, y0, label_w + int(bar_w * v / top), y0 + 14), c)
            d.text((label_w + int(bar_w * v / top) + 6, y0), f"{v:g}", "black", font(12))
        d.text((label_w + bar_w + 70, y + 10), f"{r:.2f}x", (0, 120, 0) if r >= 1 else (180, 0, 0), font(15, True))
        y += row_h
    img.save(sys.argv[2])


if __name__ == "__main__":
    main()
