#!/usr/bin/env python3
"""cli_blender_outputs: every file a blender run promises, read back
independently.

Runs the tiny blender case (tests/cli/cases/tiny_blender.toml: 300 beads,
0.5 revolutions, samples and snapshots every 1/8, pictures at 0 and 0.5) and
proves that the run directory holds, complete and consistent:

- case.toml: the resolved case (TOML, the --set override applied), the same
  text as the checkpoints' 'case' attribute;
- mixing.csv: the documented header, one row at each of 0, 1/8, ..., 1/2
  revolutions, times increasing, every index 'ok'; and its lacey and
  axial_lacey values are those a Python implementation of the documented
  definition (mixing_indices.hpp) computes from the snapshot of that
  revolution, to 1e-9;
- rates.csv: rows full, axial, radial;
- mixing.png (when gnuplot is installed), pictures/{radial,axial}_rev00.000
  and _rev00.500 .png: PNG files;
- snapshots/particles.xdmf and particles_00000k.h5, k = 0..4: opened with
  h5py, every frame has the case's particle count, the documented datasets,
  shapes and dtypes; species only 0/1, half and half, constant per id over
  the run; id a permutation of 0..n-1; time and revolutions attributes
  increasing and equal to the mixing.csv row of the same frame; revolutions
  agreeing with the rotation schedule at the frame's time (within the one
  step by which the run may pass a target); position_body is position
  turned back by that angle about the rotation axis (1e-9 m); the XDMF is a
  temporal collection whose Time values are the frames' times and whose
  DataItems name existing datasets of the stated shape;
- settled.h5 (phase 'settled') and checkpoint.h5 (phase 'rotating', at the
  time of the last sample) with the documented arrays; DONE;
- the run record: `tumble --version` (tumble, git revision, Kokkos);
  run.log (command line, that version, dates, backend, host, what was
  printed); summary.json (particles, samples, rates equal to rates.csv,
  final index equal to the last mixing.csv row, wall time); the
  tumble_version and command_line attributes of checkpoint.h5;
- a shorter run of the case needs only --set blender.revolutions: the
  picture revolution past the end is skipped with a note; with settling cut
  short (fill.settle_time 0.06 s) the run warns that the bed may still be
  moving, and summary.json says settling was not quiet (the main run's
  outcome agrees with its own energy and target);
- drive.csv: one row per mixing sample (same revolutions and times), no
  power at rest, a positive torque while the body lifts the bed;
- no temporary (*.tmp-*, *.partial) left anywhere.
"""
import glob
import json
import math
import os
import re
import shutil
import tomllib
import xml.etree.ElementTree as ET

import clitest as T

h5py, np = T.import_h5py()
ctx = T.Context()
with open(T.TINY_BLENDER, "rb") as f:
    case = tomllib.load(f)
n_expected = int(case["fill"]["count"])
revs = float(case["blender"]["revolutions"])
interval = float(case["analysis"]["interval"])
snap_interval = float(case["output"]["snapshot_interval"])
cell = float(case["analysis"]["cell_size"])
min_particles = int(case["analysis"]["min_particles"])
rpm = float(case["blender"]["rpm"])
ramp = float(case["blender"]["ramp_time"])
axis, centre, origin = T.analysis_geometry(case)

run = ctx.path("run")
stdout, stderr = ctx.run_blender(run)

# The turning surfaces' sizes are printed with the snapshots' line: the
# exact meshes, 20 and 248 triangles (docs/output-files.md).
T.check("vessel.xdmf 20 triangles" in stdout and "baffle.xdmf 248 triangles" in stdout,
        "the run prints the turning surfaces' sizes")
T.check(re.search(r"wall time: +[0-9.]+ s: settling [0-9.]+, rotating steps [0-9.]+ \([0-9.e+]+ particle-steps/s\)", stdout)
        is not None, "the run prints where its wall time went")

# ---------------------------------------------------------------- files
for name in ("case.toml", "mixing.csv", "rates.csv", "settled.h5", "checkpoint.h5", "DONE",
             "snapshots/particles.xdmf"):
    T.check(os.path.isfile(os.path.join(run, name)), f"{name} written")
