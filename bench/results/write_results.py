#!/usr/bin/python3
"""Writes docs/results.md from the raw captures of `make bench` (bench/results/captured/).

    write_results.py CAPTURED_DIR OUT.md

Every figure on the page is read from a capture, the program's own output (Google Benchmark JSON, the JSON
the bench scripts write with --json, their standard output, the design.json, metrics.json and
statistics.json of the paper mission), and every derived number (ratios, rates, met / not met against a
goal) is computed here, never typed. One function per section, each reading one capture; a missing capture
gives a section that says so. The output depends on the captures only (no clock), so that the CTest
docs.results_generated can regenerate the page and compare it with the committed one.
Standard library only.
"""
import json
import os
import re
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

# The project's goals, each where the project states it (the numbers are the goals, not measurements).
# The project's performance goals, stated here once (the pages that discuss them refer to docs/results.md).
GOAL_GAINGEN_OCTAVE = 10.0  # gaingen design against Octave doing the same design: ratio of the medians >= 10
GOAL_HOSTSIM_SCIPY = 100.0  # hostsim run against scipy simulating the same loops: >= 100x per method, outputs included
GOAL_MONTECARLO_RUNS_S = 100.0  # Monte Carlo on 2 cores: >= 100 runs/s (paper mission, 4000 s, three methods a run)
GOAL_STEP_INSTRUCTIONS = 300  # Cortex-M4F: <= 300 instructions per step (in step)
GOAL_FLASH_B = 2048  # Cortex-M4F: <= 2 KiB flash for step plus tables
GOAL_RAM_B = 256  # Cortex-M4F: <= 256 B RAM, controller and step stack
GOAL_MAKE_TEST_S = 15 * 60  # make test on a fresh clone with the packages present: <= 15 min
GOAL_ARITHMETICS = ("float", "q31")  # the arithmetics the firmware goals are for (docs/firmware.md)

SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


# ---- formatting ----

def num(x, digits=3):
    """x to `digits` significant digits; a·10ⁿ outside [10⁻³, 10⁶)."""
    if x is None:
        return "—"
    if isinstance(x, int) and not isinstance(x, bool):
        return str(x)
    if x == 0:
        return "0"
    if 1e-3 <= abs(x) < 1e6:
        text = "%.*g" % (digits, x)
        if "e" in text:  # %g chose the exponent near the upper end
            text = "%.0f" % x
    else:
        mantissa, exponent = ("%.*e" % (digits - 1, x)).split("e")
        text = "%s·10%s" % (mantissa, str(int(exponent)).translate(SUPERSCRIPT))
    return text.replace("-", "−", 1) if text.startswith("-") else text


def seconds(x, digits=3):
    """A duration in seconds, in the unit that suits it."""
    if x is None:
        return "—"
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6)):
        if abs(x) >= scale:
            return "%s %s" % (num(x / scale, digits), unit)
    return "%s ns" % num(x / 1e-9, digits)


def minutes(x):
    """A wall time of minutes, as `14 m 17 s`."""
    whole = int(round(x))
    return "%d m %02d s" % (whole // 60, whole % 60) if whole >= 60 else "%d s" % whole


def met(ok):
    return "**met**" if ok else "**not met**"


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in header) + " |"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def spread(values, fmt=seconds):
    return "%s / %s / %s" % (fmt(min(values)), fmt(statistics.median(values)), fmt(max(values)))


class Captures:
    """The captured directory: where each capture is, as the page names it, and its content."""

    def __init__(self, directory):
        self.directory = directory
        rel = os.path.relpath(os.path.abspath(directory), ROOT)
        self.shown = directory.rstrip("/") if rel.startswith("..") else rel

    def name(self, file):
        return "`%s/%s`" % (self.shown, file)

    def path(self, file):
        path = os.path.join(self.directory, file)
        return path if os.path.isfile(path) else None

    def json(self, file):
        text = self.text(file)
        return None if text is None else json.loads(text)

    def text(self, file):
        path = self.path(file)
        if path is None:
            return None
        with open(path) as f:
            return f.read()


def provenance(captures, command, file, make="bench"):
    """The command (in `make MAKE`) and the capture; its commit when provenance.json says it was taken at another
    commit than the page's header (some captures taken again since)."""
    text = "Command: `%s` (in `make %s`); capture: %s" % (command, make, captures.name(file))
    own = (captures.json("provenance.json") or {}).get(file)
    header = captures.json("header.json") or {}
    if own and own["commit"] != header.get("commit"):
        tree = "clean" if own["uncommitted_changes"] == 0 else "%d uncommitted changes" % own["uncommitted_changes"]
        text += ", taken again %s UTC at commit `%s` (working tree %s)" % (own["date_utc"], own["commit"], tree)
    return text + "."


def missing(captures, file):
    return "No capture: no `%s` in `%s/` (run `make bench`)." % (file, captures.shown)


def gbench_rows(data):
    """Google Benchmark JSON: name -> row (iterations), (run_name, aggregate) -> row (aggregates)."""
    rows = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate":
            rows[(b["run_name"], b["aggregate_name"])] = b
        else:
            rows[b["name"]] = b
    return rows


def gbench_medians(c, program, file, data, what):
    """A Google Benchmark program run by make bench with 5 repetitions, aggregates only: its medians (run name ->
    row) and the sentence of its provenance, the repetitions and `what` (text after them) and the load."""
    medians = {run: row for (run, agg), row in gbench_rows(data).items() if agg == "median"}
    reps = sorted({row.get("repetitions") for row in medians.values() if row.get("repetitions") is not None})
    text = provenance(c, program + " --benchmark_repetitions=5 --benchmark_report_aggregates_only=true", file)
    return medians, text + " Median CPU time of %s repetitions%s" % (", ".join(str(r) for r in reps), what) + \
        gbench_load(data)


def gbench_load(data):
    """The load average Google Benchmark recorded at the program's start, as a sentence."""
    load = data.get("context", {}).get("load_avg")
    return " Load average at its start: %s." % ", ".join("%.2f" % x for x in load) if load else ""


def cpu_seconds(row):
    return row["cpu_time"] * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[row["time_unit"]]


# ---- sections ----

def section_header(c):
    h = c.json("header.json")
    if h is None:
        return "Capture header: " + missing(c, "header.json")
    tree = "clean" if h["uncommitted_changes"] == 0 else "%d uncommitted changes" % h["uncommitted_changes"]
    load = ", ".join("%.2f" % x for x in h["load_average"])
    return ("Captured %s UTC at commit `%s` (working tree %s, the captures and this page left out), on %d CPUs "
            "(%s), load average %s at the start (%s)." % (h["date_utc"], h["commit"], tree, h["nproc"],
                                                        h["cpu_model"], load, c.name("header.json")))


