#!/usr/bin/python3
"""`hostsim lambert` end to end (docs/design.md 2.4 and 4): the public vectors through the command line, the
JSON shape, and the exit status of each kind of bad request.
   lambert_cli_test.py HOSTSIM CASE"""
import json
import math
import subprocess
import sys

hostsim, case = sys.argv[1], sys.argv[2]


def run(*args):
    p = subprocess.run([hostsim, "lambert", *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def close(a, b, rel):
    return all(abs(x - y) <= rel * max(abs(y), 1e-300) for x, y in zip(a, b)) and len(a) == len(b)


def solutions(*args):
    status, out, err = run(*args)
    assert status == 0, f"exit {status}: {err}"
    doc = json.loads(out)
    for s in doc["solutions"]:
        assert all(math.isfinite(v) for v in s["v1"] + s["v2"]), s
    return doc["solutions"]


if case == "vallado-7-5":  # km, s; the published 10 significant digits
    s = solutions("--mu", "398600.4418", "--r1", "15945.34,0", "--r2", "12214.83899,10249.46731", "--tof", "4560")
    assert len(s) == 1 and s[0]["revs"] == 0 and s[0]["branch"] is None
    assert close(s[0]["v1"], [2.058913354, 2.915964352], 1e-9), s
    assert close(s[0]["v2"], [-3.451564845, 0.910314248], 1e-9), s
elif case == "curtis-5-2":  # refined values of docs/design.md 4
    s = solutions("--mu", "398600.4418", "--r1", "5000,10000,2100", "--r2", "-14600,2500,7000", "--tof", "3600")
    assert close(s[0]["v1"], [-5.992495020, 1.925366714, 3.245638050], 1e-9), s
    assert close(s[0]["v2"], [-3.312458503, -4.196619008, -0.385289060], 1e-9), s
elif case == "retrograde-quarter":  # mu = 1, three quarters of a circle the long way round
    s = solutions("--mu", "1", "--r1", "1,0,0", "--r2", "0,1,0", "--tof", repr(1.5 * math.pi), "--retrograde")
    assert all(abs(a - b) <= 1e-12 for a, b in zip(s[0]["v1"], [0, -1, 0])), s
    assert all(abs(a - b) <= 1e-12 for a, b in zip(s[0]["v2"], [1, 0, 0])), s
elif case == "multi-revolution":
    s = solutions("--mu", "1", "--r1", "1,0", "--r2", "0,1.5", "--tof", "40", "--revs", "2")
    assert [(x["revs"], x["branch"]) for x in s] == [(0, None), (1, "low"), (1, "high"), (2, "low"), (2, "high")], s
elif case == "bad-input":
    for args in (["--r1", "1,0", "--r2", "-1,0", "--tof", "3"],          # 180 degrees: plane undefined
                 ["--r1", "1,0", "--r2", "2,0", "--tof", "3"],           # 0 degrees
                 ["--r1", "1,0", "--r2", "0,1", "--tof", "0"],           # tof = 0
                 ["--r1", "1,0", "--r2", "0,1", "--tof", "-1"],          # tof < 0
                 ["--r1", "0,0", "--r2", "0,1", "--tof", "1"],           # |r1| = 0
                 ["--r1", "1,0,0,0", "--r2", "0,1,0,0", "--tof", "1"],   # 4 components
                 ["--r1", "nan,0", "--r2", "0,1", "--tof", "1"],         # NaN
                 ["--r1", "1,0", "--r2", "0,1,0", "--tof", "1"]):        # mixed dimensions
        status, out, err = run("--mu", "1", *args)
        assert status == 2 and out == "" and "error:" in err, (args, status, out, err)
elif case == "infeasible-revolutions":
    status, out, err = run("--mu", "1", "--r1", "1,0", "--r2", "0,1", "--tof", "3", "--revs", "5")
    assert status == 3 and out == "" and "infeasible" in err, (status, out, err)
else:
    sys.exit(f"unknown case {case}")
print(case, "ok")
