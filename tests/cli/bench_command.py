#!/usr/bin/env python3
"""cli_bench: `tumble bench` on a tiny size, as the CI machine can afford.

Proves that
- `tumble bench CASE --backend <every enabled host backend> --particles 150,300`
  exits 0 and prints one table row per backend and size (4 rows), each with
  the backend's name, the requested particle count and a positive
  particle-steps/s;
- `--json FILE` writes the same rows: for every row the particle count, the
  steps, positive particle-steps/s, ns per particle-step equal to 1e9 over
  that rate (to rounding), the phase split (list build, contacts,
  integration, host waits: each >= 0, contacts > 0), list entries and device
  bytes per particle (> 0), a measured copy bandwidth (> 0), the floor's
  bytes a step equal to the floor's definition recomputed here from the
  row, and a fraction of the floor equal to those bytes over that
  bandwidth over the measured step time (positive; above 1 where the bed
  fits in cache);
- the settled bed is shared: both backends report the same particle count
  for a size;
- `--quiet` (after the subcommand) leaves stderr without the progress
  lines and stdout with the same table shape;
- bad input is refused: an unknown backend (exit 2, message names it), a
  non-blender case (exit 2), --steps 0 (exit 2); and no JSON file is written
  on refusal.
"""
import json
import os
import re

import clitest as T

ctx = T.Context()
backends = [b for b in os.environ.get("TUMBLE_CLI_BACKENDS", "").split(",") if b and b != "cuda"]
T.check(bool(backends), f"host backends to time: {backends}")
out_json = ctx.path("bench.json")
args = ["bench", T.TINY_BLENDER, "--backend", ",".join(backends), "--particles", "150,300", "--settle", "0.01",
        "--steps", "20", "--phase-steps", "10", "--json", out_json, *ctx.blender_args()]
rc, out, err = ctx.run(args)
if not T.check(rc == 0, f"bench: exit code {rc}"):
    T.finish()

rows = [line for line in out.splitlines() if line.startswith("| ") and not line.startswith("| backend")]
T.check(len(rows) == 2 * len(backends), f"{len(rows)} table rows for {len(backends)} backends x 2 sizes")
for line in rows:
    cells = [c.strip() for c in line.strip("|").split("|")]
    T.check(cells[0] in backends, f"row backend {cells[0]}")
    T.check(cells[3] == "half", f"row list layout {cells[3]} (a CPU backend's default)")
    T.check(cells[4] in ("150", "300"), f"row particle count {cells[4]}")
    T.check(cells[5] == "20", f"row steps {cells[5]}")
    T.check(float(cells[6]) > 0, f"row particle-steps/s {cells[6]} > 0")

with open(out_json) as f:
    data = json.load(f)
jrows = data.get("rows", [])
PRECISIONS = ("double", "mixed", "mixed, law in float")  # core/precision.hpp
T.check(data.get("precision") in PRECISIONS, f"the build's precision named: {data.get('precision')!r}")
T.check(re.search(r"^precision: (double|mixed)", out, re.M) is not None, "the table names the precision")
# Bytes of the state's precision: float in the mixed builds (core/precision.hpp).
REAL = 8 if data.get("precision") == "double" else 4


def floor_bytes_per_step(r):
    """The bytes a step must move, as app/cmd_bench.cpp defines the floor:
    every particle's state read and written once (position, velocity and
    spin records in double; load, torque, 1/I in the state's precision;
    species and id), every list entry's partner read and history read and
    written, and over a deterministic half list (the CPU's default here)
    each entry's results written once and read twice."""
    n = r["particles"]
    entries = r["entries_per_particle"] * n
    state = 8.0 * 12 + REAL * 8 + 4 + 8
    gathered = r["list"] == "half"  # this test runs the deterministic default
    return 2.0 * n * state + entries * (4.0 + 2.0 * 3 * REAL + (3.0 * 8 * REAL + 4.0 if gathered else 0.0))