leftovers = [os.path.relpath(p, run) for p in glob.glob(os.path.join(run, "**", "*"), recursive=True)
             if ".tmp-" in os.path.basename(p) or p.endswith(".partial")]
T.check(not leftovers, f"no temporaries left ({leftovers})")
T.check(open(os.path.join(run, "DONE")).read().startswith("finished at t = "), "DONE says when the run finished")

with open(os.path.join(run, "case.toml"), "rb") as f:
    saved_case = tomllib.load(f)
T.check(saved_case["fill"]["count"] == n_expected, "case.toml is the case (fill.count)")
T.check(saved_case["grid"]["cache_dir"] == ctx.grid_cache, "case.toml holds the --set override of grid.cache_dir")

if shutil.which("gnuplot"):
    T.check(T.is_png(os.path.join(run, "mixing.png")), "mixing.png is a PNG (gnuplot is installed)")
else:
    print("note: gnuplot not installed; mixing.png not required")
pictures = sorted(os.listdir(os.path.join(run, "pictures")))
want_pictures = sorted(f"{k}_rev{r:06.3f}.png" for k in ("radial", "axial") for r in case["analysis"]["pictures_at"])
T.check(pictures == sorted(want_pictures + ["layers"]), f"pictures/ holds {pictures}, expected {want_pictures} and layers/")
layers = sorted(os.listdir(os.path.join(run, "pictures", "layers")))
T.check(layers == sorted(want_pictures + [p[:-4] + ".gp" for p in want_pictures]),
        f"pictures/layers/ holds each picture's layer and gnuplot script ({layers})")
VESSEL_GREY, BAFFLE_BLACK = (110, 110, 110), (20, 20, 20)
for p in want_pictures:
    figure, layer = os.path.join(run, "pictures", p), os.path.join(run, "pictures", "layers", p)
    T.check(T.is_png(figure) and T.is_png(layer), f"pictures/{p} and its layer are PNGs")
    bare = T.png_pixels(layer)
    if bare:
        # The wall outline where the plane cuts the vessel and the baffle: the
        # vessel's section is about 0.9 m round at 0.9 mm a pixel and 2.5 px
        # wide (2500 px), the baffle's about 0.5 m (1300 px); the bounds
        # are a fifth of that, so beads drawn over the walls cannot fail it.
        T.check(T.count_colour(bare, VESSEL_GREY) > 500 and T.count_colour(bare, BAFFLE_BLACK) > 100,
                f"layers/{p}: the vessel and baffle sections are drawn ({T.count_colour(bare, VESSEL_GREY)} grey, "
                f"{T.count_colour(bare, BAFFLE_BLACK)} black pixels)")
    if shutil.which("gnuplot"):
        drawn = T.png_pixels(figure)
        T.check(drawn is not None and bare is not None and drawn[0] > bare[0] and drawn[1] > bare[1],
                f"pictures/{p}: the labelled figure, larger than its layer")
        with open(os.path.join(run, "pictures", "layers", p[:-4] + ".gp")) as f:
            script = f.read()
        r = float(p.split("_rev")[1][:-4])
        kind = p.split("_")[0]
        for want in (f"tumble: {T.TINY_BLENDER}", f"{kind} pattern at revolution {r:.3f} (t = ", "beads within 7.5 mm",
                     " mm' at ", "title 'species A'", "title 'species B'",
                     "title 'vessel (section)'", "title 'baffle (section)'", "set size ratio -1"):
            T.check(want in script, f"layers/{p[:-4]}.gp says {want!r}")

# ---------------------------------------------------------------- mixing.csv
header, rows = T.read_csv(os.path.join(run, "mixing.csv"))
fields = ["cells_used", "cells_skipped", "n_mean", "variance", "p", "cell_size", "status"]
want_header = ["revolutions", "time_s"] + [f"{pre}{f}" for pre in ("", "axial_", "radial_") for f in ("lacey", "rsd")] + \
              [f"{pre}{f}" for f in fields for pre in ("", "axial_", "radial_")]
