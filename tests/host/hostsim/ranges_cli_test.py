#!/usr/bin/python3
"""hostsim ranges end to end (docs/hostsim.md, "Proposing fixed-point ranges").

  maxima       the evidence printed for every range axis equals, exactly, the largest magnitude computed here
               from the CSV of `hostsim run --method own --arith double` (the signal, the value and the first
               time it is reached), on leo-cubesat and on the explicit example
  covers       gains designed with the proposed ranges and flown in q31 saturate nothing the double run does not
               (no out-of-range rejection, every saturation at the thrusters' limit, the q31 estimate and
               command within a small fraction of the double ones), on leo-cubesat (whose declared
               disturbance_range the q31 disturbance estimate visibly clamps) and on a mission not shipped
               (the paper plant with other injection errors and sample time, no thrust limit)
  flagged      declared ranges the nominal run exceeds are warned about on stderr, naming the key, the declared
               and the seen value; exit 0; --out writes the same fragment as stdout
  bad-input    missing file, bad --margin, --runs without [montecarlo]: exit 2 with the documented message
  montecarlo   with --runs N each maximum is >= the nominal one, and --jobs 1 and --jobs 2 print the same bytes

Usage: ranges_cli_test.py HOSTSIM SOURCE_DIR WORKDIR CASE"""
import csv
import decimal
import math
import os
import re
import subprocess
import sys

import cli_support
from cli_support import expect

HOSTSIM, SOURCE, WORK, CASE = sys.argv[1:5]
LEO = os.path.join(SOURCE, "missions", "leo-cubesat.toml")
PAPER = os.path.join(SOURCE, "missions", "paper.toml")
EXPLICIT = os.path.join(SOURCE, "missions", "explicit-example.toml")
RANGE_KEYS = ("position_error_range", "velocity_error_range", "state_error_range", "output_error_range",
              "command_range", "disturbance_range")


def hostsim(*args):
    return subprocess.run([HOSTSIM, *args], capture_output=True, text=True, timeout=600)


def fresh(name):
    return cli_support.fresh(WORK, name)


def variant(source, name, replace):
    return cli_support.edited_copy(source, WORK, name, replace)


AXIS = re.compile(r"^#   (\S+): seen (\S+) \(([a-z ]+), (nominal run|Monte Carlo run \d+), t = (\S+) s\)")


def fragment(text):
    """{key: {"values": [...], "axes": {axis: (seen, signal, run, t)}}} from the printed fragment."""
    keys, pending = {}, {}
    for line in text.splitlines():
        m = AXIS.match(line)
        if m:
            pending[m.group(1)] = (float(m.group(2)), m.group(3), m.group(4), float(m.group(5)))
            continue
        m = re.match(r"^(\w+) = (.*)$", line)
        if m and m.group(1) in RANGE_KEYS:
            v = m.group(2).strip()
            values = [float(x) for x in v.strip("[]").split(",")]
            keys[m.group(1)] = {"values": values, "text": v, "axes": pending}
            pending = {}
    return keys


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return rows


def largest(rows, column):
    """(max |v|, first t) over the rows, nan cells skipped."""
    best, when = 0.0, 0.0
    for r in rows:
        v = float(r[column])
        if math.isnan(v):
            continue
        if abs(v) > best:
            best, when = abs(v), float(r["t_s"])
    return best, when


def own_run(mission, arith, out, sets=()):
    args = ["run", mission, "--method", "own", "--arith", arith, "--out", out]
    for s in sets:
        args += ["--set", s]
    expect(hostsim(*args), 0)
    (name,) = [n for n in os.listdir(out) if n.endswith(".csv")]
    return read_csv(os.path.join(out, name))


