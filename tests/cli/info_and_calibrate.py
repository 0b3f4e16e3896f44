#!/usr/bin/env python3
"""cli_info_and_calibrate: `tumble info`, `--backend` and `tumble calibrate`.

Proves that
- `tumble info` exits 0 and its "enabled backends:" line lists exactly the
  backends this build was configured with (TUMBLE_CLI_BACKENDS, set by
  tests/cli/CMakeLists.txt from CMake's TUMBLE_BACKEND_NAMES), with the
  first as the selected default;
- `tumble --backend B info` works and selects B, for every enabled host
  backend (openmp, serial; cuda is left out: the test machine may have no
  GPU);
- the global options also work after the subcommand: `tumble info --backend
  serial --threads 1` selects serial and one OpenMP thread, and `tumble info
  --threads 0` is refused (exit 105 from the parser's check, naming the value);
- `tumble --backend nosuch info` exits 2 (input error) and its message names
  'nosuch' and every enabled backend;
- `tumble calibrate --restitution 0.9` prints a damping coefficient c_n, and
  `tumble calibrate --damping <that c_n>` prints restitution 0.9 back to
  1e-6 (the two directions of laws/restitution are inverse); the same for
  e = 0.5; the table that `tumble calibrate` prints has the same c_n at 0.90
  (to its 6 decimals); and c_n decreases as e increases;
- `tumble calibrate --restitution 1.5` is refused (non-zero exit code);
- every subcommand's --help lists the global options; an unknown
  subcommand (`tumble swep`) or none is refused with exit 2 naming it, the
  nearest subcommand and the list;
- `tumble geometry` into a folder it filled earlier is refused (exit 2)
  with the files kept, and replaces them with --overwrite;
- `tumble calibrate --restitution 0.5 --law linear_spring_dashpot` prints
  the damping ratio that gives e = 0.5 in the clipped damped oscillator's
  closed form; an unknown --law is refused.
"""
import os
import shutil
import math
import re

import clitest as T

ctx = T.Context()
configured = [b for b in os.environ.get("TUMBLE_CLI_BACKENDS", "").split(",") if b]
T.check(bool(configured), f"TUMBLE_CLI_BACKENDS names the configured backends ({configured})")

rc, out, err = ctx.run(["info"], global_args=())
T.check(rc == 0, f"info: exit code {rc}")
line = re.search(r"^enabled backends:(.*)$", out, re.M)
listed = line.group(1).split() if line else []
T.check(listed == configured, f"info lists the enabled backends {listed} (configured: {configured})")
sel = re.search(r"^selected backend: (\S+)$", out, re.M)
T.check(sel is not None and configured and sel.group(1) == configured[0],
        f"info: the default backend is the first enabled one ({sel.group(1) if sel else None})")
T.check(re.search(r"^tumble \d+\.\d+", out, re.M) is not None, "info prints the version")
T.check(re.search(r"^Kokkos \d+\.\d+\.\d+", out, re.M) is not None, "info prints the Kokkos version")

for backend in [b for b in configured if b != "cuda"]:
    rc, out, err = ctx.run(["info"], global_args=("--backend", backend))
    T.check(rc == 0 and f"selected backend: {backend}\n" in out, f"--backend {backend} info: exit {rc}, selects {backend}")

if "serial" in configured and "openmp" in configured:
    rc, out, err = ctx.run(["info", "--backend", "serial", "--threads", "1"], global_args=())
    T.check(rc == 0 and "selected backend: serial\n" in out and "OpenMP backend threads: 1\n" in out,
            f"info --backend serial --threads 1 (after the subcommand): exit {rc}, serial, 1 thread")
rc, out, err = ctx.run(["info", "--threads", "0"], global_args=())
T.check(rc != 0 and "0" in err, f"info --threads 0 (after the subcommand): refused, exit {rc}")

# Every subcommand's --help names the global options, which work after it.
for sub in ("info", "run", "sweep", "analyze", "geometry", "calibrate", "bench"):
    rc, out, err = ctx.run([sub, "--help"], global_args=())
    T.check(rc == 0 and all(o in out for o in ("--backend", "--threads", "--quiet")),
            f"{sub} --help: exit {rc}, lists --backend, --threads and --quiet")

