#!/usr/bin/env python3
"""Writes the two small textures of the oracle scenes (run once; the PNGs are kept).

* rgba_disc.png (64x64 RGBA): colour ramps (red along x, green down the picture, blue
  checks of 8 texels) under a radial alpha that falls from 255 at the centre to 0 at the
  rim, with a fully transparent ring, so every alpha from 0 to 255 occurs.
* luminance_rings.png (64x64 grey, PNG colour type 0): concentric rings times a ramp.
"""
import math
from pathlib import Path

from PIL import Image

HERE = Path(__file__).resolve().parent
N = 64

rgba = Image.new("RGBA", (N, N))
lum = Image.new("L", (N, N))
for y in range(N):          # y: PNG row, 0 = top
    for x in range(N):
        d = math.hypot(x + 0.5 - N / 2, y + 0.5 - N / 2) / (N / 2)
        a = max(0.0, min(1.0, 1.1 - d))
        if 0.45 < d < 0.55:
            a = 0.0
        b = 230 if ((x // 8) + (y // 8)) % 2 else 30
        rgba.putpixel((x, y), (x * 255 // (N - 1), y * 255 // (N - 1), b, round(255 * a)))
        ring = 0.5 + 0.5 * math.cos(d * math.pi * 5)
        lum.putpixel((x, y), round(255 * ring * (0.3 + 0.7 * x / (N - 1))))
rgba.save(HERE / "rgba_disc.png", optimize=True)
lum.save(HERE / "luminance_rings.png", optimize=True)