T.check(header == want_header, f"mixing.csv header {header}")
mix = {name: [r[i] for r in rows] for i, name in enumerate(header)}
mix_revs = [float(v) for v in mix.get("revolutions", [])]
want_revs = [k * interval for k in range(int(round(revs / interval)) + 1)]
T.check(mix_revs == want_revs, f"mixing.csv rows at revolutions {mix_revs}, expected {want_revs}")
mix_times = [float(v) for v in mix.get("time_s", [])]
T.check(all(b > a for a, b in zip(mix_times, mix_times[1:])), "mixing.csv times increase")
for pre in ("", "axial_", "radial_"):
    T.check(all(s == "ok" for s in mix.get(pre + "status", ["missing"])), f"mixing.csv {pre}status all ok")

rheader, rrows = T.read_csv(os.path.join(run, "rates.csv"))
T.check(rheader == ["index", "k", "k_stderr", "m0", "rms_residual", "points", "ok", "message"], f"rates.csv header {rheader}")
for r in rrows:
    T.check(r[2] == "" or (math.isfinite(float(r[2])) and float(r[2]) >= 0), f"rates.csv {r[0]} k_stderr {r[2]!r} empty or >= 0")
T.check([r[0] for r in rrows] == ["full", "axial", "radial"], "rates.csv rows full, axial, radial")


# ---------------------------------------------------------------- snapshots
def rotation(angle):
    """Rodrigues: turns vectors by angle about the rotation axis."""
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


omega = rpm * 2 * math.pi / 60
with h5py.File(os.path.join(run, "checkpoint.h5"), "r") as f:
    rotation_start = float(f.attrs["rotation_start"])


def schedule_revolutions(t):
    s = t - rotation_start
    if s <= 0:
        return 0.0
    angle = 0.5 * omega * s * s / ramp if s < ramp else 0.5 * omega * ramp + omega * (s - ramp)
    return angle / (2 * math.pi)


fields3 = ("position", "position_body", "velocity", "angular_velocity")
frames = sorted(glob.glob(os.path.join(run, "snapshots", "particles_*.h5")))
want_frames = int(round(revs / snap_interval)) + 1
T.check([os.path.basename(p) for p in frames] == [f"particles_{k:06d}.h5" for k in range(want_frames)],
        f"{len(frames)} snapshot frames particles_000000.h5 ... (expected {want_frames})")
