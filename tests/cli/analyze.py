#!/usr/bin/env python3
"""cli_analyze: `tumble analyze RUN_DIR` recomputes the mixing indices from
the run's snapshots.

Runs the tiny blender case with snapshots every 1/4 revolution (samples
every 1/8), then proves:

- `tumble analyze RUN` (the case's cell size) exits 0 and writes
  RUN/analysis/mixing.csv with one row per snapshot (0, 0.25, 0.5
  revolutions: the snapshots', not the samples'), the same header as the
  run's mixing.csv, and every value equal to the run's own row at that
  revolution (numbers to 1e-12, counts and statuses exactly): the run's
  analysis and the analysis of its snapshot files agree;
- `tumble analyze RUN --cell-size 0.05` writes one row per snapshot with
  cell_size 0.05 in every index, and its 3-D Lacey index is what a Python
  implementation of the documented definition computes from the snapshot
  with 0.05 m cells (to 1e-9), and differs from the 0.03 m result in at
  least one row (the option is used);
- analyze never touches the run's own results (mixing.csv, rates.csv,
  mixing.png, snapshots: sha256 before and after) and writes
  analysis/rates.csv;
- analyze of a directory that is not a run directory exits 2 and says so;
- a second analyze into the same folder is refused (exit 2, naming the file
  and --overwrite) and leaves the first one's files as they were; --out
  writes elsewhere, --overwrite replaces them.
"""
import glob
import os
import subprocess
import shutil
import tomllib

import clitest as T

h5py, np = T.import_h5py()
ctx = T.Context()
with open(T.TINY_BLENDER, "rb") as f:
    case = tomllib.load(f)
axis, centre, origin = T.analysis_geometry(case)
min_particles = int(case["analysis"]["min_particles"])
case_cell = float(case["analysis"]["cell_size"])

run = ctx.path("run")
ctx.run_blender(run, extra=["--set", "output.snapshot_interval=0.25"])
own = {name: T.sha256(os.path.join(run, name)) for name in ("mixing.csv", "rates.csv", "mixing.png") if
       os.path.exists(os.path.join(run, name))}
own_snapshots = T.tree_hashes(os.path.join(run, "snapshots"))
run_header, run_rows = T.read_csv(os.path.join(run, "mixing.csv"))
by_rev = {float(r[0]): r for r in run_rows}
frames = sorted(glob.glob(os.path.join(run, "snapshots", "particles_*.h5")))
snap_revs = []
for path in frames:
    with h5py.File(path, "r") as f:
        snap_revs.append(float(f.attrs["revolutions"]))
T.check(snap_revs == [0.0, 0.25, 0.5], f"snapshots at revolutions {snap_revs}")
T.check(len(run_rows) == 5, f"the run's mixing.csv has {len(run_rows)} rows (every 1/8)")

# 1. the case's cell size: the same numbers as the run's own mixing.csv
rc, out, err = ctx.run(["analyze", run])
T.check(rc == 0, f"analyze: exit code {rc}")
header, rows = T.read_csv(os.path.join(run, "analysis", "mixing.csv"))
T.check(header == run_header, "analysis/mixing.csv has the run's mixing.csv header")
T.check([float(r[0]) for r in rows] == snap_revs, f"analysis/mixing.csv: one row per snapshot ({[r[0] for r in rows]})")
T.check(os.path.isfile(os.path.join(run, "analysis", "rates.csv")), "analysis/rates.csv written")
T.check(f"{len(frames)} snapshots analysed" in out, "stdout says how many snapshots were analysed")
for r in rows:
    rev = float(r[0])
    want = by_rev.get(rev)
    if not T.check(want is not None, f"revolution {rev}: the run has a mixing.csv row"):
        continue
    bad = []
    for name, a, b in zip(header, r, want):
        try:
            x, y = float(a), float(b)
            same = abs(x - y) <= 1e-12 * max(1.0, abs(y))
        except ValueError:
            same = a == b
        if not same:
            bad.append(f"{name}: {a} vs {b}")
    T.check(not bad, f"revolution {rev}: analyze = the run's own row in every column {bad}")

