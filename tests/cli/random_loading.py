#!/usr/bin/env python3
"""cli_random_loading: the loading profile chosen on the command line is the
one the run colours its bed with, and the Lacey index measures it.

Two tiny blender runs stopped right after settling and colouring
(`--stop-after 0`: the sample at revolution 0 is written, the vessel never
turns):

- `--set fill.loading=random`: the full 3-D Lacey index M (column `lacey`)
  at revolution 0 is 1 within 4 sigma of its sampling spread. Tolerance,
  from the definitions of mixing_indices.hpp: for a random binary mixture
  the weighted cell variance s^2 has mean sr^2 = P(1-P)/n_mean (N particles
  in C used cells, n_mean = N/C) and, like a chi-square with C-1 degrees of
  freedom divided by C-1, a relative spread sqrt(2/(C-1)). With
  M = (s0^2 - s^2)/(s0^2 - sr^2) and s0^2 = n_mean sr^2,
      sigma_M = sqrt(2/(C-1)) sr^2/(s0^2 - sr^2) = sqrt(2/(C-1)) / (n_mean - 1),
  and M has mean 1 + 1/(N - C) (the header's expectation). The test
  requires |M - (1 + 1/(N - C))| <= 4 sigma_M, using the C and n_mean the
  run reports (cells_used, n_mean). For the tiny case (about 17 cells of 17
  particles) 4 sigma is about 0.09, while an unmixed bed gives M ~ 0.3.
- `--set fill.loading=axial` (explicitly; also the case's own value): the
  axial index (`axial_lacey`, slabs across the axis with a face on the split
  plane) at revolution 0 is below 0.2: the two halves are separated along
  the axis. And the random bed's axial index is above 0.5: the axial index
  tells the two apart.

Both: the stored case.toml records the chosen loading, half the particles
are of each species (snapshot), and the status of the indices is ok.
"""
import glob
import math
import os
import tomllib

import clitest as T

h5py, np = T.import_h5py()
ctx = T.Context()


def revolution_zero(loading):
    run = ctx.path(loading)
    ctx.run_blender(run, extra=["--set", f"fill.loading={loading}", "--stop-after", "0"], what=f"{loading} loading run")
    with open(os.path.join(run, "case.toml"), "rb") as f:
        T.check(tomllib.load(f)["fill"]["loading"] == loading, f"{loading}: case.toml records loading = {loading!r}")
    cols = T.csv_columns(os.path.join(run, "mixing.csv"))
    T.check(cols.get("revolutions") == ["0"], f"{loading}: mixing.csv has the row at revolution 0 only ({cols.get('revolutions')})")
    frames = sorted(glob.glob(os.path.join(run, "snapshots", "particles_*.h5")))
    if T.check(len(frames) == 1, f"{loading}: one snapshot (revolution 0)"):
        with h5py.File(frames[0], "r") as f:
            sp = f["species"][()]
        T.check(abs(int(np.count_nonzero(sp == 1)) - len(sp) / 2) <= 1, f"{loading}: half the particles are species 1")
    for pre in ("", "axial_"):
        T.check(cols[pre + "status"][0] == "ok", f"{loading}: {pre}status ok")
    return {k: v[0] for k, v in cols.items()}


rnd = revolution_zero("random")
m = float(rnd["lacey"])
cells = int(rnd["cells_used"])
n_mean = float(rnd["n_mean"])
particles = n_mean * cells
expect = 1.0 + 1.0 / (particles - cells)
sigma = math.sqrt(2.0 / (cells - 1)) / (n_mean - 1.0)
T.check(abs(m - expect) <= 4 * sigma,
        f"random loading: Lacey M = {m:.4f} at revolution 0 is {expect:.4f} +- 4 sigma = {4 * sigma:.4f} "
        f"({cells} cells, n_mean {n_mean:.2f})")
T.check(4 * sigma < 0.5, f"the tolerance 4 sigma = {4 * sigma:.3f} is tight enough to tell a random bed from an unmixed one")

axial = revolution_zero("axial")
ma = float(axial["axial_lacey"])
T.check(ma < 0.2, f"axial loading: axial Lacey {ma:.4f} at revolution 0 is below 0.2")
T.check(float(rnd["axial_lacey"]) > 0.5, f"random loading: axial Lacey {float(rnd['axial_lacey']):.4f} is above 0.5")
T.finish()
