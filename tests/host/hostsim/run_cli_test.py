#!/usr/bin/python3
"""hostsim run end to end: bad input exits 2 with FILE:LINE:COL messages and writes nothing, an
infeasible method exits 3 and writes nothing, two runs are byte-identical, the outputs have the
documented shape. Usage: run_cli_test.py HOSTSIM SOURCE_DIR WORKDIR CASE"""
import json
import math
import os
import re
import subprocess
import sys

import cli_support
from cli_support import expect

HOSTSIM, SOURCE, WORK, CASE = sys.argv[1:5]
# The paper and leo-cubesat missions' modules built by srpctl_add_mission (case "firmware"), then their replay
# programs (case "fixed-point").
EXTRA = sys.argv[5:]
PAPER = os.path.join(SOURCE, "missions", "paper.toml")


def run(*args, env=None, command="run"):
    return subprocess.run([HOSTSIM, command, *args], capture_output=True, text=True, timeout=120, env=env)


def fresh(name):
    return cli_support.fresh(WORK, name)


def mission(name, replace=None):
    """The paper mission at a 20 s horizon, with `replace` applied."""
    return cli_support.edited_copy(PAPER, WORK, name, [("horizon = 4000.0", "horizon = 20.0")] + list(replace or []))


def expect_nothing_written(out):
    if os.path.exists(out) and os.listdir(out):
        sys.exit("files written on failure: %s" % os.listdir(out))


def files(out):
    return {n: open(os.path.join(out, n), "rb").read() for n in sorted(os.listdir(out))}


if CASE == "bad-input":
    short = mission("short.toml")
    # Input the mission's checks pass but the design numerics refuse: A T so large that exp(A T)
    # overflows. gaingen exits 2 for it (gaingen.cli tests); hostsim the same.
    with open(os.path.join(SOURCE, "missions", "explicit-example.toml")) as f:
        explicit = f.read()
    assert "[-1.0, -0.2]]" in explicit
    overflow = os.path.join(WORK, "overflow.toml")
    with open(overflow, "w") as f:
        f.write(explicit.replace("[-1.0, -0.2]]", "[1.0e9, 0.0]]"))
    cases = [
        (["--out", "x", "--method", "lqrr", short], r"--method: unknown method \"lqrr\""),
        (["--out", "x", "--arith", "half", short], r"--arith: unknown arithmetic \"half\""),
        (["--out", "x", os.path.join(WORK, "missing.toml")], r"missing\.toml:0:0: error: <file>: "),
        (["--out", "x", mission("typo.toml", [("horizon = 20.0", "horizn = 20.0")])],
         r"typo\.toml:\d+:\d+: error: scenario\.horizn: "),
        (["--out", "x", mission("neg.toml", [("sample_time = 0.1 ", "sample_time = -0.1 ")])],
         r"neg\.toml:\d+:\d+: error: controller\.sample_time: "),
        (["--out", "x", mission("collinear.toml", [("target_position = [-2000.0e3, 8878.0e3]",
                                                     "target_position = [8585.74e3, 17848.34e3]")])],
         r"collinear\.toml:0:0: error: guidance: no reference arc: "),
        (["--out", "x", "--arith", "q31", mission("noq31.toml", [('arithmetics = ["double", "float", "q31"]', 'arithmetics = ["double", "float"]')])],
         r"--arith q31: the mission emits no q31 tables \(firmware\.arithmetics lacks \"q31\"\)"),
        (["--out", "x", "--arith", "q31", "--method", "lqr", PAPER], r"method lqr has no q31 tables"),
        # --steps, --sensor-faults, --golden (docs/hostsim.md "Golden traces"): 20 s at 0.1 s is 201 samples.
        (["--out", "x", "--steps", "0", short], r"--steps: 0: expected 1 to 201 "),
        (["--out", "x", "--steps", "202", short], r"--steps: 202: expected 1 to 201 "),
        (["--out", "x", "--steps", "-3", short], r"--steps"),
        (["--out", "x", "--steps", "20", "--max-steps", "30", short], r"--max-steps: expected --steps or --max-steps, not both"),
        (["--out", "x", "--max-steps", "0", short], r"--max-steps: 0: expected at least 1"),
        (["--out", "x", "--sensor-faults", "12", short], r"--sensor-faults: \"12\": expected SPAN:KIND"),
        (["--out", "x", "--sensor-faults", "5:boom", short], r"unknown kind \"boom\"; expected nan, inf, -inf, drop"),
        (["--out", "x", "--sensor-faults", "5-3:nan", short], r"the last sample is before the first"),
        (["--out", "x", "--sensor-faults", "x:nan", short], r"the samples are K, K-LAST or K\+COUNT"),
        (["--out", "x", "--sensor-faults", "5+0:nan", short], r"the count after '\+' must be >= 1"),
        (["--out", "x", "--sensor-faults", "5:nan,", short], r"an empty fault"),
        (["--out", "x", "--sensor-faults", "201:nan", short], r"step 201 is after the last step, 200"),
        (["--out", "x", "--sensor-faults", "5:nan@2", short], r"@2: the measurement has 2 components"),
        (["--out", "x", "--sensor-faults", "5:drop@0", short], r"drop clears the measurement's valid flag"),
        (["--out", "x", "--sensor-faults", "5:set=inf", short], r"expected a finite number \[m\] after '='"),
        (["--out", "x", "--sensor-faults", "5:offset=", short], r"expected a finite number"),
        (["--out", "x", "--golden", "--method", "open-loop", short], r"--golden: method open-loop runs no firmware"),
        (["--out", "x", "--golden", mission("name.toml", [('name = "paper"', 'name = "a/b"')])],
         r"--golden: mission.name \"a/b\" names the golden files"),
        (["--out", "x", "--method", "lqr", overflow], r"overflow\.toml: error: expm: the exponential overflows"),
    ]
    for args, pattern in cases:
        out = fresh("bad-out")
        args = [out if a == "x" else a for a in args]
        r = run(*args)
        expect(r, 2, pattern)
        expect_nothing_written(out)
    r = subprocess.run([HOSTSIM, "run", short], capture_output=True, text=True)  # --out missing
    expect(r, 2)
    # --max-steps flies at most N samples: the whole horizon when it is shorter, the first N otherwise.
    for n, rows in (("100000", 201), ("50", 50)):
        d = fresh("max-steps-" + n)
        expect(run("--out", d, "--method", "lqr", "--max-steps", n, short), 0)
        assert json.load(open(os.path.join(d, "metrics.json")))["lqr"]["samples"] == rows
