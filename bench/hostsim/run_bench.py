#!/usr/bin/python3
"""Whole-process time of `hostsim run missions/paper.toml --method all` against the same closed loops in
scipy (solve_ivp RK45, closed_loops_scipy.py) and Octave (ode45, closed_loops_octave.m), at the mission's
tolerances, measured in one run, with the metrics of the three compared (they simulate the same loops).

Multi-input pole placement is not unique (gaingen's Tits-Yang, scipy's place_poles and SLICOT's place
give different L for the same poles), so the scripts take gaingen's observer gains L (from `gaingen
design` on the mission and on its copy without disturbance states, not timed) and compute everything else
(ZOH, dlqr) themselves: all three then simulate the same loops.

Usage: run_bench.py HOSTSIM GAINGEN [--horizon SECONDS] [--no-octave]
--horizon shortens the mission's 4000 s for all three alike (the interpreters take minutes at 4000 s).
"""
import argparse
import json
import math
import os
import re
import subprocess
import tempfile
import time
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
METHODS = ["open-loop", "lqr", "observer", "observer-lqr", "observer-lqr-dob"]


def timed(cmd):
    start = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    if r.returncode != 0:
        raise SystemExit("%s failed (%d):\n%s" % (cmd[0], r.returncode, r.stderr))
    return elapsed, r.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hostsim")
    ap.add_argument("gaingen")
    ap.add_argument("--horizon", type=float, default=None)
    ap.add_argument("--no-octave", action="store_true")
    a = ap.parse_args()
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

    results = {}
    t_host, _ = timed([a.hostsim, "run", mission_copy, "--out", os.path.join(work, "out"), "--method", "all"])
    results["hostsim"] = (t_host, json.load(open(os.path.join(work, "out", "metrics.json"))))
    t_py, out = timed(["/usr/bin/python3", os.path.join(HERE, "closed_loops_scipy.py"), params_path])
    results["scipy"] = (t_py, json.loads(out))
    if not a.no_octave:
        t_oct, out = timed(["octave-cli", "--no-gui", "-q", os.path.join(HERE, "closed_loops_octave.m"), params_path])
        js = json.loads(out.strip().splitlines()[-1])
        results["octave"] = (t_oct, {k.replace("_", "-"): v for k, v in js.items()})

    print("paper mission, %g s horizon (%d samples of %g s), %d methods, rtol %g, atol %g m" %
          (horizon, params["samples"], T, len(METHODS), params["rtol"], params["atol"]))
    for name, (t, _) in results.items():
        print("  %-8s %8.2f s   %8.1f x hostsim" % (name, t, t / t_host))
    # Relative to the method's RMS error for the errors (a terminal error at the rounding level, 1e-22 m
    # after the 4.6 km transient, has no relative digits), relative to itself for the energy.
    print("metric agreement with hostsim (max difference over the methods; errors relative to the RMS error):")
    for name in [n for n in results if n != "hostsim"]:
        for key in ["terminal_error_m", "rms_error_m", "steady_state_error_m", "control_energy"]:
            worst, where = 0.0, ""
            for method in METHODS:
                h, o = results["hostsim"][1][method][key], results[name][1][method][key]
                scale = max(abs(h), abs(o)) if key == "control_energy" else results["hostsim"][1][method]["rms_error_m"]
                d = abs(h - o) / scale if scale > 0 else 0.0
                if d > worst:
                    worst, where = d, method
            print("  %-8s %-20s %.2e %s" % (name, key, worst, where))


if __name__ == "__main__":
    main()