times, frame_revs, species_by_id, sign = [], [], None, None
for k, path in enumerate(frames):
    name = os.path.basename(path)
    with h5py.File(path, "r") as f:
        pose = {"rotation_matrix", "rotation_axis", "rotation_centre", "surface_vessel_points",
                "surface_vessel_triangles", "surface_baffle_points", "surface_baffle_triangles"}
        T.check(set(f.keys()) == set(fields3) | {"radius", "species", "id", "vertex_cells"} | pose,
                f"{name}: datasets {sorted(f.keys())}")
        n = int(f.attrs["n"])
        T.check(n == n_expected, f"{name}: n = {n} is the case's count {n_expected}")
        T.check(T.attr_text(f.attrs["format"]) == "tumble snapshot 1", f"{name}: format attribute")
        for d in fields3:
            T.check(f[d].shape == (n, 3) and f[d].dtype == np.float64, f"{name}: {d} is ({n}, 3) float64")
        T.check(f["radius"].shape == (n,) and f["radius"].dtype == np.float64, f"{name}: radius is ({n},) float64")
        T.check(f["species"].shape == (n,) and f["species"].dtype == np.int32, f"{name}: species is ({n},) int32")
        T.check(f["id"].shape == (n,) and f["id"].dtype == np.int64, f"{name}: id is ({n},) int64")
        T.check(f["vertex_cells"].dtype == np.int32 and np.array_equal(f["vertex_cells"][()], np.arange(n)),
                f"{name}: vertex_cells is 0 .. n-1, int32")
        sp, ids = f["species"][()], f["id"][()]
        x, xb = f["position"][()], f["position_body"][()]
        T.check(np.all(np.isfinite(x)) and np.all(np.isfinite(f["velocity"][()])), f"{name}: finite state")
        T.check(np.array_equal(np.sort(ids), np.arange(n)), f"{name}: id is a permutation of 0..{n - 1}")
        T.check(set(np.unique(sp).tolist()) <= {0, 1}, f"{name}: species only 0 and 1")
        ones = int(np.count_nonzero(sp == 1))
        T.check(abs(ones - n / 2) <= 1, f"{name}: {ones} of {n} particles are species 1 (half)")
        T.check(np.allclose(f["radius"][()], 0.5 * float(case["fill"]["diameter"]), rtol=0, atol=1e-15),
                f"{name}: radius is half the fill diameter")
        by_id = np.empty(n, dtype=np.int32)
        by_id[ids] = sp
        if species_by_id is None:
            species_by_id = by_id
        else:
            T.check(np.array_equal(by_id, species_by_id), f"{name}: every particle keeps its species")
        t, r = float(f.attrs["time"]), float(f.attrs["revolutions"])
        step = int(f.attrs["step"])
        times.append(t)
        frame_revs.append(r)
        T.check(r == k * snap_interval, f"{name}: revolutions {r} is {k} x {snap_interval}")
        if k < len(mix_revs) and r in mix_revs:
            row = mix_revs.index(r)
            T.check(t == mix_times[row], f"{name}: time {t!r} equals mixing.csv's at revolution {r}")
            m3, used3, _ = T.lacey(np.floor((xb - origin) / cell).astype(np.int64), sp, min_particles)
            ma, useda, _ = T.lacey(np.floor(((xb - centre) @ axis) / cell).astype(np.int64)[:, None], sp, min_particles)
            got3, gota = float(mix["lacey"][row]), float(mix["axial_lacey"][row])
            T.check(abs(m3 - got3) <= 1e-9 and used3 == int(mix["cells_used"][row]),
                    f"{name}: Lacey (3-D) from the snapshot {m3:.12g} ({used3} cells) = mixing.csv {got3:.12g}")
            T.check(abs(ma - gota) <= 1e-9 and useda == int(mix["axial_cells_used"][row]),
                    f"{name}: axial Lacey from the snapshot {ma:.12g} ({useda} cells) = mixing.csv {gota:.12g}")
        # Revolutions against the rotation schedule at the frame's time: the
        # run lands on or just past each target, by less than one step.
        dt = t / step if step > 0 else 0.0
        actual = schedule_revolutions(t)
        T.check(-1e-12 <= actual - r <= omega * dt / (2 * math.pi) + 1e-12,
                f"{name}: schedule gives {actual:.9f} revolutions at t = {t:.9f} s (attribute {r})")
        # position_body is position turned back about the axis through the centre.
        if k == 0:
            T.check(np.allclose(x, xb, rtol=0, atol=1e-12), f"{name}: at rest, body frame = lab frame")
        else:
            errs = {s: float(np.max(np.abs((xb - centre) @ rotation(s * 2 * math.pi * actual).T + centre - x)))
                    for s in (1, -1)}
            best = min(errs, key=errs.get)
            sign = sign or best
            T.check(best == sign and errs[best] <= 1e-9,
                    f"{name}: position = position_body turned by {actual:.6f} rev about the axis "
                    f"(max error {errs[best]:.3g} m, sense {best:+d})")
T.check(all(b > a for a, b in zip(times, times[1:])), "snapshot times increase")
T.check(all(b > a for a, b in zip(frame_revs, frame_revs[1:])), "snapshot revolutions increase")

xdmf = os.path.join(run, "snapshots", "particles.xdmf")
try:
    collection = ET.parse(xdmf).getroot().find("Domain/Grid")
except (OSError, ET.ParseError) as e:
    collection = None
    T.check(False, f"particles.xdmf is XML ({e})")