elif CASE == "infeasible":
    # hinf alone: exit 3 ("not available") until gaingen implements it, then a normal run.
    out = fresh("hinf-out")
    r = run(mission("hinf.toml"), "--out", out, "--method", "hinf")
    if r.returncode == 3:
        expect(r, 3, r"method hinf: design infeasible: ")
        expect_nothing_written(out)
    else:
        expect(r, 0)
        assert "hinf" in json.load(open(os.path.join(out, "metrics.json")))
    # A mission whose observer cannot be placed (pole multiplicity above the outputs): exit 3.
    out = fresh("place-out")
    r = run(mission("place.toml", [("poles = [-2.0, -2.1, -2.2, -2.3, -2.4, -2.5]", "poles = [-2.0, -2.0, -2.0, -2.3, -2.4, -2.5]")]),
            "--out", out, "--method", "observer-lqr")
    expect(r, 3, r"design infeasible")
    expect_nothing_written(out)
elif CASE == "outputs":
    out = fresh("all-out")
    r = run(mission("all.toml"), "--out", out, "--method", "all")
    expect(r, 0)
    metrics = json.load(open(os.path.join(out, "metrics.json")))
    for method in ["open-loop", "lqr", "observer", "observer-lqr", "observer-lqr-dob"]:
        m = metrics[method]
        for key in ["terminal_error_m", "rms_error_m", "control_energy", "settling_time_s", "steady_state_error_m"]:
            assert key in m, (method, key)
        with open(os.path.join(out, method + ".csv")) as f:
            header = f.readline().strip().split(",")
            rows = f.readlines()
        assert header[:5] == ["t_s", "x_m", "y_m", "vx_m_s", "vy_m_s"], header
        assert len(rows) == 201, len(rows)  # 20 s at 0.1 s, both ends
        assert all(len(row.split(",")) == len(header) for row in rows)
    assert "hinf" in metrics or "hinf" in metrics.get("unavailable", {})
    for line in ["method", "observer-lqr-dob"]:
        assert line in r.stdout, r.stdout
    assert r.stderr.count("%") == 0, "progress on a non-terminal stderr"
    assert not [n for n in os.listdir(out) if n.startswith(".")], "staged files left behind"
    # An output directory that cannot be made (a regular file is in the way): exit 1, the file untouched.
    blocker = os.path.join(WORK, "blocker")
    open(blocker, "w").write("keep")
    r = run(mission("all.toml"), "--out", os.path.join(blocker, "sub"))
    expect(r, 1)
    assert open(blocker).read() == "keep"
elif CASE == "deterministic":
    path = mission("det.toml")
    a, b = fresh("det-a"), fresh("det-b")
    expect(run(path, "--out", a, "--method", "all"), 0)
    expect(run(path, "--out", b, "--method", "all"), 0)
    fa, fb = files(a), files(b)
    assert fa == fb, "two runs differ: %s" % [n for n in fa if fa[n] != fb.get(n)]
    leo = os.path.join(SOURCE, "missions", "leo-cubesat.toml")
    with open(leo) as f:
        text = f.read().replace("horizon = 1800.0", "horizon = 60.0")
    leo_short = os.path.join(WORK, "leo.toml")
    with open(leo_short, "w") as f:
        f.write(text)
    a, b = fresh("leo-a"), fresh("leo-b")
    expect(run(leo_short, "--out", a, "--arith", "float"), 0)
    expect(run(leo_short, "--out", b, "--arith", "float"), 0)
    assert files(a) == files(b)
