#!/usr/bin/env python3
"""cli_sweep_jobs: `tumble sweep --jobs 2` runs two points at once as
separate processes; a worker killed half-way does not stop the other, and
the same command again resumes it, ending with the summary of a sweep that
was never interrupted.

1. Reference: the two-point sweep (fill.seed = 1, 2; one revolution of the
   tiny tote) one point after the other, in one process.
2. `tumble --threads 2 sweep ... --jobs 2`: stderr says 2 workers of 1
   thread each (the cores divided, never more threads than cores) and
   names each worker's pid; once seed 2 has written its first checkpoint,
   that worker is killed with SIGKILL. The sweep goes on: exit code 3, the
   killed point reported as killed by signal 9; seed 1 finishes; summary.csv
   has seed 1's row only and summary.md lists seed 2 as not finished.
3. The same command again: seed 1 is skipped (finished), seed 2 resumes
   from its checkpoint; exit 0; summary.csv equals the reference's in every
   cell but the wall time; each point's rates.csv and mixing.csv are
   byte-for-byte the reference's.
4. --jobs 3 on 2 threads makes 2 workers; --devices without CUDA is refused
   (exit 2) before anything runs.
5. SIGTERM to the sweep once both workers have checkpointed: it waits for
   them (they checkpoint and stop), writes the summary and exits 3; the
   same command resumes both and ends with the reference's summary.
"""
import os
import signal
import subprocess
import threading
import time

import clitest as T

ctx = T.Context()


