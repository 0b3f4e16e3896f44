#!/usr/bin/env python3
"""cli_sweep_resume: a sweep stopped part-way is resumed by re-running the
same command, and a finished sweep is not run again.

1. `tumble sweep CASE --vary baffle.blade_length=0.12,0.2 --out DIR
   --stop-after 0.25`: exit 0; starts both runs (stderr), each stops at 0.25
   revolutions with a checkpoint and no DONE; summary.csv has the header
   (blade_length, particles, revolutions, per index k/m0/rms/points/ok,
   final Lacey indices, drive torque and power, wall time, run_dir,
   messages) and no rows;
   stdout says 0 of 2 runs finished. Each run's case.toml has its own
   blade_length.
2. The same command without --stop-after: stderr says both runs are
   resuming; both finish (DONE); summary.csv has 2 rows, one per
   blade_length in order, whose k and ok columns are the runs' own rates.csv
   cells (full precision), whose final axial Lacey index is the run's last
   sample and whose run_dir is the point's folder name; summary.md has a row
   per point; stdout says 2 of 2; rates.png is a PNG when gnuplot exists.
3. The same command again: stderr says both were skipped, nothing in the run
   directories changes (sha256 of every file), summary.csv is the same.
4. The same command with a changed setting (--set fill.seed=2):
   refused (exit 2, what differs), the finished runs untouched.
5. A bad value at the second point: exit 2 before the first point runs, no
   sweep directory made.
"""
import os
import shutil
import tomllib

import clitest as T

ctx = T.Context()
sweep = ctx.path("sweep")
values = ["0.12", "0.2"]
names = [f"baffle.blade_length_{v}" for v in values]
command = ["sweep", T.TINY_BLENDER, "--vary", "baffle.blade_length=" + ",".join(values), "--out", sweep,
           *ctx.blender_args()]
summary_header = ["baffle.blade_length", "particles", "revolutions"]
for index in ("full", "axial", "radial"):
    summary_header += [f"k_{index}_per_rev", f"k_stderr_{index}", f"m0_{index}", f"rms_residual_{index}", f"points_{index}", f"ok_{index}"]
summary_header += ["final_lacey_full", "final_lacey_axial", "final_lacey_radial", "mean_drive_torque_nm",
                   "mean_drive_power_w", "wall_time_s", "run_dir", "messages"]

# 1. stopped after 0.25 revolutions
rc, out, err = ctx.run(command + ["--stop-after", "0.25"])
T.check(rc == 0, f"sweep --stop-after 0.25: exit code {rc}")
for name, v in zip(names, values):
    run = os.path.join(sweep, name)
    T.check(f"tumble sweep: run {name}\n" in err, f"first sweep: stderr says run {name} started (not resuming)")
    T.check(os.path.isfile(os.path.join(run, "checkpoint.h5")), f"first sweep: {name} has a checkpoint")
    T.check(not os.path.exists(os.path.join(run, "DONE")), f"first sweep: {name} is not DONE")
    try:
        with open(os.path.join(run, "case.toml"), "rb") as f:
            blade = tomllib.load(f)["baffle"]["blade_length"]
    except (OSError, KeyError, tomllib.TOMLDecodeError) as e:
        blade = repr(e)
    T.check(blade == float(v), f"first sweep: {name}/case.toml has blade_length {blade}")
header, rows = T.read_csv(os.path.join(sweep, "summary.csv"))
T.check(header == summary_header, f"first sweep: summary.csv header {header}")
T.check(rows == [], f"first sweep: summary.csv has no finished runs ({len(rows)} rows)")
T.check("0 of 2 runs finished" in out, "first sweep: stdout says 0 of 2 runs finished")

# 2. resumed to the end
rc, out, err = ctx.run(command)
T.check(rc == 0, f"sweep (resume): exit code {rc}")
for name in names:
    T.check(f"tumble sweep: run {name} (resuming)" in err, f"second sweep: stderr says {name} is resuming")
    T.check(os.path.isfile(os.path.join(sweep, name, "DONE")), f"second sweep: {name} is DONE")
