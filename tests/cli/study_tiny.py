#!/usr/bin/env python3
"""cli_study_tiny: `scripts/run-study --tiny` runs the study's whole pipeline
(issue 13) on the CPU and gathers a report that matches its runs.

1. `scripts/run-study --tiny --list` names the eight groups (axial and
   top-bottom: blades, none, seeds; front-back: blades, none).
2. `scripts/run-study --tiny --out DIR --tumble TUMBLE --threads 1`: exit 0;
   every group's sweep folder has summary.csv and summary.md; the report has
   runs.csv with one row per configuration (12: 2 blade lengths, no baffle
   with 2 seeds and the default blade's second seed for axial and
   top-bottom, no baffle and the default blade for front-back), each row's k
   and particles equal to its run's rates.csv and summary.json; rates.csv
   with one row per loading and baffle whose k is the mean of its runs and
   whose seed spread is their standard deviation; a mixing curve per run;
   the rate and curve plots as PNG files (when gnuplot exists).
3. The same command again runs nothing (every point finished: the sweeps
   skip them) and writes the same runs.csv.
4. `--restore KEPT` into a new study folder, KEPT holding only each run's
   small results (case.toml, rates.csv, summary.json, mixing.csv,
   drive.csv) in the <group>/<point> layout: exit 0, every point restored
   and none run (the sweeps skip all 12 as finished with the same case),
   the same runs.csv as the study that ran them; a partial folder already
   in the way is set aside, not deleted; a kept run without rates.csv is
   refused with exit 2 naming the file.
4b. `--collect --restore` from kept results lacking one point of a group:
   exit 0, 11 restored, nothing run, the missing point named; runs.csv has
   the 11 finished runs; the partial group's summary.csv has its one
   finished point (tumble sweep --collect with the study's case, --vary and
   --set, which writes sweep.json, so that `tumble sweep --collect DIR`
   alone then works); --collect with another sweep's --vary, or a case
   without --vary, is refused with exit 2.
4c. `--jobs openmp:1 --points axial-blades/baffle.blade_length_0.12` in a
   fresh folder: exit 0, that point alone ran (its DONE) and its group's
   summary has it; a --points pattern naming no point, or --points without
   --jobs, is refused with exit 2.
5. A definition with an unknown key is refused with exit 2 naming the key.
6. The dispersion fit (run-study's fit_dispersion, the report's dispersion.csv):
   the step's variance F is 1 at tau = 0 and matches its one-mode limit
   (8/pi^2) exp(-2 pi^2 tau) at large tau, and the series meets the early
   limit 1 - 4 sqrt(2 tau / pi) (an unbounded step's spread) where the
   function switches between them; from a curve made by the model with d = 0.005 per revolution and
   M(0) = 0.02, sampled like a run, the fit recovers d within 1 % with a
   residual below 1e-6; from an exponential curve it finds a worse fit
   than the exponential's own; dispersion.csv has one row per run of the
   tiny study.
"""
import csv
import importlib.machinery
import importlib.util
import json
import math
import os
import shutil
import subprocess
import sys

import clitest as T

ctx = T.Context()
script = os.path.join(T.REPO, "scripts", "run-study")
out = ctx.path("study")
base = [sys.executable, script, "--tiny", "--out", out, "--tumble", ctx.tumble, "--threads", "1",
        "--set", f"grid.cache_dir={ctx.grid_cache}"]


def run(cmd, timeout=1500):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    print(f"$ {' '.join(cmd)}   # rc {p.returncode}")
    for line in (p.stdout + p.stderr).strip().splitlines()[-12:]:
        print("    " + line)
    return p