def section_design(c):
    file = "paper-design.json"
    out = ["## The paper mission's design", ""]
    d = c.json(file)
    if d is None:
        return out + [missing(c, file)]
    out.append(provenance(c, "gaingen design missions/paper.toml --out DIR", file) + " From its design.json.")
    out.append("")

    def matrix(m):
        return "[" + ", ".join("[" + ", ".join(num(x if abs(x) > 1e-12 else 0.0, 8) for x in row) + "]"
                               for row in m) + "]"

    def poles(modes):
        """The upper half-plane poles, each pair once, with its damping and multiplicity."""
        shown = {}
        for p in modes:
            if p["s"][1] >= 0:
                text = "%s ± %si (ζ = %s)" % (num(p["s"][0], 4), num(p["s"][1], 4), num(p["damping"], 4))
                shown[text] = shown.get(text, 0) + 1
        return ", ".join(text + (" ×%d" % n if n > 1 else "") for text, n in shown.items())

    ctl, lqr = d["controller"], d["lqr"]
    rows = [("controller", "`%s`" % ctl["design"]),
            ("discrete LQR K (flown, T = %s s)" % num(d["discrete"]["sample_time"]), matrix(lqr["discrete"]["K"])),
            ("DARE relative residual", num(lqr["discrete"]["residual"], 2)),
            ("disturbance feedback K_d", matrix(ctl["K_disturbance"])),
            ("continuous LQR K", matrix(lqr["continuous"]["K"])),
            ("closed-loop poles s (ζ)", poles(ctl["poles"])),
            ("observer (%s, %s form, disturbance states: %s) poles s" % (d["observer"]["design"], d["observer"]["form"],
                                                                        "yes" if d["observer"]["disturbance"] else "no"),
             ", ".join(num(s, 3) for s in sorted(p["s"][0] for p in d["observer"]["poles"]))),
            ("closed loop's spectral radius (double; q31 quantized)",
             "%s; %s" % (num(d["loop"]["spectral_radius"], 4), num(d["quantization"]["loop_spectral_radius"], 4)))]
    q = d["quantization"]
    rows.append(("q31 formats (fractional bits)",
                 "estimate Q%d, measurements Q%d, commands Q%d, Φ−I Q%d, Γ Q%d, C Q%d, L Q%d, K Q%d" % (
                     q["state_frac_bits"], q["measurement_frac_bits"], q["command_frac_bits"],
                     q["phi_minus_i"]["frac_bits"], q["gamma"]["frac_bits"], q["c"]["frac_bits"],
                     q["l"]["frac_bits"], q["k"]["frac_bits"])))
    out += [table(["quantity", "value"], rows), ""]
    out += ["Loops and margins (design.json `analysis.loops`, loop broken at the plant input, one channel at a time; "
            "the worst channel):", ""]
    rows = []
    for loop in d["analysis"]["loops"]:
        m = loop["margins"]
        channels = m["channels"]
        lower = [ch["gain_margin_lower_db"] for ch in channels if ch["gain_margin_lower_db"] is not None]
        upper = [ch["gain_margin_upper_db"] for ch in channels if ch["gain_margin_upper_db"] is not None]
        gm = "%s … %s dB" % (num(max(lower)) if lower else "−∞", num(min(upper)) if upper else "+∞")
        pm = min(ch["phase_margin_deg"] for ch in channels if ch["phase_margin_deg"] is not None)
        disk = m["disk_balanced"]
        rows.append(("`%s` (%s)" % (loop["method"], loop["domain"]), gm, "%s°" % num(pm),
                     "%s, ±%s°, ±%s dB" % (num(disk["alpha"]), num(disk["phase_deg"]), num(disk["gain_upper_db"])),
                     num(m["disk_return_difference"]["alpha"])))
    out.append(table(["loop", "gain margin", "phase margin", "balanced disk: α, phase, gain",
                      "return-difference disk α"], rows))
    return out


def section_run(c):
    file = "paper-run-metrics.json"
    out = ["## hostsim run, the paper mission, every method", ""]
    m = c.json(file)
    if m is None:
        return out + [missing(c, file)]
    out += [provenance(c, "hostsim run missions/paper.toml --method all --out DIR", file) +
            " From its metrics.json (definitions: docs/hostsim.md).", ""]
    rows = []
    for method, r in m.items():
        if method in ("unavailable", "truth"):
            continue
        settling = "never" if r["settling_time_s"] is None else "%s s" % num(r["settling_time_s"])
        rows.append(("`%s`" % method, "%s m" % num(r["terminal_error_m"]), "%s m" % num(r["rms_error_m"]),
                     "%s m²/s³" % num(r["control_energy"]), settling, "%s m" % num(r["steady_state_error_m"]),
                     "%s m" % num(r["peak_error_m"]), r["samples"], r["arithmetic"], r["integrator"]["method"]))
    out.append(table(["method", "terminal error", "RMS error", "control energy", "settling", "steady-state error",
                      "peak error", "samples", "arithmetic", "truth step"], rows))
    if m.get("unavailable"):
        out += ["", "Not flown: %s." % json.dumps(m["unavailable"])]
    if "lqr" in m and "observer-lqr" in m and m["lqr"]["steady_state_error_m"]:
        out += ["", "The 4-state observer's steady-state error over LQR's: %s× (observer-lqr / lqr)." % num(
            m["observer-lqr"]["steady_state_error_m"] / m["lqr"]["steady_state_error_m"], 2)]
    return out


def section_montecarlo(c):
    file = "paper-montecarlo-statistics.json"
    out = ["## Monte Carlo campaign, the paper mission", ""]
    s = c.json(file)
    if s is None:
        return out + [missing(c, file)]
    camp = s["campaign"]
    out += [provenance(c, "hostsim montecarlo missions/paper.toml --runs %d --seed %d --out DIR" %
                       (camp["runs"], camp["seed"]), file) +
            " From its statistics.json (%s arithmetic, firmware %s; dispersions: the mission's `[montecarlo]`, "
            "docs/montecarlo.md). Mean ± standard deviation; p99; worst (run index)." % (camp["arithmetic"],
                                                                                       camp["firmware"]), ""]
    rows = []
    for method, r in s["methods"].items():
        ms = r["metrics"]

        def stat(key, unit):
            x = ms[key]
            return "%s ± %s %s, p99 %s, worst %s (%d)" % (num(x["mean"]), num(x["std"], 2), unit, num(x["p99"]),
                                                           num(x["worst"]), x["worst_run"])

        status = ", ".join("%s %d" % (k, v) for k, v in r["status"].items() if v or k == "ok")
        rows.append(("`%s`" % method, "%s of %d" % (status, r["runs"]), stat("terminal_error_m", "m"),
                     stat("rms_error_m", "m"), stat("control_energy", "m²/s³"), stat("settling_time_s", "s")))
    out.append(table(["method", "runs", "terminal error", "RMS error", "control energy", "settling"], rows))
    return out


def section_riccati(c):
    file = "bench_riccati.json"
    out = ["## CARE and DARE solve times", ""]
    data = c.json(file)
    if data is None:
        return out + [missing(c, file)]
    out += [provenance(c, "build/host/bin/bench_riccati", file) +
            " Google Benchmark, CPU time per solve, random stabilizable systems of n states." + gbench_load(data), ""]
    rows = gbench_rows(data)
    sizes = sorted({int(name.split("/")[1]) for name in rows if isinstance(name, str) and name.startswith("BM_care/")})
    out.append(table(["n", "CARE", "DARE"], [
        (n, seconds(cpu_seconds(rows["BM_care/%d" % n])), seconds(cpu_seconds(rows["BM_dare/%d" % n])))
        for n in sizes]))
    return out


def section_lambert(c):
    out = ["## Lambert solves (Izzo 2015) and scipy", ""]
    file = "lambert_bench.json"
    data = c.json(file)
    if data is None:
        return out + [missing(c, file)]
    out += [provenance(c, "build/host/bin/lambert_bench", file) +
            " Google Benchmark, CPU time per call (each solve includes a Kepler landing check)." + gbench_load(data),
            ""]
    rows = gbench_rows(data)
    labels = {"BM_LambertSingleRevolution": "Vallado 7-5, single revolution",
              "BM_LambertUpToTwoRevolutions": "up to two revolutions (five solutions)",
              "BM_LambertRandomSingleRevolution": "random single-revolution problems"}
    out.append(table(["problem", "CPU time per call"],
                     [(labels.get(name, name), seconds(cpu_seconds(row))) for name, row in rows.items()]))
    return out