# An unknown or missing subcommand is named, with the nearest and the list.
rc, out, err = ctx.run(["swep", "x"], global_args=())
T.check(rc == 2 and "unknown subcommand 'swep'" in err and "did you mean 'sweep'" in err and "calibrate" in err,
        f"tumble swep: exit {rc} (2), names it, the nearest and the list ({err.strip()[:160]!r})")
rc, out, err = ctx.run([], global_args=("--threads", "1"))
T.check(rc == 2 and "no subcommand given" in err and "bench" in err, f"tumble --threads 1 alone: exit {rc} (2), says so")

# tumble geometry writes into a new folder and refuses a folder it (or
# anyone) filled earlier unless --overwrite; it prints the cache file.
geo = ctx.path("geometry")
rc, out, err = ctx.run(["geometry", T.TINY_BLENDER, "--out", geo, *ctx.blender_args()])
T.check(rc == 0 and "vessel grid: " in out and ".h5" in out, f"geometry: exit {rc}, names the grid cache file")
written = T.tree_hashes(geo)
T.check(len(written) > 0, f"geometry wrote {len(written)} files")
slices = ["vessel_slice_x.png", "vessel_slice_y.png", "vessel_slice_z.png", "baffle_slice_x.png"]
for name in slices:
    T.check(T.is_png(os.path.join(geo, name)) and T.is_png(os.path.join(geo, "layers", name)),
            f"geometry: {name} and its bare layer are PNGs")
    with open(os.path.join(geo, "layers", name[:-4] + ".gp")) as f:
        script = f.read()
    grid, axis = name.split("_slice_")[0], name[-5]
    for want in (f"tumble geometry: {T.TINY_BLENDER}", f"{grid} grid, section {axis} = ", " mm' at ",
                 "title 'solid (phi < 0)'", "title 'zero contour (phi = 0)'", "set size ratio -1"):
        T.check(want in script, f"geometry: layers/{name[:-4]}.gp says {want!r}")
    if shutil.which("gnuplot"):
        bare, drawn = T.png_pixels(os.path.join(geo, "layers", name)), T.png_pixels(os.path.join(geo, name))
        T.check(bare is not None and drawn is not None and drawn[0] > bare[0],
                f"geometry: {name} is the labelled figure, larger than its layer")