elif CASE == "q31":
    out = fresh("q31-out")
    r = run(os.path.join(SOURCE, "missions", "explicit-example.toml"), "--out", out, "--arith", "q31", "--method", "all")
    expect(r, 0)
    metrics = json.load(open(os.path.join(out, "metrics.json")))
    assert metrics["observer-lqr-dob"]["gains"].startswith("firmware step compiled from the generated tables"), metrics["observer-lqr-dob"]
    assert "lqr" in metrics["unavailable"]
    # A mission no test has seen, as a new user makes one: leo-cubesat renamed, one weight changed, a short
    # horizon. Every arithmetic flies its own design with the firmware step compiled from its tables.
    with open(os.path.join(SOURCE, "missions", "leo-cubesat.toml")) as f:
        text = f.read()
    for old, new in (('name = "leo-cubesat"', 'name = "my-sat"'), ("R = [1.0e6, 1.0e6, 1.0e6]", "R = [2.0e6, 1.0e6, 1.0e6]")):
        assert old in text, old
        text = text.replace(old, new, 1)
    mine = os.path.join(WORK, "my-sat.toml")
    with open(mine, "w") as f:
        f.write(text)
    for arith in ("double", "float", "q31"):
        d = fresh("my-sat-" + arith)
        expect(run(mine, "--out", d, "--arith", arith, "--method", "observer-lqr-dob", "--steps", "120"), 0)
        m = json.load(open(os.path.join(d, "metrics.json")))["observer-lqr-dob"]
        assert m["arithmetic"] == arith and m["gains"].startswith("firmware step compiled"), m
    # ... and a Monte Carlo campaign of it in q31.
    d = fresh("my-sat-montecarlo")
    r = run(mine, "--runs", "4", "--seed", "1", "--arith", "q31", "--method", "observer-lqr-dob", "--jobs", "2", "--out", d,
            command="montecarlo")
    expect(r, 0)
    rows = open(os.path.join(d, "runs.csv")).read().splitlines()
    assert len(rows) == 5 and all(row.split(",")[2] in ("ok", "saturated") for row in rows[1:]), rows  # flown, none failed
