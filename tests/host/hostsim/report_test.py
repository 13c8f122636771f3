#!/usr/bin/python3
"""hostsim report end to end: the paper mission (200 s horizon, the paper's short run) designed, flown by
every method and reported with the 24 h SRP drift of missions/srp-drift-24h.toml and a small campaign; the page is self-contained (no external reference) and, opened in headless
Chromium, shows every figure with a size and every table. Usage:
    report_test.py GAINGEN HOSTSIM SOURCE_DIR WORKDIR"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

GAINGEN, HOSTSIM, SOURCE, WORK = sys.argv[1:5]
CHROMIUM = "/usr/bin/chromium"


def check(cond, what):
    if not cond:
        print(f"FAIL: {what}", file=sys.stderr)
        sys.exit(1)


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    with open(os.path.join(SOURCE, "missions", "paper.toml")) as f:
        text = f.read()
    check("horizon = 4000.0" in text, "paper.toml states a 4000 s horizon")
    mission = os.path.join(WORK, "paper-200s.toml")
    with open(mission, "w") as f:
        f.write(text.replace("horizon = 4000.0", "horizon = 200.0"))
    out = os.path.join(WORK, "out")
    drift = os.path.join(WORK, "drift")
    campaign = os.path.join(WORK, "campaign")
    for cmd in ([GAINGEN, "design", mission, "--out", os.path.join(out, "gains"), "--quiet"],
                [HOSTSIM, "run", mission, "--out", out, "--method", "all"],
                [HOSTSIM, "run", os.path.join(SOURCE, "missions", "srp-drift-24h.toml"), "--out", drift,
                 "--method", "open-loop"],
                [HOSTSIM, "montecarlo", mission, "--runs", "8", "--seed", "1", "--out", campaign],
                [HOSTSIM, "report", out, "--drift", drift, "--montecarlo", campaign]):
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
        check(r.returncode == 0, f"{' '.join(cmd)} exited {r.returncode}: {r.stderr}")
    page_path = os.path.join(out, "report.html")
    with open(page_path) as f:
        page = f.read()
    figures = re.findall(r'<figure data-figure="([^"]+)">', page)
    # Design figures (poles, disturbance step, three Nyquist, sigma), run figures (trajectory, error,
    # estimation error, commands) and the paper's figure 1 (24 h of SRP drift).
    for name in ("pole_map", "disturbance_step", "nyquist_lqr-continuous", "nyquist_observer-lqr", "sigma",
                 "trajectory", "position_error", "estimation_error", "control_inputs", "srp_drift_24h", "orbital_plane",
                 "states_observer-lqr", "montecarlo_dispersion"):
        check(name in figures, f"figure {name} in the page")
        for ext in ("png", "svg"):
            check(os.path.getsize(os.path.join(out, "figures", f"{name}.{ext}")) > 1000, f"{name}.{ext} written")
    for heading in ("Closed-loop eigenvalues", "Stability margins", "Metrics", "Monte Carlo campaign"):
        check(heading in page, f"table '{heading}' in the page")
    for method in ("open-loop", "lqr", "observer-lqr", "observer-lqr-dob", "hinf"):
        check(f"<td>{method}</td>" in page, f"method {method} in the metrics table")
    # Self-contained: nothing to fetch (links to the figure files beside it are not loads).
    check(not re.search(r'(src|href)="(https?:)?//', page), "no network reference")
    check(not re.search(r'<(img|script|link)[^>]+(src|href)=', page), "no external image, script or style")

    with tempfile.TemporaryDirectory() as profile:
        r = subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                            "--no-first-run", "--disable-background-networking", "--disable-component-update",
                            "--disable-sync", f"--user-data-dir={profile}", "--window-size=1200,900",
                            "--dump-dom", "file://" + os.path.abspath(page_path)],
                           capture_output=True, text=True, timeout=120)
    check(r.returncode == 0, f"chromium exited {r.returncode}: {r.stderr[-2000:]}")
    body = re.search(r'<body[^>]*data-figures="(\d+)"[^>]*data-figures-broken="([^"]*)"', r.stdout)
    check(body is not None, "the page's check script ran in the browser")
    check(int(body.group(1)) == len(figures), f"browser saw {body.group(1)} figures, the page has {len(figures)}")
    check(body.group(2) == "", f"figures without a rendered size: {body.group(2)}")
    print(f"report: {len(figures)} figures rendered in Chromium, none broken")


if __name__ == "__main__":
    main()