# 2. --cell-size 0.05: refused over the first analysis, then --overwrite
first = {name: T.sha256(os.path.join(run, "analysis", name)) for name in ("mixing.csv", "rates.csv")}
rc, out, err = ctx.run(["analyze", run, "--cell-size", "0.05"])
T.check(rc == 2 and "--overwrite" in err and "mixing.csv" in err,
        f"analyze over an earlier analysis: exit code {rc} (2), names the file and --overwrite")
for name, h in first.items():
    T.check(T.sha256(os.path.join(run, "analysis", name)) == h, f"the earlier analysis's {name} kept on refusal")
elsewhere = ctx.path("analysis-elsewhere")
rc, out, err = ctx.run(["analyze", run, "--cell-size", "0.05", "--out", elsewhere])
T.check(rc == 0 and os.path.exists(os.path.join(elsewhere, "mixing.csv")), f"analyze --out another folder: exit {rc}")
rc, out, err = ctx.run(["analyze", run, "--cell-size", "0.05", "--overwrite"])
T.check(rc == 0, f"analyze --cell-size 0.05 --overwrite: exit code {rc}")
T.check(T.sha256(os.path.join(run, "analysis", "mixing.csv")) == T.sha256(os.path.join(elsewhere, "mixing.csv")),
        "--out and --overwrite give the same mixing.csv")
header, rows = T.read_csv(os.path.join(run, "analysis", "mixing.csv"))
col = {name: i for i, name in enumerate(header)}
T.check([float(r[0]) for r in rows] == snap_revs, "analyze --cell-size 0.05: one row per snapshot")
differs = False
for r, path in zip(rows, frames):
    rev = float(r[0])
    for pre in ("", "axial_", "radial_"):
        T.check(float(r[col[pre + "cell_size"]]) == 0.05, f"revolution {rev}: {pre}cell_size is 0.05")
    with h5py.File(path, "r") as f:
        xb, sp = f["position_body"][()], f["species"][()]
    m, used, _ = T.lacey(np.floor((xb - origin) / 0.05).astype(np.int64), sp, min_particles)
    got = float(r[col["lacey"]])
    T.check(abs(m - got) <= 1e-9 and used == int(r[col["cells_used"]]),
            f"revolution {rev}: Lacey with 0.05 m cells {got:.12g} = Python's {m:.12g} ({used} cells)")
    differs = differs or abs(got - float(by_rev[rev][col["lacey"]])) > 1e-6
T.check(differs, f"the 0.05 m cells give another Lacey index than the case's {case_cell} m cells in some row")

# 2b. the run's own plot script re-renders from inside the run directory
gnuplot = shutil.which("gnuplot")
if gnuplot and os.path.exists(os.path.join(run, "mixing.gp")):
    before = T.sha256(os.path.join(run, "mixing.png"))
    probe = subprocess.run([gnuplot, "-e", "outfile='again.png'", "mixing.gp"], cwd=run, capture_output=True, text=True)
    again = os.path.join(run, "again.png")
    T.check(probe.returncode == 0 and os.path.getsize(again) > 0,
            f"gnuplot mixing.gp inside the run directory: exit {probe.returncode} {probe.stdout[-300:]}")
    os.remove(again)
    T.check(T.sha256(os.path.join(run, "mixing.png")) == before, "the run's mixing.png untouched by the probe")

# 3. the run's own results are untouched
for name, h in own.items():
    T.check(T.sha256(os.path.join(run, name)) == h, f"the run's {name} untouched by analyze")
T.check(T.tree_hashes(os.path.join(run, "snapshots")) == own_snapshots, "the run's snapshots untouched by analyze")

# 4. not a run directory
empty = ctx.path("not_a_run")
os.makedirs(empty)
rc, out, err = ctx.run(["analyze", empty])
T.check(rc == 2 and "not a tumble run directory" in err, f"analyze of an empty directory: exit code {rc} (2), says why")
T.check(os.listdir(empty) == [], "analyze of an empty directory writes nothing into it")
T.finish()
