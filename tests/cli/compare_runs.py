#!/usr/bin/env python3
"""cli_compare_runs: `scripts/compare-runs` refits study runs over a common
window and agrees with tumble's own fits where the window is the whole run.

1. Over every sample of every run kept under docs/study/data/ (the coarse
   10 mm study, the 6 mm and 4 mm key points: runs tumble made on the GPU
   and the CPU), for each of the three indices: k equals the run's
   rates.csv k (tumble's Levenberg-Marquardt, analysis/mixing_rate.cpp) to
   1e-6 of itself, its standard error to 1e-5 of itself, M0 to 1e-6 (where
   tumble's fit is ok and k is off its bound; the two fits agree to about
   2e-8, so a different model, window or error formula fails); for the index that
   measures each run's loading, d equals the dispersion.csv that
   `scripts/run-study` wrote beside it.
2. Over the first 3 revolutions of one run: as many samples as mixing.csv
   has up to N = 3 with status ok, the index at 1, 2, 3 revolutions as in
   mixing.csv, and the rate differs from the whole run's.
3. Synthetic mixing.csv files: samples of M = 1 - 0.9 exp(-0.37 N) give
   k = 0.37 and M0 = 0.1 to 1e-6; a falling index gives k = 0 (the bound);
   samples whose status is not ok are left out.
4. Bad input exits 2 naming what is wrong: a missing folder, a folder
   without mixing.csv, a mixing.csv without the index's column, a
   non-number in it, a window of 0, an argument without LABEL=.
5. --plot writes a PNG (where gnuplot exists), --csv and --markdown their
   tables.
"""
import csv
import math
import os
import shutil
import subprocess
import sys

from clitest import REPO, Context, check, finish, is_png

SCRIPT = os.path.join(REPO, "scripts", "compare-runs")
DATA = os.path.join(REPO, "docs", "study", "data")
MEASURED_BY = {"axial": "axial", "top-bottom": "radial", "front-back": "radial"}


def compare(args, cwd):
    p = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True, cwd=cwd, timeout=600)
    return p.returncode, p.stdout, p.stderr


