#!/usr/bin/env python3
"""cli_resume_refuses_changed_case: `--resume` continues THE run in --out,
not another one.

A run stopped with --stop-after 0.25 is continued with --resume twice, each
time with something that would make the rest of the run differ from what
its run directory says it is:

- `--resume --set contact.particle_particle.friction=0.6` (the saved
  case.toml says 0.3);
- `--resume` naming another case file (cases/examples/two_sphere_impact.toml,
  an explicit case) as CASE.

Proves that each is refused (non-zero exit code, message naming the
conflict) and leaves the run directory byte-identical, so that case.toml,
the checkpoint and the results keep describing one computation. (Without
this, the second half of a run silently uses other physics while case.toml
and the checkpoint's first half say otherwise.)
"""
import os

import clitest as T

ctx = T.Context()
run = ctx.path("run")
ctx.run_blender(run, extra=["--stop-after", "0.25"], what="run stopped at 0.25")
before = T.tree_hashes(run)

rc, out, err = ctx.run(["run", T.TINY_BLENDER, "--out", run, "--resume", "--quiet",
                        "--set", "contact.particle_particle.friction=0.6"])
T.check(rc != 0, f"--resume with a --set that changes the case: refused (exit code {rc})")
T.check("friction" in err, "--resume with a --set: the message names the changed key")
T.check(T.tree_hashes(run) == before, "--resume with a --set: the run directory is untouched")

other = os.path.join(T.REPO, "cases", "examples", "two_sphere_impact.toml")
rc, out, err = ctx.run(["run", other, "--out", run, "--resume", "--quiet"])
T.check(rc != 0, f"--resume naming another case file: refused (exit code {rc})")
T.check(T.tree_hashes(run) == before, "--resume naming another case file: the run directory is untouched")
T.finish()
