"""The ASCII STL writer of the example meshes' generators (cases/mesh_bin,
cases/mesh_shell): every facet with its own three corners (a triangle soup,
as CAD tools export; tumble merges the corners) and its unit normal from
the corner order (counter-clockwise seen from the side it faces)."""
import math


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def write_ascii_stl(path, name, tris):
    """Writes the triangles (three (x, y, z) corners each) to `path` as solid `name`."""
    with open(path, "w") as f:
        f.write(f"solid {name}\n")
        for a, b, c in tris:
            nx, ny, nz = cross(sub(b, a), sub(c, a))
            norm = math.sqrt(nx * nx + ny * ny + nz * nz)
            f.write(f"  facet normal {nx / norm:.6e} {ny / norm:.6e} {nz / norm:.6e}\n    outer loop\n")
            for v in (a, b, c):
                f.write(f"      vertex {v[0]:.6f} {v[1]:.6f} {v[2]:.6f}\n")
            f.write("    endloop\n  endfacet\n")
        f.write(f"endsolid {name}\n")
