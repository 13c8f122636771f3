#!/usr/bin/python3
"""Runs per second of `hostsim montecarlo` against --jobs for the paper mission (4000 s horizon, 0.1 s
sample, its three controlled methods per run), whole process, wall clock, best of --repeat.
The paper mission's own [montecarlo] dispersions.
Usage: montecarlo_bench.py HOSTSIM [--runs N] [--jobs 1,2] [--repeat R] [--method M]"""
import argparse
import os
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
PAPER = os.path.join(HERE, "..", "..", "missions", "paper.toml")

ap = argparse.ArgumentParser()
ap.add_argument("hostsim")
ap.add_argument("--runs", type=int, default=40)
ap.add_argument("--jobs", default="1,2")
ap.add_argument("--repeat", type=int, default=3)
ap.add_argument("--method", default=None)
a = ap.parse_args()
with tempfile.TemporaryDirectory() as tmp:
    mission = PAPER  # its [montecarlo] section: the dispersions of docs/montecarlo.md
    print(f"paper mission, 4000 s / 0.1 s, {a.runs} runs, methods: {a.method or 'lqr, observer-lqr, observer-lqr-dob'}")
    print(f"{'jobs':>4} {'best s':>8} {'runs/s':>8} {'method-runs/s':>14}")
    base = None
    for jobs in [int(j) for j in a.jobs.split(",")]:
        best = float("inf")
        for _ in range(a.repeat):
            cmd = [a.hostsim, "montecarlo", mission, "--runs", str(a.runs), "--seed", "1", "--jobs", str(jobs),
                   "--out", os.path.join(tmp, f"out{jobs}")]
            if a.method:
                cmd += ["--method", a.method]
            t0 = time.perf_counter()
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            best = min(best, time.perf_counter() - t0)
        methods = 1 if a.method else 3
        print(f"{jobs:>4} {best:8.3f} {a.runs / best:8.2f} {a.runs * methods / best:14.2f}")
        with open(os.path.join(tmp, f"out{jobs}", "runs.csv"), "rb") as f:
            data = f.read()
        if base is not None and data != base:
            raise SystemExit("runs.csv differs between job counts")
        base = data