def section_lambert_scipy(c):
    file = "lambert_compare_scipy.json"
    out = ["### Lambert: srpctl against scipy, one run", ""]
    data = c.json(file)
    if data is None:
        return out + [missing(c, file)]
    out += [provenance(c, "/usr/bin/python3 bench/lambert/compare_scipy.py build/host/bin/lambert_bench --json FILE",
                       file) + " Both measured in that one run; scipy: a universal-variable solver "
                               "(`brentq`, bench/lambert/lambert_scipy.py).", ""]
    rows = []
    for key, label in (("vallado_7_5", "Vallado 7-5"), ("random_single_revolution", "random single-revolution")):
        ours, theirs = data["srpctl"][key] * 1e-6, data["scipy"][key] * 1e-6
        rows.append((label, seconds(ours), seconds(theirs), "%s×" % num(theirs / ours)))
    out.append(table(["problem", "srpctl", "scipy", "scipy / srpctl"], rows))
    return out


def section_integrator_tolerance(c):
    file = "integrator_tolerance.txt"
    out = ["## Dormand–Prince 5(4) against tolerance", ""]
    text = c.text(file)
    if text is None:
        return out + [missing(c, file)]
    out += [provenance(c, "build/host/bin/integrator_tolerance", file) +
            " Two-body orbits over 10 periods against analytic Kepler; absolute tolerance rtol · (1 m, 1 mm/s).", ""]
    rows = []
    for line in text.splitlines()[1:]:
        fields = line.split()
        if len(fields) < 7:
            continue
        name = " ".join(fields[:-6])
        rtol, accepted, rejected, evaluations, dr, rel = fields[-6:]
        rows.append((name, num(float(rtol), 1), accepted, rejected, evaluations, "%s m" % num(float(dr)),
                     num(float(rel))))
    out.append(table(["orbit (10 periods)", "rtol", "accepted", "rejected", "evaluations", "\\|dr\\|",
                      "\\|dr\\|/\\|r\\|"], rows))
    return out


def section_dopri5(c):
    file = "dopri5_bench.json"
    out = ["## Dormand–Prince: srpctl's against Boost.Odeint's", ""]
    data = c.json(file)
    if data is None:
        return out + [missing(c, file)]
    medians, text = gbench_medians(c, "build/host/bin/dopri5_bench", file, data,
                                   "; odeint at the tolerance (rel) that gives at least the own integrator's accuracy "
                                   "(cowell), at the same tolerances (encke: hostsim's chained per-sample arcs).")
    out += [text, ""]
    table_rows = []
    problems = []
    for run in medians:
        problem = run.rsplit("/", 1)[0]
        if problem not in problems:
            problems.append(problem)
    for problem in problems:
        own, od = medians.get(problem + "/own"), medians.get(problem + "/odeint")
        if own is None or od is None:
            continue
        table_rows.append(("`%s`" % problem, int(own["evals"]), "%s m" % num(own["err_m"]),
                           seconds(cpu_seconds(own)), num(od["tol"], 2), int(od["evals"]), "%s m" % num(od["err_m"]),
                           seconds(cpu_seconds(od)), "%s×" % num(cpu_seconds(od) / cpu_seconds(own))))
    out.append(table(["problem", "own: evaluations", "own: error", "own: time", "odeint: rel", "odeint: evaluations",
                      "odeint: error", "odeint: time", "odeint / own time"], table_rows))
    return out


FORCE_MODELS = (("none", "none (two-body)"), ("j2", "`j2`"), ("zonal", "`zonal` (J2..J6)"),
                ("field", "`field` (20 × 20)"), ("drag", "`drag` (Harris–Priester)"), ("sun", "`sun`"),
                ("moon", "`moon`"), ("srp", "`srp` (conical shadow)"), ("all", "all: `field,drag,sun,moon,srp`"))
FORCE_MODEL_PARTS = (("rotation_N_to_F", "`rotation_N_to_F` (precession, nutation, GAST): j2, zonal, field"),
                     ("sun_position_N", "`sun_position_N`: drag, sun, srp"), ("moon_position_N", "`moon_position_N`: moon"),
                     ("geodetic_height", "`geodetic_height`: every evaluation's re-entry check"))


def section_force_model(c):
    file = "force_model_bench.json"
    out = ["## The truth model's forces: cost per evaluation and per truth step", ""]
    data = c.json(file)
    if data is None:
        return out + [missing(c, file)]
    medians, text = gbench_medians(c, "build/host/bin/force_model_bench", file, data,
                                   " (bench/astro/force_model_bench.cpp: the leo-cubesat orbit, 500 km, 51.6°; "
                                   "docs/force-models.md). An evaluation is `ForceModel::acceleration_N`; a truth step "
                                   "is `propagate_force_model` over 1 s, the state carried on (one Dormand–Prince "
                                   "step).")
    out += [text, ""]
    two_body = medians.get("truth_step_1s/none")
    table_rows = []
    for key, label in FORCE_MODELS:
        a, step = medians.get("acceleration/" + key), medians.get("truth_step_1s/" + key)
        if a is None or step is None:
            continue
        ratio = "%s×" % num(cpu_seconds(step) / cpu_seconds(two_body)) if two_body else "—"
        table_rows.append((label, seconds(cpu_seconds(a)), seconds(cpu_seconds(step)), num(step["evals"]), ratio))
    out.append(table(["model", "per evaluation", "per 1 s truth step", "evaluations per step",
                      "truth step over two-body"], table_rows))
    parts = [(label, seconds(cpu_seconds(medians["part/" + key]))) for key, label in FORCE_MODEL_PARTS
             if "part/" + key in medians]
    if parts:
        out += ["", "The parts the models share, per call:", "", table(["part: used by", "CPU time"], parts)]
    corrections = []
    for key, label in (("j2", "`j2`"), ("all", "`field,drag,sun,moon,srp`")):
        r = medians.get("correction/" + key)
        if r is not None:
            corrections.append((label, seconds(cpu_seconds(r)), int(r["iterations"]), int(r["propagations"]),
                                "%s km" % num(r["open_loop_miss_m"] / 1e3), "%s m" % num(r["miss_m"], 2)))
    if corrections:
        out += ["", "The differential correction of the leo-cubesat arc (1800 s; `correct_transfer_velocity`, "
                    "docs/force-models.md) from Lambert's velocity:", "",
                table(["forces", "CPU time", "iterations", "propagations", "open-loop miss", "final miss"],
                      corrections)]
    return out


def section_hostsim_run_bench(c):
    file = "hostsim_run_bench.json"
    out = ["## hostsim run against scipy and Octave, whole process", ""]
    b = c.json(file)
    if b is None:
        return out + [missing(c, file)]
    out += [provenance(c, "/usr/bin/python3 bench/hostsim/run_bench.py build/host/bin/hostsim build/host/bin/gaingen "
                          "--horizon 400 --json FILE", file) +
            " The paper mission at %s s (%d samples of %s s), rtol %s, atol %s m, the same closed loops in each "
            "program (bench/hostsim/README.md); load average %s at the end." % (
                num(b["horizon_s"]), b["samples"], num(b["sample_time_s"]), num(b["rtol"], 2), num(b["atol_m"], 2),
                ", ".join("%.2f" % x for x in b["load_average"])), ""]
    progs = b["programs"]
    rows = []
    for name, p in progs.items():
        rows.append((name, len(p["wall_s"]), p["methods"], spread(p["wall_s"]), spread(p["cpu_s"]),
                     "%s, %s" % (seconds(statistics.median(p["wall_s"]) / p["methods"]),
                                 seconds(statistics.median(p["cpu_s"]) / p["methods"]))))
    out.append(table(["program", "runs", "methods", "wall: min / median / max", "CPU: min / median / max",
                      "per method (median wall, CPU)"], rows))
    out += ["", "Per-method ratios, (time / its methods) over hostsim's; median [worst, best over the repeats]. "
                "The goal, at least %s× scipy per method with every output written, is judged on the wall "
                "clock against the full-output hostsim run:" % num(GOAL_HOSTSIM_SCIPY), ""]
    rows = []
    for name, p in progs.items():
        if name.startswith("hostsim"):
            continue
        for host_name, h in progs.items():
            if not host_name.startswith("hostsim"):
                continue
            cells = [name, host_name]
            for kind in ("wall_s", "cpu_s"):
                def ratio(theirs, ours):
                    return (theirs / p["methods"]) / (ours / h["methods"])
                median = ratio(statistics.median(p[kind]), statistics.median(h[kind]))
                cells.append("%s× [%s, %s]" % (num(median), num(ratio(min(p[kind]), max(h[kind]))),
                                               num(ratio(max(p[kind]), min(h[kind])))))
            if name == "scipy" and host_name == "hostsim":
                wall = ratio(statistics.median(p["wall_s"]), statistics.median(h["wall_s"]))
                cells.append("≥ %s×: %s" % (num(GOAL_HOSTSIM_SCIPY), met(wall >= GOAL_HOSTSIM_SCIPY)))
            else:
                cells.append("")
            rows.append(cells)
    out.append(table(["program", "over", "wall ratio", "CPU ratio", "goal"], rows))
    out += ["", "`--every %d` leaves metrics.json %s. Metric agreement with hostsim (largest difference over the "
                "methods; errors relative to the method's RMS error, the energy to itself):" % (
                    b["every"], "byte-identical" if b["every_metrics_identical"] else "**different**"), ""]
    rows = []
    for name, keys in b["agreement"].items():
        for key, a in keys.items():
            rows.append((name, "`%s`" % key, num(a["max_difference"], 2), a["method"] or "—"))
    out.append(table(["program", "metric", "largest difference", "method"], rows))
    return out


