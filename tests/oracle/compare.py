#!/usr/bin/env python3
"""Renders tests/scenes/<name>.toml with baft and compares it with the oracle image
tests/reference/oracle/<name>.png: PSNR and the fraction of pixels with any channel off
by more than 8/255 (tolerance: PSNR >= 35 dB and <= 1%).  A scene whose header says
`# oracle-frame = N` is rendered at frame N.

    python3 tests/oracle/compare.py [NAME ...]      (needs `cargo build --release`)
"""
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image

ROOT = Path(__file__).resolve().parents[2]
BAFT = ROOT / "target/release/baft"


def compare(expected, actual):
    e = expected.astype(np.int32)
    a = actual.astype(np.int32)
    d = np.abs(e - a)
    mse = float((d * d).mean())
    psnr = float("inf") if mse == 0 else 10 * np.log10(255 * 255 / mse)
    off = float((d.max(axis=2) > 8).mean())
    return psnr, off, int(d.max())


def main(names):
    if not names:
        names = sorted(p.stem for p in (ROOT / "tests/scenes").glob("*.toml"))
    failed = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            toml = ROOT / "tests/scenes" / f"{name}.toml"
            m = re.search(r"^# oracle-frame = (\S+)", toml.read_text(), re.M)
            out = Path(tmp) / f"{name}.png"
            cmd = [str(BAFT), "render", str(toml), "-o", str(out)] + (["--frame", m.group(1)] if m else [])
            subprocess.run(cmd, check=True)
            exp = np.asarray(Image.open(ROOT / "tests/reference/oracle" / f"{name}.png").convert("RGB"))
            act = np.asarray(Image.open(out).convert("RGB"))
            psnr, off, mx = compare(exp, act)
            ok = psnr >= 35 and off <= 0.01
            failed += not ok
            print(f"{'ok  ' if ok else 'FAIL'} {name:28s} PSNR {psnr:6.2f} dB  off>8 {100 * off:6.3f}%  max {mx}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
