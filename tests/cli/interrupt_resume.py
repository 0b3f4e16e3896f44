#!/usr/bin/env python3
"""cli_interrupt_resume: whatever stops a blender run, --resume ends with
the files of the run left alone, and damaged or foreign files are refused.

Run A goes uninterrupted to the end. Each other run is stopped one way,
continued with --resume, and must end with A's mixing.csv and rates.csv
and drive.csv byte for byte and A's snapshot frames (names, steps and
times):

  kill-after-checkpoint  a run that took samples after its last checkpoint
                         and was then killed (SIGKILL, full disk): made
                         exactly by putting back the 0.25-revolution
                         checkpoint after the run had gone on to 0.375
  kill-before-rotation   killed after settling, before the first rotation
                         checkpoint: only settled.h5 is there
  sigterm-settling       SIGTERM while settling
  sigint-rotating        Ctrl-C (SIGINT) once two samples are written
  kill-in-checkpoint-write, kill-in-mixing-write
                         SIGKILL inside the write of the second rotation
                         checkpoint / the fifth mixing.csv, with the file
                         complete in its temporary and not yet renamed
                         (TUMBLE_FAULT_KILL_BEFORE_RENAME)
  disk-full              no file may grow past 100 kB (RLIMIT_FSIZE): the
                         settled bed cannot be written, exit 4 naming the
                         file; --resume then starts the run again in place

Also: after the Ctrl-C case's --resume, summary.json's this_invocation
counts only the steps the resumed process took; a stale NAME.tmp-PID file
of a killed run is removed on --resume; a second process on a run
directory that one holds is refused (exit 2, "another tumble process");
--from-settled refuses a rotating checkpoint; a flipped byte in a dataset
of checkpoint.h5 is refused on --resume (exit 2, the file named), not run
and not reported as an internal error.
"""
import fcntl
import glob
import json
import resource
import os
import shutil
import signal
import subprocess
import time

import clitest as T

h5py, np = T.import_h5py()
ctx = T.Context()
# Samples every 1/32 revolution: fewer steps between two events than the
# 2000 of one stretch, so an interrupt while stepping always falls in the
# stretch that reaches the next event (where a run that honoured it before
# observing that event would lose the sample).
FINE = ["--set", "analysis.interval=0.03125"]


def frames(run):
    out = []
    for path in sorted(glob.glob(os.path.join(run, "snapshots", "particles_*.h5"))):
        with h5py.File(path, "r") as f:
            out.append((os.path.basename(path), int(f.attrs["step"]), float(f.attrs["time"])))
    return out


def text(path):
    with open(path) as f:
        return f.read()


def same_as_a(run, what):
    for name in ("mixing.csv", "drive.csv", "rates.csv"):
        a, b = text(os.path.join(run_a, name)), text(os.path.join(run, name)) if os.path.exists(os.path.join(run, name)) else ""
        T.check(a == b, f"{what}: {name} identical to the uninterrupted run's "
                        f"({len(b.splitlines())} lines against {len(a.splitlines())})")
    T.check(frames(run) == frames(run_a), f"{what}: the uninterrupted run's snapshot frames ({len(frames(run))})")


def run_blender(run, extra=(), what="blender run"):
    return ctx.run_blender(run, extra=[*FINE, *extra], what=what)


def resume(run, what):
    rc, out, err = ctx.run(["run", T.TINY_BLENDER, "--out", run, *FINE, "--resume"], show=False)
    T.check(rc == 0, f"{what}: --resume exit code {rc}")
    return err