elif CASE == "fixed-point":
    # q31 (and float) runs compared with their design (docs/hostsim.md, "Fixed point against its design").
    import csv

    def columns(path):
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        return {h: [float(r[i]) for r in rows[1:]] for i, h in enumerate(rows[0])}

    def largest(a, b, name):
        return max(abs(x - y) for x, y in zip(a[name], b[name]))

    # The paper mission (20 s): its declared ranges hold, no warning; the command difference to the double run
    # is the one computed from the two CSVs, exactly, and so are the state and estimate differences.
    path = mission("fp.toml")
    runs = {}
    for arith in ("double", "float", "q31"):
        d = fresh("fp-" + arith)
        r = run(path, "--out", d, "--method", "own", "--arith", arith)
        expect(r, 0)
        assert "warning" not in r.stderr, r.stderr
        runs[arith] = (d, json.load(open(os.path.join(d, "metrics.json")))["observer-lqr-dob"])
    assert "fixed_point" not in runs["double"][1], runs["double"][1]
    ref = columns(os.path.join(runs["double"][0], "observer-lqr-dob.csv"))
    for arith in ("float", "q31"):
        d, m = runs[arith]
        f = m["fixed_point"]
        assert f["reference"] == "double", f
        mine = columns(os.path.join(d, "observer-lqr-dob.csv"))
        cmd = [c for c in mine if c.startswith("cmd_")]
        assert cmd and f["max_command_difference_m_s2"] == max(largest(mine, ref, c) for c in cmd), (arith, f)
        assert f["max_command_difference_m_s2"] > 0.0, f  # another arithmetic differs somewhere
        for c in cmd:
            assert f["command_difference"][c] == largest(mine, ref, c), (arith, c, f)
        for key in ("max_state_difference", "max_estimate_difference"):
            assert f[key], (key, f)
            for c, v in f[key].items():
                assert v == largest(mine, ref, c), (arith, key, c, v, largest(mine, ref, c))
        if arith == "float":
            assert f["signals"] == [] and f["ranges_hold"] is None and f["firmware_range"] is None, f
    q = runs["q31"][1]["fixed_point"]
    assert q["ranges_hold"] is True and q["signals"], q
    no_range_report = {"range_exceeded_steps": 0, "estimate_range_steps": 0, "innovation_range_steps": 0,
                       "command_range_steps": 0, "command_limited": False, "holds": True}
    assert q["firmware_range"] == no_range_report, q  # the firmware's own: no sum saturated
    keys = {(s["key"], s["axis"], s["signal"]) for s in q["signals"]}
    for k in (("position_error_range", "x", "estimate"), ("position_error_range", "y", "measurement"),
              ("velocity_error_range", "vx", "estimate"), ("command_range", "y", "command"),
              ("disturbance_range", "x", "disturbance estimate")):
        assert k in keys, (k, keys)
    for s in q["signals"]:
        assert s["holds"] and s["max_abs"] <= s["declared"] and s["samples_at_limit"] == 0, s
        frac = 30 if s["signal"] in ("measurement", "command") else 29
        assert s["limit"] == (2**31 - 1) * 2.0**-frac * s["declared"], s
    # --every: the same metrics.json, the CSV's rows those of the full run.
    d = fresh("fp-q31-every")
    expect(run(path, "--out", d, "--method", "own", "--arith", "q31", "--every", "7"), 0)
    assert files(d)["metrics.json"] == files(runs["q31"][0])["metrics.json"], "--every 7 changes metrics.json"
    full = open(os.path.join(runs["q31"][0], "observer-lqr-dob.csv")).read().splitlines()
    thin = open(os.path.join(d, "observer-lqr-dob.csv")).read().splitlines()
    assert thin == [full[0]] + [full[1 + k] for k in range(len(full) - 1) if k % 7 == 0 or k == len(full) - 2], \
        "--every 7 rows"

    # Same input (fixed_point.same_input): a second lane of the run's arithmetic given the double run's delivered
    # measurements. Independent check: the double run's golden trace (those exact measurements and flags,
    # docs/trace-format.md) replayed through that lane of the mission's replay program gives the same commands, so
    # the same per-axis maxima to the double commands, exactly.
    import struct

    def commands(text, arith):
        return [[struct.unpack(">d", bytes.fromhex(h))[0] for h in line.split()[4:]]
                for line in text.splitlines() if line.startswith("u ") and line.split()[2] == arith]

    def replayed_difference(program, golden, arith):
        """Per command axis: max_k |c_k (arith lane, replayed) - c_k (double, golden)|."""
        double = commands(open(os.path.join(golden, "observer-lqr-dob-double.expected")).read(), "double")
        r = subprocess.run([program, os.path.join(golden, "observer-lqr-dob-double.trace"), arith],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stderr
        mine = commands(r.stdout, arith)
        assert len(mine) == len(double) > 0, (len(mine), len(double))
        return [max(abs(a[j] - b[j]) for a, b in zip(mine, double)) for j in range(len(double[0]))]

    def check_same_input(f, program, golden, arith, label):
        s = f["same_input"]
        assert "max_state_difference" not in s, s  # the lane flies no plant
        assert list(s["command_difference"]) == list(f["command_difference"]), s
        replayed = replayed_difference(program, golden, arith)
        assert list(s["command_difference"].values()) == replayed, (label, s, replayed)
        assert s["max_command_difference_m_s2"] == max(replayed) > 0.0, (label, s)
        estimate = s["max_estimate_difference"]
        assert list(estimate) == list(f["max_estimate_difference"]), s
        assert all(math.isfinite(v) for v in estimate.values()) and max(estimate.values()) > 0.0, (label, s)
        print("%s same input: command %.6g m/s^2 (closed loop %.6g), of limit %s (closed loop %s), estimate %s"
              % (label, s["max_command_difference_m_s2"], f["max_command_difference_m_s2"],
                 s["max_command_difference_of_limit"], f["max_command_difference_of_limit"], estimate))
        return s

    g = fresh("fp-double-golden")
    expect(run(path, "--out", g, "--method", "own", "--arith", "double", "--golden"), 0)
    # Bounds: 10 x measured (float 3.7e-3, q31 2.8e-4 m/s^2 on commands of ~1e3 m/s^2).
    for arith, bound in (("float", 4e-2), ("q31", 3e-3)):
        s = check_same_input(runs[arith][1]["fixed_point"], EXTRA[2], g, arith, "paper 20 s " + arith)
        assert s["max_command_difference_m_s2"] <= bound and s["max_command_difference_of_limit"] is None, s
    # leo-cubesat over its whole horizon: in q31 the arithmetic alone stays within 0.1 % of the thrusters' limit
    # (closed loop 0.32 %: the loops diverge).
    leo = os.path.join(SOURCE, "missions", "leo-cubesat.toml")
    g = fresh("leo-double-golden")
    expect(run(leo, "--out", g, "--method", "own", "--arith", "double", "--golden"), 0)
    for arith in ("float", "q31"):
        d = fresh("leo-" + arith)
        expect(run(leo, "--out", d, "--method", "own", "--arith", arith), 0)
        f = json.load(open(os.path.join(d, "metrics.json")))["observer-lqr-dob"]["fixed_point"]
        s = check_same_input(f, EXTRA[3], g, arith, "leo-cubesat " + arith)
        assert s["max_command_difference_of_limit"] == s["max_command_difference_m_s2"] / 1.0e-3, s
        if arith == "q31":
            assert s["max_command_difference_of_limit"] <= 1e-3, s
            assert f["ranges_hold"] is True and f["firmware_range"] == dict(no_range_report, command_limited=True), f

    # A copy of leo-cubesat whose command range only just holds the 1e-3 m/s^2 thrusters: -K z saturates at the
    # Q30 limit (2.2e-3) in the transient, the firmware counts it, and the per-axis limit clamps it to the
    # command the exact sum gives: the ranges hold, no warning, the same input still follows double.
    def leo_300s_with(key, value, name):
        """A copy of leo-cubesat, 300 s, with one [firmware] range replaced."""
        with open(leo) as f:
            text = f.read()
        text, count = re.subn(r"(?m)^%s = [^#\n]*" % key, "%s = %s " % (key, value), text)
        assert count == 1, "leo-cubesat.toml declares " + key
        text = re.sub(r"(?m)^horizon = [^#\n]*", "horizon = 300.0 ", text, count=1)
        path = os.path.join(WORK, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    narrow = leo_300s_with("command_range", "[0.0011, 0.0011, 0.0011]", "leo-narrow-command.toml")
    d = fresh("leo-narrow-command-q31")
    r = run(narrow, "--out", d, "--method", "own", "--arith", "q31")
    expect(r, 0)
    assert "warning" not in r.stderr, r.stderr
    f = json.load(open(os.path.join(d, "metrics.json")))["observer-lqr-dob"]["fixed_point"]
    fr = f["firmware_range"]
    assert fr["command_range_steps"] == fr["range_exceeded_steps"] > 0, fr
    assert fr["estimate_range_steps"] == fr["innovation_range_steps"] == 0 and fr["holds"] is True, fr
    assert f["ranges_hold"] is True and f["same_input"]["max_command_difference_of_limit"] <= 1e-3, f
    print("leo narrow command range: %d steps with -K z saturated, same input %.3g of the limit"
          % (fr["command_range_steps"], f["same_input"]["max_command_difference_of_limit"]))

    # A copy of leo-cubesat with a deliberately small disturbance range: the q31 disturbance estimate clamps at
    # its Q29 limit, metrics.json says so, and a warning on stderr names it; the exit status stays 0.
    small = leo_300s_with("disturbance_range", "1.0e-6", "leo-small-range.toml")
    d = fresh("leo-small-q31")
    r = run(small, "--out", d, "--method", "own", "--arith", "q31")
    expect(r, 0, r"hostsim run: warning: observer-lqr-dob q31: firmware\.disturbance_range \(axis [xyz]\) declared 1e-06 "
                 r"m/s\^2, reached [0-9.e-]+ .*: the q31 disturbance estimate saturates \(run hostsim ranges "
                 + re.escape(small) + r" for a proposal\)")
    # ... and the firmware said so itself: its status bit and counters (docs/firmware.md).
    assert re.search(r"hostsim run: warning: observer-lqr-dob q31: the firmware reported range_exceeded in [1-9][0-9]* "
                     r"steps \(a sum of the step saturated; steps by class: estimate [1-9][0-9]*, innovation [0-9]+, "
                     r"command [0-9]+\)", r.stderr), r.stderr
    f = json.load(open(os.path.join(d, "metrics.json")))["observer-lqr-dob"]["fixed_point"]
    assert f["ranges_hold"] is False, f
    fr = f["firmware_range"]
    classes = [fr["estimate_range_steps"], fr["innovation_range_steps"], fr["command_range_steps"]]
    assert fr["estimate_range_steps"] > 0 and max(classes) <= fr["range_exceeded_steps"] <= sum(classes), fr
    assert fr["holds"] is False and fr["command_limited"] is True, fr
    bad = [s for s in f["signals"] if not s["holds"]]
    assert bad and all(s["key"] == "disturbance_range" for s in bad), bad
    assert all(s["samples_at_limit"] > 0 and s["max_abs"] >= s["limit"] - s["declared"] * 2.0**-29 for s in bad), bad
    assert f["max_command_difference_of_limit"] == f["max_command_difference_m_s2"] / 1.0e-3, f  # 1e-3 m/s^2 thrusters
    print("leo small range: command difference %.6g m/s^2 (%.3g of the limit), dhat max %s"
          % (f["max_command_difference_m_s2"], f["max_command_difference_of_limit"], [s["max_abs"] for s in bad]))
    # The same check per Monte Carlo run: runs.csv's ranges_hold, statistics.json's count; --jobs 1 = --jobs 2.
    outs = []
    for jobs in ("1", "2"):
        d = fresh("leo-small-mc-" + jobs)
        r = run(small, "--runs", "4", "--seed", "3", "--arith", "q31", "--method", "observer-lqr-dob", "--jobs", jobs,
                "--out", d, command="montecarlo")
        expect(r, 0, r"hostsim montecarlo: warning: 4 rows whose q31 signals left a declared \[firmware\] range")
        outs.append(files(d))
    assert outs[0] == outs[1], "--jobs 1 and 2 differ"
    rows = outs[0]["runs.csv"].decode().splitlines()
    header = rows[0].split(",")
    assert header[-1] == "ranges_hold", header
    assert [row.split(",")[-1] for row in rows[1:]] == ["0"] * 4, rows
    st = json.loads(outs[0]["statistics.json"])["methods"]["observer-lqr-dob"]["ranges"]
    assert st == {"checked": 4, "not_held": 4, "runs_not_held": [0, 1, 2, 3]}, st
    # The paper mission's campaign in q31: every run's ranges hold; a double campaign checks none.
    d = fresh("fp-mc-q31")
    r = run(path, "--runs", "3", "--seed", "1", "--arith", "q31", "--method", "observer-lqr-dob", "--out", d,
            command="montecarlo")
    expect(r, 0)
    assert "warning" not in r.stderr, r.stderr
    st = json.loads(files(d)["statistics.json"])["methods"]["observer-lqr-dob"]["ranges"]
    assert st == {"checked": 3, "not_held": 0, "runs_not_held": []}, st
elif CASE == "every":
    # --every N: the CSVs hold rows k = 0, N, 2N, ... and the last, byte for byte those of the full CSV; the
    # metrics (metrics.json, the summary table) are those of every sample.
    path = mission("every.toml")
    full = fresh("every-1")
    r_full = run(path, "--out", full, "--method", "all")
    expect(r_full, 0)
    everything = files(full)
    for n in (10, 7, 1000):
        d = fresh("every-%d" % n)
        r = run(path, "--out", d, "--method", "all", "--every", str(n))
        expect(r, 0)
        decimated = files(d)
        assert sorted(decimated) == sorted(everything), sorted(decimated)
        assert decimated["metrics.json"] == everything["metrics.json"], n
        assert r.stdout == r_full.stdout, (n, r.stdout, r_full.stdout)
        for name in [f for f in everything if f.endswith(".csv")]:
            header, *rows = everything[name].splitlines(keepends=True)
            assert len(rows) == 201, len(rows)  # 20 s at 0.1 s, both ends
            kept = sorted(set(range(0, len(rows), n)) | {len(rows) - 1})
            assert decimated[name] == header + b"".join(rows[k] for k in kept), (n, name)
            assert decimated[name].endswith(rows[-1])
    # The golden files hold every step whatever the CSVs keep.
    golden = {}
    for n in ("1", "10"):
        d = fresh("every-golden-" + n)
        expect(run(path, "--out", d, "--method", "lqr", "--golden", "--every", n), 0)
        golden[n] = {k: v for k, v in files(d).items() if not k.endswith(".csv")}
    assert golden["1"] == golden["10"] and "lqr-double.trace" in golden["1"], sorted(golden["10"])
    for bad in ["0", "-3", "x", "", "1.5", "10x", "99999999999999999999"]:
        out = fresh("every-bad")
        r = run(path, "--out", out, "--every", bad)
        expect(r, 2, r"--every: \"%s\": expected an integer N >= 1" % re.escape(bad))
        expect_nothing_written(out)
    out = fresh("every-missing")
    r = run(path, "--out", out, "--every")
    expect(r, 2, r"--every")
    expect_nothing_written(out)
elif CASE == "golden":
    # The golden trace holds exactly what the firmware was given and answered (docs/trace-format.md),
    # checked against the CSV of the same run, a run without faults, and an independent FNV-1a.
    import struct
    path = mission("golden.toml")
    bits = lambda v: struct.unpack("<Q", struct.pack("<d", v))[0]
    value = lambda h: struct.unpack("<d", struct.pack("<Q", int(h, 16)))[0]
    clean, out = fresh("golden-clean"), fresh("golden-out")
    expect(run(path, "--out", clean, "--method", "observer-lqr-dob", "--arith", "float", "--steps", "60", "--golden"), 0)
    faults = "10:nan@0,20-22:drop,30:set=1e12@1,35:inf,36:-inf@1,40:offset=5,45:set=-0@0"
    r = run(path, "--out", out, "--method", "observer-lqr-dob", "--arith", "float", "--steps", "60",
            "--sensor-faults", faults, "--golden")
    expect(r, 0)
    assert sorted(os.listdir(out)) == ["metrics.json", "observer-lqr-dob-float.expected", "observer-lqr-dob-float.trace",
                                       "observer-lqr-dob.csv"], os.listdir(out)
    def load(d):
        trace = open(os.path.join(d, "observer-lqr-dob-float.trace")).read().splitlines()
        expected = open(os.path.join(d, "observer-lqr-dob-float.expected")).read().splitlines()
        with open(os.path.join(d, "observer-lqr-dob.csv")) as f:
            header = f.readline().strip().split(",")
            csv = [dict(zip(header, row.strip().split(","))) for row in f]
        return trace, expected, csv
    trace, expected, csv = load(out)
    trace0, expected0, csv0 = load(clean)
    assert trace[0] == "srpctl-trace 1" and trace[1].startswith("# golden trace: hostsim run golden.toml"), trace[:2]
    m = [line.split() for line in trace if line.startswith("m ")]
    m0 = [line.split() for line in trace0 if line.startswith("m ")]
    u = [line.split() for line in expected if line.startswith("u ")]
    assert len(m) == 60 and len(u) == 60 and len(csv) == 60, (len(m), len(u), len(csv))
    assert m[:10] == m0[:10], "the run before the first fault differs from the clean run"
    assert m[10][2] == "7ff8000000000000" and m[10][3] == m0[10][3]
    assert [row[1] for row in m[19:24]] == ["1", "0", "0", "0", "1"]
    assert all(not math.isnan(value(h)) for row in m[20:23] for h in row[2:]), "a dropped sample keeps the sensor's value"
    # A physical plant's firmware is given the raw position (the guidance arc's plus the measured deviation, to which
    # the faults apply: docs/hostsim.md) and subtracts its own reference: the CSV's ref columns are that arc.
    ref = lambda k, axis: float(csv[k]["ref_%s_m" % axis])
    assert abs(value(m[30][3]) - ref(30, "y") - 1e12) <= 1e-3 and m[35][2:] == ["7ff0000000000000"] * 2
    assert m[36][3] == "fff0000000000000" and value(m[45][2]) == ref(45, "x")
    for k, row in enumerate(m):  # the CSV's meas columns: the measured deviation, nan when flagged invalid
        for i, axis in enumerate("xy"):
            v = value(row[2 + i])
            c = csv[k]["meas_%s_m" % axis]
            if row[1] == "0" or math.isnan(v):
                assert c == "nan", (k, axis, c, v)
            elif math.isinf(v):
                assert float(c) == v, (k, axis, c, v)
            else:  # v = ref + deviation, rounded once to double (ulp 2e-9 m at 1e7 m)
                assert abs(v - ref(k, axis) - float(c)) <= 1e-8 * max(1.0, abs(float(c))) + 4e-9, (k, axis, c, v)
    # The offset against a clean run is exact only while the two runs agree: check it in a run with that fault alone.
    only = fresh("golden-offset")
    expect(run(path, "--out", only, "--method", "observer-lqr-dob", "--arith", "float", "--steps", "60",
               "--sensor-faults", "40:offset=5", "--golden"), 0)
    mo = [line.split() for line in load(only)[0] if line.startswith("m ")]
    assert mo[:40] == m0[:40] and all(abs(value(mo[40][2 + i]) - value(m0[40][2 + i]) - 5.0) <= 4e-9 for i in range(2))
    status = [int(row[3], 16) for row in u]
    expected_rejection = {10: 2, 20: 1, 21: 1, 22: 1, 30: 3, 35: 2, 36: 2}
    for k, row in enumerate(u):
        assert row[:3] == ["u", str(k), "float"], row
        assert status[k] & 0xFF == int(csv[k]["rejection"]) == expected_rejection.get(k, 0), (k, row)
        assert [bits(float(csv[k]["cmd_%s_m_s2" % a])) for a in "xy"] == [int(h, 16) for h in row[4:]], k
    n = expected[-2].split()
    assert n[:2] == ["n", "float"] and n[2] == "60" and n[4:8] == ["3", "3", "1", "0"], n  # steps, invalid, not finite, range, gate
    fnv = 0xCBF29CE484222325
    values = 0
    for row in u:
        for v in [int(h, 16) for h in row[4:]] + [int(row[3], 16)]:
            for b in range(8):
                fnv = ((fnv ^ ((v >> (8 * b)) & 0xFF)) * 0x100000001B3) % 2**64
            values += 1
    for v in map(int, n[2:]):
        for b in range(8):
            fnv = ((fnv ^ ((v >> (8 * b)) & 0xFF)) * 0x100000001B3) % 2**64
        values += 1
    assert expected[-1] == "replay digest %016x values %d" % (fnv, values), expected[-1]
    # Deterministic, and --method all writes one golden pair per firmware method (not open-loop).
    again = fresh("golden-again")
    expect(run(path, "--out", again, "--method", "observer-lqr-dob", "--arith", "float", "--steps", "60",
               "--sensor-faults", faults, "--golden"), 0)
    assert files(again) == files(out)
    every = fresh("golden-all")
    expect(run(path, "--out", every, "--steps", "20", "--golden"), 0)
    traces = sorted(n for n in os.listdir(every) if n.endswith(".trace"))
    assert traces == sorted(["%s-double.trace" % m for m in ["lqr", "observer", "observer-lqr", "observer-lqr-dob", "hinf"]]), traces
elif CASE == "cache":
    # The firmware cache (firmware_module.hpp): a cold run says it compiles and where; a warm one is silent;
    # a corrupt entry (its module's SHA-256 differs) is rebuilt, never loaded; an unwritable cache is exit 1
    # with the directory named, nothing written.
    short = mission("short.toml", [("R = [1.0, 1.0]", "R = [1.5, 1.0]")])
    cache = fresh("cache")
    env = dict(os.environ, SRPCTL_CACHE_DIR=cache)
    args = ["--out", fresh("cache-out"), "--method", "observer-lqr-dob", "--arith", "q31", short]
    r = run(*args, env=env)
    expect(r, 0, r"hostsim: compiling the firmware step of paper \(.*\): " + re.escape(cache) + r"/sil/[0-9a-f]{64}")
    entries = [e for e in os.listdir(os.path.join(cache, "sil")) if not e.startswith(".")]
    assert len(entries) == 1, entries  # no temporary directory left behind
    reference = files(args[1])
    args[1] = fresh("cache-warm")
    r = run(*args, env=env)
    expect(r, 0)
    assert "compiling" not in r.stderr, r.stderr
    assert files(args[1]) == reference
    module = os.path.join(cache, "sil", entries[0], "module.so")
    with open(module, "r+b") as f:  # one byte of the module changed
        f.seek(4096)
        b = f.read(1)
        f.seek(4096)
        f.write(bytes([b[0] ^ 0xFF]))
    args[1] = fresh("cache-corrupt")
    r = run(*args, env=env)
    expect(r, 0, r"the cache entry .* is corrupt \(its module's SHA-256 differs\); rebuilding it")
    assert files(args[1]) == reference
    blocked = os.path.join(WORK, "not-a-directory")
    open(blocked, "w").write("a file where the cache directory would be\n")
    args[1] = fresh("cache-unwritable")
    r = run(*args, env=dict(os.environ, SRPCTL_CACHE_DIR=os.path.join(blocked, "cache")))
    expect(r, 1, r"cannot create the firmware cache " + re.escape(os.path.join(blocked, "cache", "sil")) + r".*SRPCTL_CACHE_DIR")
    expect_nothing_written(args[1])
elif CASE == "firmware":
    # --firmware: the mission's firmware as a user's project builds it (srpctl_add_mission's srpctl_<name>_sil)
    # flies the same bits as the step hostsim compiles; a module of another mission is refused (exit 2).
    paper_module, other_module = EXTRA[:2]
    a, b = fresh("fw-compiled"), fresh("fw-user")
    common = ["--method", "observer-lqr-dob", "--arith", "q31", "--steps", "400", PAPER]
    expect(run("--out", a, *common), 0)
    expect(run("--out", b, "--firmware", paper_module, *common), 0)
    fa, fb = files(a), files(b)
    assert fa["observer-lqr-dob.csv"] == fb["observer-lqr-dob.csv"]
    assert json.loads(fb["metrics.json"])["observer-lqr-dob"]["gains"].startswith("firmware step " + paper_module)
    c = fresh("fw-other")
    r = run("--out", c, "--firmware", other_module, "--firmware-name", "paper", *common)
    expect(r, 2, r"has no srpctl_paper_info\(\)")
    r = run("--out", c, "--firmware", other_module, "--firmware-name", "leo_cubesat", *common)
    expect(r, 2, r"flies other tables than this mission's design: its tables of mission \"leo-cubesat\"")
    expect_nothing_written(c)
    r = run("--out", c, "--firmware", paper_module, "--method", "lqr", PAPER)
    expect(r, 2, r"--firmware flies the mission's own design \(method observer-lqr-dob\), not lqr")
elif CASE == "set":
    # --set KEY=VALUE overrides a key as editing the file does (docs/mission-format.md, "Overriding keys"):
    # the same outputs; a VALUE that is not TOML and a value the loader rejects exit 2 naming the override.
    base = mission("set-base.toml")
    edited = mission("set-edited.toml", [("sample_time = 0.1 ", "sample_time = 0.05 ")])
    a, b, c = fresh("set-a"), fresh("set-b"), fresh("set-c")
    common = ["--method", "observer-lqr-dob"]
    expect(run(base, "--out", a, *common, "--set", "controller.sample_time=0.2", "--set", "controller.sample_time=0.05"), 0)
    expect(run(edited, "--out", b, *common), 0)
    expect(run(base, "--out", c, *common), 0)
    fa, fb, fc = files(a), files(b), files(c)
    assert fa == fb, "--set differs from the edited file: %s" % [n for n in fa if fa[n] != fb.get(n)]
    assert fa != fc, "--set controller.sample_time=0.05 changed nothing"
    d = fresh("set-bad")
    expect(run(base, "--out", d, "--set", "controller.sample_time=abc"),
           2, r"^--set 'controller\.sample_time=abc':1:24: error: <--set>: VALUE is not a TOML value")
    expect(run(base, "--out", d, "--set", "controller.sample_time=-1"),
           2, r"^<--set controller\.sample_time>:1:24: error: controller\.sample_time: is -1")
    expect_nothing_written(d)
else:
    sys.exit("unknown case " + CASE)