def check_maxima(mission, physical, axes_xyz):
    r = expect(hostsim("ranges", mission, "--runs", "0"), 0)
    keys = fragment(r.stdout)
    rows = own_run(mission, "double", fresh("maxima-" + os.path.basename(mission)))
    cols = rows[0].keys()
    expected = {}  # key -> axis -> list of (signal, column)
    if physical:
        for a in axes_xyz:
            expected.setdefault("position_error_range", {})[a] = [("estimate", a + "hat_m"), ("measurement", "meas_" + a + "_m")]
            expected.setdefault("velocity_error_range", {})["v" + a] = [("estimate", "v" + a + "hat_m_s")]
            expected.setdefault("command_range", {})[a] = [("command", "cmd_" + a + "_m_s2")]
            if "dhat_" + a + "_m_s2" in cols:
                expected.setdefault("disturbance_range", {})[a] = [("disturbance estimate", "dhat_" + a + "_m_s2")]
    else:
        for c in cols:
            m = re.match(r"^x(\d+)hat_u$", c)
            if m:
                expected.setdefault("state_error_range", {})[m.group(1)] = [("estimate", c)]
            m = re.match(r"^meas_(\d+)_u$", c)
            if m:
                expected.setdefault("output_error_range", {})[m.group(1)] = [("measurement", c)]
            m = re.match(r"^cmd_(\d+)_u$", c)
            if m:
                expected.setdefault("command_range", {})[m.group(1)] = [("command", c)]
            m = re.match(r"^dhat_(\d+)_u$", c)
            if m:
                expected.setdefault("disturbance_range", {})[m.group(1)] = [("disturbance estimate", c)]
    if set(expected) != set(keys):
        sys.exit("%s: keys %s, expected %s\n%s" % (mission, sorted(keys), sorted(expected), r.stdout))
    checked = 0
    for key, axes in expected.items():
        if set(axes) != set(keys[key]["axes"]):
            sys.exit("%s: %s axes %s, expected %s" % (mission, key, sorted(keys[key]["axes"]), sorted(axes)))
        for axis, sources in axes.items():
            best = None
            for signal, column in sources:
                v, t = largest(rows, column)
                if best is None or v > best[0]:
                    best = (v, signal, t)
            seen, signal, run, t = keys[key]["axes"][axis]
            if (seen, signal, run, t) != (best[0], best[1], "nominal run", best[2]):
                sys.exit("%s: %s[%s]: reported %r, the CSV gives %r" % (mission, key, axis, (seen, signal, run, t), best))
            # the proposal: 2 x seen rounded up to 2 significant digits
            proposed = keys[key]["values"][list(axes).index(axis)] if len(axes) > 1 else keys[key]["values"][0]
            need = decimal.Decimal(2.0 * seen)  # exact
            up = need.quantize(decimal.Decimal(1).scaleb(need.adjusted() - 1), rounding=decimal.ROUND_CEILING)
            if proposed != float(up):
                sys.exit("%s: %s[%s]: proposed %r for seen %r, expected %s" % (mission, key, axis, proposed, seen, up))
            checked += 1
    print("%s: %d range axes match the CSV exactly" % (os.path.basename(mission), checked))


def sets_from(text):
    return ["firmware.%s=%s" % (k, v["text"]) for k, v in fragment(text).items()]