MONTECARLO_BENCHES = (("montecarlo_bench.json", "--runs 400 --repeat 3"),
                      ("montecarlo_bench_orbit_raise.json",
                       "--mission missions/leo-orbit-raise.toml --runs 40 --repeat 1"))


def section_montecarlo_bench(c):
    out = ["## Monte Carlo throughput", ""]
    for file, options in MONTECARLO_BENCHES:
        b = c.json(file)
        if b is None:
            out += [missing(c, file), ""]
            continue
        paper = b.get("mission", "missions/paper.toml") == "missions/paper.toml"  # captures before --mission
        what = ("the paper mission (4000 s at 0.1 s)" if paper else
                "`%s` (its truth under `[forces]`, docs/force-models.md)" % b.get("mission"))
        goal_text = (" The goal, %s runs/s on 2 cores, is judged on the wall clock with 2 jobs." %
                     num(GOAL_MONTECARLO_RUNS_S) if paper else "")
        out += [provenance(c, "/usr/bin/python3 bench/hostsim/montecarlo_bench.py build/host/bin/hostsim %s "
                              "--json FILE" % options, file) +
                " Whole `hostsim montecarlo` campaigns of %s, %d runs, methods %s, best of the repeats; runs.csv the "
                "same bytes for every job count: %s.%s" % (what, b["runs"], ", ".join(b["methods"]),
                                                           "yes" if b["runs_csv_identical_across_jobs"] else "**no**",
                                                           goal_text), ""]
        rows = []
        for camp in b["campaigns"]:
            wall, cpu = min(camp["wall_s"]), min(camp["cpu_s"])
            rate = b["runs"] / wall
            goal = ""
            if paper and camp["jobs"] == 2:
                goal = "≥ %s runs/s: %s" % (num(GOAL_MONTECARLO_RUNS_S), met(rate >= GOAL_MONTECARLO_RUNS_S))
            rows.append((camp["jobs"], len(camp["wall_s"]), seconds(wall), num(rate), num(rate * len(b["methods"])),
                         seconds(cpu), num(b["runs"] / cpu), "%.2f" % camp["load_average_1min"], goal))
        out += [table(["jobs", "repeats", "best wall", "runs/s", "method-runs/s", "best CPU", "runs per CPU second",
                       "load average", "goal"], rows), ""]
    return out[:-1]


# The shipped mission under the full force model, as shipped and in two variants (make bench; docs/force-models.md).
FORCES_RUNS = (("orbit-raise-full-metrics.json", "as shipped: every force, the corrected reference",
                "missions/leo-orbit-raise.toml", ""),
               ("orbit-raise-kepler-metrics.json", "every force, the Kepler reference",
                "missions/leo-orbit-raise.toml --set guidance.reference=\"kepler\"", ""),
               ("orbit-raise-srp-metrics.json", "without the unmodelled forces: SRP alone",
                "leo-orbit-raise-srp.toml", " That file is missions/leo-orbit-raise.toml with its `[forces]` cut to "
                "`models = [\"srp\"]` by the Makefile's bench recipe."))


def section_forces(c):
    out = ["## Controllers under the full force model", ""]
    out += ["`missions/leo-orbit-raise.toml` flown by every method (`hostsim run ... --method all`) with its truth as "
            "shipped (the GGM03S field to 20 × 20, Harris–Priester drag, the Sun, the Moon, SRP with the conical "
            "shadow, on the arc corrected for them), with the Lambert arc as the reference instead, and with SRP alone "
            "(what the design models). The design and the gains are the same in all three; the landing miss is the "
            "true position's distance from the target at the time of flight (docs/hostsim.md).", ""]
    for file, label, mission, note in FORCES_RUNS:
        m = c.json(file)
        out += ["### %s" % label[0].upper() + label[1:], ""]
        if m is None:
            out += [missing(c, file), ""]
            continue
        g = m.get("truth", {}).get("guidance", {})
        out += [provenance(c, "hostsim run %s --method all --out DIR" % mission, file) + note +
                " The Lambert arc flown under these forces misses the target by %s m; the reference followed misses by "
                "%s m (%d corrections, %s m/s)." % (num(g.get("lambert_open_loop_miss_m", float("nan"))),
                                                    num(g.get("reference_miss_m", float("nan")), 2),
                                                    g.get("iterations", 0), num(g.get("correction_m_s", 0.0))), ""]
        rows = []
        for method, r in m.items():
            if method in ("unavailable", "truth"):
                continue
            rows.append(("`%s`" % method, "%s m" % num(r["terminal_error_m"]), "%s m" % num(r["rms_error_m"]),
                         "%s m²/s³" % num(r["control_energy"]), "%s m" % num(r.get("landing_miss_m", float("nan"))),
                         r["firmware"]["saturated_steps"]))
        out += [table(["method", "terminal error", "RMS error", "control energy", "landing miss",
                       "saturated steps"], rows), ""]
    return out[:-1]


def section_module_bench(c):
    file = "module_bench.json"
    out = ["## The firmware module: an unseen mission, and the seam", ""]
    b = c.json(file)
    if b is None:
        return out + [missing(c, file)]
    out += [provenance(c, "/usr/bin/python3 bench/hostsim/module_bench.py build/host/bin/hostsim "
                          "build/host/bin/seam_bench build/host/lib/libsrpctl_paper_sil.so --json FILE", file), ""]
    u = b["unseen_mission"]
    out += [table(["unseen mission to its first q31 SIL result (leo-cubesat renamed, R changed; %d samples)"
                   % u["samples"], "best wall", "repeats"],
                  [("cold (empty cache: design, emit, compile, run)", seconds(min(u["cold_s"])), len(u["cold_s"])),
                   ("cached", seconds(min(u["cached_s"])), len(u["cached_s"]))]), ""]
    run = b["paper_run_q31"]
    per_sample = run["wall_s"] / run["samples"]
    out += ["One step of the paper mission's design (seam_bench, median CPU time) against the time per sample of a "
            "whole `hostsim run missions/paper.toml --method %s --arith q31` (%s):" % (run["method"],
                                                                                     seconds(per_sample)), ""]
    rows = []
    for arith, s in b["seam_median_cpu_ns"].items():
        diff = (s["module"] - s["compiled_in"]) * 1e-9
        rows.append((arith, seconds(s["module"] * 1e-9), seconds(s["compiled_in"] * 1e-9), seconds(diff),
                     "%s %%" % num(100.0 * diff / per_sample, 2)))
    out.append(table(["arithmetic", "through the loaded module", "compiled in", "difference",
                      "of a whole run's sample"], rows))
    return out