T.check(not [d for d in os.listdir(sweep) if ".incomplete-" in d], "second sweep: no run was set aside as incomplete")
T.check("2 of 2 runs finished" in out, "second sweep: stdout says 2 of 2 runs finished")
header, rows = T.read_csv(os.path.join(sweep, "summary.csv"))
T.check(header == summary_header, f"second sweep: summary.csv header {header}")
T.check(len(rows) == 2, f"second sweep: summary.csv has {len(rows)} rows (2)")
for row, name, v in zip(rows, names, values):
    T.check(row[0] == v, f"summary row for {name}: blade_length {row[0]}")
    run_dir = row[summary_header.index("run_dir")]
    T.check(run_dir == name, f"summary row for {name}: run_dir {run_dir} (relative to the sweep folder)")
    T.check(row[summary_header.index("particles")] == "300", f"summary row for {name}: 300 particles")
    rates = {r[0]: r for r in T.read_csv(os.path.join(sweep, name, "rates.csv"))[1]}
    for index in ("full", "axial", "radial"):
        column = f"k_{index}_per_rev"
        got = row[summary_header.index(column)]
        want = rates[index][1] if index in rates else "missing"
        T.check(got == want, f"summary row for {name}: {column} {got} = rates.csv k {want} (full precision)")
        T.check(row[summary_header.index(f"ok_{index}")] == rates[index][6], f"summary row for {name}: ok_{index}")
        T.check(row[summary_header.index(f"k_stderr_{index}")] == rates[index][2],
                f"summary row for {name}: k_stderr_{index} = rates.csv k_stderr")
    final = T.read_csv(os.path.join(sweep, name, "mixing.csv"))
    T.check(float(row[summary_header.index("final_lacey_axial")]) == float(final[1][-1][final[0].index("axial_lacey")]),
            f"summary row for {name}: final axial Lacey = the run's last sample")
md = open(os.path.join(sweep, "summary.md")).read()
T.check(md.count("\n| 0.") == 2 and "k axial /rev" in md, "second sweep: summary.md has a row per point")
if shutil.which("gnuplot"):
    T.check(T.is_png(os.path.join(sweep, "rates.png")), "second sweep: rates.png is a PNG")
summary_text = open(os.path.join(sweep, "summary.csv")).read()

# 3. nothing left to do
before = {name: T.tree_hashes(os.path.join(sweep, name)) for name in names}
rc, out, err = ctx.run(command)
T.check(rc == 0, f"sweep (third time): exit code {rc}")
for name in names:
    T.check(f"tumble sweep: {name} finished earlier, skipped" in err, f"third sweep: stderr says {name} was skipped")
    T.check(T.tree_hashes(os.path.join(sweep, name)) == before[name], f"third sweep: {name} untouched")
T.check(open(os.path.join(sweep, "summary.csv")).read() == summary_text, "third sweep: summary.csv unchanged")

# 4. the same sweep with a changed setting (the packing seed): the finished points ran another
# case, so it is refused before anything runs (not skipped with old results)
rc, out, err = ctx.run(command + ["--set", "fill.seed=2"])
T.check(rc == 2 and "finished earlier with a different case" in err and "seed" in err,
        f"changed sweep: refused with exit 2 and what differs (rc {rc})")
for name in names:
    T.check(T.tree_hashes(os.path.join(sweep, name)) == before[name], f"changed sweep: {name} untouched")

# 5. a bad value at the second point is found before the first point runs
bad = ctx.path("bad-sweep")
rc, out, err = ctx.run(["sweep", T.TINY_BLENDER, "--vary", "baffle.blade_length=0.12,-0.2", "--out", bad,
                        *ctx.blender_args()])
T.check(rc == 2 and "blade_length" in err and "nothing was run" in err,
        f"bad value at the second point: exit 2 naming the key (rc {rc})")
T.check(not os.path.exists(bad), "bad value at the second point: no sweep directory made")
T.finish()
