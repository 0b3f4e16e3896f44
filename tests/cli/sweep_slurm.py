#!/usr/bin/env python3
"""cli_sweep_slurm: `tumble sweep --slurm --submit` on a real one-node Slurm
cluster, started here on localhost (Debian's slurm-wlm and munge, installed
by scripts/bootstrap), and `tumble sweep --collect`.

1. Start munged (its own key and socket), slurmctld and slurmd with a
   configuration written into the test's folder (free ports, this host as
   the one node with its CPUs, no accounting, no cgroups); wait until the
   node is idle. A cluster that cannot start is a failure, with the reason
   and the daemons' logs (never a pass).
2. `tumble sweep TINY --vary fill.seed=1,2 --slurm --submit --slurm-cpus 1`:
   sweep.slurm and sweep.json are written, sbatch accepts the job array;
   wait (at most 600 s) until both array tasks have left the queue; each
   task's output file exists; both points finished (DONE) and were run with
   their own seed; no task failed (scontrol: COMPLETED).
3. `tumble sweep --collect DIR`: summary.csv has one row per point, whose
   rates are the points' own rates.csv cells, and no missing point.
4. The script submitted again: both tasks skip their finished points.
5. Before the run: --collect on a folder without sweep.json is refused (exit
   2), --submit without --slurm too, and a partition that would break the
   script's #SBATCH line.
Every daemon is stopped and the folder removed at the end.
"""
import os
import re
import secrets
import shutil
import signal
import socket
import subprocess
import time

import clitest as T

ctx = T.Context()
base = ctx.path("cluster")
os.makedirs(base)
procs = []


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def show_logs():
    for name in ("munged.log", "slurmctld.log", "slurmd.log"):
        path = os.path.join(base, name)
        if os.path.isfile(path):
            with open(path, errors="replace") as f:
                lines = f.read().strip().splitlines()[-15:]
            print(f"  [{name}, last lines]")
            for line in lines:
                print("    " + line)


def stop_cluster():
    for p in reversed(procs):
        if p.poll() is None:
            p.send_signal(signal.SIGTERM)
    for p in reversed(procs):
        try:
            p.wait(timeout=20)
        except subprocess.TimeoutExpired:
            p.kill()


def fail(message):
    show_logs()
    stop_cluster()
    T.fatal(message)


# 5. refusals that need no cluster
rc, _, err = ctx.run(["sweep", "--collect", base])
T.check(rc == 2 and "sweep.json is missing" in err, f"--collect without sweep.json refused (rc {rc})")
rc, _, err = ctx.run(["sweep", T.TINY_BLENDER, "--vary", "fill.seed=1", "--out", ctx.path("x"), "--submit"])
T.check(rc == 2 and "--submit goes with --slurm" in err, f"--submit without --slurm refused (rc {rc})")
rc, _, err = ctx.run(["sweep", T.TINY_BLENDER, "--vary", "fill.seed=1", "--out", ctx.path("x"), "--slurm",
                      "--slurm-partition", "gpu\n#SBATCH --wrap=x"])
T.check(rc == 2 and "--slurm-partition" in err and not os.path.exists(ctx.path("x")),
        f"a partition with a line break refused, nothing made (rc {rc})")

# 1. the cluster
if os.geteuid() != 0:
    T.fatal("the one-node Slurm cluster needs root (slurmd runs jobs as their user); this test runs as uid "
            f"{os.geteuid()}")