if collection is not None:
    T.check(collection.get("CollectionType") == "Temporal", "particles.xdmf is a temporal collection")
    grids = collection.findall("Grid")
    xtimes = [float(g.find("Time").get("Value")) for g in grids]
    T.check(xtimes == times, f"XDMF Time values {xtimes} are the frames' times {times}")
    for k, g in enumerate(grids):
        for item in g.iter("DataItem"):
            file_name, _, dataset = item.text.strip().partition(":/")
            dims = tuple(int(v) for v in item.get("Dimensions").split())
            ok = file_name == f"particles_{k:06d}.h5"
            if ok and os.path.isfile(os.path.join(run, "snapshots", file_name)):
                with h5py.File(os.path.join(run, "snapshots", file_name), "r") as f:
                    ok = dataset in f and f[dataset].shape == dims
            else:
                ok = False
            T.check(ok, f"XDMF grid {k}: {item.text.strip()} {dims} exists with that shape")

# The turning vessel and baffle: each frame's surfaces are one body-frame
# mesh turned by the frame's rotation matrix about its centre (the same
# matrix that turns position_body into position), and vessel.xdmf and
# baffle.xdmf list them at the particle frames' times.
body_meshes = {}
frame_names = [os.path.basename(p) for p in frames]
for k, name in enumerate(frame_names):
    with h5py.File(os.path.join(run, "snapshots", name), "r") as f:
        rot = f["rotation_matrix"][()]
        centre = f["rotation_centre"][()]
        T.check(np.abs(rot @ rot.T - np.eye(3)).max() < 1e-12, f"{name}: rotation_matrix is a rotation")
        err = np.abs((f["position_body"][()] - centre) @ rot.T + centre - f["position"][()]).max()
        T.check(err < 1e-12, f"{name}: position = rotation_matrix (position_body - centre) + centre ({err:.3g} m)")
        angle = float(f.attrs["rotation_angle"])
        cos_angle = (np.trace(rot) - 1) / 2
        T.check(abs(cos_angle - math.cos(angle)) < 1e-9, f"{name}: rotation_angle {angle:.6f} is the matrix's angle")
        for surface in ("vessel", "baffle"):
            pts = f[f"surface_{surface}_points"][()]
            tri = f[f"surface_{surface}_triangles"][()]
            body_pts = (pts - centre) @ rot + centre
            if surface in body_meshes:
                same = np.abs(body_pts - body_meshes[surface][0]).max() < 1e-12 and \
                    np.array_equal(tri, body_meshes[surface][1])
                T.check(same, f"{name}: the {surface} surface is the first frame's, turned")
            else:
                body_meshes[surface] = (body_pts, tri)
            a = np.cross(pts[tri[:, 1]] - pts[tri[:, 0]], pts[tri[:, 2]] - pts[tri[:, 0]])
            T.check(tri.min() >= 0 and tri.max() < len(pts) and (np.linalg.norm(a, axis=1) > 1e-12).all(),
                    f"{name}: {surface} triangles index its points and none has zero area ({len(tri)} triangles)")
# The vessel in the body frame bounds the cavity: the tote's 14.03 L (the
# divergence theorem over its inward-facing triangles).
pts, tri = body_meshes.get("vessel", (np.zeros((0, 3)), np.zeros((0, 3), dtype=int)))
volume = -np.einsum("ij,ij->i", pts[tri[:, 0]], np.cross(pts[tri[:, 1]], pts[tri[:, 2]])).sum() / 6
T.check(abs(volume - 0.01403125) < 1e-9, f"vessel surface encloses {volume * 1e3:.6f} L (closed form 14.03125 L)")
for surface in ("vessel", "baffle"):
    path = os.path.join(run, "snapshots", f"{surface}.xdmf")
    try:
        grids = ET.parse(path).getroot().find("Domain/Grid").findall("Grid")
    except (OSError, ET.ParseError, AttributeError) as e:
        T.check(False, f"{surface}.xdmf is an XDMF collection ({e})")
        continue
    stimes = [float(g.find("Time").get("Value")) for g in grids]
    T.check(stimes == times, f"{surface}.xdmf times are the particle frames' times")
    for k, g in enumerate(grids):
        topo = g.find("Topology")
        T.check(topo is not None and topo.get("TopologyType") == "Triangle", f"{surface}.xdmf grid {k}: triangles")
        for item in g.iter("DataItem"):
            file_name, _, dataset = item.text.strip().partition(":/")
            dims = tuple(int(v) for v in item.get("Dimensions").split())
            with h5py.File(os.path.join(run, "snapshots", file_name), "r") as f:
                T.check(file_name == frame_names[k] and dataset in f and f[dataset].shape == dims,
                        f"{surface}.xdmf grid {k}: {item.text.strip()} {dims} exists with that shape")