def section_gaingen_octave(c):
    file = "gaingen_compare_octave.txt"
    out = ["## gaingen against Octave, whole process", ""]
    text = c.text(file)
    if text is None:
        return out + [missing(c, file)]
    out += [provenance(c, "bench/gaingen/compare-octave.sh build/host", file) +
            " The paper mission with `design = \"hinf\"`, gaingen against bench/gaingen/paper_design.m doing the "
            "same design (c2d, lqr, dlqr, place, both H∞ bisections), interleaved runs.", ""]
    rounds = int(re.search(r"(\d+) interleaved runs", text).group(1))

    def times(prefix):
        m = re.search(r"^" + re.escape(prefix) + r".*?([\d.]+) / +([\d.]+) / +([\d.]+) ms", text, re.M)
        return [float(x) * 1e-3 for x in m.groups()]

    g, o, lqr = times("gaingen design (hinf"), times("octave-cli"), times("gaingen design missions/paper.toml")
    out.append(table(["program (%d runs each)" % rounds, "min", "median", "max"], [
        ("`gaingen design` (hinf; also q31, emission, loop analysis)", seconds(g[0]), seconds(g[1]), seconds(g[2])),
        ("`octave-cli bench/gaingen/paper_design.m`", seconds(o[0]), seconds(o[1]), seconds(o[2])),
        ("`gaingen design missions/paper.toml` (lqr, for reference)", seconds(lqr[0]), seconds(lqr[1]),
         seconds(lqr[2]))]))
    ratio_median, ratio_min = o[1] / g[1], o[0] / g[0]
    out += ["", table(["ratio octave / gaingen", "value", "goal"], [
        ("of the medians", "%s×" % num(ratio_median), "≥ %s×: %s" % (num(GOAL_GAINGEN_OCTAVE),
                                                                     met(ratio_median >= GOAL_GAINGEN_OCTAVE))),
        ("of the minima", "%s×" % num(ratio_min), "")])]
    gamma = re.search(r"octave: gamma_min continuous ([\d.e+-]+) discrete ([\d.e+-]+)", text)
    if gamma:
        out += ["", "Octave's γ_min: continuous %s, discrete %s." % gamma.groups()]
    return out


FIRMWARE_BUILDS = {"float": "float -O3", "float_os": "float -Os", "q31": "q31 -O3", "q31_os": "q31 -Os",
                   "double": "double -O3 (software floating point)"}


def section_firmware(c):
    file = "firmware_count_instructions.txt"
    out = ["## Firmware step on Cortex-M4F: footprint and instructions", ""]
    text = c.text(file)
    if text is None:
        return out + [missing(c, file)]
    out += [provenance(c, "bench/firmware/count-instructions.sh build/cortex-m4f build/host", file) +
            " The paper tables (4 + 2 states, 2 inputs, 2 outputs), arm-none-eabi-g++, the `cortex-m4f` preset's "
            "-O3 and the same step at -Os; instructions counted exactly from a QEMU single-step trace; \"in step\" "
            "is everything executed outside the benchmark loop (method: docs/firmware.md, \"Footprint and speed\"). "
            "Flash = step code + tables; RAM = controller + step stack. Goals: ≤ %d instructions in step, "
            "≤ %d B flash, ≤ %d B RAM." % (
                GOAL_STEP_INSTRUCTIONS, GOAL_FLASH_B, GOAL_RAM_B), ""]
    builds = {}
    host = {}
    in_host = False
    for line in text.splitlines():
        fields = line.split()
        if line.startswith("host (x86-64)"):
            in_host = True
        elif in_host and len(fields) == 2:
            host[fields[0]] = int(fields[1])
        elif fields and fields[0] in FIRMWARE_BUILDS:
            # name, instr/step, in step, then five sizes "N B", then the libraries ("-": none)
            numbers = [int(x) for x in fields[1:13] if x != "B"]
            per_step, in_step, code, check, tables, controller, stack = numbers
            builds[fields[0]] = dict(per_step=per_step, in_step=in_step, code=code, check=check, tables=tables,
                                     controller=controller, stack=stack, libraries=" ".join(fields[13:]))
    rows = []
    for key, b in builds.items():
        flash, ram = b["code"] + b["tables"], b["controller"] + b["stack"]
        goals = [b["in_step"] <= GOAL_STEP_INSTRUCTIONS, flash <= GOAL_FLASH_B, ram <= GOAL_RAM_B]
        b["all_goals"] = all(goals)
        verdict = "; ".join("%s %s" % (what, "met" if ok else "**not met**")
                            for what, ok in zip(("instructions", "flash", "RAM"), goals))
        if key.split("_")[0] not in GOAL_ARITHMETICS:
            verdict = "— (the goals are float's and q31's)"
        rows.append((FIRMWARE_BUILDS[key], b["per_step"], b["in_step"], "%d B" % b["code"], "%d B" % b["tables"],
                     "%d B" % flash, "%d + %d = %d B" % (b["controller"], b["stack"], ram), "%d B" % b["check"],
                     "`%s`" % b["libraries"] if b["libraries"] != "-" else "—", verdict))
    out.append(table(["build", "instructions/step (loop)", "in step", "step code", "tables", "flash",
                      "RAM: controller + stack", "construction check", "libraries", "goals"], rows))
    out.append("")
    for arithmetic in GOAL_ARITHMETICS:
        meeting = [FIRMWARE_BUILDS[k] for k, b in builds.items() if k.split("_")[0] == arithmetic and b["all_goals"]]
        out.append("- %s: all three goals in one build: %s." % (
            arithmetic, met(bool(meeting)) + (" (%s)" % ", ".join(meeting) if meeting else "")))
    if host:
        out += ["", "Host (x86-64, valgrind callgrind, the whole loop), instructions per step: " +
                ", ".join("%s %d" % (k, v) for k, v in host.items()) + "."]
    return out


HIL_TARGETS = {"host": "host process", "aarch64": "AArch64 (qemu-aarch64)", "riscv64": "RISC-V (qemu-riscv64)",
               "cortex-m4f": "Cortex-M4F (mps2-an386, UART0)", "cortex-m7": "Cortex-M7 (mps2-an500, UART0)",
               "stm32f405": "STM32F405 (netduinoplus2, USART1)"}


def section_hil(c):
    file = "hil_link_bench.json"
    out = ["## HIL link: round trips per target", ""]
    b = c.json(file)
    if b is None:
        return out + [missing(c, file)]
    out += [provenance(c, "/usr/bin/python3 bench/hil/link_bench.py --steps %d --json FILE" % b["steps"], file) +
            " The paper mission in %s: the peer image `hil_paper` per target, HELLO, then MEASUREMENT → COMMAND "
            "round trips timed one by one (bench/hil/README.md); then the whole `hostsim hil` process." %
            b["arithmetic"], ""]
    rows = []
    for t in b["targets"]:
        label = HIL_TARGETS.get(t["target"], t["target"])
        if t["image"] is None:
            rows.append((label, "no image", "", "", "", "", ""))
            continue
        h = t["hostsim_hil"]
        whole = "—"
        if h is not None:
            whole = "%s, %s steps/s (%s)" % (seconds(h["wall_s"]), num(h["steps"] / h["wall_s"]), h["last_line"])
        rows.append((label, seconds(t["boot_s"]), t["round_trips"], seconds(t["round_trip_median_s"]),
                     seconds(t["round_trip_p99_s"]), num(t["round_trips"] / t["round_trip_total_s"]), whole))
    steps = {t["hostsim_hil"]["steps"] for t in b["targets"] if t.get("hostsim_hil")}
    out.append(table(["target", "start + HELLO", "round trips", "median round trip", "p99 round trip",
                      "round trips/s", "`hostsim hil --steps %s` (whole process)" % "/".join(map(str, sorted(steps)))],
                     rows))
    return out


