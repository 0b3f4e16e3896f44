#!/usr/bin/env python3
"""cli_mesh_bodies: a blender case with two [[body]] meshes runs, and
`tumble geometry` exports them.

The tiny blender case without its baffle, with a 40 mm cube (an ASCII STL in
millimetres this script writes) twice: one turning with the tote low in its
hopper, one fixed in the lab frame at the axis centre (the tote turns round
it; nothing of the tote comes within its reach). Cut to a short settle and
0.02 revolutions with --set:

- the run exits 0, logs a grid for each body, and its free volume from the
  grids is within 1 % of the closed form, the tote's less the two cubes'
  64 cm3 (the cubes' own grids read 6 % high at 2.5 mm; the bulk of the
  difference is the tote's);
- `tumble geometry CASE --out DIR` prints each body's material volume within
  10 % of 64 cm3 and writes body_0.stl and fixed_cube.stl: 12 triangles each,
  enclosing 64 cm3.
- the run records both mesh files in meshes.txt (key, FNV-1a 64 of the
  bytes as this script computes it, absolute path); `--resume` refuses an
  edited cube.stl and a missing one (exit 2, naming the file, the key and how
  to go on, the run directory untouched), resumes once the file is back, and
  resumes a run directory without meshes.txt (from before the record) with a
  warning, writing the record;
- a `tumble sweep` whose finished point's cube.stl was edited since is
  refused (exit 2, naming the point, the file and its key; nothing runs),
  and skips the point once the file is restored;
- a fixed cube low in the hopper, where the turning tote's lid passes, is
  refused before anything is written (exit 2, naming the [[body]], the angle
  and the depth).
The fill keeping out of the bodies is tests/blender/mesh_body_fill_test.cpp
(it reads the bead positions directly).
"""
import os
import re
import struct

import clitest
from clitest import check, finish

ctx = clitest.Context()
SHORT = ["--set", "fill.settle_time=0.02", "--set", "blender.revolutions=0.02", "--set", "analysis.pictures_at=[0]",
         "--set", "analysis.interval=0.01", "--set", "output.snapshot_interval=0.02",
         "--set", "output.checkpoint_interval=0.02"]
CUBE = 6.4e-5  # m3, the 40 mm cube


def write_cube(path):
    h = 20.0
    v = [(-h, -h, -h), (h, -h, -h), (h, h, -h), (-h, h, -h), (-h, -h, h), (h, -h, h), (h, h, h), (-h, h, h)]
    faces = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
             (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]
    with open(path, "w") as f:
        f.write("solid cube\n")
        for t in faces:
            f.write("facet normal 0 0 0\nouter loop\n")
            for k in t:
                f.write("vertex %g %g %g\n" % v[k])
            f.write("endloop\nendfacet\n")
        f.write("endsolid cube\n")


def stl_volume(path):
    with open(path, "rb") as f:
        data = f.read()
    n = struct.unpack_from("<I", data, 80)[0]
    six_v = 0.0
    for i in range(n):
        t = struct.unpack_from("<12f", data, 84 + 50 * i)
        a, b, c = t[3:6], t[6:9], t[9:12]
        six_v += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) + a[2] * (b[0] * c[1] - b[1] * c[0])
    return n, abs(six_v) / 6


write_cube(ctx.path("cube.stl"))
tiny = open(clitest.TINY_BLENDER).read()
text = re.sub(r"\[baffle\]\n(.*\n)*?\n", "", tiny) + """
[[body]]
mesh = "cube.stl"
scale = 0.001
translation = [-0.03, 0.0, -0.09]

[[body]]
name = "fixed cube"
mesh = "cube.stl"
scale = 0.001
translation = [0.0, 0.0, 0.0775]
rotating = false
"""
case = ctx.path("bodies.toml")
with open(case, "w") as f:
    f.write(text)
no_baffle = ["--set", "baffle.enabled=false"]

rc, out, err = ctx.run(["run", case, "--out", ctx.path("run"), *ctx.blender_args(), *no_baffle, *SHORT], timeout=300)
check(rc == 0, f"run with two [[body]] meshes exits 0 (rc {rc})")
log = out + err
check("body 0 grid:" in log and "fixed cube grid:" in log, "the run logs a grid for each body")
m = re.search(r"free volume ([0-9.]+) L from the grid \(closed form ([0-9.]+) L\)", log)
check(m is not None, "the run logs its free volume")
if m:
    grid, exact = float(m.group(1)), float(m.group(2))
    check(abs(grid / exact - 1) < 0.01, f"free volume {grid} L from the grids, closed form {exact} L (the tote's less 2 cubes)")
check(os.path.isfile(ctx.path("run", "mixing.csv")), "the run writes mixing.csv")