def start(run, extra=()):
    cmd = ctx.tumble_cmd(["run", T.TINY_BLENDER, "--out", run, *ctx.blender_args(), *FINE, *extra])
    return subprocess.Popen(cmd, cwd=ctx.work, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def rows(run):
    path = os.path.join(run, "mixing.csv")
    return max(0, len(text(path).splitlines()) - 1) if os.path.exists(path) else 0


def wait_for(condition, proc, limit=120.0):
    end = time.monotonic() + limit
    while time.monotonic() < end and proc.poll() is None:
        if condition():
            return True
        time.sleep(0.01)
    return False


run_a = ctx.path("A")
run_blender(run_a, what="run A (uninterrupted)")

# --- killed after samples past the last checkpoint
run = ctx.path("kill-after-checkpoint")
run_blender(run, extra=["--stop-after", "0.25"], what="stop at 0.25")
shutil.copy(os.path.join(run, "checkpoint.h5"), ctx.path("checkpoint-0.25.h5"))
rc, _, _ = ctx.run(["run", T.TINY_BLENDER, "--out", run, *FINE, "--resume", "--quiet", "--stop-after", "0.375"])
T.check(rc == 0 and rows(run) == 13, f"went on to 0.375 ({rows(run)} samples)")
shutil.copy(ctx.path("checkpoint-0.25.h5"), os.path.join(run, "checkpoint.h5"))  # as if killed at 0.375
stale = os.path.join(run, "mixing.csv.tmp-999999")
with open(stale, "w") as f:
    f.write("half a file")
resume(run, "kill-after-checkpoint")
same_as_a(run, "kill-after-checkpoint")
T.check(not os.path.exists(stale), "kill-after-checkpoint: the stale temporary file was removed on --resume")

# --- killed after settling, before the first rotation checkpoint
run = ctx.path("kill-before-rotation")
run_blender(run, extra=["--stop-after", "0.25"], what="stop at 0.25")
os.remove(os.path.join(run, "checkpoint.h5"))
err = resume(run, "kill-before-rotation")
T.check("continuing from" in err and "settled.h5" in err, "kill-before-rotation: continues from settled.h5")
same_as_a(run, "kill-before-rotation")

# --- killed inside a write: the file complete in its temporary, not yet
# renamed into place (TUMBLE_FAULT_KILL_BEFORE_RENAME, io/atomic_file.cpp):
# the second rotation checkpoint, and the fifth version of mixing.csv
for what, target in (("kill-in-checkpoint-write", "checkpoint.h5:2"), ("kill-in-mixing-write", "mixing.csv:5")):
    run = ctx.path(what)
    cmd = ctx.tumble_cmd(["run", T.TINY_BLENDER, "--out", run, "--quiet", *ctx.blender_args(), *FINE])
    env = dict(os.environ, TUMBLE_FAULT_KILL_BEFORE_RENAME=target)
    proc = subprocess.run(cmd, cwd=ctx.work, env=env, capture_output=True, text=True, timeout=600)
    T.check(proc.returncode == -signal.SIGKILL, f"{what}: killed by SIGKILL (return code {proc.returncode})")
    name = target.split(":")[0]
    left = glob.glob(os.path.join(run, name + ".tmp-*"))
    T.check(len(left) == 1, f"{what}: the complete temporary {name}.tmp-PID is left ({len(left)})")
    T.check(not os.path.exists(os.path.join(run, "DONE")), f"{what}: not marked finished")
    resume(run, what)
    same_as_a(run, what)
    T.check(not glob.glob(os.path.join(run, "*.tmp-*")), f"{what}: no temporary left after --resume")

# --- SIGTERM while settling (no settled.h5 yet)
run = ctx.path("sigterm-settling")
for attempt in range(5):
    shutil.rmtree(run, ignore_errors=True)
    p = start(run)
    wait_for(lambda: os.path.exists(os.path.join(run, "case.toml")), p)
    time.sleep(0.05 * attempt)
    settling = not os.path.exists(os.path.join(run, "settled.h5"))
    p.send_signal(signal.SIGTERM)
    out, err = p.communicate(timeout=120)
    if settling and p.returncode == 3:
        break
T.check(p.returncode == 3 and "interrupted while settling" in err,
        f"sigterm-settling: stopped while settling with exit 3 (rc {p.returncode}: {err.strip()[-200:]})")
with h5py.File(os.path.join(run, "checkpoint.h5"), "r") as f:
    T.check(f.attrs["phase"] in ("settling", b"settling"), "sigterm-settling: checkpoint in phase settling")
resume(run, "sigterm-settling")
same_as_a(run, "sigterm-settling")

# --- Ctrl-C while rotating, once two samples are in
run = ctx.path("sigint-rotating")
p = start(run)
T.check(wait_for(lambda: rows(run) >= 2, p), "sigint-rotating: two samples written before the interrupt")
p.send_signal(signal.SIGINT)
out, err = p.communicate(timeout=120)
T.check(p.returncode == 3 and "interrupted at" in err, f"sigint-rotating: exit 3 ({p.returncode}), says so")
with h5py.File(os.path.join(run, "checkpoint.h5"), "r") as f:
    step_at_interrupt = int(f.attrs["step"])
resume(run, "sigint-rotating")
same_as_a(run, "sigint-rotating")
# summary.json: "steps" is the run's whole count, this_invocation's only
# what the resumed process stepped (its speed is made from that)
summary_a, summary = (json.load(open(os.path.join(r, "summary.json"))) for r in (run_a, run))
T.check(summary["steps"] == summary_a["steps"] and 0 < step_at_interrupt < summary["steps"],
        f"sigint-rotating: the run's step count as A's ({summary['steps']}, interrupted at {step_at_interrupt})")
T.check(summary["this_invocation"]["steps"] == summary["steps"] - step_at_interrupt,
        f"sigint-rotating: this_invocation counts the resumed part's steps ({summary['this_invocation']['steps']}, "
        f"expected {summary['steps'] - step_at_interrupt})")

# --- a full disk: files may grow to 100 kB only (RLIMIT_FSIZE), so the
# settled bed cannot be written; the run stops with exit 4 naming the file
# (no crash: HDF5 keeps the failed file open), and once there is room
# --resume starts it again and ends as the uninterrupted run
run = ctx.path("disk-full")
limit = 100 * 1024
cmd = ctx.tumble_cmd(["run", T.TINY_BLENDER, "--out", run, "--quiet", *ctx.blender_args(), *FINE])
p = subprocess.run(cmd, cwd=ctx.work, capture_output=True, text=True, timeout=300,
                   preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit)))