tools = {t: shutil.which(t) for t in ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scontrol")}
missing = [t for t, p in tools.items() if p is None]
if missing:
    T.fatal(f"Slurm tools missing: {missing} (scripts/bootstrap installs slurm-wlm and munge)")

munge_dir = os.path.join(base, "munge")
os.makedirs(munge_dir, mode=0o700)
os.chmod(base, 0o755)
key = os.path.join(munge_dir, "munge.key")
with open(key, "wb") as f:
    f.write(secrets.token_bytes(1024))
os.chmod(key, 0o600)
munge_socket = os.path.join(munge_dir, "munge.socket")
procs.append(subprocess.Popen([tools["munged"], "--foreground", "--force", f"--socket={munge_socket}",
                               f"--key-file={key}", f"--log-file={os.path.join(base, 'munged.log')}",
                               f"--pid-file={os.path.join(munge_dir, 'munged.pid')}",
                               f"--seed-file={os.path.join(munge_dir, 'munged.seed')}"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT))
for _ in range(100):
    if os.path.exists(munge_socket) or procs[0].poll() is not None:
        break
    time.sleep(0.1)
if not os.path.exists(munge_socket):
    fail(f"munged did not start (exit code {procs[0].poll()})")

host = socket.gethostname().split(".")[0]
cpus = os.cpu_count() or 1
for d in ("state", "spool"):
    os.makedirs(os.path.join(base, d))
conf = os.path.join(base, "slurm.conf")
with open(conf, "w") as f:
    f.write(f"""# Written by tests/cli/sweep_slurm.py: a one-node cluster on this host.
ClusterName=tumbletest
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={munge_socket}
StateSaveLocation={base}/state
SlurmdSpoolDir={base}/spool
SlurmctldPidFile={base}/slurmctld.pid
SlurmdPidFile={base}/slurmd.pid
SlurmctldLogFile={base}/slurmctld.log
SlurmdLogFile={base}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
MinJobAge=3600
NodeName={host} NodeAddr=127.0.0.1 CPUs={cpus} State=UNKNOWN
PartitionName=tumble Nodes={host} Default=YES MaxTime=INFINITE State=UP
""")
env = dict(os.environ, SLURM_CONF=conf)
procs.append(subprocess.Popen([tools["slurmctld"], "-D", "-i", "-f", conf], env=env,
                              stdout=open(os.path.join(base, "slurmctld.out"), "w"), stderr=subprocess.STDOUT))
time.sleep(1)
procs.append(subprocess.Popen([tools["slurmd"], "-D", "-f", conf], env=env,
                              stdout=open(os.path.join(base, "slurmd.out"), "w"), stderr=subprocess.STDOUT))
state, deadline = "", time.monotonic() + 90
while time.monotonic() < deadline:
    if any(p.poll() is not None for p in procs):
        fail("a Slurm daemon exited: " + ", ".join(f"{p.args[0]} rc {p.poll()}" for p in procs if p.poll() is not None))
    r = subprocess.run([tools["sinfo"], "-h", "-N", "-o", "%T"], env=env, capture_output=True, text=True)
    state = r.stdout.strip()
    if state.startswith("idle"):
        break
    time.sleep(0.5)
if not state.startswith("idle"):
    fail(f"the Slurm node is not idle after 90 s (state '{state}')")
T.check(True, f"one-node Slurm cluster up on {host} ({cpus} CPUs)")

# 2. the sweep as a job array
try:
    sweep = ctx.path("sweep")
    values = ["1", "2"]
    names = [f"fill.seed_{v}" for v in values]
    os.environ["SLURM_CONF"] = conf  # for the sbatch that tumble calls
    rc, out, err = ctx.run(["sweep", T.TINY_BLENDER, "--vary", "fill.seed=" + ",".join(values), "--out", sweep,
                            "--slurm", "--submit", "--slurm-cpus", "1", "--slurm-time", "00:20:00",
                            *ctx.blender_args()], global_args=["--backend", "openmp"])
    T.check(rc == 0, f"sweep --slurm --submit: exit code {rc}")
    T.check(os.path.isfile(os.path.join(sweep, "sweep.slurm")) and os.path.isfile(os.path.join(sweep, "sweep.json")),
            "sweep.slurm and sweep.json written")
    m = re.search(r"Submitted batch job (\d+)", out)
    if not m:
        fail("sbatch did not report a job id")
    job = m.group(1)
    T.check(True, f"sbatch accepted job array {job}")
    deadline = time.monotonic() + 600
    while time.monotonic() < deadline:
        r = subprocess.run([tools["squeue"], "-h", "-j", job], env=env, capture_output=True, text=True)
        if r.returncode == 0 and not r.stdout.strip():
            break
        time.sleep(1)
    else:
        fail(f"job {job} still queued or running after 600 s")
    r = subprocess.run([tools["scontrol"], "show", "job", job], env=env, capture_output=True, text=True)
    states = re.findall(r"JobState=(\w+)", r.stdout)
    T.check(states == ["COMPLETED", "COMPLETED"], f"both array tasks COMPLETED ({states})")
    for k, (name, v) in enumerate(zip(names, values)):
        T.check(os.path.isfile(os.path.join(sweep, f"slurm-{job}_{k}.out")), f"task {k} wrote slurm-{job}_{k}.out")
        T.check(os.path.isfile(os.path.join(sweep, name, "DONE")), f"{name} finished (DONE)")
        try:
            with open(os.path.join(sweep, name, "case.toml")) as f:
                seed_line = next((l for l in f if l.startswith("seed")), "")
        except OSError:
            seed_line = ""
        T.check(seed_line.split("=")[-1].strip() == v, f"{name} ran with seed {v} ({seed_line.strip()})")

    # 3. collect
    rc, out, err = ctx.run(["sweep", "--collect", sweep])
    T.check(rc == 0 and "2 of 2 runs finished" in out and "not finished" not in out, f"--collect: 2 of 2 (rc {rc})")
    header, rows = T.read_csv(os.path.join(sweep, "summary.csv"))
    T.check([r[header.index("run_dir")] for r in rows] == names, "summary.csv: one row per point, in order")
    for r, name in zip(rows, names):
        _, rates = T.read_csv(os.path.join(sweep, name, "rates.csv"))
        k = {row[0]: row[1] for row in rates}
        T.check(r[header.index("k_axial_per_rev")] == k["axial"] and r[header.index("k_full_per_rev")] == k["full"],
                f"{name}: the summary's rates are its rates.csv cells")

    # 4. submitted again: nothing to run
    r = subprocess.run([tools["sbatch"], "--wait", os.path.join(sweep, "sweep.slurm")], env=env, capture_output=True,
                       text=True, timeout=300)
    job2 = re.search(r"Submitted batch job (\d+)", r.stdout)
    T.check(r.returncode == 0 and job2 is not None, f"the script submitted again (sbatch --wait rc {r.returncode})")
    if job2:
        for k, name in enumerate(names):
            path = os.path.join(sweep, f"slurm-{job2.group(1)}_{k}.out")
            text = open(path).read() if os.path.isfile(path) else ""
            T.check(f"{name} finished earlier, skipped" in text, f"resubmitted task {k} skips {name}")
finally:
    stop_cluster()
shutil.rmtree(base, ignore_errors=True)
T.finish()
