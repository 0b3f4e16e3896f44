#!/usr/bin/env python3
"""cli_paraview_readers: a blender run's snapshot series opened by ParaView's
own readers, as a user opens it, and checked against the HDF5 files.

Runs the tiny blender case (300 beads, half a revolution, 5 frames) and
opens snapshots/particles.xdmf, vessel.xdmf and baffle.xdmf with each of
ParaView's three XDMF readers (the legacy `XDMFReader` and the Xdmf3
readers `Xdmf3ReaderS` and `Xdmf3ReaderT`; Debian's python3-paraview, in
process, no display needed). For every reader and every frame:

- the reader's time steps are the frames' `time` attributes (to 1e-12 s);
- particles: as many points as the frame's `n` and as many cells (each
  particle a vertex cell: without explicit connectivity the Xdmf3 readers
  made 0 cells, so nothing was drawn), the points equal to the `position`
  dataset, and every attribute (velocity, angular_velocity, position_body,
  radius, species, id) present with the stored values and components;
- vessel and baffle: the frame's triangles and points, the points equal to
  surface_<name>_points (the surfaces turn with the bed).

Then scripts/paraview-picture draws the first and last frames (under
xvfb-run when there is no display): two PNGs of the stated size, different
from each other, each showing beads of both species colours.

Needs python3-paraview and xvfb (scripts/bootstrap installs them); without
them the test fails saying so rather than being skipped.
"""
import glob
import os

import clitest as T

h5py, np = T.import_h5py()
try:
    from paraview import servermanager as sm
    import paraview.simple as pv
    from vtkmodules.util.numpy_support import vtk_to_numpy
except ImportError as e:  # a missing module must fail the test, not skip it
    T.fatal(f"cannot import ParaView's Python modules ({e}); install python3-paraview")

ctx = T.Context()
run = ctx.path("run")
ctx.run_blender(run)
snapshots = os.path.join(run, "snapshots")
frames = sorted(glob.glob(os.path.join(snapshots, "particles_*.h5")))
T.check(len(frames) == 5, f"{len(frames)} snapshot frames (expected 5)")

stored = []
for path in frames:
    with h5py.File(path, "r") as f:
        stored.append({"time": float(f.attrs["time"]), "n": int(f.attrs["n"]),
                       **{k: f[k][()] for k in f.keys()}})
times = [s["time"] for s in stored]
ATTRIBUTES = ("velocity", "angular_velocity", "position_body", "radius", "species", "id")

READERS = {
    "XDMFReader": lambda path: pv.XDMFReader(FileNames=[path]),
    "Xdmf3ReaderS": lambda path: pv.Xdmf3ReaderS(FileName=[path]),
    "Xdmf3ReaderT": lambda path: pv.Xdmf3ReaderT(FileName=[path]),
}


def dataset_at(reader, time):
    """The reader's output at `time` as one vtkDataSet (first block of a
    multiblock, which is how the readers deliver a uniform grid)."""
    reader.UpdatePipeline(time)
    data = sm.Fetch(reader)
    while data is not None and data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    return data


def open_series(make, reader_name, file_name):
    """Opens snapshots/<file_name> with a reader, checks its time steps are
    the frames' times, and yields (frame index, stored frame, where, the
    reader's data set at that frame's time) for every frame it delivers."""
    # An absolute path: the Xdmf3 readers join a bare file name to its HDF5
    # names without a separator ("particles.xdmfparticles_000000.h5").
    reader = make(os.path.join(snapshots, file_name))
    steps = list(reader.TimestepValues)
    T.check(len(steps) == len(times) and all(abs(a - b) <= 1e-12 for a, b in zip(steps, times)),
            f"{reader_name}: {file_name} time steps are the frames' times ({len(steps)} of {len(times)})")
    for k, s in enumerate(stored):
        where = f"{reader_name}: {file_name} frame {k}"
        data = dataset_at(reader, s["time"])
        if T.check(data is not None, f"{where}: the reader delivers a data set"):
            yield k, s, where, data
    pv.Delete(reader)


def close(a, b, tol):
    return a.shape == b.shape and bool(np.all(np.abs(a.astype(float) - b.astype(float)) <= tol))


for reader_name, make in READERS.items():
    for k, s, where, data in open_series(make, reader_name, "particles.xdmf"):
        n = s["n"]
        T.check(data.GetNumberOfPoints() == n, f"{where}: {data.GetNumberOfPoints()} points (expected {n})")
        T.check(data.GetNumberOfCells() == n, f"{where}: {data.GetNumberOfCells()} cells (expected {n}: one vertex each)")
        if data.GetNumberOfPoints() == n:
            points = vtk_to_numpy(data.GetPoints().GetData())
            T.check(close(points, s["position"], 0.0), f"{where}: points are the stored positions")
        point_data = data.GetPointData()
        for name in ATTRIBUTES:
            array = point_data.GetArray(name)
            if not T.check(array is not None, f"{where}: attribute '{name}' present"):
                continue
            values = vtk_to_numpy(array)
            want = s[name]
            T.check(values.shape == want.shape, f"{where}: '{name}' shape {values.shape} (expected {want.shape})")
            T.check(close(values, want, 0.0), f"{where}: '{name}' values are the stored ones")

    for surface in ("vessel", "baffle"):
        for k, s, where, data in open_series(make, reader_name, f"{surface}.xdmf"):
            pts, tri = s[f"surface_{surface}_points"], s[f"surface_{surface}_triangles"]
            T.check(data.GetNumberOfCells() == len(tri), f"{where}: {data.GetNumberOfCells()} triangles (expected {len(tri)})")
            T.check(data.GetNumberOfPoints() == len(pts) and
                    close(vtk_to_numpy(data.GetPoints().GetData()), pts, 0.0),
                    f"{where}: points are the stored surface points (turned to this frame)")
        # The surface must turn: the first and last frames' points differ.
        T.check(not np.array_equal(stored[0][f"surface_{surface}_points"], stored[-1][f"surface_{surface}_points"]),
                f"{surface}: the surface points turn between the first and last frame")

# ------------------------------------------------- scripts/paraview-picture
import subprocess

pictures = ctx.path("pictures")
script = os.path.join(T.REPO, "scripts", "paraview-picture")
p = subprocess.run([script, run, "--out", pictures, "--size", "640", "480"], capture_output=True, text=True,
                   timeout=300)
print(p.stdout[-2000:], p.stderr[-2000:])
T.check(p.returncode == 0, f"scripts/paraview-picture: exit code {p.returncode}")
names = sorted(glob.glob(os.path.join(pictures, "paraview_rev*.png")))
T.check([os.path.basename(n) for n in names] == ["paraview_rev00.000.png", "paraview_rev00.500.png"],
        f"paraview-picture wrote the first and last frames ({[os.path.basename(n) for n in names]})")


decoded = [T.png_pixels(n) for n in names]
for name, d in zip(names, decoded):
    base = os.path.basename(name)
    if not T.check(d is not None and d[0] == 640 and d[1] == 480, f"{base}: an 8-bit PNG of 640 x 480"):
        continue
    blue, orange = T.count_colour(d, (31, 119, 180), 60), T.count_colour(d, (255, 127, 14), 60)
    T.check(blue > 200 and orange > 200, f"{base}: beads of both species drawn ({blue} blue, {orange} orange pixels)")
if len(decoded) == 2 and all(decoded):
    T.check(decoded[0][3] != decoded[1][3], "the two frames' pictures differ (the vessel and bed turned)")

T.finish()
