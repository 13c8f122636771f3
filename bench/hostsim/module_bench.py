#!/usr/bin/python3
"""From a mission file srpctl has never seen to its first q31 software-in-the-loop result, cold (the
firmware step compiled into an empty cache) and cached, and what the seam to the loaded firmware costs.

1. A new mission as a user makes one: missions/leo-cubesat.toml renamed, one weight changed (so its tables
   are new to every cache). `hostsim run MY.toml --method observer-lqr-dob --arith q31 --steps 60` with
   SRPCTL_CACHE_DIR an empty directory (cold: gaingen's design, emission, the compile, the run), then again
   (cached). Best of --repeat, each cold run with a fresh directory.
2. The seam: seam_bench (Google Benchmark) steps the paper mission's design through the loaded C entry point
   and compiled in, per arithmetic, and the per-sample time of a whole `hostsim run missions/paper.toml
   --method observer-lqr-dob --arith q31` puts the difference in proportion.

Usage: module_bench.py HOSTSIM SEAM_BENCH PAPER_MODULE [--repeat R] [--json FILE]
--json also writes the measured times as JSON (bench/results/write_results.py).
"""
import argparse
import json
import os
import re
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))


def timed(cmd, env):
    start = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        raise SystemExit("%s failed (%d):\n%s" % (" ".join(cmd), r.returncode, r.stderr))
    return time.perf_counter() - start, r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hostsim")
    ap.add_argument("seam_bench")
    ap.add_argument("paper_module")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--json", metavar="FILE", help="also write the measurements as JSON")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as work:
        text = open(os.path.join(SOURCE, "missions", "leo-cubesat.toml")).read()
        text = text.replace('name = "leo-cubesat"', 'name = "bench-sat"').replace("R = [1.0e6, 1.0e6, 1.0e6]",
                                                                                 "R = [1.7e6, 1.0e6, 1.0e6]")
        mission = os.path.join(work, "bench-sat.toml")
        open(mission, "w").write(text)
        cold, cached = [], []
        for i in range(a.repeat):
            env = dict(os.environ, SRPCTL_CACHE_DIR=os.path.join(work, "cache-%d" % i))
            cmd = [a.hostsim, "run", mission, "--method", "observer-lqr-dob", "--arith", "q31", "--steps", "60",
                   "--out", os.path.join(work, "out")]
            t, r = timed(cmd, env)
            assert "compiling the firmware step" in r.stderr, r.stderr
            cold.append(t)
            t, r = timed(cmd, env)
            assert "compiling" not in r.stderr, r.stderr
            cached.append(t)
        print("unseen mission to its first q31 SIL result (leo-cubesat renamed, R changed; 61 samples):")
        print("  cold (empty cache: design, emit, compile, run): %.2f s   cached: %.3f s   (best of %d)"
              % (min(cold), min(cached), a.repeat))

        env = dict(os.environ, SRPCTL_SEAM_MODULE=a.paper_module)
        r = subprocess.run([a.seam_bench, "--benchmark_format=json", "--benchmark_repetitions=3",
                            "--benchmark_report_aggregates_only=true"], capture_output=True, text=True, env=env, check=True)
        rows = {b["run_name"]: b["cpu_time"] for b in json.loads(r.stdout)["benchmarks"] if b["aggregate_name"] == "median"}
        out = os.path.join(work, "paper")
        t, _ = timed([a.hostsim, "run", os.path.join(SOURCE, "missions", "paper.toml"), "--method", "observer-lqr-dob",
                      "--arith", "q31", "--out", out], dict(os.environ))
        samples = json.load(open(os.path.join(out, "metrics.json")))["observer-lqr-dob"]["samples"]
        per_sample_ns = t / samples * 1e9
        print("the seam, one step of the paper mission's design (median CPU time, ns):")
        for arith in ("double", "float", "q31"):
            module, direct = rows["BM_module_" + arith], rows["BM_compiled_in_" + arith]
            print("  %-6s through the loaded module %6.1f   compiled in %6.1f   difference %5.1f = %.2f %% of a whole "
                  "hostsim run sample (%.0f ns)" % (arith, module, direct, module - direct,
                                                   100.0 * (module - direct) / per_sample_ns, per_sample_ns))
        if a.json:
            with open(a.json, "w") as f:
                json.dump({"unseen_mission": {"samples": 61, "cold_s": cold, "cached_s": cached},
                           "seam_median_cpu_ns": {arith: {"module": rows["BM_module_" + arith],
                                                          "compiled_in": rows["BM_compiled_in_" + arith]}
                                                  for arith in ("double", "float", "q31")},
                           "paper_run_q31": {"method": "observer-lqr-dob", "wall_s": t, "samples": samples}},
                          f, indent=2)
                f.write("\n")


if __name__ == "__main__":
    main()
