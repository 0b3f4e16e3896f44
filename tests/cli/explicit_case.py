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

traj_cols = ["time", "id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "fx", "fy", "fz", "tx", "ty", "tz"]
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
T.finish()