def rows_of(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


# 1. the groups
p = run([sys.executable, script, "--tiny", "--list"])
names = [line.split(":")[0] for line in p.stdout.splitlines()]
want_groups = ["axial-blades", "axial-none", "axial-seeds", "top-bottom-blades", "top-bottom-none",
               "top-bottom-seeds", "front-back-blades", "front-back-none"]
T.check(p.returncode == 0 and names == want_groups, f"--list names the groups {names}")

# 2. the whole tiny study
p = run(base)
if not T.check(p.returncode == 0, f"run-study --tiny: exit code {p.returncode}"):
    T.fatal("the tiny study did not finish")
report = os.path.join(out, "report")
for g in want_groups:
    for f in ("summary.csv", "summary.md"):
        T.check(os.path.isfile(os.path.join(out, g, f)), f"{g}/{f} exists")

runs = rows_of(os.path.join(report, "runs.csv"))
configs = sorted((r["loading"], r["baffle"], int(r["seed"])) for r in runs)
want = sorted([(l, b, s) for l in ("axial", "top-bottom") for (b, s) in
               (("0.12", 1), ("0.2", 1), ("none", 1), ("none", 2), ("0.2", 2))] +
              [("front-back", "0.2", 1), ("front-back", "none", 1)])
T.check(configs == want, f"runs.csv holds the 12 configurations: {configs}")
for r in runs:
    run_dir = os.path.join(out, r["run_dir"])
    with open(os.path.join(run_dir, "summary.json")) as f:
        s = json.load(f)
    rates = {row["index"]: row for row in rows_of(os.path.join(run_dir, "rates.csv"))}
    label = f"{r['loading']} {r['baffle']} seed {r['seed']}"
    T.check(int(r["particles"]) == s["particles"] and s["particles"] > 500, f"{label}: particles {r['particles']}")
    with open(os.path.join(run_dir, "case.toml")) as f:
        case_text = f.read()
    T.check(f'loading = "{r["loading"]}"' in case_text and f"seed = {r['seed']}" in case_text,
            f"{label}: the run's case.toml has its loading and seed")
    T.check(("enabled = false" in case_text) == (r["baffle"] == "none"), f"{label}: baffle enabled as labelled")
    for i in ("full", "axial", "radial"):
        fit = rates[i]
        if fit["ok"] == "true":
            T.check(float(r[f"k_{i}"]) == float(fit["k"]), f"{label}: k_{i} = its rates.csv k")
        else:
            T.check(r[f"k_{i}"] == "", f"{label}: k_{i} empty for a failed fit")
    T.check(os.path.isfile(os.path.join(report, "mixing",
                                        f"{r['loading']}_{'none' if r['baffle'] == 'none' else 'L' + r['baffle']}"
                                        f"_s{r['seed']}.csv")), f"{label}: mixing curve copied")

rates = rows_of(os.path.join(report, "rates.csv"))
T.check(len(rates) == 8, f"rates.csv has one row per loading and baffle ({len(rates)})")
for a in rates:
    mine = [r for r in runs if r["loading"] == a["loading"] and r["baffle"] == a["baffle"]]
    T.check(int(a["seeds"]) == len(mine), f"rates.csv {a['loading']} {a['baffle']}: {a['seeds']} seeds")
    ks = [float(r["k_axial"]) for r in mine if r["k_axial"] != ""]
    if ks:
        T.check(math.isclose(float(a["k_axial"]), sum(ks) / len(ks), rel_tol=1e-12, abs_tol=1e-15),
                f"rates.csv {a['loading']} {a['baffle']}: k_axial is the mean over the seeds")
    if len(ks) == 2:
        sd = abs(ks[0] - ks[1]) / math.sqrt(2)
        T.check(math.isclose(float(a["seed_sd_axial"]), sd, rel_tol=1e-9, abs_tol=1e-15),
                f"rates.csv {a['loading']} {a['baffle']}: seed_sd_axial is the seeds' standard deviation")
T.check(os.path.getsize(os.path.join(report, "rates.md")) > 200, "rates.md written")
if subprocess.run(["sh", "-c", "command -v gnuplot"], capture_output=True).returncode == 0:
    for png in ("rate_axial.png", "rate_radial.png", "curves_axial.png", "curves_top-bottom.png",
                "curves_front-back.png"):
        path = os.path.join(report, png)
        with open(path, "rb") as f:
            T.check(f.read(8) == b"\x89PNG\r\n\x1a\n", f"{png} is a PNG")

# 3. again: nothing runs, the same table
before = T.sha256(os.path.join(report, "runs.csv"))
p = run(base)
T.check(p.returncode == 0, f"second run-study: exit code {p.returncode}")
T.check(p.stderr.count("finished earlier, skipped") == 12, "second run-study: every point skipped")
T.check(T.sha256(os.path.join(report, "runs.csv")) == before, "second run-study: the same runs.csv")

# 4. --restore from kept small results
kept = ctx.path("kept")
for r in runs:
    os.makedirs(os.path.join(kept, r["run_dir"]))
    for f in ("case.toml", "rates.csv", "summary.json", "mixing.csv", "drive.csv"):
        shutil.copyfile(os.path.join(out, r["run_dir"], f), os.path.join(kept, r["run_dir"], f))
out2 = ctx.path("study-restored")
partial = os.path.join(out2, runs[0]["run_dir"])
os.makedirs(partial)
with open(os.path.join(partial, "user-note.txt"), "w") as f:
    f.write("a user's file\n")
base2 = [a if a != out else out2 for a in base]
p = run(base2 + ["--restore", kept])
T.check(p.returncode == 0, f"run-study --restore: exit code {p.returncode}")
T.check("12 finished point(s) restored" in p.stdout, "--restore: all 12 points restored")
T.check(p.stderr.count("finished earlier, skipped (same case)") == 12, "--restore: the sweeps skip every point, same case")
T.check(not any(os.path.isfile(os.path.join(out2, r["run_dir"], "checkpoint.h5")) for r in runs), "--restore: nothing ran")
T.check(T.sha256(os.path.join(out2, "report", "runs.csv")) == before, "--restore: the same runs.csv")
aside = [d for d in os.listdir(os.path.dirname(partial)) if d.startswith(os.path.basename(partial) + ".incomplete-")]
T.check(len(aside) == 1 and os.path.isfile(os.path.join(os.path.dirname(partial), aside[0], "user-note.txt")),
        f"--restore: the partial folder in the way was set aside ({aside})")
# 4b. a group not complete: --collect --restore takes what there is, runs nothing
kept3 = ctx.path("kept-partial")
shutil.copytree(kept, kept3)
gone = next(r["run_dir"] for r in runs if r["run_dir"].startswith("top-bottom-blades/") and r["baffle"] == "0.2")
shutil.rmtree(os.path.join(kept3, gone))
out3 = ctx.path("study-partial")
p = run([a if a != out else out3 for a in base] + ["--restore", kept3, "--collect"])
T.check(p.returncode == 0 and "11 finished point(s) restored" in p.stdout,
        f"--collect --restore with one point missing: exit {p.returncode}, 11 restored")
T.check("missing: top-bottom-blades (1 of 2 not finished)" in p.stdout, "--collect: the missing point is named")
T.check(not any(os.path.isfile(os.path.join(out3, r["run_dir"], "checkpoint.h5")) for r in runs)
        and not os.path.isdir(os.path.join(out3, gone)), "--collect: nothing ran")
partial_runs = rows_of(os.path.join(out3, "report", "runs.csv"))
T.check(sorted(r["run_dir"] for r in partial_runs) == sorted(r["run_dir"] for r in runs if r["run_dir"] != gone),
        f"--collect: runs.csv has the 11 finished runs ({len(partial_runs)})")
group3 = os.path.join(out3, "top-bottom-blades")
T.check(len(rows_of(os.path.join(group3, "summary.csv"))) == 1 and os.path.isfile(os.path.join(group3, "sweep.json")),
        "--collect: the partial group's summary has its finished point; its sweep.json written")
p = run([ctx.tumble, "sweep", "--collect", group3])
T.check(p.returncode == 0 and "1 of 2 runs finished" in p.stdout, f"tumble sweep --collect DIR alone then: {p.returncode}")
p = run([ctx.tumble, "sweep", T.TINY_BLENDER, "--vary", "fill.seed=1", "--collect", group3])
T.check(p.returncode == 2 and "defines another sweep" in p.stderr, "tumble sweep --collect with another sweep refused")
p = run([ctx.tumble, "sweep", T.TINY_BLENDER, "--collect", group3])
T.check(p.returncode == 2 and "--vary together" in p.stderr, "tumble sweep --collect with a case but no --vary refused")

# 4c. --points: only the points named run, in a fresh study folder
out4 = ctx.path("study-points")
one = "axial-blades/baffle.blade_length_0.12"
p = run([a if a != out else out4 for a in base] + ["--jobs", "openmp:1", "--points", one])
T.check(p.returncode == 0, f"--points {one}: exit code {p.returncode}")
ran = sorted(os.path.relpath(r, out4) for r, _, files in os.walk(out4) if "DONE" in files)
T.check(ran == [one], f"--points: only the point named ran ({ran})")
T.check(len(rows_of(os.path.join(out4, "axial-blades", "summary.csv"))) == 1, "--points: its group's summary has it")
p = run([a if a != out else out4 for a in base] + ["--jobs", "openmp:1", "--points", "axial-blades/no_such_point"])
T.check(p.returncode == 2 and "no_such_point" in p.stderr, f"--points naming no point refused: {p.stderr.strip()[-160:]}")
p = run([a if a != out else out4 for a in base] + ["--points", one])
T.check(p.returncode == 2 and "--jobs" in p.stderr, "--points without --jobs refused")

os.remove(os.path.join(kept, runs[1]["run_dir"], "rates.csv"))
p = run([a if a != out else ctx.path("study-bad") for a in base] + ["--restore", kept])
T.check(p.returncode == 2 and "rates.csv" in p.stderr and runs[1]["run_dir"] in p.stderr,
        f"--restore: a kept run without rates.csv refused: {p.stderr.strip()[-200:]}")

# 5. a bad definition
bad = ctx.path("bad.toml")
with open(bad, "w") as f:
    f.write('case = "x.toml"\nrevolutions = 1\nblade_lenghts = [0.1]\n')
p = run([sys.executable, script, "--definition", bad, "--list"])
T.check(p.returncode == 2 and "blade_lenghts" in p.stderr and bad in p.stderr,
        f"unknown key refused naming it and the file: {p.stderr.strip()}")

# 6. the dispersion fit
loader = importlib.machinery.SourceFileLoader("run_study", script)
spec = importlib.util.spec_from_loader("run_study", loader)
rs = importlib.util.module_from_spec(spec)
loader.exec_module(rs)
T.check(rs.step_variance(0.0) == 1.0, f"F(0) = {rs.step_variance(0.0)}")
for tau in (0.1, 0.3):
    one = 8 / math.pi ** 2 * math.exp(-2 * math.pi ** 2 * tau)
    T.check(math.isclose(rs.step_variance(tau), one, rel_tol=1e-6), f"F({tau}) = its one-mode limit")
# Where the function switches (EARLY_TAU = 1e-3) and above, the series and
# the unbounded step's form differ only by the closed ends' image terms, of
# order exp(-1 / (4 tau)) (< 1e-27 here); 1e-7 leaves room for rounding in
# the 200-term sum and is still far below any Lacey index resolution.
for tau in (1e-3, 2e-3, 4e-3):
    early = 1 - 4 * math.sqrt(2 * tau / math.pi)
    T.check(abs(rs.step_variance_series(tau) - early) < 1e-7,
            f"F({tau}): the series {rs.step_variance_series(tau)} meets the early limit {early}")
# Sampled like a study run (every 1/8 revolution, 0 to 10). The model's own
# curve is fitted exactly up to the golden sections' convergence (40
# steps shrink the bracket in log d by 0.618^40 ~ 4e-9), hence 1 % and
# 1e-6. An exponential curve (M(0) = 0.2, rising linearly at first) is not
# one the model can make (from its M(0) it rises as sqrt(N) at first): its
# best fit was 0.031 when this test was written; 0.01 is a third of that.
revs = [k / 8 for k in range(81)]
model = [1 - 0.98 * rs.step_variance(0.005 * n) for n in revs]
d, res = rs.fit_dispersion(revs, model)
T.check(math.isclose(d, 0.005, rel_tol=0.01) and res < 1e-6, f"fit_dispersion recovers d = 0.005: {d}, rms {res}")
expo = [1 - 0.8 * math.exp(-0.4 * n) for n in revs]
d, res = rs.fit_dispersion(revs, expo)
T.check(res > 0.01, f"an exponential curve is no dispersion: rms {res}")
disp = rows_of(os.path.join(report, "dispersion.csv"))
T.check(len(disp) == len(runs) and all(r["index"] == ("axial" if r["loading"] == "axial" else "radial") for r in disp),
        f"dispersion.csv: one row per run, the loading's index ({len(disp)} rows)")

T.finish()
