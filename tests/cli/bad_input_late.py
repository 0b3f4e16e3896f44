#!/usr/bin/env python3
"""cli_bad_input_late_checks: input errors found while the model is built
are refused like every other input error: exit 2, a message with the file,
line and key (or the --set that caused them), and NOTHING written.

docs/case-format.md: "Every error names the file, the line, the table and
the key"; README: "A new run never writes into an existing non-empty
directory" and cmd_run.cpp: "Read and validate everything before the run
directory is touched". The checks below are made by build_explicit_model
(explicit cases) and make_blender_world (blender cases), which run_case
calls only after prepare_run_directory has created --out with case.toml,
snapshots/ and pictures/. A user who fixes the case and runs the same
command again is then refused ("already exists and is not empty").

Mistakes: an unsafe fixed time step (explicit case, in the file and by
--set); two particles overlapping by 4 % of their radius; an unsafe fixed
time step in a blender case (in the file and by --set); a blender fill of
more particles than fit in the vessel.

Each is run in a fresh empty working directory with --out out; the test
proves the directory is still empty afterwards.
"""
import os

import clitest as T

ctx = T.Context()
explicit_path = os.path.join(T.REPO, "cases", "examples", "two_sphere_impact.toml")
explicit = open(explicit_path).read()
blender = open(T.TINY_BLENDER).read()


def variant(name, text, old, new, occurrence=1):
    """A copy of text with the occurrence-th line containing old changed;
    returns (path, 1-based line number)."""
    lines = text.splitlines(keepends=True)
    hits = [i for i, s in enumerate(lines) if old in s]
    i = hits[occurrence - 1]
    lines[i] = lines[i].replace(old, new)
    path = ctx.path(name + ".toml")
    with open(path, "w") as f:
        f.write("".join(lines))
    return path, i + 1


def refused(what, args, must_say):
    cwd = ctx.path("cwd-" + what.replace(" ", "_").replace("/", "_"))
    os.makedirs(cwd)
    rc, out, err = ctx.run(args + ["--out", "out", "--quiet"], cwd=cwd)
    T.check(rc == 2, f"{what}: exit code {rc} (expected 2)")
    for s in must_say:
        T.check(s in err, f"{what}: the message contains {s!r}")
    left = sorted(os.listdir(cwd))
    T.check(not left, f"{what}: nothing written (the working directory holds {left})")


# Explicit case: the Hertz contact lasts ~40 us, the case's step is 2e-7 s.
path, line = variant("explicit_unsafe_step", explicit, "time_step = 2e-7", "time_step = 1e-5")
refused("explicit unsafe step in the file", ["run", path], (f"{path}:{line}", "time_step", "unsafe"))
refused("explicit unsafe step by --set", ["run", explicit_path, "--set", "simulation.time_step=1e-5"],
        ("--set simulation.time_step=1e-5", "time_step", "unsafe"))

# Particle 1 moved to overlap particle 0 by 0.4 mm (4 % of the 10 mm radius).
path, line = variant("overlap", explicit, "position = [0.0101, 0, 0]", "position = [0.0095, 0, 0]")
refused("overlapping particles", ["run", path], (path, "#0", "#1", "overlap"))

# Blender case: 1e-3 s is far above 0.3 t_Rayleigh ~ 2.8e-4 s of 10 mm soft glass.
path, line = variant("blender_unsafe_step", blender, 'time_step = "auto"', "time_step = 1e-3")
refused("blender unsafe step in the file", ["run", path, *ctx.blender_args()], (f"{path}:{line}", "time_step", "unsafe"))
refused("blender unsafe step by --set",
        ["run", T.TINY_BLENDER, *ctx.blender_args(), "--set", "simulation.time_step=1e-3"],
        ("--set simulation.time_step=1e-3", "time_step", "unsafe"))

# A million 10 mm beads do not fit in 14 litres.
refused("blender fill too large",
        ["run", T.TINY_BLENDER, *ctx.blender_args(), "--set", "fill.count=1000000"],
        ("--set fill.count=1000000", "count", "fit"))
T.finish()