def check_covers(mission, sets=(), limit=None):
    r = expect(hostsim("ranges", mission, "--runs", "0", *sum((["--set", s] for s in sets), [])), 0)
    proposal = sets_from(r.stdout)
    base = os.path.basename(mission)
    double = own_run(mission, "double", fresh("covers-double-" + base), sets)
    q31 = own_run(mission, "q31", fresh("covers-q31-" + base), list(sets) + proposal)
    cols = [c for c in double[0].keys()]
    if len(double) != len(q31):
        sys.exit("row counts differ")
    out_of_range = sum(1 for r in q31 if r["rejection"] == "3")
    if out_of_range:
        sys.exit("%s: %d q31 measurements out of the proposed range" % (base, out_of_range))
    cmd = [c for c in cols if c.startswith("cmd_")]
    # Saturation: without thruster limits none at all; with them only where the double run saturates too (the
    # limits, not the Q format: the q31 steps flagged are within 1 % of the double's, and never beyond a limit).
    saturated = sum(1 for r in q31 if r["saturated"] != "0")
    saturated_double = sum(1 for r in double if r["saturated"] != "0")
    if limit is None and saturated:
        sys.exit("%s: %d q31 steps saturated with no thruster limit" % (base, saturated))
    if limit is not None:
        if abs(saturated - saturated_double) > 0.01 * saturated_double:
            sys.exit("%s: %d q31 steps saturated, %d in double" % (base, saturated, saturated_double))
        for r in q31:
            for c in cmd:
                if abs(float(r[c])) > limit * (1 + 1e-6):
                    sys.exit("%s: q31 command %s = %s beyond the limit %r" % (base, c, r[c], limit))
    # The q31 loop follows the double one: estimates and commands within 2 % of each signal's largest value.
    report = []
    for c in cols:
        if not (c.startswith("cmd_") or "hat" in c):
            continue
        scale = max(abs(float(r[c])) for r in double)
        diff = max(abs(float(a[c]) - float(b[c])) for a, b in zip(double, q31))
        report.append("%s %.3g of %.3g" % (c, diff, scale))
        if scale > 0 and diff > 0.02 * scale:
            sys.exit("%s: q31 %s differs from double by %.3g, %.3g of its largest %.3g\n%s" %
                     (base, c, diff, diff / scale, scale, "\n".join(proposal)))
    print("%s: proposed %s; saturated steps q31 %d, double %d; largest q31-double differences: %s" %
          (base, " ".join(proposal), saturated, saturated_double, ", ".join(report)))
    return double, q31


if CASE == "maxima":
    check_maxima(LEO, True, ["x", "y", "z"])
    check_maxima(EXPLICIT, False, None)

elif CASE == "covers":
    check_covers(LEO, limit=1.0e-3)
    # The declared ranges do not cover the disturbance estimate: its q31 value clamps near 4 x 1e-5 m/s^2
    # (Q29 of the range), far from the double's (the check above would fail with them).
    # (pinned: another change may widen the shipped mission's range)
    small = ("firmware.disturbance_range=1.0e-5",)
    double = own_run(LEO, "double", fresh("declared-double"), sets=small)
    q31 = own_run(LEO, "q31", fresh("declared-q31"), sets=small)
    dq = max(abs(float(r["dhat_x_m_s2"])) for r in q31)
    dd = max(abs(float(r["dhat_x_m_s2"])) for r in double)
    if not (dq <= 4.0e-5 < dd):
        sys.exit("declared leo-cubesat ranges: q31 dhat_x reaches %r, double %r: expected a clamp at 4e-5" % (dq, dd))
    print("declared leo-cubesat ranges: q31 |dhat_x| <= %.3g, double %.3g" % (dq, dd))
    other = variant(PAPER, "paper-variant.toml", [
        ("sample_time = 0.1 ", "sample_time = 0.2 "),
        ("meco_velocity = [7800.0, 0.0]", "injection_position_error = [30.0, -20.0]\n"
                                          "injection_velocity_error = [0.5, -0.3]"),
        ("horizon = 4000.0", "horizon = 100.0"),
    ])
    check_covers(other, limit=None)