# ---------------------------------------------------------------- checkpoints
arrays = {"x": 3, "v": 3, "w": 3, "force": 3, "torque": 3, "radius": 1, "material": 1, "species": 1, "id": 1,
          "rolling": 1, "inv_mass": 1, "inv_inertia": 1, "list_offsets": 1, "list_partners": 1, "list_history": 3,
          "x_at_build": 3, "wall_history": 3}
case_text = open(os.path.join(run, "case.toml")).read()
for name, phase in (("settled.h5", "settled"), ("checkpoint.h5", "rotating")):
    with h5py.File(os.path.join(run, name), "r") as f:
        T.check(T.attr_text(f.attrs["phase"]) == phase, f"{name}: phase {T.attr_text(f.attrs['phase'])!r}")
        T.check(int(f.attrs["n"]) == n_expected, f"{name}: n = {int(f.attrs['n'])}")
        T.check(T.attr_text(f.attrs["format"]) == "tumble checkpoint 1", f"{name}: format attribute")
        T.check(T.attr_text(f.attrs["case"]) == case_text, f"{name}: its 'case' attribute is case.toml")
        T.check(set(arrays) <= set(f.keys()), f"{name}: holds {sorted(arrays)} (has {sorted(f.keys())})")
        for a, cols in arrays.items():
            if a in f:
                T.check(f[a].ndim == 2 and f[a].shape[1] == cols, f"{name}: {a} has shape {f[a].shape}")
        if name == "checkpoint.h5":
            T.check(float(f.attrs["time"]) == mix_times[-1], f"{name}: time {float(f.attrs['time'])} is the last sample's")
# ---------------------------------------------------------------- run record
rc, vout, verr = ctx.run(["--version"], global_args=[])
T.check(rc == 0 and vout.startswith("tumble ") and "git " in vout and "Kokkos " in vout,
        f"tumble --version names tumble, the git revision and Kokkos ({vout.strip()!r})")
version = vout.strip()
log = open(os.path.join(run, "run.log")).read()
T.check("# command: " in log and "--out " + run in log, "run.log: the command line")
T.check(f"# version: {version}" in log, "run.log: the version, as --version prints it")
T.check("# started " in log and "# ended " in log and "# backend: " in log and "# host: " in log,
        "run.log: start and end dates, backend, host")
T.check("mixing rate k per revolution" in log, "run.log: what the run printed")
summary = json.load(open(os.path.join(run, "summary.json")))
T.check(summary.get("tumble_version") == version, "summary.json: tumble_version")
T.check(summary.get("particles") == 300, f"summary.json: particles {summary.get('particles')}")
T.check(summary.get("samples") == len(rows), f"summary.json: samples {summary.get('samples')} = mixing.csv rows")
for r in rrows:
    fit = summary.get("rates", {}).get(r[0], {})
    T.check(abs(fit.get("k_per_revolution", -1) - float(r[1])) <= 1e-12 * max(1.0, abs(float(r[1]))),
            f"summary.json: rate {r[0]} k = rates.csv k ({fit.get('k_per_revolution')} vs {r[1]})")
    T.check(fit.get("ok") == (r[6] == "true"), f"summary.json: rate {r[0]} ok as in rates.csv")
last = rows[-1]
T.check(abs(summary.get("final", {}).get("full", {}).get("lacey", -1) - float(last[header.index("lacey")])) < 1e-12,
        "summary.json: final full Lacey index = the last mixing.csv row")
T.check(summary.get("this_invocation", {}).get("wall_time_s", 0) > 0, "summary.json: wall time")
# Where the wall time went: every phase counted, none negative, together the
# whole wall time (the last, "other", is the remainder, never below 0).
inv = summary.get("this_invocation", {})
phases = inv.get("phases_s", {})
T.check(sorted(phases) == ["checkpoints", "observing", "other", "rotating_steps", "settling"],
        f"summary.json: phases_s keys {sorted(phases)}")