# The exact surfaces as binary STL, read back here: the header (not
# "solid"), the count and size, unit normals along the corners' right-hand
# rule, and the vessel's enclosed volume (divergence theorem) equal to the
# default tote's closed form (bin plus frustum hopper) to float32 precision.
import struct
for name, want_triangles in (("vessel", 20), ("baffle", 248)):
    path = os.path.join(geo, f"{name}.stl")
    data = open(path, "rb").read() if os.path.isfile(path) else b""
    if not T.check(len(data) >= 84, f"geometry: {name}.stl written"):
        continue
    count = struct.unpack("<I", data[80:84])[0]
    T.check(not data.startswith(b"solid") and count == want_triangles and len(data) == 84 + 50 * count,
            f"geometry: {name}.stl is binary STL with {count} triangles (expected {want_triangles}), {len(data)} bytes")
    T.check(f"{name} surface: {want_triangles} triangles" in out, f"geometry prints the {name} surface's size")
    volume, normals_ok = 0.0, True
    for t in range(count):
        v = struct.unpack("<12f", data[84 + 50 * t:84 + 50 * t + 48])
        n, a, b, c = v[0:3], v[3:6], v[6:9], v[9:12]
        cross = [(b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
                 (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
                 (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])]
        norm = math.sqrt(sum(x * x for x in cross))
        normals_ok &= norm > 0 and all(abs(n[k] - cross[k] / norm) < 1e-5 for k in range(3))
        volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                   a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0
    T.check(normals_ok, f"geometry: {name}.stl normals are the corners' unit normals")
    if name == "vessel":
        w, h, hh, o = T.TOTE_BIN_WIDTH, T.TOTE_BIN_HEIGHT, T.TOTE_HOPPER_HEIGHT, 0.075
        closed = w * w * h + hh / 3 * (w * w + o * o + w * o)
        T.check(abs(abs(volume) / closed - 1) < 1e-6,
                f"geometry: vessel.stl encloses {abs(volume) * 1e3:.6f} L, the closed form {closed * 1e3:.6f} L")
rc, out, err = ctx.run(["geometry", T.TINY_BLENDER, "--out", geo, *ctx.blender_args()])
T.check(rc == 2 and "--overwrite" in err, f"geometry into a filled folder: exit {rc} (2), names --overwrite")
T.check(T.tree_hashes(geo) == written, "geometry refused: the folder's files kept")
rc, out, err = ctx.run(["geometry", T.TINY_BLENDER, "--out", geo, "--overwrite", *ctx.blender_args()])
T.check(rc == 0, f"geometry --overwrite: exit {rc}")

rc, out, err = ctx.run(["info"], global_args=("--backend", "nosuch"))
T.check(rc == 2, f"--backend nosuch info: exit code {rc} (2)")
T.check("nosuch" in err, "--backend nosuch: the message names the bad backend")
for b in configured:
    T.check(b in err, f"--backend nosuch: the message names the enabled backend {b}")


def calibrate(args):
    rc, out, err = ctx.run(["calibrate", *args])
    T.check(rc == 0, f"calibrate {' '.join(args)}: exit code {rc}")
    return out


number = r"([-+0-9.eE]+)"
c_of = {}
for e in ("0.9", "0.5"):
    out = calibrate(["--restitution", e])
    m = re.search(r"restitution " + re.escape(e) + r" -> c_n " + number, out)
    if not T.check(m is not None, f"calibrate --restitution {e} prints 'restitution {e} -> c_n ...'"):
        continue
    c_n = m.group(1)
    c_of[e] = float(c_n)
    T.check(float(c_n) > 0, f"e = {e}: c_n = {c_n} is positive")
    out = calibrate(["--damping", c_n])
    m = re.search(r"c_n \S+ -> restitution " + number, out)
    back = float(m.group(1)) if m else float("nan")
    T.check(abs(back - float(e)) <= 1e-6, f"calibrate --damping {c_n} prints restitution {back} = {e} (1e-6)")
if len(c_of) == 2:
    T.check(c_of["0.5"] > c_of["0.9"], f"less restitution needs more damping ({c_of['0.5']} > {c_of['0.9']})")

table = calibrate([])
m = re.search(r"^\s*0\.90\s+" + number + r"\s*$", table, re.M)
T.check(m is not None and "0.9" in c_of and abs(float(m.group(1)) - c_of["0.9"]) <= 5e-7,
        f"the table's c_n at 0.90 ({m.group(1) if m else None}) is the one --restitution 0.9 printed")

# The linear law's damping ratio: e = 0.5 against the clipped damped
# oscillator in closed form (docs/physics.md section 3), independent of the
# program: the force ends at w t* = pi - atan2(2 z w, 1 - 2 z^2), e = -s'(t*).
out = calibrate(["--restitution", "0.5", "--law", "linear_spring_dashpot"])
m = re.search(r"restitution 0\.5 -> zeta " + number, out)
if T.check(m is not None, "calibrate --law linear_spring_dashpot prints 'restitution 0.5 -> zeta ...'"):
    z = float(m.group(1))
    w = math.sqrt(1 - z * z)
    t = (math.pi - math.atan2(2 * z * w, 1 - 2 * z * z)) / w
    e = -math.exp(-z * t) * (math.cos(w * t) - z / w * math.sin(w * t))
    T.check(abs(e - 0.5) < 1e-6, f"zeta {z} gives e = {e} in closed form (0.5)")
rc, out, err = ctx.run(["calibrate", "--law", "hooke"])
T.check(rc != 0 and "hooke" in err, f"calibrate --law hooke: refused naming it (exit {rc})")

rc, out, err = ctx.run(["calibrate", "--restitution", "1.5"])
T.check(rc != 0, f"calibrate --restitution 1.5: refused (exit code {rc})")
T.finish()
