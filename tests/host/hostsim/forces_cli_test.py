#!/usr/bin/python3
"""`hostsim run` under `[forces]` end to end (docs/force-models.md, "In a mission"; docs/hostsim.md):

  every-method   missions/leo-orbit-raise.toml flown by every method under the full force model: metrics.json's
                 `truth` lists the epoch and each force with its parameters in the file's order, the corrected
                 reference lands within 1e-6 m of the target while the Lambert arc flown under the forces misses by
                 kilometres, every closed loop lands within 5 m (the truth's 2 m GNSS noise, 5e-4 m/s^2 thrusters)
                 and design.json names the truth's forces; the report's truth table shows them
  bad-input      a truncated gravity file exits 2 with `FILE: error: forces: ...`, a MECO below the atmosphere's
                 floor exits 1 with `FILE: error: truth: re-entry: ...`, and neither writes anything
  campaign-reentry  a Monte Carlo run whose dispersed orbit re-enters fails with the re-entry as its reason
  user-mission   a mission srpctl does not ship (gaingen init's GEO template with [forces]) on the corrected and the
                 Kepler reference

   forces_cli_test.py HOSTSIM GAINGEN SOURCE_DIR WORK CASE"""
import json
import os
import subprocess
import sys

from cli_support import edited_copy, expect, fresh

hostsim, gaingen, source, work, case = sys.argv[1:6]
MISSION = os.path.join(source, "missions", "leo-orbit-raise.toml")
FORCES = ["field", "drag", "sun", "moon", "srp"]
CONTROLLED = ["lqr", "observer-lqr", "observer-lqr-dob", "hinf"]


def run(mission, out, *extra):
    return subprocess.run([hostsim, "run", mission, "--out", out, *extra], capture_output=True, text=True)


if case == "every-method":
    out = fresh(work, "run")
    expect(run(MISSION, out, "--method", "all"), 0)
    with open(os.path.join(out, "metrics.json")) as f:
        metrics = json.load(f)
    truth = metrics["truth"]
    assert truth["model"] == "encke", truth
    assert truth["epoch"] == "2026-06-21T06:00:00Z", truth
    assert [f["name"] for f in truth["forces"]] == FORCES, truth["forces"]
    field = truth["forces"][0]
    assert field["degree"] == 20 and field["order"] == 20, field
    assert truth["forces"][1]["atmosphere"] == "harris-priester", truth["forces"][1]
    assert truth["forces"][4]["shadow"] == "conical", truth["forces"][4]
    # GGM03S's GM against the mission's mu (the design's): -3e5 m^3/s^2.
    assert abs(truth["central_gm_difference_m3_s2"] - (3.986004415e14 - 3.986004418e14)) < 1.0, truth
    g = truth["guidance"]
    assert truth["guidance_reference"] == "corrected", truth
    assert g["reference_miss_m"] < 1e-6 and g["lambert_open_loop_miss_m"] > 1e3 and g["iterations"] >= 1, g
    for method in CONTROLLED:
        m = metrics[method]
        assert m["landing_miss_m"] < 5.0, (method, m["landing_miss_m"])
        assert m["integrator"]["method"] == "dormand-prince 5(4)", m["integrator"]
    # Uncontrolled, the injection errors alone carry it far off the arc.
    assert metrics["open-loop"]["landing_miss_m"] > 50.0, metrics["open-loop"]
    design_out = fresh(work, "gains")
    expect(subprocess.run([gaingen, "design", MISSION, "--out", design_out], capture_output=True, text=True), 0)
    with open(os.path.join(design_out, "design.json")) as f:
        mission = json.load(f)["mission"]
    assert mission["truth_forces"] == FORCES and mission["guidance_reference"] == "corrected", mission
    assert mission["epoch"] == "2026-06-21T06:00:00Z", mission
    # The report's truth table (its figures are hostsim.report.renders_in_chromium's) shows the truth the run flew
    # and each method's landing miss.
    sys.path.insert(0, os.path.join(source, "hostsim", "report"))
    import make_report
    page = make_report.truth_table(truth, {k: v for k, v in metrics.items() if k not in ("unavailable", "truth")})
    assert "<h2>Truth model</h2>" in page and "harris-priester" in page and "landing miss" in page, page