rc, out, err = ctx.run(["geometry", case, "--out", ctx.path("geometry"), *ctx.blender_args(), *no_baffle], timeout=300)
check(rc == 0, f"tumble geometry exits 0 (rc {rc})")
for name in ("body 0", "fixed cube"):
    m = re.search(re.escape(name) + r": ([0-9.]+) cm3 of material from the grid", out)
    check(m is not None and abs(float(m.group(1)) * 1e-6 / CUBE - 1) < 0.1, f"{name}: grid material {m and m.group(1)} cm3")
    stl = ctx.path("geometry", name.replace(" ", "_") + ".stl")
    check(os.path.isfile(stl), f"{name}: {stl} written")
    if os.path.isfile(stl):
        n, v = stl_volume(stl)
        check(n == 12 and abs(v / CUBE - 1) < 1e-4, f"{name}: STL of {n} triangles enclosing {v * 1e6:.3f} cm3")


def fnv1a64(path):
    h = 14695981039346656037
    with open(path, "rb") as f:
        for byte in f.read():
            h = ((h ^ byte) * 1099511628211) % (1 << 64)
    return "%016x" % h


# The mesh record, and --resume against an edited, a missing and a restored mesh.
run_dir = ctx.path("run")
cube = ctx.path("cube.stl")
record = os.path.join(run_dir, "meshes.txt")
check(os.path.isfile(record), "the run writes meshes.txt")
rows = [line.split("\t") for line in open(record).read().splitlines() if line and not line.startswith("#")] \
    if os.path.isfile(record) else []
check([r[0] for r in rows] == ["[[body]] #0 mesh", "[[body]] #1 mesh"], f"meshes.txt names both bodies' keys ({rows})")
check(all(len(r) == 3 and r[1] == fnv1a64(cube) and os.path.isabs(r[2]) and os.path.samefile(r[2], cube) for r in rows),
      "meshes.txt: each line the FNV-1a 64 of cube.stl's bytes and its absolute path")
resume = ["run", case, "--out", run_dir, "--resume", *ctx.blender_args(), *no_baffle, *SHORT]
original = open(cube).read()
log_size = os.path.getsize(os.path.join(run_dir, "run.log"))
with open(cube, "w") as f:
    f.write(original.replace("vertex -20 ", "vertex -21 "))  # one face moved out by 1 mm
rc, out, err = ctx.run(resume)
check(rc == 2 and "cube.stl" in err and "[[body]] #0 mesh" in err and "has changed since the run" in err
      and "restore the file" in err and "start a new run" in err,
      f"--resume with an edited mesh is refused, naming the file and its key (rc {rc})")
check(os.path.getsize(os.path.join(run_dir, "run.log")) == log_size, "the refused resume leaves run.log untouched")
os.rename(cube, cube + ".away")
rc, out, err = ctx.run(resume)
check(rc == 2 and "cube.stl" in err and "[[body]] #0 mesh" in err and "is missing" in err and "start a new run" in err,
      f"--resume with the mesh gone is refused, naming it (rc {rc})")
os.remove(cube + ".away")
with open(cube, "w") as f:
    f.write(original)
rc, out, err = ctx.run(resume)
check(rc == 0 and "meshes.txt" not in err, f"--resume with the mesh restored runs (rc {rc})")
os.remove(record)
rc, out, err = ctx.run(resume)
check(rc == 0 and "warning:" in err and "meshes.txt is missing" in err,
      f"--resume of a run directory without meshes.txt runs, with a warning (rc {rc})")
check(os.path.isfile(record) and fnv1a64(cube) in open(record).read(), "... and records the meshes for later resumes")

# A sweep's finished point is checked against its mesh files too: an edited
# cube.stl is refused (exit 2, naming the point, the file and its key;
# nothing runs), the restored one skips the point.
sweep = ["sweep", case, "--vary", "fill.seed=1", "--out", ctx.path("sweep"), *ctx.blender_args(), *no_baffle, *SHORT]
rc, out, err = ctx.run(sweep, timeout=300)
check(rc == 0, f"a sweep of the mesh case runs (rc {rc})")
with open(cube, "w") as f:
    f.write(original.replace("vertex -20 ", "vertex -21 "))
rc, out, err = ctx.run(sweep)
check(rc == 2 and "tumble sweep: point fill.seed_1" in err and "cube.stl" in err and "[[body]] #0 mesh" in err
      and "has changed since the run" in err and "nothing was run" in err,
      f"a sweep whose finished point's mesh was edited is refused, naming the point and the file (rc {rc}): {err.strip()[-300:]}")
with open(cube, "w") as f:
    f.write(original)
rc, out, err = ctx.run(sweep)
check(rc == 0 and "finished earlier, skipped" in err, f"... and with the mesh restored the point is skipped (rc {rc})")

# A fixed body the turning walls pass through.
low = ctx.path("low.toml")
with open(low, "w") as f:
    f.write(text.replace("translation = [0.0, 0.0, 0.0775]", "translation = [0.03, 0.0, -0.09]"))
rc, out, err = ctx.run(["run", low, "--out", ctx.path("low-run"), *ctx.blender_args(), *no_baffle, *SHORT])
check(rc == 2 and "low.toml:" in err and '[[body]] #1 mesh ("fixed cube", fixed in the lab frame' in err
      and "deg about its axis" in err and "mm into the walls" in err,
      f"a fixed body in the turning walls' way is refused, naming it (rc {rc})")
check(not os.path.exists(ctx.path("low-run")), "... and no run directory is made")
finish()
