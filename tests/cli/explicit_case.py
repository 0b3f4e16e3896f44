#!/usr/bin/env python3
"""cli_explicit_case: `tumble run cases/examples/two_sphere_impact.toml --out DIR`.

Proves that an explicit case runs end to end from the command line: exit code
0, the run directory holds case.toml, trajectory.csv and final_state.csv with
the documented columns and no leftover temporaries; the trajectory has one
row per listed particle per sample, from t = 0 to the case's duration; the
two spheres really collided (each velocity reversed, and parted at about the
restitution 0.9 times the impact speed); and the total momentum, with masses
from the case's density and radii, is the same in the first and the last
trajectory rows and in final_state.csv (time, id, state, radius,
material, species; at the last sample's time) to 1e-9 relative to the momentum
each sphere carries.
"""
import math
import os
import tomllib

import clitest as T

ctx = T.Context()
case_path = os.path.join(T.REPO, "cases", "examples", "two_sphere_impact.toml")
with open(case_path, "rb") as f:
    case = tomllib.load(f)
density = {m["name"]: float(m["density"]) for m in case["material"]}
mass = [density[p["material"]] * 4.0 / 3.0 * math.pi * float(p["radius"]) ** 3 for p in case["particle"]]
v0 = [[float(c) for c in p.get("velocity", [0, 0, 0])] for p in case["particle"]]
duration = float(case["simulation"]["duration"])
restitution = float(case["contact"]["particle_particle"]["restitution"])

out = ctx.path("impact")
rc, stdout, stderr = ctx.run(["run", case_path, "--out", out, "--quiet"])
T.check(rc == 0, f"exit code {rc} is 0")
for name in ("case.toml", "trajectory.csv", "final_state.csv"):
    T.check(os.path.isfile(os.path.join(out, name)), f"{name} written")
if not os.path.isfile(os.path.join(out, "trajectory.csv")):
    T.finish()
leftovers = [f for f in os.listdir(out) if ".tmp-" in f or f.endswith(".partial")]
T.check(not leftovers, f"no temporaries or .partial files left ({leftovers})")

traj_cols = ["time", "id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "fx", "fy", "fz", "tx", "ty", "tz",
             "overlap", "contacts"]
header, rows = T.read_csv(os.path.join(out, "trajectory.csv"))
T.check(header == traj_cols, f"trajectory.csv columns {header}")
rows = [[float(v) for v in r] for r in rows]
col = {name: i for i, name in enumerate(header)}

# Rows come in groups of one per trajectory id at each sample time.
ids = [int(i) for i in case["output"]["trajectory_ids"]]
T.check(len(rows) >= 2 * len(ids) and len(rows) % len(ids) == 0, f"{len(rows)} rows, a whole number of samples")
samples = [rows[k:k + len(ids)] for k in range(0, len(rows) - len(rows) % len(ids), len(ids))]
T.check(all([int(r[col["id"]]) for r in s] == ids for s in samples), "each sample has one row per trajectory id, in order")
T.check(all(len({r[col["time"]] for r in s}) == 1 for s in samples), "rows of one sample share their time")
times = [s[0][col["time"]] for s in samples]
T.check(times[0] == 0.0, f"first sample at t = {times[0]}")
T.check(abs(times[-1] - duration) <= 1e-9 * duration + 1e-12, f"last sample at t = {times[-1]} (duration {duration})")
T.check(all(b > a for a, b in zip(times, times[1:])), "sample times increase")
interval = float(case["output"]["trajectory_interval"])
expected_samples = round(duration / interval) + 1
T.check(abs(len(samples) - expected_samples) <= 1, f"{len(samples)} samples (about {expected_samples} at the interval)")


def momentum(sample_rows, vcols=("vx", "vy", "vz")):
    p = [0.0, 0.0, 0.0]
    for r in sample_rows:
        m = mass[int(r[col["id"]])]
        for k, c in enumerate(vcols):
            p[k] += m * r[col[c]]
    return p


scale = sum(m * math.sqrt(sum(c * c for c in v)) for m, v in zip(mass, v0))  # sum |m_i v_i|
p_first, p_last = momentum(samples[0]), momentum(samples[-1])
p_case = [sum(m * v[k] for m, v in zip(mass, v0)) for k in range(3)]
T.check(all(abs(a - b) <= 1e-12 * scale for a, b in zip(p_first, p_case)),
        f"first row momentum {p_first} is the case's {p_case}")
dp = max(abs(a - b) for a, b in zip(p_first, p_last))
T.check(dp <= 1e-9 * scale, f"momentum first {p_first} vs last {p_last}: |dp| = {dp:.3g} <= 1e-9 x {scale:.6g}")

# The collision happened: velocities reversed, parting speed ~ e x impact speed.
for r in samples[-1]:
    i = int(r[col["id"]])
    vx_end, vx_start = r[col["vx"]], v0[i][0]
    T.check(vx_end * vx_start < 0, f"particle {i}: vx {vx_start} -> {vx_end} reversed by the impact")
    T.check(abs(abs(vx_end) - restitution * abs(vx_start)) <= 0.02 * abs(vx_start),
            f"particle {i}: parting speed {abs(vx_end):.4f} ~ e x {abs(vx_start)} (2 %)")
    T.check(all(abs(r[col[c]]) == 0.0 for c in ("fx", "fy", "fz")), f"particle {i}: no force after the contact ended")
    T.check(r[col["overlap"]] == 0.0 and r[col["contacts"]] == 0.0, f"particle {i}: no contact left at the end")

