#!/usr/bin/env python3
"""Writes grid_20000.obj, the mesh of the `triangles` benchmark scene.

A 100x100 grid of quads, two triangles each (20,000 triangles), over
x, y in [-1.2, 1.2], bent into a gentle wave z = 0.15 sin(2x) cos(1.6y).
Every vertex has its exact normal (from the gradient of z) and texture
coordinates (s, t) = 2 * ((x + 1.2) / 2.4, (y + 1.2) / 2.4), two repeats of
the texture across the grid. Triangles wind counter-clockwise seen from +z.

The output is deterministic (fixed formatting, no randomness):
    python3 bench/scenes/make_grid.py            # -> bench/scenes/grid_20000.obj
"""
import math
import os

N = 100          # quads per side
HALF = 1.2       # the grid spans [-HALF, HALF] in x and y
REPEATS = 2.0    # texture repeats across the grid
AMP, KX, KY = 0.15, 2.0, 1.6


def main():
    out = [
        "# grid_20000.obj: written by make_grid.py (the baft benchmark's `triangles` scene)",
        f"# {N}x{N} quads, {2 * N * N} triangles, z = {AMP} sin({KX}x) cos({KY}y)",
    ]
    verts, texs, norms = [], [], []
    for j in range(N + 1):          # rows, along y
        for i in range(N + 1):      # columns, along x
            u, v = i / N, j / N
            x, y = -HALF + 2 * HALF * u, -HALF + 2 * HALF * v
            z = AMP * math.sin(KX * x) * math.cos(KY * y)
            dzdx = AMP * KX * math.cos(KX * x) * math.cos(KY * y)
            dzdy = -AMP * KY * math.sin(KX * x) * math.sin(KY * y)
            length = math.sqrt(dzdx * dzdx + dzdy * dzdy + 1.0)
            verts.append(f"v {x:.6f} {y:.6f} {z:.6f}")
            texs.append(f"vt {REPEATS * u:.6f} {REPEATS * v:.6f}")
            norms.append(f"vn {-dzdx / length:.6f} {-dzdy / length:.6f} {1.0 / length:.6f}")
    out += verts + texs + norms
    for j in range(N):
        for i in range(N):
            a = j * (N + 1) + i + 1           # OBJ indices start at 1
            b, c, d = a + 1, a + N + 2, a + N + 1  # (i+1, j), (i+1, j+1), (i, j+1)
            out.append(f"f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}")
            out.append(f"f {a}/{a}/{a} {c}/{c}/{c} {d}/{d}/{d}")
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "grid_20000.obj")
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