elif case == "bad-input":
    # A gravity file cut in the middle of its coefficient table.
    with open(os.path.join(source, "data", "gravity", "GGM03S-degree20.txt")) as f:
        lines = f.read().splitlines(True)
    os.makedirs(work, exist_ok=True)
    truncated = os.path.join(work, "truncated.txt")
    with open(truncated, "w") as f:
        f.writelines(lines[: len(lines) // 2])
    mission = edited_copy(MISSION, work, "truncated.toml",
                          [("order = 20\n", "order = 20\ngravity_file = \"truncated.txt\"\n")])
    out = fresh(work, "out-truncated")
    r = expect(run(mission, out, "--method", "lqr"), 2, r"^" + mission.replace(".", r"\.") + r": error: forces: ")
    assert not os.path.exists(out), os.listdir(out)
    # MECO at 90 km, below Harris-Priester's 100 km floor (the target unchanged: the arc dives from there).
    low = edited_copy(MISSION, work, "low.toml",
                      [("meco_position = [5887359.340406933, 3399068.5, 0.0]",
                        "meco_position = [5601291.6, 3233906.0, 0.0]")])
    out = fresh(work, "out-low")
    expect(run(low, out, "--method", "lqr"), 1, r"^" + low.replace(".", r"\.") + r": error: truth: re-entry: ")
    assert not os.path.exists(out), os.listdir(out)
elif case == "campaign-reentry":
    # Injection velocity errors of 1.5 km/s (1 sigma) over 400 s: run 0 of seed 3 dives below 100 km and fails
    # with the re-entry as its reason; the campaign goes on and says so in statistics.json.
    out = fresh(work, "mc")
    expect(subprocess.run([hostsim, "montecarlo", MISSION, "--runs", "6", "--seed", "3", "--method", "lqr",
                           "--set", "scenario.horizon=400.0", "--set", "montecarlo.injection_velocity_sigma=1500.0",
                           "--out", out], capture_output=True, text=True), 0)
    with open(os.path.join(out, "runs.csv")) as f:
        rows = [line.split(",") for line in f.read().splitlines()[1:]]
    failed = [r for r in rows if r[2] == "failed"]
    assert failed and all(r[3].startswith("re-entry: ") for r in failed), failed
    assert any(r[2] == "ok" for r in rows), rows
    with open(os.path.join(out, "statistics.json")) as f:
        stats = json.load(f)["methods"]["lqr"]
    assert stats["status"]["failed"] == len(failed), stats["status"]
    assert all(f["reason"].startswith("re-entry: ") for f in stats["failed"]), stats["failed"]
elif case == "user-mission":
    # A mission srpctl does not ship: `gaingen init --template geo` given an epoch and [forces] (an 8 x 8 field, the
    # Sun and the Moon, SRP with the conical shadow of the Earth and the Moon). On the corrected reference its own
    # design lands within 10 m; on the Lambert arc, which misses by kilometres under these forces, it lands worse.
    mission = os.path.join(work, "my-geo.toml")
    os.makedirs(work, exist_ok=True)
    if os.path.exists(mission):
        os.remove(mission)
    expect(subprocess.run([gaingen, "init", mission, "--template", "geo"], capture_output=True, text=True), 0)
    with open(mission) as f:
        text = f.read()
    lines = [line for line in text.splitlines(True) if not line.startswith("sun_direction = ")]
    text = "".join(lines)
    for old, new in (('name = "my-geo"', 'name = "my-geo"\nepoch = "2027-03-01T00:00:00Z"'),
                     ('shadow = "cylindrical"', 'shadow = "conical"'),
                     ("time_of_flight = 21600.0", 'time_of_flight = 21600.0\nreference = "corrected"')):
        assert old in text, old
        text = text.replace(old, new, 1)
    text += '\n[forces]\nmodels = ["field", "sun", "moon", "srp"]\ndegree = 8\nmoon_shadow = true\n'
    with open(mission, "w") as f:
        f.write(text)
    misses = {}
    for reference in ("corrected", "kepler"):
        out = fresh(work, "run-" + reference)
        expect(run(mission, out, "--method", "own", "--set", 'guidance.reference="%s"' % reference), 0)
        with open(os.path.join(out, "metrics.json")) as f:
            metrics = json.load(f)
        g = metrics["truth"]["guidance"]
        assert g["lambert_open_loop_miss_m"] > 1e3, g
        (method,) = [k for k in metrics if k not in ("unavailable", "truth")]
        misses[reference] = metrics[method]["landing_miss_m"]
        if reference == "corrected":
            assert g["reference_miss_m"] < 1e-6 and g["iterations"] >= 1, g
    assert misses["corrected"] < 10.0 and misses["kepler"] > 2.0 * misses["corrected"], misses
else:
    sys.exit("unknown case " + case)
print("ok", case)