def section_hil_transports(c):
    """bench/hil/transport_bench.py: latency per transport of hostsim hil --peer, the highest rate sustained."""
    file = "hil_transport_bench.json"
    out = ["## HIL transports: latency per link and the highest rate sustained", ""]
    b = c.json(file)
    if b is None:
        return out + [missing(c, file)]
    out += [provenance(c, "/usr/bin/python3 bench/hil/transport_bench.py --samples %d --qemu-samples %d --json FILE"
                       % (b["samples"], b["qemu_samples"]), file) +
            " `hostsim hil missions/paper.toml --peer ...` in lock-step over each transport (the round trip from "
            "`metrics.json` `link.timing`), then `--realtime --period-ms P --grace-samples %d` for P on the ladder %s ms "
            "from the first period above the lock-step p99: the highest rate is the shortest period with no overrun "
            "(no deadline miss after the %d start-up samples) over the run (docs/hil.md), a period abandoned at its "
            "first overrun; `hostsim hil` (and an `exec:` peer, its child) scheduled %s, socat and QEMU as any "
            "process." %
            (b["grace_samples"], ", ".join(num(p) for p in b["ladder_ms"]), b["grace_samples"],
             "`%s`" % b["scheduling"] if b.get("scheduling") else "as any process"), ""]
    rows = []
    for t in b["transports"]:
        if "round_trip_median_s" not in t:
            rows.append((t["transport"], "no image" if t.get("image", 1) is None else "failed", "", "", "", "", ""))
            continue
        s = t["sustained"]
        tried = ", ".join("%s ms: %s" % (num(x["period_ms"]), "first overrun at sample %d" % x["halted_at_sample"]
                                         if x.get("halted_at_sample") is not None else "%s overruns" % x["overruns"])
                          for x in t["tried"])
        rows.append((t["transport"], t["samples"], seconds(t["round_trip_median_s"]), seconds(t["round_trip_p99_s"]),
                     seconds(t["round_trip_max_s"]),
                     "%s Hz (%s ms)" % (num(s["rate_hz"]), num(s["period_ms"])) if s else "none on the ladder",
                     tried))
    out.append(table(["transport", "samples", "median round trip", "p99", "max", "highest rate, no overrun",
                      "periods tried"], rows))
    return out


def section_soak(c):
    """tests/soak/soak.py's summary (make soak): the figures of the 24 h soak."""
    file = "soak.json"
    out = ["## Soak: a day of mission time in HIL with link faults", ""]
    s = c.json(file)
    if s is None:
        return out + ["No capture: no `%s` in `%s/` (run `make soak`)." % (file, c.shown)]
    out += [provenance(c, "/usr/bin/python3 tests/soak/soak.py --mission missions/%s.toml --hours %s ... --json FILE"
                       % (s["mission"], num(s["hours"])), file, make="soak") +
            " The %s mission (`%s`, %s) for %s h of mission time in HIL, the firmware in the host peer over the link "
            "with the random fault mix `%s` (%d ms per attempt, %d attempts), then in SIL (docs/soak.md)." %
            (s["mission"], s["method"], s["arith"], num(s["hours"]), s["link_faults"], s["timeout_ms"], s["attempts"]),
            ""]
    kinds = list(s["injected"]["tx"])
    fw, host, m = s["firmware"], s["host"], s["memory"]
    failed = s["checks_failed"]
    out.append(table(["samples", "HIL = SIL", "faults injected", "survived", "samples lost", "retries (timeouts)",
                      "firmware steps", "checks"],
                     [(s["samples"], "bit for bit" if s["identical"] else "**no**", s["injected_total"],
                       s["survived"] if s["survived"] is not None else "**no**", host["lost_samples"],
                       "%d (%d)" % (host["retries"], host["timeouts"]), fw["steps"],
                       "all passed" if not failed else "**failed**: " + "; ".join(failed))]))
    out += ["", table(["direction"] + kinds + ["damaged frames detected"],
                      [(d, *[s["injected"][d][k] for k in kinds], s["detected_damaged_frames"][d])
                       for d in ("tx", "rx")])]
    mib = lambda kib: "%s MiB" % num(kib / 1024.0)
    out += ["", table(["process", "VmRSS at the start", "VmRSS at the end", "growth", "peak"],
                      [("hostsim hil", mib(m["hostsim_rss_start_kib"]), mib(m["hostsim_rss_end_kib"]),
                        "%s (its trace: %s)" % (mib(m["hostsim_rss_end_kib"] - m["hostsim_rss_start_kib"]),
                                                mib(m["hostsim_trace_kib"])), mib(m["hostsim_peak_rss_kib"])),
                       ("peer (firmware)", mib(m["peer_rss_start_kib"]), mib(m["peer_rss_end_kib"]),
                        "%d KiB" % (m["peer_rss_end_kib"] - m["peer_rss_start_kib"]), mib(m["peer_hwm_kib"])),
                       ("hostsim run (SIL)", "", "", "", mib(m["sil_peak_rss_kib"]))])]
    out += ["", "Wall time: %s for the HIL flight (with hostsim's own SIL comparison and its outputs), %s for "
            "`hostsim run`. VmRSS sampled %d times while the peer ran, from its first COMMAND to its end." %
            (minutes(s["hil_wall_s"]), seconds(s["sil_wall_s"]), m["rss_samples"])]
    return out


ARC_COUNTS = (("Cortex-M4F (software double)", "arc_count_instructions_m4f.txt", "build/cortex-m4f mps2-an386"),
              ("Cortex-M7 (hardware double)", "arc_count_instructions_m7.txt", "build/cortex-m7 mps2-an500"))


def counted(c, captures, parse):
    """{core: parse(rows)} from the captured tables of a count script (a header line, then rows of words), one per
    (core, file, args) of `captures`, and the lines that say which are missing."""
    counts, absent = {}, []
    for core, file, _ in captures:
        text = c.text(file)
        if text is None:
            absent.append(missing(c, file))
            continue
        counts[core] = parse([line.split() for line in text.splitlines()[1:] if line.strip()])
    return counts, absent


def arc_instructions(c):
    """{core: {scalar: instructions per sample}} from count-arc-instructions.sh's captures, and the missing ones."""
    return counted(c, ARC_COUNTS, lambda rows: {scalar: int(n) for scalar, n in rows})


def counts_section(c, heading, captures, script, counts, absent, description):
    """The head of a count script's section: its heading, each present capture's provenance, the description, the
    lines for the missing captures."""
    out = [heading, ""]
    for core, file, args in captures:
        if core in counts:
            out += [provenance(c, script + " " + args, file), ""]
    return out + [description, ""] + absent


def section_reference_arc(c):
    counts, absent = arc_instructions(c)
    out = counts_section(
        c, "## The reference arc onboard: instructions per sample", ARC_COUNTS,
        "bench/firmware/count-arc-instructions.sh", counts, absent,
        "One sample of `srpctl/firmware/reference_arc.hpp` (bench/firmware/arc_cost.cpp, exact QEMU counts, every "
        "instruction with the library's): double, `arc_state` on leo-cubesat's Lambert arc 900 s after MECO (3 "
        "Newton iterations); float, `arc_deviation` 10 s after an epoch of that arc (docs/firmware.md).")
    if counts:
        out.append(table(["core", "double", "float"],
                         [(core, counts[core].get("double", "—"), counts[core].get("float", "—")) for core in counts]))
    return out


LAMBERT_COUNTS = (("Cortex-M4F (software double)", "lambert_count_instructions_m4f.txt", "build/cortex-m4f mps2-an386"),
                  ("Cortex-M7 (hardware double)", "lambert_count_instructions_m7.txt", "build/cortex-m7 mps2-an500"))


