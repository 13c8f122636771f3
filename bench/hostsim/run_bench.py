#!/usr/bin/python3
"""Whole-process time of `hostsim run missions/paper.toml --method all` against the same closed loops in
scipy (solve_ivp RK45, closed_loops_scipy.py) and Octave (ode45, closed_loops_octave.m), at the mission's
tolerances, with the metrics of the three compared (they simulate the same loops).

Multi-input pole placement is not unique (gaingen's Tits-Yang, scipy's place_poles and SLICOT's place
give different L for the same poles), so the scripts take gaingen's observer gains L (from `gaingen
design` on the mission and on its copy without disturbance states, not timed) and compute everything else
(ZOH, dlqr) themselves: all three then simulate the same loops.

hostsim compiles each method's firmware step once into its module cache ($SRPCTL_CACHE_DIR, else
~/.cache/srpctl): one untimed warm-up run fills it, so the timed runs measure flying and writing, not the
compiler. hostsim is timed --repeat times with every sample written and --repeat times with --every N, scipy
--scipy-repeat times, Octave once (it takes minutes); each line gives min / median / max of the wall clock and
of the CPU time (user + system of the process, which other jobs on a shared machine do not inflate), and the
per-method ratios divide each program's time by the methods it flies (hostsim: those in its metrics.json;
the scripts: 5).

Usage: run_bench.py HOSTSIM GAINGEN [--horizon SECONDS] [--repeat R] [--scipy-repeat R] [--every N] [--no-octave]
                    [--json FILE]
--horizon shortens the mission's 4000 s for all three alike (the interpreters take minutes at 4000 s).
--json also writes every measured time and the metric agreement as JSON (bench/results/write_results.py).
"""
import argparse
import json
import math
import os
import re
import resource
import statistics
import subprocess
import tempfile
import time
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
METHODS = ["open-loop", "lqr", "observer", "observer-lqr", "observer-lqr-dob"]


