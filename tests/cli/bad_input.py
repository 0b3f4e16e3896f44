#!/usr/bin/env python3
"""cli_bad_input: `tumble run` refuses bad input before it writes anything.

Proves, for each kind of user mistake, that `tumble run` exits non-zero (2,
tumble's input-error code, where tumble itself reports it; any non-zero code
where CLI11 answers first), says where the mistake is (the case file's name,
the line and the key; for a --set, the --set text and the key) and writes
nothing: the working directory it runs in stays empty, so neither --out nor
the default runs/<case> directory was created.

Mistakes: an unknown key (a typo), a negative radius, an unsafe fixed time
step (explicit case), a missing case file, --set of an unknown key, --set of
a value of the wrong type, --set of a value out of range (friction = -1 in
an explicit case, fill.polydispersity = 0.9 in a blender case).

And: a run into an existing non-empty --out directory is refused with a
message that says so, and every file there is left byte-identical (sha256
before and after), with nothing added or removed.

The checks that tumble makes only after it has created the run directory
(time step, particle overlap, blender fill) are proved to write nothing by
bad_input_late.py (entry cli_bad_input_late_checks); here the unsafe step's
exit code and message are checked.
"""
import os
import shutil

import clitest as T

ctx = T.Context()
base_path = os.path.join(T.REPO, "cases", "examples", "two_sphere_impact.toml")
with open(base_path) as f:
    base = f.read()


def line_of(text, needle, occurrence=1):
    """1-based line number of the occurrence-th line containing needle."""
    seen = 0
    for number, line in enumerate(text.splitlines(), 1):
        if needle in line:
            seen += 1
            if seen == occurrence:
                return number
    raise AssertionError(f"'{needle}' not in the case text")


def variant(name, old, new, occurrence=1):
    """Writes a copy of the explicit case with one line changed; returns
    (path, line number of the change)."""
    lines = base.splitlines(keepends=True)
    number = line_of(base, old, occurrence)
    lines[number - 1] = lines[number - 1].replace(old, new)
    path = ctx.path(name + ".toml")
    with open(path, "w") as f:
        f.write("".join(lines))
    return path, number


def refused(what, args, expect_rc=2, must_say=(), cwd_name=None, writes_nothing=True):
    """Runs tumble in a fresh empty directory and checks the refusal."""
    cwd = ctx.path("cwd-" + (cwd_name or what.replace(" ", "_").replace("/", "_")))
    os.makedirs(cwd)
    rc, out, err = ctx.run(args + ["--out", "out"], cwd=cwd)
    text = out + err
    if expect_rc is None:
        T.check(rc != 0, f"{what}: exit code {rc} is non-zero")
    else:
        T.check(rc == expect_rc, f"{what}: exit code {rc} (expected {expect_rc})")
    for s in must_say:
        T.check(s in text, f"{what}: the message contains {s!r}")
    left = sorted(os.listdir(cwd))
    if writes_nothing:
        T.check(not left, f"{what}: nothing written (the working directory holds {left})")
    else:
        print(f"note: {what}: 'nothing written' is checked by cli_bad_input_late_checks (holds {left})")
    return text


# Unknown key: 'friction' misspelt in [contact.particle_particle].
path, line = variant("unknown_key", "friction = 0.3", "frction = 0.3")
refused("unknown key", ["run", path], must_say=(f"{path}:{line}", "frction", "friction"))

# Negative radius of the second particle ([[particle]] #1).
path, line = variant("negative_radius", "radius = 0.010", "radius = -0.010", occurrence=2)
refused("negative radius", ["run", path], must_say=(f"{path}:{line}", "radius", "#1"))

# Unsafe fixed step: the Hertz contact of two 10 m/s spheres lasts ~40 us,
# so 1e-5 s is far above t_Hertz / 8 (the case uses 2e-7).
path, line = variant("unsafe_step", "time_step = 2e-7", "time_step = 1e-5")
refused("unsafe time step (explicit case)", ["run", path], must_say=(f"{path}:{line}", "time_step", "unsafe"),
        writes_nothing=False)

# Missing case file: CLI11 checks existence itself.
missing = ctx.path("no_such_case.toml")
refused("missing case file", ["run", missing], expect_rc=None, must_say=(missing,))