def rows_of(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def kept_runs():
    """(label, folder, loading) of every run folder under docs/study/data."""
    runs = []
    for dirpath, _, files in os.walk(DATA):
        if "mixing.csv" in files and "rates.csv" in files and "case.toml" in files:
            rel = os.path.relpath(dirpath, DATA)
            group = rel.split(os.sep)[1]
            loading = next(l for l in MEASURED_BY if group.startswith(l + "-"))
            runs.append((rel, dirpath, loading))
    return sorted(runs)


def dispersion_of(folder):
    """d_per_rev of this run from its study's collected/dispersion.csv."""
    study_dir = os.path.join(DATA, os.path.relpath(folder, DATA).split(os.sep)[0])
    path = os.path.join(study_dir, "collected", "dispersion.csv")
    if not os.path.isfile(path):
        return None
    for r in rows_of(os.path.join(study_dir, "collected", "runs.csv")):
        if os.path.normpath(os.path.join(study_dir, r["run_dir"])) == os.path.normpath(folder):
            for d in rows_of(path):
                if (d["loading"], d["baffle"], d["seed"]) == (r["loading"], r["baffle"], r["seed"]):
                    return float(d["d_per_rev"])
    return None


def close(a, b, abs_tol, rel_tol):
    return abs(a - b) <= abs_tol + rel_tol * abs(b)


def write_mixing(path, samples, column="axial_lacey"):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(f"revolutions,{column},axial_status\n")
        for n, m, status in samples:
            f.write(f"{n!r},{m!r},{status}\n")


def main():
    ctx = Context()
    runs = kept_runs()
    # 27 kept: the 20 coarse runs, 3 at 6 mm, 2 at 4 mm over 3 revolutions
    # and 2 over 10 (docs/study/README.md)
    check(len(runs) >= 20, f"{len(runs)} kept runs found under docs/study/data")

    # 1. the whole run: the same fit as tumble's
    by_folder = {}
    for index in ("axial", "radial", "full"):
        table = ctx.path(f"whole_{index}.csv")
        rc, out, err = compare(["--index", index, "--csv", table] + [f"{l}={f}" for l, f, _ in runs], ctx.work)
        if not check(rc == 0, f"compare-runs --index {index} over {len(runs)} runs: exit {rc} {err.strip()[:300]}"):
            continue
        got = {r["label"]: r for r in rows_of(table)}
        checked = 0
        for label, folder, loading in runs:
            tumble = {r["index"]: r for r in rows_of(os.path.join(folder, "rates.csv"))}[index]
            mine = got[label]
            if tumble["ok"] != "true" or float(tumble["k"]) == 0.0:
                continue
            checked += 1
            k, se, m0 = float(tumble["k"]), float(tumble["k_stderr"]), float(tumble["m0"])
            check(close(float(mine["k"]), k, 1e-7, 1e-6), f"{label} {index}: k {mine['k']} against tumble's {k}",
                  quiet=True)
            check(close(float(mine["k_stderr"]), se, 0.0, 1e-5),
                  f"{label} {index}: k's standard error {mine['k_stderr']} against tumble's {se}", quiet=True)
            check(close(float(mine["m0"]), m0, 1e-6, 0.0), f"{label} {index}: M0 {mine['m0']} against {m0}",
                  quiet=True)
            check(int(mine["samples"]) == int(tumble["points"]),
                  f"{label} {index}: {mine['samples']} samples against tumble's {tumble['points']}", quiet=True)
            if MEASURED_BY[loading] == index:
                by_folder[folder] = float(mine["d_per_rev"])
        # all 27 but where tumble's k sits at its bound 0 (the 3-revolution
        # 4 mm no-baffle run's radial index)
        check(checked >= 20, f"--index {index}: {checked} runs compared with tumble's rates.csv")
    compared = 0
    for folder, d in by_folder.items():
        kept = dispersion_of(folder)
        if kept is not None:
            compared += 1
            check(close(d, kept, 0.0, 1e-9), f"{folder}: d {d} against dispersion.csv's {kept}", quiet=True)
    check(compared >= 20, f"d compared with run-study's dispersion.csv for {compared} runs")

    # 2. a window of 3 revolutions
    label, folder, _ = next(r for r in runs if r[0].endswith("key-6mm/axial-blades/baffle.blade_length_0.16"))
    table = ctx.path("window.csv")
    rc, out, err = compare(["--up-to", "3", "--csv", table, f"w={folder}"], ctx.work)
    check(rc == 0, f"--up-to 3: exit {rc} {err.strip()[:300]}")
    if rc == 0:
        row = rows_of(table)[0]
        mixing = rows_of(os.path.join(folder, "mixing.csv"))
        within = [r for r in mixing if float(r["revolutions"]) <= 3 + 1e-9 and r["axial_status"] == "ok"]
        # 8 samples a revolution (analysis.interval 0.125) from N = 0 to 3
        check(int(row["samples"]) == len(within) == 25, f"--up-to 3: {row['samples']} samples ({len(within)} in mixing.csv)")
        for n in (1, 2, 3):
            kept = next(float(r["axial_lacey"]) for r in mixing if abs(float(r["revolutions"]) - n) < 1e-9)
            check(float(row[f"lacey_at_{n}"]) == kept, f"--up-to 3: index at {n} revolutions {row[f'lacey_at_{n}']} = {kept}")
        whole = float({r["index"]: r for r in rows_of(os.path.join(folder, "rates.csv"))}["axial"]["k"])
        # 0.429 over 3 revolutions against 0.327 over 10 (docs/study/README.md)
        check(abs(float(row["k"]) - whole) > 0.05, f"--up-to 3: k {row['k']} is not the whole run's {whole}")
        check("| w |" in out and "N <= 3" in out, "--up-to 3: the Markdown table names the run and the window")

    # 3. synthetic data
    model = [(i / 8, 1 - 0.9 * math.exp(-0.37 * i / 8), "ok") for i in range(41)]
    write_mixing(ctx.path("model", "mixing.csv"), model + [(5.125, 0.0, "too_few")])
    falling = [(i / 8, 0.5 - 0.01 * i, "ok") for i in range(20)]
    write_mixing(ctx.path("falling", "mixing.csv"), falling)
    table = ctx.path("synthetic.csv")
    rc, out, err = compare(["--csv", table, f"model={ctx.path('model')}", f"falling={ctx.path('falling')}"], ctx.work)
    check(rc == 0, f"synthetic runs: exit {rc} {err.strip()[:300]}")
    if rc == 0:
        got = {r["label"]: r for r in rows_of(table)}
        check(abs(float(got["model"]["k"]) - 0.37) < 1e-6 and abs(float(got["model"]["m0"]) - 0.1) < 1e-6,
              f"the model's samples give k {got['model']['k']}, M0 {got['model']['m0']} (0.37, 0.1)")
        check(got["model"]["samples"] == "41", f"the sample whose status is not ok is left out ({got['model']['samples']} of 42)")
        check(float(got["falling"]["k"]) == 0.0, f"a falling index gives k = {got['falling']['k']} (the bound 0)")

    # 4. bad input
    write_mixing(ctx.path("nocolumn", "mixing.csv"), model, column="radial_lacey")
    bad_number = ctx.path("badnumber", "mixing.csv")
    write_mixing(bad_number, model)
    with open(bad_number, "a") as f:
        f.write("5.25,abc,ok\n")
    cases = [
        ([f"x={ctx.path('absent')}"], ctx.path("absent")),
        ([f"x={ctx.work}"], os.path.join(ctx.work, "mixing.csv")),
        ([f"x={ctx.path('nocolumn')}"], "axial_lacey"),
        ([f"x={ctx.path('badnumber')}"], "line 43"),  # header, 41 model rows, then the bad one
        (["--up-to", "0", f"x={ctx.path('model')}"], "--up-to"),
        ([ctx.path("model")], "LABEL=RUN_DIR"),
    ]
    for args, named in cases:
        rc, out, err = compare(args, ctx.work)
        check(rc == 2 and named in err, f"compare-runs {' '.join(args)}: exit {rc}, names '{named}': {err.strip()[:200]}")

    # 5. the outputs
    png, md = ctx.path("curves.png"), ctx.path("table.md")
    rc, out, err = compare(["--up-to", "3", "--plot", png, "--markdown", md, f"model={ctx.path('model')}",
                            f"falling={ctx.path('falling')}"], ctx.work)
    check(rc == 0, f"--plot --markdown: exit {rc}")
    with open(md) as f:
        check(f.read() == out, "--markdown writes the table it prints")
    if shutil.which("gnuplot"):
        check(is_png(png), "--plot writes a PNG")
    else:
        print("note: gnuplot not found: the plot is not checked")
    finish()


if __name__ == "__main__":
    main()
