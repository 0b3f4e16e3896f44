#!/usr/bin/env python3
"""Writes shell_drum.stl: an example CAD vessel body with wall thickness for a
mesh case with inside = "walls" (shell_drum.toml): a closed cylindrical
container about the x axis, its material between an outer 48-sided prism
(radius 110 mm, 170 mm long) and an inner one (radius 100 mm, 150 mm long:
walls and ends 10 mm thick), in millimetres (the case's scale = 0.001 turns
them into metres). ASCII STL, a triangle soup as CAD tools export it, the
outer surface facing out of the material and the inner one into the cavity.

    python3 cases/mesh_shell/make_shell_drum.py    # rewrites cases/mesh_shell/shell_drum.stl
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from ascii_stl import write_ascii_stl  # noqa: E402  (cases/ascii_stl.py)

SIDES = 48
R_OUT, L_OUT = 110.0, 170.0   # outer prism: circumradius and length, mm
R_IN, L_IN = 100.0, 150.0     # inner prism (the cavity), mm


def prism(r, length):
    """A closed prism about x, triangles counter-clockwise seen from outside."""
    ring = lambda x: [(x, r * math.cos(2 * math.pi * k / SIDES), r * math.sin(2 * math.pi * k / SIDES)) for k in range(SIDES)]
    lo, hi = ring(-length / 2), ring(length / 2)
    tris = []
    for k in range(SIDES):
        n = (k + 1) % SIDES
        tris += [(lo[k], lo[n], hi[n]), (lo[k], hi[n], hi[k])]
    for k in range(1, SIDES - 1):
        tris.append((hi[0], hi[k], hi[k + 1]))   # +x end, seen from +x: counter-clockwise in (y, z)
        tris.append((lo[0], lo[k + 1], lo[k]))   # -x end, seen from -x
    return tris


def main():
    tris = prism(R_OUT, L_OUT) + [(a, c, b) for a, b, c in prism(R_IN, L_IN)]  # the inner one faces the cavity
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "shell_drum.stl")
    write_ascii_stl(path, "shell_drum", tris)
    # Closed forms: a regular n-gon of circumradius r has area n/2 r^2 sin(2 pi/n).
    area = lambda r: SIDES / 2 * r * r * math.sin(2 * math.pi / SIDES)
    cavity = area(R_IN) * L_IN * 1e-6
    material = area(R_OUT) * L_OUT * 1e-6 - cavity
    print(f"wrote {path}: {len(tris)} triangles; cavity {cavity:.4f} L, material {material:.4f} L")


if __name__ == "__main__":
    main()
