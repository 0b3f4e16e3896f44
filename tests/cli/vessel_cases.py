#!/usr/bin/env python3
"""cli_vessel_cases: every built-in vessel's case fills and runs, exports a
clean STL, and a CAD vessel read back from the tote's STL fills like the tote.

- cases/{bohle,v_blender,double_cone,drum,drum_fixed_ends}_small.toml and
  the CAD examples cases/mesh_bin/hex_bin.toml (an ASCII STL in mm) and
  cases/mesh_shell/shell_drum.toml (a vessel body with 10 mm walls, inside =
  "walls": the free volume is the cavity it encloses), each cut to a short
  settle and 0.02 revolutions with --set: the run exits 0, prints its
  filling and the grid's free volume within 1 % of the closed form (the
  2 mm grid's smoothing, sdf_grid.hpp), and writes mixing.csv;
- `tumble geometry CASE --out DIR` of each writes vessel.stl: a binary STL
  whose size is 84 + 50 n, every normal of unit length and agreeing with
  its corners' order, no zero-area triangle, the enclosed volume (divergence
  theorem) within 0.3 % of the closed form (96-gons inscribed in circles);
  the drum with fixed ends writes its open shell and end_plates.stl, which
  together enclose it; shell_drum's vessel.stl is its mesh, which encloses
  the material (outer prism less the cavity) instead;
- the tiny blender case without its baffle, and the same with [vessel]
  type = "mesh" reading the vessel.stl `tumble geometry` wrote for it
  (relative to the case file), fill the same number of beads from the same
  fill_fraction and seed, and their grids' free volumes agree within 0.1 %;
  the mesh run resumes (extended) and analyses from elsewhere, and --resume
  refuses it once vessel.stl's bytes have changed (naming the file and
  [vessel] mesh), and resumes again once it is restored.
"""
import math
import os
import re
import struct

import clitest
from clitest import check, finish

ctx = clitest.Context()
SHORT = ["--set", "fill.settle_time=0.02", "--set", "blender.revolutions=0.02", "--set", "analysis.pictures_at=[0]",
         "--set", "analysis.interval=0.01", "--set", "output.snapshot_interval=0.02",
         "--set", "output.checkpoint_interval=0.02"]


def read_stl(path):
    with open(path, "rb") as f:
        data = f.read()
    n = struct.unpack_from("<I", data, 80)[0]
    tris = [struct.unpack_from("<12f", data, 84 + 50 * i) for i in range(n)]
    return len(data), n, tris


def check_stl(paths, closed_form, what):
    tris = []
    for path in paths:  # pieces that together make one closed surface
        size, n, part = read_stl(path)
        check(size == 84 + 50 * n and n > 0, f"{what}: {os.path.basename(path)}: {n} triangles, {size} bytes = 84 + 50 n")
        tris += part
    bad_normal = zero_area = 0
    six_v = 0.0
    for t in tris:
        nrm, a, b, c = t[0:3], t[3:6], t[6:9], t[9:12]
        u = [b[k] - a[k] for k in range(3)]
        w = [c[k] - a[k] for k in range(3)]
        cr = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        area2 = math.sqrt(sum(x * x for x in cr))
        if area2 == 0:
            zero_area += 1
            continue
        if abs(math.sqrt(sum(x * x for x in nrm)) - 1) > 1e-5 or sum(nrm[k] * cr[k] for k in range(3)) / area2 < 0.999:
            bad_normal += 1
        six_v += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) + a[2] * (b[0] * c[1] - b[1] * c[0])
    check(zero_area == 0, f"{what}: no zero-area triangle ({zero_area})")
    check(bad_normal == 0, f"{what}: every normal unit and along the corners' order ({bad_normal} bad)")
    v = abs(six_v) / 6
    check(abs(v / closed_form - 1) < 3e-3, f"{what}: encloses {v * 1e3:.4f} L, closed form {closed_form * 1e3:.4f} L")


def volumes(out):
    m = re.search(r"free volume ([0-9.]+) L from the grid \(closed form ([0-9.]+) L\)", out)
    return (float(m.group(1)), float(m.group(2))) if m else (None, None)


# shell_drum's mesh encloses its material: 48-gons of circumradius 110 mm
# (170 mm long) less 100 mm (150 mm long), n/2 r^2 sin(2 pi/n) each.
def ngon_prism(r, length, n=48):
    return n / 2 * r * r * math.sin(2 * math.pi / n) * length


SHELL_MATERIAL = (ngon_prism(0.110, 0.170) - ngon_prism(0.100, 0.150)) * 1e3  # L
for case_name in ("bohle_small", "v_blender_small", "double_cone_small", "drum_small", "drum_fixed_ends_small",
                  "mesh_bin/hex_bin", "mesh_shell/shell_drum"):
    case = os.path.join(clitest.REPO, "cases", case_name + ".toml")
    name = os.path.basename(case_name)
    rc, out, err = ctx.run(["run", case, "--out", ctx.path(name), *ctx.blender_args(), *SHORT], timeout=300)
    check(rc == 0, f"{name}: run exits 0 (rc {rc})")
    grid, exact = volumes(out + err)
    check(grid is not None and abs(grid / exact - 1) < 0.01, f"{name}: grid free volume {grid} L vs closed form {exact} L")
    check("filling:" in out + err, f"{name}: the run reports its filling")
    check(os.path.isfile(ctx.path(name, "mixing.csv")), f"{name}: mixing.csv written")
    rc, out, err = ctx.run(["geometry", case, "--out", ctx.path(name + "-geometry"), *ctx.blender_args()], timeout=300)
    check(rc == 0, f"{name}: tumble geometry exits 0")
    if rc == 0 and exact:
        stl = [ctx.path(name + "-geometry", "vessel.stl")]
        if name == "drum_fixed_ends_small":
            check("end plates: 2 plane walls fixed in the lab frame" in out, f"{name}: tumble geometry names the end plates")
            stl.append(ctx.path(name + "-geometry", "end_plates.stl"))
        check_stl(stl, (SHELL_MATERIAL if name == "shell_drum" else exact) * 1e-3, f"{name} vessel.stl")

