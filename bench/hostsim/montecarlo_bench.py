#!/usr/bin/python3
"""Runs per second of `hostsim montecarlo` against --jobs for a mission (by default the paper's: 4000 s horizon,
0.1 s sample, 40 001 samples per run and method; --mission another, e.g. missions/leo-orbit-raise.toml under the full
force model), its controlled methods per run, whole process, best of --repeat, with the mission's own [montecarlo]
dispersions.

Per job count it prints the wall-clock rate and the CPU rate (runs per CPU second, user + system of the
process): on a shared machine the wall clock measures the other jobs too, the CPU time does not; on an idle
machine 2 jobs give at most 2x the 1-job CPU rate in wall-clock runs/s. The load average is printed with
each line. The runs.csv of every job count must be the same bytes (checked).

--perf: afterwards, `perf record` one 1-job campaign and print where the time goes, by function (flat
profile, self time, the top entries).

--json FILE: also write every repeat's wall and CPU time per job count as JSON (bench/results/write_results.py).

Usage: montecarlo_bench.py HOSTSIM [--mission FILE] [--runs N] [--jobs 1,2] [--repeat R] [--method M] [--perf]
       [--json FILE]"""
import argparse
import json
import os
import resource
import shutil
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
PAPER = os.path.join(HERE, "..", "..", "missions", "paper.toml")


def campaign(hostsim, runs, jobs, out, method, mission=PAPER):
    cmd = [hostsim, "montecarlo", mission, "--runs", str(runs), "--seed", "1", "--jobs", str(jobs), "--out", out]
    if method:
        cmd += ["--method", method]
    return cmd


def timed(cmd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def profile(hostsim, runs, tmp, method):
    if shutil.which("perf") is None:
        print("perf: not installed")
        return
    data = os.path.join(tmp, "perf.data")
    subprocess.run(["perf", "record", "-q", "-F", "2000", "-o", data, "--",
                    *campaign(hostsim, runs, 1, os.path.join(tmp, "perf-out"), method, a.mission)],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    report = subprocess.run(["perf", "report", "-i", data, "--no-children", "--sort", "symbol", "--stdio"],
                            check=True, capture_output=True, text=True).stdout
    print(f"\nwhere the time goes (perf, 1 job, {runs} runs; self time by function):")
    shown = 0
    for line in report.splitlines():
        if not line.strip() or line.startswith("#") or "%" not in line.split()[0]:
            continue
        pct, _, symbol = line.strip().split(None, 2)
        print(f"{pct:>8}  {symbol[:150]}")
        shown += 1
        if shown == 15:
            break


ap = argparse.ArgumentParser()
ap.add_argument("hostsim")
ap.add_argument("--mission", default=PAPER)
ap.add_argument("--runs", type=int, default=200)
ap.add_argument("--jobs", default="1,2")
ap.add_argument("--repeat", type=int, default=3)
ap.add_argument("--method", default=None)
ap.add_argument("--perf", action="store_true")
ap.add_argument("--json", metavar="FILE", help="also write the measurements as JSON")
a = ap.parse_args()
mission = os.path.relpath(os.path.realpath(a.mission), os.path.realpath(os.path.join(HERE, "..", "..")))
with tempfile.TemporaryDirectory() as tmp:
    label = a.method or "the mission's controlled ones"
    print(f"{mission}, {a.runs} runs, methods: {label}, {os.cpu_count()} CPUs")
    print(f"{'jobs':>4} {'best wall s':>11} {'runs/s':>8} {'method-runs/s':>14} {'CPU s':>7} {'runs/CPU-s':>11} {'load avg':>9}")
    base = None
    measured = []
    for jobs in [int(j) for j in a.jobs.split(",")]:
        best_wall, best_cpu = float("inf"), float("inf")
        out = os.path.join(tmp, f"out{jobs}")
        walls, cpus = [], []
        for _ in range(a.repeat):
            wall, cpu = timed(campaign(a.hostsim, a.runs, jobs, out, a.method, a.mission))
            best_wall, best_cpu = min(best_wall, wall), min(best_cpu, cpu)
            walls.append(wall)
            cpus.append(cpu)
        load = os.getloadavg()[0]
        with open(os.path.join(out, "runs.csv")) as f:
            methods = list(dict.fromkeys(line.split(",")[1] for line in f.read().splitlines()[1:]))
        measured.append({"jobs": jobs, "wall_s": walls, "cpu_s": cpus, "load_average_1min": load})
        print(f"{jobs:>4} {best_wall:11.3f} {a.runs / best_wall:8.1f} {a.runs * len(methods) / best_wall:14.1f} "
              f"{best_cpu:7.3f} {a.runs / best_cpu:11.1f} {load:9.2f}")
        with open(os.path.join(out, "runs.csv"), "rb") as f:
            data = f.read()
        if base is not None and data != base:
            raise SystemExit("runs.csv differs between job counts")
        base = data
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"mission": mission, "runs": a.runs, "seed": 1, "methods": methods,
                       "cpus": os.cpu_count(), "runs_csv_identical_across_jobs": True, "campaigns": measured},
                      f, indent=2)
            f.write("\n")
    if a.perf:
        profile(a.hostsim, a.runs, tmp, a.method)
