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

The one change accepted: a larger blender.revolutions extends a finished
run, and ends with the files of a run made that long from the start.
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
# The one change --resume accepts: more revolutions for a finished run
# (issue 12: extend a run without starting over). A run made for 0.25
# revolutions, finished (DONE), extended to 0.5 ends with the same
# mixing.csv, drive.csv and rates.csv as a run made for 0.5 from the
# start; a shorter length, or another key changed with it, is refused.
full, short = ctx.path("full"), ctx.path("short")
ctx.run_blender(full, what="run for 0.5 revolutions")
ctx.run_blender(short, extra=["--set", "blender.revolutions=0.25"], what="run for 0.25 revolutions")
T.check(os.path.isfile(os.path.join(short, "DONE")), "the 0.25 run finished")
done_before = T.tree_hashes(short)
rc, out, err = ctx.run(["run", T.TINY_BLENDER, "--out", short, "--resume", "--quiet",
                        "--set", "blender.revolutions=0.5", "--set", "contact.particle_particle.friction=0.6"])
T.check(rc == 2 and "friction" in err, f"extending and changing friction at once: refused (rc {rc})")
T.check(T.tree_hashes(short) == done_before, "refused extension: the run directory is untouched")
rc, out, err = ctx.run(["run", T.TINY_BLENDER, "--out", short, "--resume", "--set", "blender.revolutions=0.5"])
T.check(rc == 0 and "extending the run" in err, f"--resume --set blender.revolutions=0.5 extends the run (rc {rc})")
for name in ("mixing.csv", "drive.csv", "rates.csv"):
    T.check(open(os.path.join(short, name)).read() == open(os.path.join(full, name)).read(),
            f"extended run: {name} identical to the run made for 0.5 revolutions")
T.check("revolutions = 0.5" in open(os.path.join(short, "case.toml")).read(), "extended run: case.toml says 0.5")
rc, out, err = ctx.run(["run", T.TINY_BLENDER, "--out", short, "--resume", "--quiet", "--set", "blender.revolutions=0.3"])
T.check(rc == 2 and "not shortened" in err, f"--resume with fewer revolutions: refused (rc {rc})")

T.finish()