# inside = "walls" with a mesh that encloses no cavity (the hex bin, a plain
# solid): refused (exit 2) naming the case file, the line and the key.
shell_case = os.path.join(clitest.REPO, "cases", "mesh_shell", "shell_drum.toml")
inside_line = next(i for i, text in enumerate(open(shell_case), 1) if text.startswith("inside"))
rc, out, err = ctx.run(["run", shell_case, "--out", ctx.path("no_cavity"), *ctx.blender_args(), *SHORT,
                        "--set", "vessel.mesh=../mesh_bin/hex_bin.stl"])
check(rc == 2 and f"shell_drum.toml:{inside_line}: [vessel] inside = \"walls\": the mesh encloses no cavity" in err,
      f"a mesh without a cavity is refused at its key (rc {rc}: {err.strip()[-300:]})")

# The tote through STL and back.
tiny = open(clitest.TINY_BLENDER).read().replace("count = 300", "fill_fraction = 0.05")
tote_case = ctx.path("tote.toml")
with open(tote_case, "w") as f:
    f.write(tiny)
no_baffle = ["--set", "baffle.enabled=false"]
rc, out, err = ctx.run(["geometry", tote_case, "--out", ctx.path("tote-geometry"), *ctx.blender_args(), *no_baffle])
check(rc == 0, "tote: tumble geometry exits 0")
mesh_case = ctx.path("tote-geometry", "..", "mesh_tote.toml")
mesh_text = re.sub(r"\[baffle\]\n(.*\n)*?\n", "", tiny).replace(
    "[grid]", '[vessel]\ntype = "mesh"\nmesh = "tote-geometry/vessel.stl"\n\n[grid]')
with open(mesh_case, "w") as f:
    f.write(mesh_text)
runs = {}
for what, case, extra in (("built-in tote", tote_case, no_baffle), ("mesh tote", mesh_case, [])):
    rc, out, err = ctx.run(["run", case, "--out", ctx.path(what.replace(" ", "_")), *ctx.blender_args(), *extra, *SHORT])
    check(rc == 0, f"{what}: run exits 0 (rc {rc})")
    m = re.search(r"filling: (\d+) particles", out + err)
    runs[what] = (int(m.group(1)) if m else None, volumes(out + err)[0])
print(runs)
(n0, v0), (n1, v1) = runs["built-in tote"], runs["mesh tote"]
check(n0 is not None and n0 == n1, f"the mesh tote fills {n1} beads, the built-in tote {n0}")
check(v0 and v1 and abs(v1 / v0 - 1) < 1e-3, f"free volumes {v1} L (mesh) and {v0} L (built in) within 0.1 %")

# The mesh run's case.toml names the mesh relative to the case file, not to
# the run directory: --resume (here extending the run) and `tumble analyze`,
# from another working directory, still find it (case_origin.txt).
mesh_run = ctx.path("mesh_tote")
origin = open(os.path.join(mesh_run, "case_origin.txt")).read().strip()
check(os.path.isabs(origin) and os.path.samefile(origin, os.path.dirname(mesh_case)),
      f"case_origin.txt names the case's directory ({origin})")
longer = [a if a != "blender.revolutions=0.02" else "blender.revolutions=0.04" for a in SHORT]
rc, out, err = ctx.run(["run", mesh_case, "--out", mesh_run, "--resume", *ctx.blender_args(), *longer])
check(rc == 0 and "extending the run" in err, f"mesh tote: --resume extends the run (rc {rc}: {err.strip()[-300:]})")
elsewhere = ctx.path("elsewhere")
os.makedirs(elsewhere, exist_ok=True)
rc, out, err = ctx.run(["analyze", os.path.abspath(mesh_run)], cwd=elsewhere)
check(rc == 0, f"mesh tote: tumble analyze from another directory exits 0 (rc {rc}: {err.strip()[-300:]})")

# The vessel's mesh edited under the run (here its STL header, 80 bytes no
# reader uses: the bytes differ, the surface not): --resume refuses it,
# naming the file and [vessel] mesh, and goes on once it is restored.
stl = ctx.path("tote-geometry", "vessel.stl")
original = open(stl, "rb").read()
with open(stl, "wb") as f:
    f.write(b"edited".ljust(80, b" ") + original[80:])
rc, out, err = ctx.run(["run", mesh_case, "--out", mesh_run, "--resume", *ctx.blender_args(), *longer])
check(rc == 2 and "vessel.stl" in err and "[vessel] mesh" in err and "has changed since the run" in err,
      f"mesh tote: --resume with the vessel's mesh edited is refused (rc {rc}: {err.strip()[-300:]})")
with open(stl, "wb") as f:
    f.write(original)
rc, out, err = ctx.run(["run", mesh_case, "--out", mesh_run, "--resume", *ctx.blender_args(), *longer])
check(rc == 0, f"mesh tote: --resume with the mesh restored exits 0 (rc {rc}: {err.strip()[-300:]})")
finish()
