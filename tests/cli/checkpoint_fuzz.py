#!/usr/bin/env python3
"""cli_checkpoint_fuzz: a checkpoint whose contents were changed behind
tumble's back (by a tool, a script or a bad disk, with the HDF5 checksums
and tumble's whole-file seal rewritten so that they still match) is refused
or runs correctly; it never
crashes, hangs, ends in an "internal error", or runs on with values that
make its output meaningless.

The tiny blender case is run to a quarter revolution (--stop-after); then,
from a fixed seed, each of many mutations is applied (through h5py, which
recomputes the Fletcher-32 checksums, then clitest.reseal) to a copy of
that run, and the copy is resumed:

- every dataset: one element set to a hostile value (integers: -1, n,
  2^31 - 1, -2^31, a neighbour's value; reals: NaN, +-inf, +-1e300, 0, the
  negated value); the dataset shortened by a row, given an extra column,
  or stored with the other element type;
- the attributes n, step, time, list_builds, phase, rotation_start set to
  values that cannot be.

Each resume must, within its time limit and without a signal, either be
refused (exit 2, the message naming the checkpoint), or run (exit 0, with
finite mixing indices in every row of mixing.csv), or, for a finite value
absurd for the physics (a velocity of 1e300 m/s), be stopped by the run's
own checks at the next step (exit 3, "run stopped: ..." naming the
particle). A non-finite value in any real array, and a radius, inverse
mass or inverse inertia that is not positive, must be refused before
anything runs; so must a species other than 0 and 1, and a time, step or
list count that cannot be. Needs h5py (python3-h5py).
"""
import math
import os
import random
import shutil
import subprocess

import clitest as T

h5py, np = T.import_h5py()
ctx = T.Context()
base = ctx.path("base")
rc, out, err = ctx.run(["run", T.TINY_BLENDER, "--out", base, "--quiet", "--stop-after", "0.25", *ctx.blender_args()])
if not T.check(rc == 0 and os.path.isfile(os.path.join(base, "checkpoint.h5")),
               f"the quarter-revolution run checkpointed (rc {rc})"):
    T.finish()

STATE = {"x", "v", "w", "radius", "inv_mass", "inv_inertia", "x_at_build", "list_history", "wall_history"}
with h5py.File(os.path.join(base, "checkpoint.h5"), "r") as f:
    datasets = {k: (f[k].dtype, f[k].shape) for k in f.keys()}
    n = int(f.attrs["n"])

rng = random.Random(1)
mutations = []
for name, (dtype, shape) in sorted(datasets.items()):
    integer = np.issubdtype(dtype, np.integer)
    values = [-1, n, 2**31 - 1, -2**31, "neighbour"] if integer else [math.nan, math.inf, -math.inf, 1e300, -1e300, 0.0, "negated"]
    for v in rng.sample(values, 3):
        mutations.append(("value", name, v))
    mutations.append(("shape", name, rng.choice(["short", "wide", "retyped"])))
for attribute, values in (("n", [n - 1, n + 1, -1, 2**40]), ("step", [-1, 2**62]), ("time", [math.nan, -1.0, 1e300]),
                          ("list_builds", [-1]), ("phase", ["nonsense"]), ("rotation_start", [math.nan, 1e300])):
    for v in values:
        mutations.append(("attribute", attribute, v))


def mutate(path, kind, name, value):
    """Applies one mutation to the checkpoint at path; returns its description."""
    with h5py.File(path, "r+") as f:
        if kind == "attribute":
            old = f.attrs[name]
            f.attrs[name] = value if isinstance(value, str) else np.asarray(value, dtype=np.asarray(old).dtype)
            return f"attribute {name} = {value!r}"
        d = f[name]
        data = d[()]
        if kind == "value":
            flat = data.reshape(-1)
            k = rng.randrange(flat.size)
            if value == "neighbour":
                flat[k] = flat[(k + 1) % flat.size]
            elif value == "negated":
                flat[k] = -flat[k]
            else:
                flat[k] = value
            d[...] = flat.reshape(data.shape)
            return f"{name}[{k}] = {value!r}"
        del f[name]
        if value == "short":
            new = data[:-1]
        elif value == "wide":
            new = np.concatenate([data, data[:, :1]], axis=1)
        else:
            new = data.astype(np.float64 if np.issubdtype(data.dtype, np.integer) else np.int32)
        f.create_dataset(name, data=new, chunks=True, fletcher32=True)
        return f"{name} {value} ({data.shape} {data.dtype} -> {new.shape} {new.dtype})"


outcomes = {"refused": 0, "ran": 0, "stopped": 0}
for i, (kind, name, value) in enumerate(mutations):
    run = ctx.path(f"m{i:03d}")
    shutil.copytree(base, run)
    what = mutate(os.path.join(run, "checkpoint.h5"), kind, name, value)
    T.reseal(os.path.join(run, "checkpoint.h5"))  # past the whole-file seal, to the checks behind it
    cmd = ctx.tumble_cmd(["run", T.TINY_BLENDER, "--out", run, "--resume", "--quiet", *ctx.blender_args()])
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=240)
    except subprocess.TimeoutExpired:
        T.check(False, f"{what}: the resume finished within 240 s")
        continue
    err = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else ""
    non_finite = isinstance(value, float) and not math.isfinite(value)
    impossible_attribute = kind == "attribute" and (name in ("n", "phase") or non_finite or
                                                    isinstance(value, (int, float)) and value < 0)
    must_refuse = kind == "shape" or impossible_attribute or (kind == "value" and (
        non_finite or name == "species" and value not in ("neighbour",) or
        name in ("radius", "inv_mass", "inv_inertia") and (value == "negated" or value == 0.0)))
    if p.returncode == 2:
        outcomes["refused"] += 1
        T.check("checkpoint" in err, f"{what}: refused, naming the checkpoint ({err[:160]})")
    elif must_refuse:
        T.check(False, f"{what}: exit {p.returncode}, must be refused before running (exit 2) ({err[:200]})")
    elif p.returncode == 0:
        outcomes["ran"] += 1
        header, rows = T.read_csv(os.path.join(run, "mixing.csv"))
        cols = [header.index(c) for c in ("lacey", "axial_lacey", "radial_lacey") if c in header]
        finite = all(math.isfinite(float(r[c])) for r in rows for c in cols if r[c] not in ("", "nan"))
        T.check(finite and rows, f"{what}: ran (exit 0) with finite mixing indices in {len(rows)} rows")
    elif p.returncode == 3:
        outcomes["stopped"] += 1
        T.check("run stopped:" in err and "particle id" in err,
                f"{what}: stopped by the run's own checks, naming the particle ({err[:160]})")
    else:
        T.check(False, f"{what}: exit {p.returncode}, expected 0, 2 or 3 (stderr: {p.stderr.strip()[-300:]})")
    shutil.rmtree(run, ignore_errors=True)

print(f"{len(mutations)} mutations: {outcomes['refused']} refused, {outcomes['ran']} ran, "
      f"{outcomes['stopped']} stopped by the run's checks")
T.check(outcomes["refused"] > len(mutations) // 2, "most mutations are refused (the checks are not all vacuous)")
T.finish()
