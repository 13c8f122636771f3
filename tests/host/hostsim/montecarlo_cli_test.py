#!/usr/bin/python3
"""hostsim montecarlo / merge end to end on a 20 s copy of the paper mission with dispersions (and, for
jobs, leo-cubesat as shipped):
sharded + merged == unsharded and 1 job == 2 jobs byte for byte, a run re-run alone reproduces its rows,
the GNU parallel path gives the same bytes, statistics.json agrees with numpy on runs.csv, failed runs are
counted and listed, bad input exits 2 and writes nothing; over the HIL link (--hil host, the shipped paper
mission: the peer image's tables are generated from that file) the rows are those of software in the loop,
byte for byte, and a link that fails for good makes every run link_lost, counted and listed.
At the limits (docs/montecarlo.md, "Killed, interrupted, out of space"): a file over RLIMIT_FSIZE fails with its
name and errno and leaves nothing; SIGTERM/SIGINT stop between runs with exit 128+N and nothing written; a SIGKILL
while the outputs are renamed (strace's fault injection) leaves hidden temporaries that a restart refuses, naming
them, until they are removed; --out holding another campaign is refused, the same campaign rewritten.
Usage: montecarlo_cli_test.py HOSTSIM SOURCE_DIR WORKDIR CASE [HIL_PAPER_IMAGE]"""
import csv
import json
import math
import os
import resource
import shutil
import signal
import subprocess
import sys
import time

HOSTSIM, SOURCE, WORK, CASE = sys.argv[1:5]
HIL_IMAGE = sys.argv[5] if len(sys.argv) > 5 else None
PAPER = os.path.join(SOURCE, "missions", "paper.toml")
FILES = ("runs.csv", "statistics.json", "campaign.json")
RUNS, SEED = 24, 2026

DISPERSIONS = """
[montecarlo]
injection_position_sigma = 100.0
injection_velocity_sigma = 1.0
srp_area_sigma = 0.1
srp_mass_sigma = 0.02
srp_reflectivity_sigma = 0.05
srp_incidence_sigma = 0.01
sensor_bias_sigma = 0.5
thrust_scale_sigma = 0.02
thrust_misalignment_sigma = 0.005
"""


def fresh(name):
    path = os.path.join(WORK, name)
    shutil.rmtree(path, ignore_errors=True)
    return path