T.check(p.returncode == 4 and ".h5" in p.stderr and "internal error" not in p.stderr,
        f"disk-full: stopped with exit 4 naming the file (rc {p.returncode}: {p.stderr.strip()[-300:]})")
T.check(not glob.glob(os.path.join(run, "**", "*.tmp-*"), recursive=True), "disk-full: no temporary file left")
resume(run, "disk-full")
same_as_a(run, "disk-full")

# --- one process per run directory
run = ctx.path("locked")
run_blender(run, extra=["--stop-after", "0.125"], what="stop at 0.125")
with open(os.path.join(run, ".lock"), "a") as lock:
    fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)  # as another tumble would hold it
    rc, out, err = ctx.run(["run", T.TINY_BLENDER, "--out", run, *FINE, "--resume", "--quiet"])
    T.check(rc == 2 and "another tumble process" in err, f"locked: --resume on a held directory is refused (rc {rc})")
    fcntl.flock(lock, fcntl.LOCK_UN)
holder = start(run, ["--resume"])


def held():
    with open(os.path.join(run, ".lock"), "a") as probe:
        try:
            fcntl.flock(probe, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            return True
        fcntl.flock(probe, fcntl.LOCK_UN)
        return False


T.check(wait_for(held, holder), "locked: a running --resume holds the run directory's lock")
holder.communicate(timeout=120)
T.check(holder.returncode == 0, f"locked: that --resume finished (rc {holder.returncode})")
T.check(not held(), "locked: the lock is released when the run ends")

# --- --from-settled with a rotating checkpoint
rc, out, err = ctx.run(["run", T.TINY_BLENDER, "--out", ctx.path("from-rotating"), "--quiet", *ctx.blender_args(),
                        *FINE, "--from-settled", os.path.join(run_a, "checkpoint.h5")])
T.check(rc == 2 and "not a settled bed" in err, f"--from-settled refuses a rotating checkpoint (rc {rc})")

# --- a flipped byte in a dataset of the checkpoint
run = ctx.path("damaged")
run_blender(run, extra=["--stop-after", "0.25"], what="stop at 0.25")
path = os.path.join(run, "checkpoint.h5")
with h5py.File(path, "r") as f:
    d = f["id"]
    offset = d.id.get_chunk_info(0).byte_offset if d.chunks else d.id.get_offset()
with open(path, "r+b") as f:
    f.seek(offset + 5)
    b = f.read(1)
    f.seek(offset + 5)
    f.write(bytes([b[0] ^ 0x10]))
rc, out, err = ctx.run(["run", T.TINY_BLENDER, "--out", run, *FINE, "--resume", "--quiet"])
T.check(rc == 2 and "checkpoint.h5" in err and "internal error" not in err,
        f"damaged checkpoint: refused with exit 2 naming the file (rc {rc}: {err.strip()[-300:]})")
T.check(not os.path.exists(os.path.join(run, "DONE")), "damaged checkpoint: not run")
T.finish()