elif CASE == "flagged":
    out = os.path.join(fresh("flagged"), "firmware.toml")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    r = expect(hostsim("ranges", LEO, "--runs", "0", "--set", "firmware.command_range=1.0e-5",
                       "--set", "firmware.disturbance_range=1.0e-5",
                       "--set", "firmware.velocity_error_range=[1.0, 1.0e-4, 1.0]", "--out", out), 0)
    with open(out) as f:
        if f.read() != r.stdout:
            sys.exit("--out differs from stdout")
    keys = fragment(r.stdout)
    for key, axis, declared in (("disturbance_range", "x", "1e-05"), ("command_range", "x", "1e-05"),
                                ("velocity_error_range", "vy", "0.0001")):
        seen = keys[key]["axes"][axis][0]
        pattern = r"hostsim ranges: warning: firmware\.%s: declared %s m/s(\^2)? \(axis %s\), the nominal run reaches %.6g" % (
            key, re.escape(declared), axis, seen)
        if not re.search(pattern, r.stderr):
            sys.exit("no warning %r in:\n%s" % (pattern, r.stderr))
    if "position_error_range" in r.stderr or "velocity_error_range: declared 1 " in r.stderr:
        sys.exit("a range that holds is flagged:\n" + r.stderr)
    if "too small, the nominal run exceeds it" not in r.stdout or "holds" not in r.stdout:
        sys.exit("the fragment does not say which declared ranges hold:\n" + r.stdout)
    # The proposal pasted back: no warning.
    r2 = expect(hostsim("ranges", LEO, "--runs", "0", *sum((["--set", s] for s in sets_from(r.stdout)), [])), 0)
    if "warning" in r2.stderr:
        sys.exit("the proposed ranges are flagged:\n" + r2.stderr)
    print(r.stderr)

elif CASE == "bad-input":
    missing = os.path.join(WORK, "no-such-mission.toml")
    expect(hostsim("ranges", missing), 2, r"^" + re.escape(missing) + r":0:0: error: ")
    for margin in ("1", "0.5", "x", "nan", "inf", ""):
        expect(hostsim("ranges", LEO, "--runs", "0", "--margin", margin), 2, r"^hostsim ranges: error: --margin: ")
    expect(hostsim("ranges", EXPLICIT, "--runs", "5"), 2,
           r"^hostsim ranges: error: --runs: 5: the mission has no \[montecarlo\] section")
    expect(hostsim("ranges", LEO, "--runs", "-1"), 2, r"^hostsim ranges: error: --runs: -1: expected")
    expect(hostsim("ranges", LEO, "--seed", "-3"), 2, r"^hostsim ranges: error: --seed: ")
    expect(hostsim("ranges", LEO, "--set", "firmware.command_range=-1.0"), 2, r"<--set firmware\.command_range>:1:\d+: error: ")
    # nothing written on failure
    out = os.path.join(fresh("bad"), "firmware.toml")
    expect(hostsim("ranges", EXPLICIT, "--runs", "5", "--out", out), 2)
    if os.path.exists(out):
        sys.exit("--out written on failure")
    # the explicit example has no [montecarlo]: the nominal run only, by default
    r = expect(hostsim("ranges", EXPLICIT), 0)
    if "Monte Carlo" in r.stdout:
        sys.exit("a campaign without [montecarlo]:\n" + r.stdout)

elif CASE == "montecarlo":
    short = ["--set", "scenario.horizon=600.0"]
    nominal = fragment(expect(hostsim("ranges", LEO, "--runs", "0", *short), 0).stdout)
    one = expect(hostsim("ranges", LEO, "--runs", "12", "--seed", "7", "--jobs", "1", *short), 0)
    two = expect(hostsim("ranges", LEO, "--runs", "12", "--seed", "7", "--jobs", "2", *short), 0)
    if one.stdout != two.stdout:
        sys.exit("--jobs 1 and --jobs 2 differ:\n%s\n---\n%s" % (one.stdout, two.stdout))
    campaign = fragment(one.stdout)
    grown = 0
    for key, v in nominal.items():
        for axis, (seen, *_rest) in v["axes"].items():
            mc = campaign[key]["axes"][axis]
            if mc[0] < seen:
                sys.exit("%s[%s]: campaign max %r below the nominal %r" % (key, axis, mc[0], seen))
            if mc[2] != "nominal run":
                grown += 1
    if "12 Monte Carlo runs (seed 7" not in one.stdout:
        sys.exit("the campaign is not described:\n" + one.stdout)
    if grown == 0:
        sys.exit("no maximum comes from a Monte Carlo run:\n" + one.stdout)
    print("%d of the maxima come from Monte Carlo runs" % grown)

else:
    sys.exit("unknown case " + CASE)