def lambert_instructions(c):
    """{core: (instructions per solve, flash bytes)} from count-lambert-instructions.sh's captures, and the missing
    ones."""
    return counted(c, LAMBERT_COUNTS,
                   lambda rows: {problem: (int(n), int(flash)) for problem, n, flash in rows}["leo-cubesat"])


def section_lambert_onboard(c):
    counts, absent = lambert_instructions(c)
    out = counts_section(
        c, "## Lambert onboard: instructions per solve", LAMBERT_COUNTS,
        "bench/firmware/count-lambert-instructions.sh", counts, absent,
        "One solve of `srpctl/firmware/lambert.hpp` (bench/firmware/lambert_cost.cpp, exact QEMU counts, every "
        "instruction with the library's): leo-cubesat's transfer, (6878137, 0, 0) m to its target in 1800 s, "
        "single revolution. Flash: the text the solver adds to an image (the 100-solve image's minus the 0-solve "
        "image's, which has no solver), the software double routines it pulls in on Cortex-M4F included "
        "(docs/firmware.md).")
    if counts:
        out.append(table(["core", "instructions per solve", "flash [bytes]"],
                         [(core, n, flash) for core, (n, flash) in counts.items()]))
    return out


STEP_PATH_COUNTS = (("Cortex-M4F (mps2-an386)", "step_paths_m4f.txt", "build/cortex-m4f"),
                    ("STM32F405 (netduinoplus2)", "step_paths_stm32f405.txt", "build/stm32f405"),
                    ("PowerPC 750 (qemu-ppc, Linux)", "step_paths_powerpc.txt", "build/powerpc-linux"),
                    ("LEON3 (leon3_generic)", "step_paths_leon3.txt", "build/leon3"))
STEP_PATHS = ("nominal", "rejected", "gate", "limits")
STEP_PATH_MISSIONS = {"paper": "paper (4 + 2 states, 2 in, 2 out)", "leo_cubesat": "leo-cubesat (6 + 3, 3 in, 3 out)"}


def step_path_counts(c):
    """{core: {(mission, arithmetic): {path: in-step instructions, "worst": path, "flash": B, "ram": B}}} from
    count-step-paths.sh's captures (rows: mission arithmetic path instr/step in-step then sizes "N B"), and the
    missing ones."""
    def parse(rows):
        out = {}
        for fields in rows:
            mission, arithmetic, path = fields[:3]
            numbers = [int(x) for x in fields[3:15] if x != "B"]
            in_step, code, _check, tables, controller, stack = numbers[1:7]
            entry = out.setdefault((mission, arithmetic), {})
            if path.startswith("worst:"):
                entry.update(worst=path[len("worst:"):], flash=code + tables, ram=controller + stack)
            else:
                entry[path] = in_step
        return out
    return counted(c, STEP_PATH_COUNTS, parse)


def step_path_rows(counts):
    rows = []
    for core, by_loop in counts.items():
        for (mission, arithmetic), e in by_loop.items():
            rows.append((core, STEP_PATH_MISSIONS.get(mission, mission), arithmetic,
                         *[e.get(p, "—") for p in STEP_PATHS], "%d (%s)" % (e[e["worst"]], e["worst"]),
                         "%d B" % e["flash"], "%d B" % e["ram"]))
    return rows


STEP_PATH_HEADER = ["core", "loop", "arithmetic"] + list(STEP_PATHS) + ["worst (path)", "flash", "RAM"]


def section_step_paths(c):
    counts, absent = step_path_counts(c)
    out = counts_section(
        c, "## Firmware step on every path: the nominal and the worst case", STEP_PATH_COUNTS,
        "bench/firmware/count-step-paths.sh", counts, absent,
        "Instructions in step (everything executed outside the benchmark loop, library code included; exact QEMU "
        "counts, bench/firmware/step_paths.cpp) on each path: `nominal` a measurement corrected, no limit hit; "
        "`rejected` the measurement flagged invalid; `gate` rejected by the innovation gate after the innovation is "
        "formed; `limits` corrected with every command axis saturated and the norm limited (q31: with the sums' range "
        "counted). Each image runs under its build's own test emulator with QEMU's single-step trace: the board's QEMU "
        "machine, qemu-ppc for the PowerPC 750 (Linux: its loader and libc start-up run in both images of a pair and "
        "cancel); what ran fewer than 100 more instructions in the 100-step image (start-up, exit) is not the step's "
        "(bench/firmware/step_footprint.py). Every counted step is checked to take its path. The paper's tables have neither a gate nor limits "
        "(—: no such path). Flash = step code + tables, RAM = controller + step stack, of the worst path's image "
        "(docs/firmware.md, \"Footprint and speed\").")
    if counts:
        out += ([""] if absent else []) + [table(STEP_PATH_HEADER, step_path_rows(counts))]
    return out


def readme_step_paths(c):
    counts, absent = step_path_counts(c)
    if absent and not counts:
        return absent
    return [table(STEP_PATH_HEADER, step_path_rows(counts))] + ([""] + absent if absent else [])


def readme_lambert(c):
    counts, absent = lambert_instructions(c)
    if absent:
        return absent
    return [table(["Lambert solve (leo-cubesat's transfer)", "instructions", "flash [bytes]"],
                  [(core, n, flash) for core, (n, flash) in counts.items()])]


def readme_reference_arc(c):
    counts, absent = arc_instructions(c)
    if absent:
        return absent
    return [table(["reference arc, instructions per sample", "double", "float (from an epoch)"],
                  [(core, counts[core]["double"], counts[core]["float"]) for core in counts])]


MAKE_COMMANDS = ("test", "demo", "gains")


def make_logs(c, name):
    """The saved logs of `make NAME`: make-NAME.log and make-NAME-VARIANT.log (e.g. a second run), by name."""
    pattern = re.compile(r"^make-%s(-[a-z0-9-]+)?\.log$" % name)
    files = sorted(f for f in os.listdir(c.directory) if pattern.match(f)) if os.path.isdir(c.directory) else []
    return files or ["make-%s.log" % name]


FIXED_POINT_RUNS = (("paper", "paper-q31-run-metrics.json"), ("leo-cubesat", "leo-q31-run-metrics.json"))


def section_fixed_point(c):
    """hostsim run --arith q31's comparison with the double design (metrics.json fixed_point)."""
    out = ["## q31 against its double design", "",
           "metrics.json's `fixed_point` (docs/hostsim.md, \"Fixed point against its design\"): closed loop, the "
           "same design flown in double in the same run; same input, a q31 lane given the double run's "
           "measurements (the arithmetic alone); the firmware's own range report (status bit 21).", ""]
    rows = []
    for mission, file in FIXED_POINT_RUNS:
        m = c.json(file)
        if m is None:
            out += [missing(c, file), ""]
            continue
        out += [provenance(c, "hostsim run missions/%s.toml --method own --arith q31 --out DIR" % mission, file), ""]
        for method, r in m.items():
            fp = r.get("fixed_point") if isinstance(r, dict) else None
            if not fp:
                continue
            used = max((s["max_abs"] / s["declared"] for s in fp["signals"]), default=None)
            at_limit = sum(s["samples_at_limit"] for s in fp["signals"])

            def difference(d):
                of_limit = d.get("max_command_difference_of_limit")
                return "%s m/s²%s" % (num(d["max_command_difference_m_s2"]),
                                      "" if of_limit is None else " (%s %% of the limit)" % num(100.0 * of_limit, 2))
            same = fp.get("same_input")
            firmware = fp.get("firmware_range")
            rows.append((mission, "`%s`" % method, difference(fp), "—" if same is None else difference(same),
                         "—" if used is None else "%s %%" % num(100.0 * used, 3), str(at_limit),
                         "—" if firmware is None else str(firmware["range_exceeded_steps"]),
                         "yes" if fp["ranges_hold"] else "**no**"))
    out.append(table(["mission", "method", "largest command difference, closed loop", "same input",
                      "largest range use", "samples at a limit", "steps with range_exceeded", "ranges hold"], rows))
    return out