# --set of a key the schema does not know.
refused("--set unknown key", ["run", base_path, "--set", "simulation.tme_step=1e-7"],
        must_say=("--set simulation.tme_step=1e-7", "tme_step"))

# --set with a value of the wrong type.
refused("--set wrong type", ["run", base_path, "--set", "simulation.time_step=abc"],
        must_say=("--set simulation.time_step=abc", "time_step", "expected a number"))
refused("--set wrong type (string for a number)", ["run", base_path, "--set", "particle.0.radius=\"big\""],
        must_say=("--set particle.0.radius=\"big\"", "radius"), cwd_name="set_string_radius")

# --set out of range.
refused("--set friction out of range", ["run", base_path, "--set", "contact.particle_particle.friction=-1"],
        must_say=("--set contact.particle_particle.friction=-1", "friction", ">= 0"))
refused("--set polydispersity out of range",
        ["run", T.TINY_BLENDER, *ctx.blender_args(), "--set", "fill.polydispersity=0.9"],
        must_say=("--set fill.polydispersity=0.9", "polydispersity"))

# An existing non-empty --out directory is never written into.
existing = ctx.path("existing")
os.makedirs(os.path.join(existing, "snapshots"))
shutil.copy(base_path, os.path.join(existing, "case.toml"))
with open(os.path.join(existing, "trajectory.csv"), "w") as f:
    f.write("time,id\n0,0\n")
with open(os.path.join(existing, "snapshots", "notes.txt"), "w") as f:
    f.write("a user's earlier results\n")
before = T.tree_hashes(existing)
rc, out, err = ctx.run(["run", base_path, "--out", existing, "--quiet"])
T.check(rc != 0, f"run into a non-empty --out: exit code {rc} is non-zero")
T.check(rc == 2, f"run into a non-empty --out: exit code {rc} is 2 (input error)")
T.check("already exists and is not empty" in err and existing in err,
        "run into a non-empty --out: the message names the directory and says it is not empty")
after = T.tree_hashes(existing)
T.check(after == before, f"run into a non-empty --out: every file byte-identical, none added or removed "
        f"(added {sorted(set(after) - set(before))}, removed {sorted(set(before) - set(after))}, "
        f"changed {sorted(k for k in before if k in after and before[k] != after[k])})")

# The same directory with --resume is refused too for an explicit case (no
# checkpoint exists), again without touching it.
rc, out, err = ctx.run(["run", base_path, "--out", existing, "--resume", "--quiet"])
T.check(rc == 2, f"--resume of an explicit case: exit code {rc} is 2")
T.check(T.tree_hashes(existing) == before, "--resume of an explicit case: the directory is untouched")
# Thread counts the machine cannot run, and a bad number: one line each,
# no 309-digit bound (CLI11's own range check printed one).
for threads, says in (("0", "at least 1"), ("100000", "hardware threads"), ("two", "not a number")):
    rc, out, err = ctx.run(["run", base_path, "--out", ctx.path("threads-" + threads)], global_args=["--threads", threads])
    T.check(rc != 0 and says in err and len(err) < 300, f"--threads {threads}: refused, saying {says!r} ({err.strip()!r})")
    T.check(not os.path.exists(ctx.path("threads-" + threads)), f"--threads {threads}: nothing written")

# What cannot fit in memory is refused before it is allocated (a 0.05 mm
# grid of the tote needs about 6 TiB; 1e9 beads about 1.4 TiB), naming the
# key, in seconds, with nothing written.
refused("a grid that cannot fit", ["run", T.TINY_BLENDER, "--set", "grid.spacing=0.00005", *ctx.blender_args()],
        must_say=("grid.spacing", "GiB of memory", "coarser"))
refused("a bed that cannot fit", ["run", T.TINY_BLENDER, "--set", "fill.count=1000000000",
                                  "--set", "fill.diameter=0.0001", *ctx.blender_args()],
        must_say=("fill.count", "GiB of memory"))

# A sphere half inside the plane (centre 0.05 m above it, radius 0.1 m):
# refused, naming the particle and the wall, instead of launched.
plane_case = os.path.join(T.REPO, "cases", "examples", "sphere_on_plane.toml")
refused("sphere half inside a wall", ["run", plane_case, "--set", "particle.0.position=[0, 0, 0.05]"],
        must_say=("[[particle]] #0", "[[wall]]", "overlaps"))

T.finish()
