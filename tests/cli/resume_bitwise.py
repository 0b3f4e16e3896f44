#!/usr/bin/env python3
"""cli_resume_bitwise: `--stop-after` then `--resume` continues a blender
run exactly.

Run A goes uninterrupted to 0.5 revolutions. Run B stops with
`--stop-after 0.25` (exit 0, stdout says to continue with --resume; no DONE,
no rates.csv yet; mixing.csv and the snapshots end at 0.25) and is then
continued with `tumble run CASE --out B --resume` to 0.5 (stderr says it
continues from the checkpoint). Proves that a restart continues the same
computation, contact history included: A's and B's final checkpoint.h5 hold
bitwise-identical datasets (every one: x, v, w, force, torque, list_history,
wall_history, list_partners, list_offsets, x_at_build, ...; same dtype,
shape and bytes) and attributes (time, step, list_builds, phase, ...); their
mixing.csv and rates.csv are identical text; and every snapshot frame of B
(those written before the stop and after the resume) is identical to A's,
with an XDMF index listing the same frames at the same times.

With TUMBLE_CLI_MUTATE=drop-history the script zeroes the contact history
of B's checkpoint before the resume and must then fail (a self-test: the
comparison detects a restart that loses the history).
"""
import glob
import os

import clitest as T

h5py, np = T.import_h5py()
ctx = T.Context()
run_a, run_b = ctx.path("A"), ctx.path("B")

ctx.run_blender(run_a, what="run A (uninterrupted)")
out, err = ctx.run_blender(run_b, extra=["--stop-after", "0.25"], what="run B, --stop-after 0.25")
T.check("continue with --resume" in out, "run B: stdout says it stopped and how to continue")
T.check(not os.path.exists(os.path.join(run_b, "DONE")), "run B stopped: no DONE")
T.check(not os.path.exists(os.path.join(run_b, "rates.csv")), "run B stopped: no rates.csv")
header, rows = T.read_csv(os.path.join(run_b, "mixing.csv"))
T.check([float(r[0]) for r in rows] == [0.0, 0.125, 0.25], f"run B stopped: mixing.csv ends at 0.25 ({[r[0] for r in rows]})")
T.check(len(glob.glob(os.path.join(run_b, "snapshots", "particles_*.h5"))) == 3, "run B stopped: 3 snapshot frames")
with h5py.File(os.path.join(run_b, "checkpoint.h5"), "r") as f:
    T.check(float(f.attrs["time"]) == float(rows[-1][1]), "run B stopped: checkpoint at the time of the 0.25 sample")

# Self-test of this checker (entry cli_resume_bitwise_detects_lost_history):
# with TUMBLE_CLI_MUTATE=drop-history, the tangential contact history in B's
# checkpoint is zeroed before the resume, as a restart that forgot it would;
# the comparison below must then report differences.
if os.environ.get("TUMBLE_CLI_MUTATE") == "drop-history":
    with h5py.File(os.path.join(run_b, "checkpoint.h5"), "r+") as f:
        h = f["list_history"]
        T.check(np.count_nonzero(h[()]) > 0, "mutation: the checkpoint holds non-zero contact history to drop")
        h[...] = 0.0
    T.reseal(os.path.join(run_b, "checkpoint.h5"))
    print("MUTATION: list_history of B's checkpoint zeroed before --resume")

# Continue: the case is read back from B/case.toml (no --set needed).
rc, out, err = ctx.run(["run", T.TINY_BLENDER, "--out", run_b, "--resume"])  # not --quiet: it says where it continues from
T.check(rc == 0, f"run B --resume: exit code {rc}")
T.check("continuing from" in err and "checkpoint.h5" in err, "run B --resume: stderr says it continues from the checkpoint")
T.check(os.path.isfile(os.path.join(run_b, "DONE")), "run B resumed: DONE")


def same_file_contents(a, b, what):
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        T.check(sorted(fa.keys()) == sorted(fb.keys()), f"{what}: the same datasets ({sorted(fa.keys())})")
        for name in sorted(set(fa.keys()) & set(fb.keys())):
            da, db = fa[name][()], fb[name][()]
            same = da.dtype == db.dtype and da.shape == db.shape and da.tobytes() == db.tobytes()
            detail = ""
            if not same and da.shape == db.shape and da.dtype == db.dtype:
                bad = np.argwhere(da != db)
                detail = f", first difference at {tuple(bad[0]) if len(bad) else '(NaN payload)'}"
            T.check(same, f"{what}: dataset {name} {da.dtype} {da.shape} bitwise identical{detail}")
        # command_line says which command wrote the file (io/provenance):
        # "--resume" for B's later files, so it is the one attribute that
        # must differ.
        ka = {k: v for k, v in fa.attrs.items() if k != "command_line"}
        kb = {k: v for k, v in fb.attrs.items() if k != "command_line"}
        T.check("command_line" in fa.attrs and "command_line" in fb.attrs, f"{what}: both say which command wrote them")
        T.check(sorted(ka) == sorted(kb), f"{what}: the same attributes")
        for key in sorted(set(ka) & set(kb)):
            va, vb = np.asarray(ka[key]), np.asarray(kb[key])
            T.check(va.dtype == vb.dtype and va.tobytes() == vb.tobytes(), f"{what}: attribute {key} identical ({ka[key]!r})")


same_file_contents(os.path.join(run_a, "checkpoint.h5"), os.path.join(run_b, "checkpoint.h5"), "final checkpoint.h5")
for name in ("mixing.csv", "rates.csv", "case.toml"):
    a = open(os.path.join(run_a, name)).read()
    b = open(os.path.join(run_b, name)).read()
    T.check(a == b, f"{name}: A and B identical ({len(a.splitlines())} lines)")
frames_a = sorted(os.path.basename(p) for p in glob.glob(os.path.join(run_a, "snapshots", "particles_*.h5")))
frames_b = sorted(os.path.basename(p) for p in glob.glob(os.path.join(run_b, "snapshots", "particles_*.h5")))
T.check(frames_a == frames_b and len(frames_a) == 5, f"snapshot frames A {frames_a} = B {frames_b}")
for name in sorted(set(frames_a) & set(frames_b)):
    same_file_contents(os.path.join(run_a, "snapshots", name), os.path.join(run_b, "snapshots", name), name)
xa = open(os.path.join(run_a, "snapshots", "particles.xdmf")).read()
xb = open(os.path.join(run_b, "snapshots", "particles.xdmf")).read()
T.check(xa == xb, "particles.xdmf: A and B identical")
T.finish()
