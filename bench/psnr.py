#!/usr/bin/env python3
"""PSNR between two images of one size (RGB, 8 bits), and the share of pixels
with a channel off by more than 8/255:

    python3 bench/psnr.py A.png B.png [DIFF.png]
    -> "41.3 dB, 0.012% of pixels off by > 8"

DIFF.png, if given, gets the absolute difference, amplified 4x.
Needs Pillow and numpy."""
import sys

import numpy as np
from PIL import Image


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    a, b = (np.asarray(Image.open(p).convert("RGB"), dtype=np.int32) for p in sys.argv[1:3])
    if a.shape != b.shape:
        sys.exit(f"psnr.py: sizes differ: {a.shape[1]}x{a.shape[0]} and {b.shape[1]}x{b.shape[0]}")
    diff = np.abs(a - b)
    mse = float(np.mean(diff.astype(np.float64) ** 2))
    psnr = "identical" if mse == 0 else f"{10 * np.log10(255.0 ** 2 / mse):.1f} dB"
    off = 100.0 * float(np.mean(diff.max(axis=2) > 8))
    print(f"{psnr}, {off:.3f}% of pixels off by > 8")
    if len(sys.argv) == 4:
        Image.fromarray(np.clip(4 * diff, 0, 255).astype(np.uint8)).save(sys.argv[3])


if __name__ == "__main__":
    main()