def start_sweep(cmd, note=""):
    """Starts a sweep in the background; its stderr lines collect in a list
    as they come (read by a thread, so a full pipe never blocks it)."""
    print("$ " + " ".join(cmd) + note)
    p = subprocess.Popen(cmd, cwd=ctx.work, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    lines = []
    reader = threading.Thread(target=lambda: lines.extend(iter(p.stderr.readline, "")), daemon=True)
    reader.start()
    return p, lines, reader


def finish_sweep(p, lines, reader, timeout, what):
    """Waits for the sweep; returns (exit code, its stderr)."""
    try:
        rc = p.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        T.fatal(f"{what} did not end within {timeout} s")
    reader.join(5)
    err = "".join(lines)
    print("  [stderr]\n" + "\n".join("    " + l for l in err.strip().splitlines()[-12:]))
    return rc, err

values = ["1", "2"]
names = [f"fill.seed_{v}" for v in values]
common = ["sweep", T.TINY_BLENDER, "--vary", "fill.seed=" + ",".join(values), "--set", "blender.revolutions=1",
          *ctx.blender_args()]

# 1. the reference, uninterrupted, in one process
ref = ctx.path("reference")
rc, _, _ = ctx.run(common + ["--out", ref])
T.check(rc == 0, f"reference sweep: exit code {rc}")
ref_header, ref_rows = T.read_csv(os.path.join(ref, "summary.csv"))
T.check(len(ref_rows) == 2, f"reference summary has 2 rows ({len(ref_rows)})")

# 2. two workers, one killed after its first checkpoint
par = ctx.path("parallel")
p, err_lines, reader = start_sweep(ctx.tumble_cmd(common + ["--out", par, "--jobs", "2"], global_args=["--threads", "2"]))
victim = names[1]
checkpoint = os.path.join(par, victim, "checkpoint.h5")
killed_pid, deadline = None, time.monotonic() + 400
while p.poll() is None and time.monotonic() < deadline and killed_pid is None:
    pid = next((int(l.split("pid ")[1].split(",")[0]) for l in list(err_lines) if f"run {victim} (worker" in l), None)
    if pid is not None and os.path.exists(checkpoint) and not os.path.exists(os.path.join(par, victim, "DONE")):
        os.kill(pid, signal.SIGKILL)
        killed_pid = pid
        print(f"  killed the worker of {victim} (pid {pid}) after its first checkpoint")
    time.sleep(0.02)
rc, err = finish_sweep(p, err_lines, reader, 400, "the sweep with --jobs 2")
T.check(killed_pid is not None, f"the worker of {victim} was found and killed mid-run")
T.check("2 worker(s) on openmp, each on 1 thread" in err, "2 workers of 1 thread each on 2 threads")
T.check(rc == 3, f"a sweep with a killed point exits with 3 ({rc})")
T.check(f"{victim} failed: killed by signal 9 (SIGKILL)" in err, "the killed point is reported with its signal")
T.check(os.path.isfile(os.path.join(par, names[0], "DONE")), f"{names[0]} finished although {victim} was killed")
T.check(not os.path.exists(os.path.join(par, victim, "DONE")), f"{victim} is not finished")
_, rows = T.read_csv(os.path.join(par, "summary.csv"))
T.check([r[-2] for r in rows] == [names[0]], f"summary.csv holds the finished point only ({[r[-2] for r in rows]})")
with open(os.path.join(par, "summary.md")) as f:
    md = f.read()
T.check("Not finished" in md and f"- {victim}: killed by signal 9" in md, "summary.md lists the killed point as not finished")

# 3. the same command again resumes the killed point
rc, out, err = ctx.run(common + ["--out", par, "--jobs", "2"], global_args=["--threads", "2"])
T.check(rc == 0, f"the sweep run again: exit code {rc}")
T.check(f"{names[0]} finished earlier, skipped" in err, f"{names[0]} is skipped")
T.check(f"run {victim} (resuming) (worker" in err, f"{victim} resumes from its checkpoint")
header, rows = T.read_csv(os.path.join(par, "summary.csv"))
T.check(header == ref_header, "summary.csv has the reference's columns")
wall = header.index("wall_time_s")
strip = lambda table: [[c for k, c in enumerate(r) if k != wall] for r in table]
T.check(strip(rows) == strip(ref_rows), "summary.csv equals the uninterrupted sweep's in every cell but the wall time")
for name in names:
    for table in ("rates.csv", "mixing.csv"):
        a, b = os.path.join(par, name, table), os.path.join(ref, name, table)
        same = os.path.isfile(a) and os.path.isfile(b) and T.sha256(a) == T.sha256(b)
        T.check(same, f"{name}/{table} is byte-for-byte the reference's")

# 5. SIGTERM to the sweep itself (a scheduler's limit, `kill`): no new point
# starts, the running workers are told to stop, checkpoint, and the summary
# is written; the same command resumes.
term = ctx.path("terminated")
p, err_lines, reader = start_sweep(ctx.tumble_cmd(common + ["--out", term, "--jobs", "2"], global_args=["--threads", "2"]),
                                  "   # SIGTERM once both workers have a checkpoint")
deadline, sent = time.monotonic() + 400, False
while p.poll() is None and time.monotonic() < deadline and not sent:
    if all(os.path.exists(os.path.join(term, n, "checkpoint.h5")) for n in names):
        p.send_signal(signal.SIGTERM)
        sent = True
    time.sleep(0.02)
rc, err = finish_sweep(p, err_lines, reader, 300, "the terminated sweep")
unfinished = [n for n in names if not os.path.exists(os.path.join(term, n, "DONE"))]
T.check(sent, "SIGTERM sent while both workers ran")
T.check(rc == 3 and "waiting for" in err, f"the terminated sweep waited for its workers and exits 3 ({rc})")
T.check(unfinished and all(os.path.isfile(os.path.join(term, n, "checkpoint.h5")) for n in unfinished),
        f"the stopped points {unfinished} kept their checkpoints")
T.check(os.path.isfile(os.path.join(term, "summary.csv")), "the summary was written")
rc, out, err = ctx.run(common + ["--out", term, "--jobs", "2"], global_args=["--threads", "2"])
_, rows = T.read_csv(os.path.join(term, "summary.csv"))
T.check(rc == 0 and strip(rows) == strip(ref_rows), f"resumed after SIGTERM: the reference's summary (rc {rc})")

# 4. the workers never oversubscribe; --devices needs CUDA
three = ctx.path("three")
rc, out, err = ctx.run(["sweep", T.TINY_BLENDER, "--vary", "fill.seed=1", "--out", three, "--jobs", "3",
                        "--stop-after", "0.01", *ctx.blender_args()], global_args=["--threads", "2"])
T.check(rc == 0 and "2 worker(s) on openmp, each on 1 thread" in err, f"--jobs 3 on 2 threads: 2 workers (rc {rc})")
rc, out, err = ctx.run(common + ["--out", ctx.path("devices"), "--jobs", "2", "--devices", "0"],
                       global_args=["--threads", "2", "--backend", "openmp"])
T.check(rc == 2 and "--devices: only with --backend cuda" in err, f"--devices with openmp refused (rc {rc})")
T.check(not os.path.exists(ctx.path("devices")), "nothing made for the refused sweep")
T.finish()