def section_make_times(c):
    """The lines bench/results/timed.sh prints around `make NAME`, from each saved log."""
    out = ["## How long the commands take", "",
           "Each `make NAME` prints the commit and the ccache's fill when it starts and its wall time when it ends "
           "(bench/results/timed.sh); the logs of runs on fresh clones, with the Debian packages present, are "
           "saved as the captures named below. A ccache holding 0 files is a cold build.", ""]
    rows = []
    for name in MAKE_COMMANDS:
        for file in make_logs(c, name):
            text = c.text(file)
            if text is None:
                rows.append(("`make %s`" % name, "—", "—", "—", "no capture (no `%s`)" % file, ""))
                continue
            start = re.findall(r"^make %s: start at commit (\S+), ccache holding (.+) files$" % name, text, re.M)
            wall = re.findall(r"^make %s: wall ([\d.]+) s" % name, text, re.M)
            commit, files = start[-1] if start else ("?", "?")
            goal = ""
            if name == "test" and wall:
                goal = "≤ %s: %s" % (minutes(GOAL_MAKE_TEST_S), met(float(wall[-1]) <= GOAL_MAKE_TEST_S))
            rows.append(("`make %s`" % name, c.name(file), "`%s`" % commit, files,
                         minutes(float(wall[-1])) if wall else "not in the log (the run failed?)", goal))
    out.append(table(["command", "log", "commit", "ccache files at the start", "wall time", "goal"], rows))
    return out


def section_make_test(c):
    file = "make-test.log"
    out = ["## make test", ""]
    text = c.text(file)
    if text is None:
        return out + ["No capture: no `%s` in `%s/` (the output of a `make test` run saved there gives this "
                      "section)." % (file, c.shown)]
    out += ["Command: `make test`; capture: %s." % c.name(file), ""]
    out += ["Its wall time: \"How long the commands take\" above.", ""]
    rows = []
    preset = None
    digests = []
    in_digests = False
    digest_file = None
    for line in text.splitlines():
        head = re.match(r"^=== (\S.*)$", line)
        if head:
            preset = head.group(1).strip()
            in_digests = "digests" in preset
            continue
        result = re.search(r"(\d+)% tests passed, (\d+) tests? failed out of (\d+)", line)
        if result and not in_digests:
            rows.append((preset or "?", int(result.group(3)) - int(result.group(2)), result.group(2),
                         result.group(3)))
            continue
        if in_digests:
            name = re.match(r"^(\S+\.txt)$", line)
            entry = re.match(r"^\s+(\S+)\s+(\w+) digest ([0-9a-f]+) values (\d+)", line)
            if name:
                digest_file = name.group(1)
            elif entry:
                digests.append((digest_file, entry.group(1), entry.group(2), entry.group(3), entry.group(4)))
            elif line.startswith("compare-digests:"):
                digests.append((None, None, None, None, line))
    out.append(table(["preset", "passed", "failed", "tests"], rows) if rows else "No ctest summary lines in the log.")
    out.append("")
    if not digests:
        out.append("No digest lines in the log.")
        return out
    by_file = {}
    verdict = None
    for f, who, kind, digest, values in digests:
        if f is None:
            verdict = values
            continue
        by_file.setdefault(f, []).append((who, kind, digest, values))
    rows = []
    for f, entries in by_file.items():
        distinct = sorted({d for _, _, d, _ in entries})
        rows.append(("`%s`" % f, entries[0][1], " ".join("`%s`" % d for d in distinct), entries[0][3],
                     ", ".join(w for w, _, _, _ in entries),
                     "identical" if len(distinct) == 1 else "**differ**"))
    out.append("Cross-target digests (tests/target/compare-digests.sh):")
    out.append("")
    out.append(table(["digest", "kind", "digest value", "values", "presets", "agreement"], rows))
    if verdict:
        out += ["", "`%s`" % verdict]
    return out


SECTIONS = [section_design, section_run, section_montecarlo, section_forces, section_riccati, section_lambert,
            section_lambert_scipy, section_integrator_tolerance, section_dopri5, section_force_model,
            section_hostsim_run_bench, section_montecarlo_bench, section_module_bench, section_gaingen_octave,
            section_firmware, section_step_paths, section_reference_arc, section_lambert_onboard, section_hil, section_hil_transports, section_soak, section_fixed_point,
            section_make_times,
            section_make_test]


def render(directory):
    c = Captures(directory)
    parts = ["# Results", "",
             "Generated by bench/results/write_results.py from bench/results/captured/ (make bench) — do not edit.", "",
             section_header(c), ""]
    for section in SECTIONS:
        parts += section(c) + [""]
    return "\n".join(parts).rstrip("\n") + "\n"


# The README's generated blocks: the figures a user reads first, from the same captures as docs/results.md, between
#   <!-- generated by bench/results/write_results.py: NAME -->  and  <!-- end of NAME -->
# (the text between the markers is replaced; everything else in the README is left as it is).
def readme_forces(c):
    rows = {}
    present = []
    for file, label, _, _ in FORCES_RUNS:
        m = c.json(file)
        if m is None:
            return [missing(c, file)]
        present.append(label)
        for method, r in m.items():
            if method not in ("unavailable", "truth"):
                rows.setdefault(method, []).append("%s m" % num(r.get("landing_miss_m", float("nan"))))
    return [table(["landing miss of `leo-orbit-raise`"] + present,
                  [("`%s`" % method, *misses) for method, misses in rows.items()])]


def readme_soak(c):
    s = c.json("soak.json")
    if s is None:
        return ["No capture: no `soak.json` in `%s/` (run `make soak`)." % c.shown]
    m = s["memory"]
    mib = lambda kib: "%s MiB" % num(kib / 1024.0)
    return [table(["soak (`make soak`)", "samples", "HIL = SIL", "link faults injected", "survived", "samples lost",
                   "peer VmRSS start → end", "hostsim VmRSS start → end (its trace)"],
                  [("%s h of `%s`" % (num(s["hours"]), s["mission"]), s["samples"],
                    "bit for bit" if s["identical"] else "**no**", s["injected_total"],
                    s["survived"] if s["survived"] is not None else "**no**", s["host"]["lost_samples"],
                    "%s → %s" % (mib(m["peer_rss_start_kib"]), mib(m["peer_rss_end_kib"])),
                    "%s → %s (%s)" % (mib(m["hostsim_rss_start_kib"]), mib(m["hostsim_rss_end_kib"]),
                                      mib(m["hostsim_trace_kib"])))])]


README_BLOCKS = {"forces": readme_forces, "soak": readme_soak, "reference-arc": readme_reference_arc,
                 "lambert": readme_lambert, "step-paths": readme_step_paths}


def render_readme(directory, text):
    """`text` (a README) with each generated block's body rendered again from the captures in `directory`."""
    c = Captures(directory)
    for name, block in README_BLOCKS.items():
        begin = "<!-- generated by bench/results/write_results.py: %s -->\n" % name
        end = "<!-- end of %s -->" % name
        i = text.find(begin)
        if i < 0:
            continue
        j = text.find(end, i)
        if j < 0:
            raise SystemExit("README: block %r has no end marker %r" % (name, end))
        text = text[:i + len(begin)] + "\n" + "\n".join(block(c)) + "\n\n" + text[j:]
    return text


def write_atomically(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main(argv):
    if len(argv) not in (3, 4):
        print("usage: write_results.py CAPTURED_DIR OUT.md [README.md]", file=sys.stderr)
        return 2
    write_atomically(argv[2], render(argv[1]))
    if len(argv) == 4:
        with open(argv[3]) as f:
            write_atomically(argv[3], render_readme(argv[1], f.read()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
