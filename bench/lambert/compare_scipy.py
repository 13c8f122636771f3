#!/usr/bin/python3
"""Time per Lambert solve, srpctl (Izzo 2015, Google Benchmark `lambert_bench`) against a scipy
universal-variable solver (`lambert_scipy.py`), measured in one run.
Usage: compare_scipy.py LAMBERT_BENCH [--json FILE]   (--json: the times, us per solve, for docs/results.md)"""
import argparse
import json
import os
import re
import subprocess

ap = argparse.ArgumentParser()
ap.add_argument("lambert_bench")
ap.add_argument("--json", metavar="FILE", help="also write the measured times (us per solve) as JSON")
a = ap.parse_args()
r = subprocess.run([a.lambert_bench, "--benchmark_format=json", "--benchmark_filter=SingleRevolution"],
                   capture_output=True, text=True, check=True)
ours = {b["name"]: b["cpu_time"] * {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b["time_unit"]]
        for b in json.loads(r.stdout)["benchmarks"]}
s = subprocess.run(["/usr/bin/python3", os.path.join(os.path.dirname(__file__), "lambert_scipy.py")],
                   capture_output=True, text=True, check=True).stdout
single, random = (float(x) for x in re.findall(r"([0-9.]+) us/solve", s))
print(s.strip())
print(f"srpctl (Izzo):                       Vallado 7-5 {ours['BM_LambertSingleRevolution']:.2f} us/solve, "
      f"random single-revolution {ours['BM_LambertRandomSingleRevolution']:.2f} us/solve")
print(f"ratio scipy/srpctl: {single / ours['BM_LambertSingleRevolution']:.0f}x (Vallado 7-5), "
      f"{random / ours['BM_LambertRandomSingleRevolution']:.0f}x (random)")
if a.json:
    with open(a.json, "w") as f:
        json.dump({"unit": "us per solve",
                   "srpctl": {"vallado_7_5": ours["BM_LambertSingleRevolution"],
                              "random_single_revolution": ours["BM_LambertRandomSingleRevolution"]},
                   "scipy": {"vallado_7_5": single, "random_single_revolution": random}}, f, indent=2)
        f.write("\n")