T.check(all(v >= 0 for v in phases.values()), f"summary.json: no phase negative {phases}")
T.check(abs(sum(phases.values()) - inv.get("wall_time_s", 0)) < 1e-6 * max(1.0, inv.get("wall_time_s", 0)),
        f"summary.json: the phases add up to the wall time ({sum(phases.values())} s against {inv.get('wall_time_s')})")
T.check(phases.get("rotating_steps", 0) > 0 and phases.get("settling", 0) > 0, "summary.json: settling and turning timed")
T.check(0 < inv.get("rotating_steps", 0) < inv.get("steps", 0), "summary.json: the rotating steps a part of the steps")
T.check(abs(inv.get("rotating_particle_steps_per_s", 0) -
            inv.get("rotating_steps", 0) * summary.get("particles", 0) / max(phases.get("rotating_steps", 1), 1e-30))
        <= 1e-9 * inv.get("rotating_particle_steps_per_s", 1), "summary.json: the turning speed from its steps and time")
with h5py.File(os.path.join(run, "checkpoint.h5"), "r") as f:
    T.check(T.attr_text(f.attrs.get("tumble_version", "")) == version, "checkpoint.h5: tumble_version attribute")
    T.check("run " in T.attr_text(f.attrs.get("command_line", "")), "checkpoint.h5: command_line attribute")

# ---------------------------------------------------------------- drive
dheader, drows = T.read_csv(os.path.join(run, "drive.csv"))
T.check(dheader == ["revolutions", "time_s", "torque_nm", "power_w"], f"drive.csv header {dheader}")
T.check([r[:2] for r in drows] == [r[:2] for r in rows], "drive.csv: one row per mixing sample, same revolutions and times")
T.check(float(drows[0][3]) == 0.0, "drive.csv: no power before the body turns")
turning = [r for r in drows if float(r[0]) > 0]
T.check(any(float(r[2]) > 0 for r in turning), "drive.csv: the drive holds a positive torque while lifting the bed")
T.check(summary.get("drive", {}).get("samples_at_full_speed", 0) > 0, "summary.json: drive summary")

# ---------------------------------------------------------------- a shorter run needs one override
short = ctx.path("short")
rc, sout, serr = ctx.run(["run", T.TINY_BLENDER, "--out", short, *ctx.blender_args(), "--set", "blender.revolutions=0.25",
                          "--set", "fill.settle_time=0.06"])
T.check(rc == 0, f"--set blender.revolutions=0.25 alone runs (pictures_at lists 0.5; rc {rc})")
T.check("pictures_at 0.5 lie past the end" in serr, "a picture revolution past the end is noted")
T.check(sorted(os.listdir(os.path.join(short, "pictures"))) == ["axial_rev00.000.png", "layers", "radial_rev00.000.png"],
        "only the pictures within the run are drawn")
# ... and settling cut short by fill.settle_time (0.06 s) is warned about
T.check("warning: settling stopped at its time limit" in serr and "raise fill.settle_time" in serr,
        "settling stopped at its time limit with the bed moving: warned")
settling = json.load(open(os.path.join(short, "summary.json"))).get("settling", {})
T.check(settling.get("quiet") is False and settling.get("mean_kinetic_energy_j", 0) > settling.get("target_j", 1),
        f"summary.json: settling not quiet ({settling})")
# ... and its plot is titled with the values it has in place of the file's
# (not grid.cache_dir, which is no physics), the script runnable in place
with open(os.path.join(short, "mixing.gp")) as f:
    title = next((line for line in f if line.startswith("set title")), "")
T.check("blender.revolutions=0.25" in title and "fill.settle_time=0.06" in title and "cache_dir" not in title,
        f"mixing.gp: the title names the --set values ({title.strip()[:200]!r})")
main_settling = summary.get("settling", {})
T.check(isinstance(main_settling.get("quiet"), bool) and
        main_settling["quiet"] == (main_settling.get("mean_kinetic_energy_j", 1) < main_settling.get("target_j", 0)),
        f"summary.json of the main run: settling outcome consistent ({main_settling})")

T.finish()