def mission(extra=DISPERSIONS, name="paper20.toml"):
    with open(PAPER) as f:
        text = f.read()
    assert "horizon = 4000.0" in text
    text = text.split("\n[montecarlo]")[0]  # the test's own dispersions replace the shipped ones
    text = text.replace("horizon = 4000.0", "horizon = 20.0") + extra
    os.makedirs(WORK, exist_ok=True)
    path = os.path.join(WORK, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def mc(*args, env=None):
    e = dict(os.environ)
    e.pop("SLURM_ARRAY_TASK_ID", None)
    e.pop("SLURM_ARRAY_TASK_COUNT", None)
    e.update(env or {})
    return subprocess.run([HOSTSIM, *args], capture_output=True, text=True, timeout=120, env=e)


def campaign(out, *extra, runs=RUNS, env=None, m=None):
    r = mc("montecarlo", m or mission(), "--runs", str(runs), "--seed", str(SEED), "--out", out, *extra, env=env)
    if r.returncode != 0:
        sys.exit(f"montecarlo {extra} failed ({r.returncode}): {r.stderr}")
    return out


def read(d, f):
    with open(os.path.join(d, f), "rb") as fh:
        return fh.read()


def same(a, b, what):
    for f in FILES:
        if read(a, f) != read(b, f):
            sys.exit(f"{what}: {f} differs between {a} and {b}")


def check_sharded():
    whole = campaign(fresh("whole"), "--jobs", "1")
    shards = [campaign(fresh(f"shard{k}"), "--shard", f"{k}/3", "--jobs", "1") for k in range(3)]
    merged = fresh("merged")
    r = mc("merge", shards[2], shards[0], shards[1], "--out", merged)
    if r.returncode != 0:
        sys.exit(f"merge failed: {r.stderr}")
    same(whole, merged, "3 shards merged vs unsharded")
    # The Slurm array variables select the same shard as --shard.
    slurm = campaign(fresh("slurm1"), "--jobs", "1", env={"SLURM_ARRAY_TASK_ID": "1", "SLURM_ARRAY_TASK_COUNT": "3"})
    same(shards[1], slurm, "SLURM_ARRAY_TASK_ID=1 of 3 vs --shard 1/3")
    rows = read(shards[1], "runs.csv").decode().splitlines()[1:]
    if not rows or any(int(line.split(",")[0]) % 3 != 1 for line in rows):
        sys.exit("shard 1/3 holds runs with index % 3 != 1")


def check_jobs():
    same(campaign(fresh("jobs1"), "--jobs", "1"), campaign(fresh("jobs2"), "--jobs", "2"), "1 job vs 2 jobs")
    # The 3D nonlinear (Encke) truth with noise, dropout, delay and saturation, as shipped.
    leo = os.path.join(SOURCE, "missions", "leo-cubesat.toml")
    one = campaign(fresh("leo1"), "--jobs", "1", runs=8, m=leo)
    same(one, campaign(fresh("leo2"), "--jobs", "2", runs=8, m=leo), "leo-cubesat 1 job vs 2 jobs")
    shards = [campaign(fresh(f"leo-s{k}"), "--shard", f"{k}/2", runs=8, m=leo) for k in range(2)]
    r = mc("merge", *shards, "--out", fresh("leo-merged"))
    if r.returncode != 0:
        sys.exit(f"leo merge failed: {r.stderr}")
    same(one, os.path.join(WORK, "leo-merged"), "leo-cubesat 2 shards merged vs unsharded")


def check_rerun():
    whole = read(campaign(fresh("whole-r"), "--jobs", "2"), "runs.csv").decode().splitlines()
    for k in (0, 13, RUNS - 1):
        alone = read(campaign(fresh(f"alone{k}"), "--shard", f"{k}/{RUNS}"), "runs.csv").decode().splitlines()
        want = [line for line in whole[1:] if line.split(",")[0] == str(k)]
        if alone[0] != whole[0] or alone[1:] != want or len(want) != 3:
            sys.exit(f"run {k} alone:\n{alone[1:]}\nin the campaign:\n{want}")


def check_parallel():
    if shutil.which("parallel") is None:
        sys.exit("GNU parallel not installed (toolchains/install-debian-packages.sh installs Debian's parallel)")
    m = mission()
    base = fresh("gnu")
    os.makedirs(base)
    # The command line of docs/montecarlo.md.
    cmd = (f"parallel --will-cite --halt now,fail=1 -j 2 '{HOSTSIM}' montecarlo '{m}' --runs {RUNS} --seed {SEED} "
           f"--jobs 1 --shard {{}}/4 --out '{base}/shard-{{}}' ::: 0 1 2 3")
    r = subprocess.run(cmd, shell=True, capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        sys.exit(f"parallel failed ({r.returncode}): {r.stderr}")
    r = mc("merge", *[f"{base}/shard-{k}" for k in range(4)], "--out", f"{base}/merged")
    if r.returncode != 0:
        sys.exit(f"merge failed: {r.stderr}")
    same(campaign(fresh("whole-p"), "--jobs", "2"), f"{base}/merged", "GNU parallel 4 shards merged vs unsharded")


def check_statistics():
    import numpy as np
    out = campaign(fresh("stats"))
    stats = json.loads(read(out, "statistics.json"))
    with open(os.path.join(out, "runs.csv")) as f:
        rows = list(csv.DictReader(f))
    metrics = ("terminal_error_m", "rms_error_m", "control_energy", "settling_time_s", "steady_state_error_m",
               "peak_error_m")
    for method, s in stats["methods"].items():
        mine = [r for r in rows if r["method"] == method]
        if s["runs"] != len(mine) or len(mine) != RUNS:
            sys.exit(f"{method}: runs {s['runs']} vs {len(mine)} rows")
        for status in ("ok", "saturated", "diverged", "failed"):
            if s["status"][status] != sum(r["status"] == status for r in mine):
                sys.exit(f"{method}: status count {status} wrong")
        for name in metrics:
            vals = [(int(r["run"]), float(r[name])) for r in mine if r[name] not in ("", "nan", "inf")]
            v = np.array([x for _, x in vals])
            got = s["metrics"][name]
            runs = np.array([k for k, _ in vals])
            want = {"mean": v.mean(), "std": v.std(ddof=1), "p50": np.percentile(v, 50), "p90": np.percentile(v, 90),
                    "p99": np.percentile(v, 99), "three_sigma": 3 * v.std(ddof=1),
                    "mean_plus_three_sigma": v.mean() + 3 * v.std(ddof=1), "worst": v.max()}
            if got["count"] != len(v) or got["missing"] != len(mine) - len(v):
                sys.exit(f"{method} {name}: count {got['count']} vs {len(v)}")
            for key, w in want.items():
                # 1e-12 relative: numpy sums pairwise, hostsim left to right.
                if not math.isclose(got[key], float(w), rel_tol=1e-12, abs_tol=1e-300):
                    sys.exit(f"{method} {name} {key}: {got[key]!r} vs numpy {float(w)!r}")
            if got["worst_run"] != int(runs[np.argmax(v)]):
                sys.exit(f"{method} {name}: worst_run {got['worst_run']} vs {int(runs[np.argmax(v)])}")


def check_failed_listed():
    # A 100 % mass dispersion makes some mass factors negative: those runs fail, counted and listed.
    m = mission(DISPERSIONS.replace("srp_mass_sigma = 0.02", "srp_mass_sigma = 1.0"), "paper20-mass.toml")
    out = campaign(fresh("failed"), m=m)
    with open(os.path.join(out, "runs.csv")) as f:
        rows = list(csv.DictReader(f))
    bad = sorted({int(r["run"]) for r in rows if float(r["srp_mass_factor"]) <= 0})
    if not bad:
        sys.exit("the test mission drew no negative mass factor: choose another sigma or seed")
    stats = json.loads(read(out, "statistics.json"))
    for method, s in stats["methods"].items():
        listed = [e["run"] for e in s["failed"]]
        if listed != bad or s["status"]["failed"] != len(bad) or s["metrics"]["rms_error_m"]["missing"] != len(bad):
            sys.exit(f"{method}: failed runs {listed} (count {s['status']['failed']}), expected {bad}")
        if not all("mass" in e["reason"] for e in s["failed"]):
            sys.exit(f"{method}: failure reasons {s['failed']}")


def check_bad_input():
    m = mission()
    a = campaign(fresh("bad-a"), "--shard", "0/2")
    b = campaign(fresh("bad-b"), "--shard", "1/2", runs=RUNS + 1)
    cases = [
        ("montecarlo", m, "--runs", "0", "--seed", "1"),
        ("montecarlo", m, "--runs", "-3", "--seed", "1"),
        ("montecarlo", m, "--runs", "20000000", "--seed", "1"),
        ("montecarlo", m, "--runs", "5", "--seed", "-1"),
        ("montecarlo", m, "--runs", "5", "--seed", "18446744073709551616"),
        ("montecarlo", m, "--runs", "5", "--seed", "1", "--shard", "3/3"),
        ("montecarlo", m, "--runs", "5", "--seed", "1", "--shard", "1-3"),
        ("montecarlo", m, "--runs", "5", "--seed", "1", "--shard", "1/0"),
        ("montecarlo", m, "--runs", "5", "--seed", "1", "--method", "bogus"),
        ("montecarlo", os.path.join(WORK, "missing.toml"), "--runs", "5", "--seed", "1"),
        ("merge", a, b),   # different campaigns (runs differ)
        ("merge", a, a),   # the same shard twice
        ("merge", a),      # a shard missing
    ]
    for args in cases:
        out = fresh("bad-out")
        r = mc(*args, "--out", out)
        if r.returncode != 2 or "error" not in r.stderr or os.path.exists(out):
            sys.exit(f"{args}: exit {r.returncode}, stderr {r.stderr!r}, output written: {os.path.exists(out)}")
    r = mc("montecarlo", m, "--runs", "5", "--seed", "1", "--out", fresh("bad-out"),
           env={"SLURM_ARRAY_TASK_ID": "4", "SLURM_ARRAY_TASK_COUNT": "2"})
    if r.returncode != 2 or "SLURM" not in r.stderr:
        sys.exit(f"bad SLURM shard: exit {r.returncode}, {r.stderr!r}")
    # A shard count far beyond the directories given is bad input (here its rows belong to another
    # shard), not an allocation of its size (it was std::bad_alloc, exit 1; tests/fuzz/merge_fuzz.cpp).
    huge = fresh("bad-huge-count")
    shutil.copytree(a, huge)
    with open(os.path.join(huge, "campaign.json")) as f:
        fingerprint = json.load(f)
    fingerprint["shard"] = [0, 10**18]
    with open(os.path.join(huge, "campaign.json"), "w") as f:
        json.dump(fingerprint, f)
    r = mc("merge", huge, "--out", fresh("bad-out"))
    if r.returncode != 2 or "/1000000000000000000" not in r.stderr or "bad_alloc" in r.stderr:
        sys.exit(f"merge of a shard of 10^18: exit {r.returncode}, {r.stderr!r}")
    r = mc("merge", a, b, "--out", fresh("bad-out"))
    if "different campaign" not in r.stderr:
        sys.exit(f"merge of different campaigns: unclear message {r.stderr!r}")
    # An arithmetic no name stands for is refused, naming the choices, not read as double.
    quad = fresh("bad-arith")
    shutil.copytree(a, quad)
    with open(os.path.join(quad, "campaign.json")) as f:
        text = f.read()
    with open(os.path.join(quad, "campaign.json"), "w") as f:
        f.write(text.replace('"arithmetic": "double"', '"arithmetic": "quad"'))
    r = mc("merge", quad, b, "--out", fresh("bad-out"))
    if r.returncode != 2 or 'unknown arithmetic "quad"; expected double, float or q31' not in r.stderr:
        sys.exit(f"merge of a campaign of arithmetic quad: exit {r.returncode}, {r.stderr!r}")


def check_hil():
    # Three runs of the shipped paper mission (its own [montecarlo] dispersions, 4000 s) with the firmware
    # in a peer process per run, 2 jobs: runs.csv is the in-process campaign's, byte for byte.
    sil = campaign(fresh("hil-sil"), "--method", "observer-lqr-dob", runs=3, m=PAPER)
    hil = campaign(fresh("hil-hil"), "--hil", "host", "--image", HIL_IMAGE, "--jobs", "2", runs=3, m=PAPER)
    if read(sil, "runs.csv") != read(hil, "runs.csv"):
        sys.exit("--hil host: runs.csv differs from the in-process campaign")
    c = json.loads(read(hil, "campaign.json"))
    if c["firmware"] != "hil host" or c["methods"] != ["observer-lqr-dob"]:
        sys.exit(f"--hil host: campaign.json {c}")
    if json.loads(read(sil, "campaign.json"))["firmware"] != "sil":
        sys.exit("the in-process campaign does not say firmware sil")
    # Another method than the peer's tables, link options without --hil, an unknown target: bad input.
    for args in (("--hil", "host", "--image", HIL_IMAGE, "--method", "lqr"), ("--link-faults", "drop@3"),
                 ("--hil", "pdp11")):
        out = fresh("hil-bad")
        r = mc("montecarlo", PAPER, "--runs", "2", "--seed", "1", "--out", out, *args)
        if r.returncode != 2 or "error" not in r.stderr or os.path.exists(out):
            sys.exit(f"{args}: exit {r.returncode}, stderr {r.stderr!r}, output written: {os.path.exists(out)}")


def check_link_lost():
    # The peer falls silent at sample 100 of every run: each run is link_lost, counted and listed with the
    # reason, without metrics; the campaign itself completes (exit 0).
    out = campaign(fresh("link-lost"), "--hil", "host", "--image", HIL_IMAGE, "--link-faults", "silence@100+100000",
                   "--timeout-ms", "20", "--attempts", "1", "--max-lost", "3", runs=3, m=PAPER)
    with open(os.path.join(out, "runs.csv")) as f:
        rows = list(csv.DictReader(f))
    if [r["status"] for r in rows] != ["link_lost"] * 3 or any(r["rms_error_m"] for r in rows):
        sys.exit(f"link lost: rows {[(r['status'], r['rms_error_m']) for r in rows]}")
    s = json.loads(read(out, "statistics.json"))["methods"]["observer-lqr-dob"]
    if s["status"]["link_lost"] != 3 or [e["run"] for e in s["link_lost"]] != [0, 1, 2]:
        sys.exit(f"link lost: statistics {s['status']} {s['link_lost']}")
    if not all("silent" in e["reason"] for e in s["link_lost"]) or s["metrics"]["rms_error_m"]["missing"] != 3:
        sys.exit(f"link lost: reasons {s['link_lost']}, metrics {s['metrics']['rms_error_m']}")
    # Shards of a link-lost campaign merge back to the same bytes.
    a = campaign(fresh("link-lost-0"), "--hil", "host", "--image", HIL_IMAGE, "--link-faults", "silence@100+100000",
                 "--timeout-ms", "20", "--attempts", "1", "--max-lost", "3", "--shard", "0/2", runs=3, m=PAPER)
    b = campaign(fresh("link-lost-1"), "--hil", "host", "--image", HIL_IMAGE, "--link-faults", "silence@100+100000",
                 "--timeout-ms", "20", "--attempts", "1", "--max-lost", "3", "--shard", "1/2", runs=3, m=PAPER)
    merged = fresh("link-lost-merged")
    r = mc("merge", a, b, "--out", merged)
    if r.returncode != 0:
        sys.exit(f"merge of link-lost shards: {r.stderr}")
    same(out, merged, "link lost, merged shards")


def listing(d):
    return sorted(os.listdir(d)) if os.path.isdir(d) else None


def check_disk_full():
    # RLIMIT_FSIZE (the limit a quota or a full disk imposes, without a mount): the first file over it fails its
    # write with EFBIG, named with its errno; exit 1, and the directory holds none of the files, nor temporaries.
    m = mission()
    want = campaign(fresh("full-want"), m=m)
    sizes = sorted(len(read(want, f)) for f in FILES)
    for limit in (100, sizes[1] - 1, sizes[2] - 1):  # the first file to be staged fails, or a later one
        out = fresh("full")
        r = subprocess.run([HOSTSIM, "montecarlo", m, "--runs", str(RUNS), "--seed", str(SEED), "--out", out],
                           capture_output=True, text=True, timeout=120,
                           preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit)))
        if (r.returncode != 1 or "File too large; nothing written to " + out not in r.stderr
                or listing(out) not in ([], None)):
            sys.exit(f"RLIMIT_FSIZE {limit}: exit {r.returncode}, {r.stderr!r}, left {listing(out)}")
    # hostsim merge likewise.
    out = fresh("full-merge")
    r = subprocess.run([HOSTSIM, "merge", want, "--out", out], capture_output=True, text=True, timeout=120,
                       preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (100, 100)))
    if r.returncode != 1 or "File too large" not in r.stderr or listing(out) not in ([], None):
        sys.exit(f"merge under RLIMIT_FSIZE: exit {r.returncode}, {r.stderr!r}, left {listing(out)}")