# The trajectory's overlap column is the geometric overlap of the two spheres.
radius = [float(p["radius"]) for p in case["particle"]]
deepest = 0.0
for s in samples:
    x = [[r[col[c]] for c in ("x", "y", "z")] for r in s]
    geo = max(0.0, radius[0] + radius[1] - math.dist(x[0], x[1]))
    deepest = max(deepest, geo)
    for r in s:
        T.check(abs(r[col["overlap"]] - geo) <= 1e-9 * radius[0] and r[col["contacts"]] == (1 if geo > 0 else 0),
                f"t = {r[col['time']]:.3g} s, particle {int(r[col['id']])}: overlap {r[col['overlap']]:.6g} m is "
                f"R0 + R1 - |x1 - x0| = {geo:.6g} m, contacts {int(r[col['contacts']])}", quiet=True)
T.check(deepest > 1e-4, f"the spheres overlapped ({deepest:.4g} m at the deepest sample)")

# final_state.csv: the same state as the last trajectory sample.
fs_cols = ["time", "id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "radius", "material", "species"]
fheader, frows = T.read_csv(os.path.join(out, "final_state.csv"))
T.check(fheader == fs_cols, f"final_state.csv columns {fheader}")
frows = [[float(v) for v in r] for r in frows]
fcol = {name: i for i, name in enumerate(fheader)}
T.check([int(r[fcol["id"]]) for r in frows] == list(range(len(case["particle"]))), "final_state.csv: one row per particle, by id")
T.check(all(r[fcol["time"]] == times[-1] for r in frows), f"final_state.csv: time is the last sample's ({times[-1]})")
for r in frows:
    i = int(r[fcol["id"]])
    T.check(r[fcol["radius"]] == float(case["particle"][i]["radius"]), f"final_state particle {i}: radius from the case")
    T.check(int(r[fcol["species"]]) == int(case["particle"][i].get("species", 0)), f"final_state particle {i}: species from the case")
    last = next(t for t in samples[-1] if int(t[col["id"]]) == i)
    T.check(all(r[fcol[c]] == last[col[c]] for c in ("x", "y", "z", "vx", "vy", "vz")),
            f"final_state particle {i}: same position and velocity as the last trajectory row")
p_final = [sum(mass[int(r[fcol["id"]])] * r[fcol[c]] for r in frows) for c in ("vx", "vy", "vz")]
dp = max(abs(a - b) for a, b in zip(p_first, p_final))
T.check(dp <= 1e-9 * scale, f"final_state momentum {p_final}: |dp| = {dp:.3g} <= 1e-9 x {scale:.6g}")
T.check("final_state.csv" in stdout, "stdout names the files written")
T.check(not os.path.exists(os.path.join(out, "contacts.csv")), "no contacts.csv unless asked for")

# [output] contacts = true: contacts.csv at the trajectory's times, one row
# per touching pair, consistent with the trajectory's force and overlap.
out2 = ctx.path("impact-contacts")
rc, stdout, stderr = ctx.run(["run", case_path, "--out", out2, "--quiet", "--set", "output.contacts=true"])
T.check(rc == 0, f"with output.contacts = true: exit code {rc} is 0")
cpath = os.path.join(out2, "contacts.csv")
T.check(os.path.isfile(cpath), "contacts.csv written")
if not os.path.isfile(cpath):
    T.finish()
cheader, crows = T.read_csv(cpath)
contact_cols = ["time", "a", "b", "wall", "overlap", "fn", "ftx", "fty", "ftz", "nx", "ny", "nz"]
T.check(cheader == contact_cols, f"contacts.csv columns {cheader}")
crows = [[float(v) for v in r] for r in crows]
ccol = {name: i for i, name in enumerate(cheader)}
by_time = {}
for r in crows:
    by_time.setdefault(r[ccol["time"]], []).append(r)
T.check(set(by_time) <= set(times), "contacts.csv rows are at trajectory sample times")
_, rows2 = T.read_csv(os.path.join(out2, "trajectory.csv"))
rows2 = [[float(v) for v in r] for r in rows2]
T.check(rows2 == rows, "asking for contacts.csv changes nothing in the trajectory")
touching_samples = [s for s in samples if s[0][col["overlap"]] > 0]
T.check(len(by_time) == len(touching_samples) > 3, f"a contact row at each of the {len(touching_samples)} samples in contact")
for s in touching_samples:
    t = s[0][col["time"]]
    c = by_time.get(t, [])
    if len(c) != 1:
        T.check(False, f"t = {t}: one contact row, not {len(c)}")
        continue
    c = c[0]
    T.check((int(c[ccol["a"]]), int(c[ccol["b"]]), int(c[ccol["wall"]])) == (0, 1, -1), f"t = {t}: the pair 0-1", quiet=True)
    T.check(abs(c[ccol["overlap"]] - s[0][col["overlap"]]) <= 1e-12 * radius[0], f"t = {t}: the trajectory's overlap", quiet=True)
    # No gravity here: particle 0's force is its one contact's, F_t - fn n.
    n = [c[ccol[k]] for k in ("nx", "ny", "nz")]
    for k, (f, ft) in enumerate(zip(("fx", "fy", "fz"), ("ftx", "fty", "ftz"))):
        expect = c[ccol[ft]] - c[ccol["fn"]] * n[k]
        T.check(abs(s[0][col[f]] - expect) <= 1e-9 * c[ccol["fn"]] and abs(s[1][col[f]] + expect) <= 1e-9 * c[ccol["fn"]],
                f"t = {t}: {f} of both spheres from the contact row ({expect:.6g} N)", quiet=True)
T.check("contacts.csv" in stdout, "stdout names contacts.csv")
T.finish()
