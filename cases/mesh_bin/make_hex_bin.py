#!/usr/bin/env python3
"""Writes hex_bin.stl: an example CAD vessel for a mesh case (hex_bin.toml),
a hexagonal bin on a hexagonal pyramid hopper with a closed outlet, in
millimetres (the case's scale = 0.001 turns them into metres), ASCII STL
with outward normals, as a CAD tool would export it: every facet written
with its own three corners (a triangle soup; tumble merges the corners).

    python3 cases/mesh_bin/make_hex_bin.py    # rewrites cases/mesh_bin/hex_bin.stl
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from ascii_stl import write_ascii_stl  # noqa: E402  (cases/ascii_stl.py)

R_BIN, H_BIN = 120.0, 160.0    # bin: circumradius and height, mm
R_OUT, H_HOP = 40.0, 120.0     # outlet circumradius, hopper height, mm


def ring(r, z):
    return [(r * math.cos(math.pi / 3 * k), r * math.sin(math.pi / 3 * k), z) for k in range(6)]


def main():
    lid, junction, outlet = ring(R_BIN, H_BIN), ring(R_BIN, 0.0), ring(R_OUT, -H_HOP)
    tris = []
    for k in range(6):
        n = (k + 1) % 6
        tris += [(junction[k], junction[n], lid[n]), (junction[k], lid[n], lid[k])]        # bin walls
        tris += [(outlet[k], outlet[n], junction[n]), (outlet[k], junction[n], junction[k])]  # hopper walls
    for k in range(1, 5):
        tris.append((lid[0], lid[k], lid[k + 1]))             # lid, seen from above: counter-clockwise
        tris.append((outlet[0], outlet[k + 1], outlet[k]))    # outlet, seen from below
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "hex_bin.stl")
    write_ascii_stl(path, "hex_bin", tris)
    # Closed form: hexagon area 3 sqrt(3)/2 r^2; prism plus frustum.
    area = lambda r: 1.5 * math.sqrt(3) * r * r
    a1, a2 = area(R_BIN), area(R_OUT)
    volume = a1 * H_BIN + H_HOP / 3 * (a1 + a2 + math.sqrt(a1 * a2))
    print(f"{path}: {len(tris)} triangles, enclosed volume {volume * 1e-6:.4f} L")


if __name__ == "__main__":
    main()