def check_interrupted():
    # A campaign far too long to finish, stopped by SIGTERM (Slurm's scancel and time limit) or SIGINT (Ctrl-C)
    # once it is under way: it stops between runs within seconds, says so, exits 128 + the signal, writes nothing.
    m = mission()
    for sig, jobs in ((signal.SIGTERM, "1"), (signal.SIGINT, "2")):
        out = fresh("interrupted")
        p = subprocess.Popen([HOSTSIM, "montecarlo", m, "--runs", "1000000", "--seed", "1", "--jobs", jobs,
                              "--out", out], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        time.sleep(1.5)
        sent = time.monotonic()
        p.send_signal(sig)
        _, err = p.communicate(timeout=60)
        took = time.monotonic() - sent
        name = signal.Signals(sig).name
        said = f"interrupted by {name} after " in err and "of 1000000 runs; nothing written to " + out in err
        if p.returncode != 128 + sig or not said or listing(out) is not None or took > 10:
            sys.exit(f"{name}: exit {p.returncode} after {took:.1f} s, {err!r}, left {listing(out)}")
    # A second SIGTERM while a long run (4*10^7 samples, seconds) is flown to its end ends the process at once.
    out = fresh("interrupted-twice")
    p = subprocess.Popen([HOSTSIM, "montecarlo", PAPER, "--runs", "4", "--seed", "1", "--jobs", "1", "--method", "lqr",
                          "--set", "scenario.horizon=4000000.0", "--out", out], stderr=subprocess.DEVNULL)
    time.sleep(1.0)
    p.send_signal(signal.SIGTERM)
    time.sleep(0.3)
    p.send_signal(signal.SIGTERM)
    p.wait(timeout=60)
    if p.returncode != -signal.SIGTERM or listing(out) is not None:
        sys.exit(f"two SIGTERMs: exit {p.returncode}, left {listing(out)}")


def check_killed():
    m = mission()
    want = campaign(fresh("killed-want"), m=m)
    # SIGKILL while the runs are flown: nothing is on the disk yet; the restart completes, the same bytes.
    out = fresh("killed")
    args = ["montecarlo", m, "--runs", str(RUNS), "--seed", str(SEED), "--jobs", "1", "--out", out]
    p = subprocess.Popen([HOSTSIM, *args[:3], "1000000", *args[4:]])
    time.sleep(1.0)
    p.kill()
    p.wait()
    if listing(out) is not None:
        sys.exit(f"SIGKILL during the runs left {listing(out)}")
    same(want, campaign(out, "--jobs", "1", m=m), "restart after SIGKILL during the runs")
    # SIGKILL at the first and at the second rename of the outputs (all staged and fsynced; none or one in place):
    # only hidden temporaries of the missing files are left, and runs.csv at the second. A restart refuses (exit 2),
    # naming a leftover and saying to remove the directory; once removed, the campaign completes, the same bytes.
    for when, renamed in ((1, []), (2, ["runs.csv"])):
        out = fresh("killed")
        subprocess.run(["strace", "-f", "-qq", "-o", "/dev/null", "-e", "trace=rename,renameat,renameat2", "-e",
                        f"inject=rename,renameat,renameat2:signal=SIGKILL:when={when}", HOSTSIM, *args],
                       capture_output=True, timeout=120)
        left = listing(out)
        temporaries = [f for f in left if f.startswith(".")]
        staged = sorted(t.split(".tmp.")[0][1:] for t in temporaries)  # ".runs.csv.tmp.0123..." -> "runs.csv"
        if [f for f in left if not f.startswith(".")] != renamed or staged != sorted(set(FILES) - set(renamed)):
            sys.exit(f"SIGKILL at rename {when}: left {left}")
        r = mc(*args)
        named = any(os.path.join(out, t) in r.stderr for t in temporaries)
        if (r.returncode != 2 or "a temporary file left by a writer that was killed" not in r.stderr or not named
                or f"remove {out} " not in r.stderr or listing(out) != left):
            sys.exit(f"restart after SIGKILL at rename {when}: exit {r.returncode}, {r.stderr!r}, now {listing(out)}")
        shutil.rmtree(out)
        same(want, campaign(out, "--jobs", "1", m=m), f"restart after SIGKILL at rename {when}, leftovers removed")


def check_out_refused():
    m = mission()
    a = campaign(fresh("refused"), m=m)
    before = {f: read(a, f) for f in FILES}
    # The same campaign again: rewritten, the same bytes.
    campaign(a, "--jobs", "2", m=m)
    if {f: read(a, f) for f in FILES} != before:
        sys.exit("the same campaign rewritten into its directory changed it")
    # Another campaign, another shard: refused, naming campaign.json and what differs; nothing changed.
    for extra, differs in ((("--runs", str(RUNS + 1)), "runs"), (("--runs", str(RUNS), "--shard", "1/2"), "shard"),
                           (("--runs", str(RUNS), "--method", "lqr"), "methods")):
        r = mc("montecarlo", m, "--seed", str(SEED), "--out", a, *extra)
        said = os.path.join(a, "campaign.json") + ": holds another campaign (" + differs in r.stderr
        if r.returncode != 2 or not said or {f: read(a, f) for f in FILES} != before:
            sys.exit(f"{extra} into a complete campaign: exit {r.returncode}, {r.stderr!r}")
    # runs.csv without a campaign.json is not a complete campaign: refused.
    partial = fresh("refused-partial")
    os.makedirs(partial)
    shutil.copy(os.path.join(a, "runs.csv"), partial)
    r = mc("montecarlo", m, "--runs", str(RUNS), "--seed", str(SEED), "--out", partial)
    if r.returncode != 2 or "runs.csv without a campaign.json" not in r.stderr:
        sys.exit(f"runs.csv alone: exit {r.returncode}, {r.stderr!r}")
    # hostsim merge follows the same rule.
    other = campaign(fresh("refused-other"), runs=RUNS + 1, m=m)
    r = mc("merge", other, "--out", a)
    said = "hostsim merge: error: --out " + os.path.join(a, "campaign.json") + ": holds another campaign (runs"
    if r.returncode != 2 or said not in r.stderr or {f: read(a, f) for f in FILES} != before:
        sys.exit(f"merge into another campaign: exit {r.returncode}, {r.stderr!r}")
    r = mc("merge", a, "--out", a)
    if r.returncode != 0 or {f: read(a, f) for f in FILES} != before:
        sys.exit(f"merge of a campaign into its own directory: exit {r.returncode}, {r.stderr!r}")


{"sharded": check_sharded, "jobs": check_jobs, "rerun": check_rerun, "parallel": check_parallel,
 "statistics": check_statistics, "failed-listed": check_failed_listed, "bad-input": check_bad_input,
 "hil": check_hil, "link-lost": check_link_lost, "disk-full": check_disk_full, "interrupted": check_interrupted,
 "killed": check_killed, "out-refused": check_out_refused}[CASE]()
print(f"montecarlo_cli_test {CASE}: ok")
