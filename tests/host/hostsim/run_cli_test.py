#!/usr/bin/python3
"""hostsim run end to end: bad input exits 2 with FILE:LINE:COL messages and writes nothing, an
infeasible method exits 3 and writes nothing, two runs are byte-identical, the outputs have the
documented shape. Usage: run_cli_test.py HOSTSIM SOURCE_DIR WORKDIR CASE"""
import json
import os
import re
import shutil
import subprocess
import sys

HOSTSIM, SOURCE, WORK, CASE = sys.argv[1:5]
PAPER = os.path.join(SOURCE, "missions", "paper.toml")


def run(*args):
    return subprocess.run([HOSTSIM, "run", *args], capture_output=True, text=True, timeout=120)


def fresh(name):
    path = os.path.join(WORK, name)
    shutil.rmtree(path, ignore_errors=True)
    return path


def mission(name, replace=None):
    with open(PAPER) as f:
        text = f.read()
    text = text.replace("horizon = 4000.0", "horizon = 20.0")
    for old, new in (replace or []):
        assert old in text, old
        text = text.replace(old, new)
    os.makedirs(WORK, exist_ok=True)
    path = os.path.join(WORK, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def expect(result, status, pattern=None):
    if result.returncode != status:
        sys.exit("expected exit %d, got %d\nstdout: %s\nstderr: %s" % (status, result.returncode, result.stdout, result.stderr))
    if pattern and not re.search(pattern, result.stderr):
        sys.exit("stderr does not match %r:\n%s" % (pattern, result.stderr))


def expect_nothing_written(out):
    if os.path.exists(out) and os.listdir(out):
        sys.exit("files written on failure: %s" % os.listdir(out))


def files(out):
    return {n: open(os.path.join(out, n), "rb").read() for n in sorted(os.listdir(out))}


if CASE == "bad-input":
    short = mission("short.toml")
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
        (["--out", "x", "--arith", "q31", short], r"q31: this mission file \(sha256 [0-9a-f]{64}\) is not one whose q31 tables are compiled in"),
        (["--out", "x", "--arith", "q31", "--method", "lqr", PAPER], r"method lqr has no q31 tables"),
    ]
    for args, pattern in cases:
        out = fresh("bad-out")
        args = [out if a == "x" else a for a in args]
        r = run(*args)
        expect(r, 2, pattern)
        expect_nothing_written(out)
    r = subprocess.run([HOSTSIM, "run", short], capture_output=True, text=True)  # --out missing
    expect(r, 2)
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
    assert metrics["observer-lqr-dob"]["gains"].startswith("compiled-in"), metrics["observer-lqr-dob"]
    assert "lqr" in metrics["unavailable"]
else:
    sys.exit("unknown case " + CASE)