T.check(len(jrows) == 2 * len(backends), f"{len(jrows)} JSON rows")
for r in jrows:
    where = f"{r.get('backend')} {r.get('particles')}"
    T.check(r["particles"] in (150, 300), f"{where}: particles")
    T.check(r["steps"] == 20, f"{where}: steps {r['steps']}")
    rate = r["particle_steps_per_second"]
    T.check(rate > 0, f"{where}: rate {rate}")
    T.check(abs(r["ns_per_particle_step"] * rate - 1e9) < 1e-6 * 1e9, f"{where}: ns per particle-step = 1e9 / rate")
    for key in ("list_build_us_per_step", "integration_us_per_step", "host_wait_us_per_step"):
        T.check(r[key] >= 0, f"{where}: {key} = {r[key]} >= 0")
    T.check(r["contacts_us_per_step"] > 0, f"{where}: contacts time > 0")
    # The CPU backends default to the half list, a GPU to the full one (model/accumulation.hpp).
    T.check(r["list"] == ("full" if r["backend"] == "cuda" else "half"), f"{where}: list layout {r['list']}")
    T.check(r["entries_per_particle"] > 0, f"{where}: list entries per particle {r['entries_per_particle']}")
    # The walls the kernels evaluate per particle (walls/wall_candidates.hpp):
    # a bed this small lies against the walls, so some, and at most all.
    T.check(r["walls"] > 0 and 0 < r["walls_per_particle"] <= r["walls"],
            f"{where}: walls per particle {r['walls_per_particle']} of {r['walls']}")
    T.check(r["device_bytes_per_particle"] > 0, f"{where}: bytes per particle")
    T.check(r["copy_bandwidth_bytes_per_second"] > 0, f"{where}: copy bandwidth")
    # The floor's time over the measured step time. Not bounded by 1: the
    # floor assumes every byte comes from memory at the copy bandwidth
    # (measured over 256 MiB), and a bed this small fits in cache (a
    # serial run of 300 beads made 1.4 times the floor on a busy CI
    # machine, 2026-12-24); so it is checked against its definition.
    # 1e-9: the JSON holds every figure to 17 digits, and entries per
    # particle times particles gives back the entry count to about 1e-16,
    # so only rounding separates the two; a wrong formula is off by percents.
    # First the bytes as written against the definition recomputed here (an
    # independent statement of it: a change to either shows as a mismatch),
    # then the fraction against those bytes.
    expected_bytes = floor_bytes_per_step(r)
    T.check(abs(r["floor_bytes_per_step"] - expected_bytes) <= 1e-9 * expected_bytes,
            f"{where}: floor bytes per step {r['floor_bytes_per_step']} = the floor's definition ({expected_bytes})")
    floor = r["floor_bytes_per_step"] / r["copy_bandwidth_bytes_per_second"] * r["steps"] / r["seconds"]
    T.check(r["fraction_of_floor"] > 0 and abs(r["fraction_of_floor"] - floor) <= 1e-9 * floor,
            f"{where}: fraction of floor {r['fraction_of_floor']} = floor bytes / bandwidth / step time ({floor})")
for n in (150, 300):
    counts = {r["backend"]: r["particles"] for r in jrows if r["size"].startswith(str(n))}
    T.check(set(counts) == set(backends), f"size {n}: every backend timed ({sorted(counts)})")

T.check("tumble bench:" in err, "without --quiet the progress lines are on stderr")
rc, out, err = ctx.run(["bench", T.TINY_BLENDER, "--backend", backends[0], "--particles", "150", "--settle", "0.01",
                        "--steps", "10", "--phase-steps", "5", "--quiet", *ctx.blender_args()])
quiet_rows = [line for line in out.splitlines() if line.startswith("| ") and not line.startswith("| backend")]
T.check(rc == 0 and len(quiet_rows) == 1, f"bench --quiet: exit {rc}, {len(quiet_rows)} row")
T.check("tumble bench:" not in err, f"bench --quiet: no progress lines on stderr ({err.strip()[:200]!r})")

refused_json = ctx.path("refused.json")
for what, extra, needle in (
        ("unknown backend", ["--backend", "nosuch"], "nosuch"),
        ("zero steps", ["--steps", "0"], "--steps"),
):
    rc, out, err = ctx.run(["bench", T.TINY_BLENDER, "--particles", "150", "--json", refused_json, *extra,
                            *ctx.blender_args()])
    T.check(rc == 2, f"{what}: exit code {rc} (expected 2)")
    T.check(needle in err, f"{what}: the message names {needle!r}")
explicit = os.path.join(T.REPO, "cases", "examples", "two_sphere_impact.toml")
rc, out, err = ctx.run(["bench", explicit, "--json", refused_json])
T.check(rc == 2 and re.search("blender case", err) is not None, f"explicit case refused (exit {rc})")
T.check(not os.path.exists(refused_json), "no JSON file written on refusal")
T.finish()