def timed(cmd):
    """One run: (wall s, CPU s, stdout)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if r.returncode != 0:
        raise SystemExit("%s failed (%d):\n%s" % (cmd[0], r.returncode, r.stderr))
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return elapsed, cpu, r.stdout


def repeated(cmd, repeat):
    """`repeat` runs: (wall times, CPU times, the last stdout)."""
    walls, cpus = [], []
    for _ in range(repeat):
        wall, cpu, out = timed(cmd)
        walls.append(wall)
        cpus.append(cpu)
    return walls, cpus, out


def spread(values):
    return "%7.3f / %7.3f / %7.3f" % (min(values), statistics.median(values), max(values))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hostsim")
    ap.add_argument("gaingen")
    ap.add_argument("--horizon", type=float, default=None)
    ap.add_argument("--repeat", type=int, default=5, help="timed hostsim runs of each kind (default 5)")
    ap.add_argument("--scipy-repeat", type=int, default=3, help="timed scipy runs (default 3)")
    ap.add_argument("--every", type=int, default=10, help="N of the decimated hostsim runs (default 10)")
    ap.add_argument("--no-octave", action="store_true")
    ap.add_argument("--json", metavar="FILE", help="also write the measurements as JSON")
    a = ap.parse_args()
    if a.repeat < 1 or a.scipy_repeat < 1 or a.every < 1:
        ap.error("--repeat, --scipy-repeat and --every take an integer >= 1")
    mission_path = os.path.join(SOURCE, "missions", "paper.toml")
    text = open(mission_path).read()
    m = tomllib.loads(text)
    horizon = a.horizon or m["scenario"]["horizon"]
    text = re.sub(r"^horizon = [0-9.e+]+", "horizon = %r" % horizon, text, count=1, flags=re.M)
    work = tempfile.mkdtemp(prefix="hostsim-bench-")
    mission_copy = os.path.join(work, "paper.toml")
    open(mission_copy, "w").write(text)

    # The reference arc's v1 from hostsim lambert (not timed): the scripts get the same initial deviation.
    sc, g = m["scenario"], m["guidance"]
    lam = json.loads(subprocess.run([a.hostsim, "lambert", "--mu", repr(m["mission"]["mu"]),
                                     "--r1", ",".join(map(repr, sc["meco_position"])),
                                     "--r2", ",".join(map(repr, g["target_position"])),
                                     "--tof", repr(g["time_of_flight"])], capture_output=True, text=True, check=True).stdout)
    v1 = lam["solutions"][0]["v1"]
    mu, r0 = m["mission"]["mu"], math.hypot(*sc["meco_position"])
    w2 = mu / r0 ** 3
    th, acc = m["srp"]["incidence"], m["srp"]["acceleration"]
    T = m["controller"]["sample_time"]
    params = {
        "A": [[0, 0, 1, 0], [0, 0, 0, 1], [w2, 0, 0, 0], [0, w2, 0, 0]],
        "B": [[0, 0], [0, 0], [1, 0], [0, 1]], "G": [[0, 0], [0, 0], [1, 0], [0, 1]],
        "C": [[1, 0, 0, 0], [0, 1, 0, 0]],
        "Q": m["controller"]["Q"], "R": m["controller"]["R"], "sample_time": T, "samples": round(horizon / T),
        "x0": [0.0, 0.0, sc["meco_velocity"][0] - v1[0], sc["meco_velocity"][1] - v1[1]],
        "w": [acc * math.cos(th) ** 2, acc * math.sin(th) * math.cos(th)],
        "observer_poles": m["observer"]["poles"], "rtol": sc["relative_tolerance"], "atol": sc["absolute_tolerance"],
        "methods": METHODS,
    }
    gains = {}
    plain_text = text.replace("disturbance = true", "disturbance = false").replace(
        "poles = [-2.0, -2.1, -2.2, -2.3, -2.4, -2.5]", "poles = [-2.0, -2.1, -2.2, -2.3]")
    for name, body in (("L_dob", text), ("L_plain", plain_text)):
        path = os.path.join(work, name + ".toml")
        open(path, "w").write(body)
        subprocess.run([a.gaingen, "design", path, "--out", os.path.join(work, name), "--quiet"], check=True)
        gains[name] = json.load(open(os.path.join(work, name, "design.json")))["observer"]["L"]
    params.update(gains)
    params_path = os.path.join(work, "params.json")
    json.dump(params, open(params_path, "w"))

    results = {}  # name: (wall times, CPU times, metrics, methods flown)
    out_dir = os.path.join(work, "out")
    host = [a.hostsim, "run", mission_copy, "--out", out_dir, "--method", "all"]
    timed(host)  # warm-up, not timed: compiles the firmware modules into the cache if they are not there
    walls, cpus, _ = repeated(host, a.repeat)
    metrics = json.load(open(os.path.join(out_dir, "metrics.json")))
    flown = len([k for k in metrics if k not in ("unavailable", "truth")])
    results["hostsim"] = (walls, cpus, metrics, flown)
    every_dir = os.path.join(work, "every")
    walls, cpus, _ = repeated([a.hostsim, "run", mission_copy, "--out", every_dir, "--method", "all",
                               "--every", str(a.every)], a.repeat)
    every_name = "hostsim --every %d" % a.every
    results[every_name] = (walls, cpus, json.load(open(os.path.join(every_dir, "metrics.json"))), flown)
    same_metrics = open(os.path.join(every_dir, "metrics.json"), "rb").read() == \
        open(os.path.join(out_dir, "metrics.json"), "rb").read()
    walls, cpus, out = repeated(["/usr/bin/python3", os.path.join(HERE, "closed_loops_scipy.py"), params_path],
                                a.scipy_repeat)
    results["scipy"] = (walls, cpus, json.loads(out), len(METHODS))
    if not a.no_octave:
        walls, cpus, out = repeated(["octave-cli", "--no-gui", "-q", os.path.join(HERE, "closed_loops_octave.m"),
                                     params_path], 1)
        js = json.loads(out.strip().splitlines()[-1])
        results["octave"] = (walls, cpus, {k.replace("_", "-"): v for k, v in js.items()}, len(METHODS))

    print("paper mission, %g s horizon (%d samples of %g s), rtol %g, atol %g m; load average %.2f %.2f %.2f" %
          ((horizon, params["samples"], T, params["rtol"], params["atol"]) + os.getloadavg()))
    print("hostsim: one untimed warm-up run first (the firmware module cache, %s, is then warm)" %
          (os.environ.get("SRPCTL_CACHE_DIR") or "~/.cache/srpctl"))
    print("  %-18s %4s %7s  %-29s  %-29s  %s" % ("", "runs", "methods", "wall s: min / median / max",
                                                 "CPU s: min / median / max", "per method (median wall, CPU)"))
    for name, (walls, cpus, _, n) in results.items():
        print("  %-18s %4d %7d  %s  %s  %8.2f ms %8.2f ms" % (name, len(walls), n, spread(walls), spread(cpus),
                                                             1e3 * statistics.median(walls) / n,
                                                             1e3 * statistics.median(cpus) / n))
    print("per-method ratio: (time / its methods) over hostsim's (time / its methods); median [worst, best]:")
    for name in [n for n in results if not n.startswith("hostsim")]:
        walls, cpus, _, n = results[name]
        for host_name in [h for h in results if h.startswith("hostsim")]:
            hw, hc, _, hn = results[host_name]
            for kind, theirs, ours in (("wall", walls, hw), ("CPU", cpus, hc)):
                ratio = lambda t, h: (t / n) / (h / hn)
                print("  %-7s / %-18s %-4s %8.1f x  [%.1f, %.1f]" % (
                    name, host_name, kind, ratio(statistics.median(theirs), statistics.median(ours)),
                    ratio(min(theirs), max(ours)), ratio(max(theirs), min(ours))))
    print("hostsim --every %d: metrics.json %s the full run's (the metrics see every sample)" %
          (a.every, "byte-identical to" if same_metrics else "DIFFERS from"))
    # Relative to the method's RMS error for the errors (a terminal error at the rounding level, 1e-22 m
    # after the 4.6 km transient, has no relative digits), relative to itself for the energy.
    print("metric agreement with hostsim (max difference over the methods; errors relative to the RMS error):")
    agreement = {}
    for name in [n for n in results if not n.startswith("hostsim")]:
        agreement[name] = {}
        for key in ["terminal_error_m", "rms_error_m", "steady_state_error_m", "control_energy"]:
            worst, where = 0.0, ""
            for method in METHODS:
                h, o = results["hostsim"][2][method][key], results[name][2][method][key]
                scale = max(abs(h), abs(o)) if key == "control_energy" else results["hostsim"][2][method]["rms_error_m"]
                d = abs(h - o) / scale if scale > 0 else 0.0
                if d > worst:
                    worst, where = d, method
            print("  %-8s %-20s %.2e %s" % (name, key, worst, where))
            agreement[name][key] = {"max_difference": worst, "method": where}
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"mission": "missions/paper.toml", "horizon_s": horizon, "samples": params["samples"],
                       "sample_time_s": T, "rtol": params["rtol"], "atol_m": params["atol"],
                       "load_average": list(os.getloadavg()), "every": a.every,
                       "every_metrics_identical": same_metrics,
                       "programs": {name: {"methods": n, "wall_s": walls, "cpu_s": cpus}
                                    for name, (walls, cpus, _, n) in results.items()},
                       "agreement": agreement}, f, indent=2)
            f.write("\n")


if __name__ == "__main__":
    main()
