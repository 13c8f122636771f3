#!/usr/bin/python3
"""The srpctl report: one self-contained HTML page (no network) from a design and its simulations.

    make_report.py DIR [--design design.json] [--drift DRIFT_DIR] [--montecarlo CAMPAIGN_DIR]

Reads DIR/design.json (or DIR/gains/design.json), DIR/metrics.json and DIR/<method>.csv when present
(what `gaingen design` and `hostsim run` write), draws every figure with matplotlib as PNG and SVG under
DIR/figures/, and writes DIR/report.html with the design summary, the metrics next to the paper's and every
figure inlined (SVG). DRIFT_DIR is an open-loop run of missions/srp-drift-24h.toml (the paper's figure 1);
CAMPAIGN_DIR a `hostsim montecarlo` output (runs.csv, statistics.json): its statistics and dispersions. Output is reproducible: no timestamps, fixed SVG ids. Files are written to a
temporary name and renamed.
"""
import argparse
import base64
import csv
import html
import io
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

plt.rcParams.update({"svg.hashsalt": "srpctl", "figure.dpi": 100, "font.size": 9, "axes.grid": True,
                     "grid.alpha": 0.3})

# The paper's Table 2 (Section VI), in its units, for the side-by-side table.
PAPER_TABLE2 = {
    "lqr": {"settling_time_s": "220", "steady_state_error": "0.12 km", "control_energy": "5.2 km²/s³"},
    "observer": {"settling_time_s": "divergent", "steady_state_error": ">10 km (unstable)", "control_energy": "N/A"},
    "observer-lqr": {"settling_time_s": "140", "steady_state_error": "0.005 km", "control_energy": "6.7 km²/s³"},
}
# The paper's Table 1: dominant closed-loop eigenvalues.
PAPER_TABLE1 = {
    "lqr": "−1.02, −0.97, −0.15±0.42i",
    "observer": "+0.08, 0, −0.02",
    "observer-lqr": "−1.25, −1.10, −0.85, −0.60",
}


class Report:
    def __init__(self, out_dir):
        self.out_dir = out_dir
        self.fig_dir = os.path.join(out_dir, "figures")
        os.makedirs(self.fig_dir, exist_ok=True)
        self.figures = []  # (name, caption, svg text, row)

    def save(self, fig, name, caption, row=None):
        """Writes name.png and name.svg atomically and keeps the SVG for the page; consecutive figures of
        the same row (not None) sit side by side there."""
        for ext in ("png", "svg"):
            path = os.path.join(self.fig_dir, f"{name}.{ext}")
            buf = io.BytesIO()
            fig.savefig(buf, format=ext, bbox_inches="tight", metadata={"Date": None} if ext == "svg" else {})
            write_atomically(path, buf.getvalue())
        svg = io.StringIO()
        fig.savefig(svg, format="svg", bbox_inches="tight", metadata={"Date": None})
        plt.close(fig)
        text = svg.getvalue()
        text = text[text.index("<svg"):]  # drop the XML prolog and doctype: inlined in HTML
        self.figures.append((name, caption, text, row))

    def html(self):
        """Every figure inlined, each row of figures in one flex box."""
        out = []
        for k, (name, caption, svg, row) in enumerate(self.figures):
            figure = (f'<figure data-figure="{name}">{svg}<figcaption>{html.escape(caption)} '
                      f'(<a href="figures/{name}.png">PNG</a>, <a href="figures/{name}.svg">SVG</a>)</figcaption></figure>')
            previous = self.figures[k - 1][3] if k else None
            following = self.figures[k + 1][3] if k + 1 < len(self.figures) else None
            if row is not None and row != previous:
                figure = '<div class="row">' + figure
            if row is not None and row != following:
                figure += "</div>"
            out.append(figure)
        return "\n".join(out)


def write_atomically(path, data):
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode("utf-8"))
    os.replace(tmp, path)


def loops_of(design):
    return design.get("analysis", {}).get("loops", [])


def pole_map(report, design):
    loops = loops_of(design)
    if not loops:
        return
    fig, ax = plt.subplots(figsize=(6, 4.5))
    markers = "oxs^dv+"
    for i, loop in enumerate(loops):
        s = [m["s"] for m in loop["modes"] if not m["deadbeat"]]
        ax.scatter([p[0] for p in s], [p[1] for p in s], marker=markers[i % len(markers)], label=loop["method"])
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_xlabel("Re(s) [1/s]")
    ax.set_ylabel("Im(s) [rad/s]")
    ax.set_title("Closed-loop poles (discrete loops as s = ln(z)/T)")
    ax.legend()
    report.save(fig, "pole_map", "Closed-loop eigenvalues of every loop the design flies (the paper's figure 10).")


def disturbance_steps(report, design):
    loops = [l for l in loops_of(design) if "disturbance_step" in l]
    if not loops:
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    for loop in loops:
        step = loop["disturbance_step"]
        t = step["t_s"]
        y = step["y_m_per_m_s2"]
        for i in range(len(y[0])):
            ax.plot(t, [yk[i][0] for yk in y], label=f"{loop['method']}: y{i + 1}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("position [m] per 1 m/s² of disturbance")
    ax.set_title("Response of the measured position to a unit disturbance step on axis 1")
    ax.legend(fontsize=7)
    report.save(fig, "disturbance_step", "Closed-loop step responses to a constant disturbance (the paper's figure 11): "
                "the disturbance states take the steady-state error to zero; state feedback and the 4-state observer keep one.")


def channel_loops(report, design):
    """Each loop's loop-at-a-time channel responses l_i(jw) (`nyquist`), as a Nyquist plot and beside it a
    Bode plot; the disturbance-observer loops are left out."""
    for loop in loops_of(design):
        if loop["method"].endswith("-dob"):
            continue
        row = f"channel_loops_{loop['method']}"  # the two side by side on the page
        nyquist(report, loop, row)
        bode(report, loop, row)


def nyquist(report, loop, row=None):
    fig, ax = plt.subplots(figsize=(5, 5))
    for ch, curve in enumerate(loop["nyquist"]):
        re = [p[0] for p in curve]
        im = [p[1] for p in curve]
        ax.plot(re, im, label=f"channel {ch + 1}, w > 0")
        ax.plot(re, [-v for v in im], ls="--", lw=0.8, label=f"channel {ch + 1}, w < 0")
    ax.plot([-1], [0], "r+", ms=12)
    ax.set_xlim(-3, 1.5)
    ax.set_ylim(-2.5, 2.5)
    ax.set_aspect("equal")
    ax.set_xlabel("Re l(jw)")
    ax.set_ylabel("Im l(jw)")
    ax.set_title(f"Nyquist, loop broken at the plant input: {loop['method']}")
    ax.legend(fontsize=7)
    report.save(fig, f"nyquist_{loop['method']}", f"Loop-at-a-time Nyquist plot of {loop['method']} "
                "(each channel with the other closed), near the critical point −1 (the paper's figures 14 and 15).",
                row=row)


def bode_curves(loop):
    """Per channel, (magnitude [dB], phase [deg]) of the `nyquist` points on the grid `frequency_rad_s`: the
    phase unwrapped along the grid, its low-frequency end taken in (−315°, 45°] (−180° for a double
    integrator, −270° for a triple). A point where l is zero up to rounding (below 1e-12 of the channel's
    largest |l|, as a discrete loop's zero at z = −1 makes it at the Nyquist frequency) has neither: NaN."""
    curves = []
    for curve in loop["nyquist"]:
        mags = [math.hypot(re, im) for re, im in curve]
        floor = 1e-12 * max(mags, default=0.0)
        mag_db = [20.0 * math.log10(a) if a > floor else math.nan for a in mags]
        phase = [math.degrees(math.atan2(im, re)) if a > floor else math.nan for (re, im), a in zip(curve, mags)]
        last = None
        for k, p in enumerate(phase):
            if math.isnan(p):
                continue
            if last is not None:
                phase[k] -= 360.0 * round((p - last) / 360.0)
            last = phase[k]
        first = next((p for p in phase if not math.isnan(p)), 45.0)
        shift = 360.0 * math.ceil((first - 45.0) / 360.0)
        curves.append((mag_db, [p - shift for p in phase]))
    return curves


def at_frequency(w, values, wq):
    """values on the grid w, interpolated linearly in log w at wq (None outside the grid)."""
    if not w or not (w[0] <= wq <= w[-1]):
        return None
    k = max(1, next(i for i, x in enumerate(w) if x >= wq))
    f = (math.log(wq) - math.log(w[k - 1])) / (math.log(w[k]) - math.log(w[k - 1])) if w[k] > w[k - 1] else 0.0
    return values[k - 1] + f * (values[k] - values[k - 1])


def bode(report, loop, row=None):
    """The Bode plot of the channels of the Nyquist plot, with the margins of `margins.channels`: the phase
    margin at the gain crossover (from the nearest odd multiple of −180°) and the upper gain margin at its
    phase crossover (from 0 dB); the lower gain margin has no frequency in design.json and is in the legend."""
    w = loop["frequency_rad_s"]
    fig, (ax_mag, ax_ph) = plt.subplots(2, 1, figsize=(5, 5), sharex=True)
    margins = {c["channel"]: c for c in loop.get("margins", {}).get("channels", [])}
    criticals = {-180.0}
    labelled = set()

    def once(label):  # channels with the same margins: one legend entry
        if label in labelled:
            return "_nolegend_"
        labelled.add(label)
        return label
    for ch, (mag_db, phase) in enumerate(bode_curves(loop)):
        color = f"C{ch}"
        ax_mag.semilogx(w, mag_db, color=color, label=f"channel {ch + 1}")
        ax_ph.semilogx(w, phase, color=color, label=f"channel {ch + 1}")
        m = margins.get(ch)
        if not m:
            continue
        wc, pm = m.get("gain_crossover_rad_s"), m.get("phase_margin_deg")
        at = at_frequency(w, phase, wc) if wc and pm is not None else None
        if at is not None:
            critical = 360.0 * round((at - pm + 180.0) / 360.0) - 180.0
            criticals.add(critical)
            for ax in (ax_mag, ax_ph):
                ax.axvline(wc, color=color, ls=":", lw=0.8)
            ax_ph.plot([wc, wc], [critical, critical + pm], color=color, lw=2.5, alpha=0.6,
                       label=once(f"PM {fmt(pm, 3)}° at {fmt(wc, 3)} rad/s"))
        wp, gm = m.get("phase_crossover_rad_s"), m.get("gain_margin_upper_db")
        gm_text = f"GM {gain_margin_interval(m)}"
        if wp and gm is not None and w and w[0] <= wp <= w[-1]:
            for ax in (ax_mag, ax_ph):
                ax.axvline(wp, color=color, ls="-.", lw=0.8)
            ax_mag.plot([wp, wp], [-gm, 0.0], color=color, lw=2.5, alpha=0.6, label=once(f"{gm_text}, upper at {fmt(wp, 3)} rad/s"))
        else:
            ax_mag.plot([], [], color=color, lw=2.5, alpha=0.6, label=once(gm_text))
    ax_mag.axhline(0.0, color="k", lw=0.8)
    for c in sorted(criticals):
        ax_ph.axhline(c, color="k", lw=0.8)
    ax_ph.yaxis.set_major_locator(matplotlib.ticker.MaxNLocator(nbins=6, steps=[1, 1.5, 3, 4.5, 9, 10]))
    ax_mag.set_ylabel("|l(jw)| [dB]")
    ax_ph.set_ylabel("arg l(jw) [deg], unwrapped")
    ax_ph.set_xlabel("w [rad/s]")
    ax_mag.set_title(f"Bode, loop broken at the plant input: {loop['method']}")
    ax_mag.legend(fontsize=6)
    ax_ph.legend(fontsize=6)
    report.save(fig, f"bode_{loop['method']}", f"Bode plot of the channels of the Nyquist plot of {loop['method']} "
                "(each channel with the other closed): magnitude and unwrapped phase, the 0 dB and −180° lines, "
                "the phase margin at the gain crossover (dotted) and the upper gain margin at its phase crossover "
                "(dash-dotted), from design.json's margins; where l is zero up to rounding (a discrete loop's zero "
                "at the Nyquist frequency) the curves stop.",
                row=row)


def sigma(report, design):
    loops = loops_of(design)
    if not loops:
        return
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.5), sharex=True)
    for loop in loops:
        w = loop["frequency_rad_s"]
        for ax, key in zip(axes, ("sigma_sensitivity", "sigma_complementary")):
            ax.loglog(w, [max(v[0], 1e-12) for v in loop[key]], label=loop["method"])
    axes[0].set_title("max singular value of S = (I + L)^-1")
    axes[1].set_title("max singular value of T = L (I + L)^-1")
    for ax in axes:
        ax.set_xlabel("w [rad/s]")
        ax.legend(fontsize=7)
    report.save(fig, "sigma", "Input sensitivity and complementary sensitivity of every loop.")


def fmt(x, digits=4):
    if x is None:
        return "∞"
    if isinstance(x, str):
        return x
    if x == 0:
        return "0"
    return f"{x:.{digits}g}"


def gain_margin_interval(channel):
    """A channel's gain margins (`margins.channels[]`) as the interval of gains tolerated, in dB."""
    lower = channel.get("gain_margin_lower_db")
    return f"[{fmt(lower, 3) if lower is not None else '−∞'}, {fmt(channel.get('gain_margin_upper_db'), 3)}] dB"


def margins_table(design):
    rows = []
    for loop in loops_of(design):
        m = loop["margins"]
        gm = ", ".join(gain_margin_interval(c) for c in m["channels"])
        pm = ", ".join(f"{fmt(c['phase_margin_deg'], 3)}°" for c in m["channels"])
        d0, d1 = m["disk_balanced"], m["disk_return_difference"]
        rows.append(f"<tr><td>{html.escape(loop['method'])}</td><td>{loop['domain']}</td><td>{gm}</td><td>{pm}</td>"
                    f"<td>{fmt(d0['alpha'], 3)}: ±{fmt(d0['phase_deg'], 3)}°, [{fmt(d0['gain_lower_db'], 3)}, "
                    f"{fmt(d0['gain_upper_db'], 3)}] dB</td>"
                    f"<td>{fmt(d1['alpha'], 3)}: ±{fmt(d1['phase_deg'], 3)}°</td></tr>")
    if not rows:
        return ""
    return ("<h2>Stability margins, loop broken at the plant input</h2>"
            "<p>Continuous LQR guarantees −6 dB/+∞ and 60° in every channel at once (return-difference disk α ≥ 1); "
            "an observer in the loop can erode that (Doyle 1978), so both are shown.</p>"
            "<table><tr><th>loop</th><th>domain</th><th>gain margin per channel</th><th>phase margin per channel</th>"
            "<th>balanced disk α: phase, gain</th><th>return-difference disk α: phase</th></tr>"
            + "".join(rows) + "</table>")


def modes_table(design):
    rows = []
    for loop in loops_of(design):
        modes = sorted(loop["modes"], key=lambda m: m["natural_frequency_rad_s"])
        text = ", ".join(f"{m['s'][0]:.3g}{'+' if m['s'][1] >= 0 else '−'}{abs(m['s'][1]):.3g}i (ζ {m['damping']:.2f})"
                         for m in modes if m["s"][1] >= 0)
        base = loop["method"].replace("-continuous", "")
        paper = PAPER_TABLE1.get(base, "") if loop["method"] in ("lqr-continuous", "observer-lqr") else ""
        rows.append(f"<tr><td>{html.escape(loop['method'])}</td><td>{text}</td><td>{paper}</td></tr>")
    if not rows:
        return ""
    return ("<h2>Closed-loop eigenvalues (the paper's Table 1)</h2><table><tr><th>loop</th>"
            "<th>ours: s [1/s] (damping), upper half plane</th><th>paper</th></tr>" + "".join(rows) + "</table>")


def metrics_table(metrics):
    if not metrics:
        return ""
    keys = ["terminal_error_m", "rms_error_m", "control_energy", "settling_time_s", "steady_state_error_m"]
    head = "".join(f"<th>{k}</th>" for k in keys)
    rows = []
    for method, m in metrics.items():
        cells = "".join(f"<td>{fmt(m.get(k))}</td>" for k in keys)
        p = PAPER_TABLE2.get(method)
        paper = (f"{p['settling_time_s']} s, {p['steady_state_error']}, {p['control_energy']}" if p else "")
        rows.append(f"<tr><td>{html.escape(method)}</td>{cells}<td>{paper}</td></tr>")
    return ("<h2>Metrics (paper eqs. 23–25; the paper's Table 2 beside ours)</h2><table><tr><th>method</th>"
            + head + "<th>paper: settling, steady-state error, control energy</th></tr>" + "".join(rows) + "</table>")


def truth_table(truth, metrics):
    """The truth model the run flew (metrics.json "truth", docs/hostsim.md): each force with its parameters, the
    guidance under them, and each method's landing miss."""
    if not truth:
        return ""
    rows = []
    for f in truth.get("forces", []):
        params = ", ".join(f"{html.escape(k)} {html.escape(fmt(v) if isinstance(v, float) else str(v))}"
                           for k, v in f.items() if k != "name")
        rows.append(f"<tr><td>{html.escape(f['name'])}</td><td>{params}</td></tr>")
    text = (f"<h2>Truth model</h2><p>{html.escape(truth.get('model', ''))} integration"
            + (f", epoch {html.escape(truth['epoch'])}" if "epoch" in truth else "")
            + (f", guidance reference {html.escape(truth['guidance_reference'])}" if "guidance_reference" in truth
               else "") + ".</p>")
    if rows:
        text += "<table><tr><th>force</th><th>parameters</th></tr>" + "".join(rows) + "</table>"
    g = truth.get("guidance")
    if g:
        text += (f"<p>The Lambert arc flown under these forces misses the target by {fmt(g['lambert_open_loop_miss_m'])}"
                 f" m; the reference followed misses by {fmt(g['reference_miss_m'])} m ({g['iterations']} corrections,"
                 f" {fmt(g['correction_m_s'])} m/s).</p>")
    misses = [(m, r["landing_miss_m"]) for m, r in (metrics or {}).items() if "landing_miss_m" in r]
    if misses:
        text += ("<table><tr><th>method</th><th>landing miss [m]</th></tr>"
                 + "".join(f"<tr><td>{html.escape(m)}</td><td>{fmt(v)}</td></tr>" for m, v in misses) + "</table>")
    return text


def fixed_point_tables(metrics):
    """Per method of a float or q31 run (metrics.json "fixed_point", docs/hostsim.md): the differences to the
    double run of the same method, closed loop and same input, and, for q31, each signal's largest magnitude
    against its declared range."""
    def differences(f):
        of_limit = f.get("max_command_difference_of_limit")
        diff = (f"largest command difference {fmt(f.get('max_command_difference_m_s2'))} m/s²"
                + (f" ({fmt(of_limit * 100.0, 3)} % of the thrusters' limit)" if of_limit is not None else ""))
        for name, key in (("true state", "max_state_difference"), ("estimate", "max_estimate_difference")):
            d = f.get(key) or {}
            if d:
                diff += f"; {name}: " + ", ".join(f"{html.escape(c)} {fmt(v)}" for c, v in d.items())
        return diff

    out = []
    for method, m in (metrics or {}).items():
        f = m.get("fixed_point") if isinstance(m, dict) else None
        if not f:
            continue
        arith = html.escape(str(m.get("arithmetic", "")))
        text = (f"<h2>Fixed point against its design: {html.escape(method)} ({arith} against "
                f"{html.escape(str(f.get('reference', 'double')))})</h2><p>Closed loop: {differences(f)}.</p>")
        if f.get("same_input"):
            text += (f"<p>Same input (the arithmetic alone: a {arith} lane given the double run's measurements): "
                     f"{differences(f['same_input'])}.</p>")
        signals = f.get("signals") or []
        if signals:
            rows = "".join(
                f"<tr><td>{html.escape(s['key'])}</td><td>{html.escape(s['axis'])}</td>"
                f"<td>{html.escape(s['signal'])}</td><td>{fmt(s.get('max_abs'))}</td><td>{fmt(s.get('declared'))}</td>"
                f"<td>{fmt(s.get('limit'))}</td><td>{'yes' if s.get('holds') else '<b>no</b>'}</td>"
                f"<td>{s.get('samples_at_limit', 0)}</td></tr>" for s in signals)
            hold = f.get("ranges_hold")
            text += (f"<p>Declared [firmware] ranges {'hold' if hold else '<b>exceeded</b>'} "
                     "(run <code>hostsim ranges</code> for a proposal).</p>"
                     "<table><tr><th>range</th><th>axis</th><th>signal</th><th>largest |value|</th><th>declared</th>"
                     "<th>q31 limit</th><th>holds</th><th>samples at the limit</th></tr>" + rows + "</table>")
        fr = f.get("firmware_range")
        if fr:
            steps = fr.get("range_exceeded_steps", 0)
            counts = (f"{steps} steps (by class: estimate {fr.get('estimate_range_steps', 0)}, innovation "
                      f"{fr.get('innovation_range_steps', 0)}, command {fr.get('command_range_steps', 0)})")
            if not steps:
                verdict = "no step"
            elif fr.get("holds"):
                verdict = (counts + ": only the command before its per-axis limits, which clamp it to the same "
                           "command as the exact one")
            else:
                verdict = f"<b>{counts}</b>"
            text += ("<p>The firmware's own report (status bit range_exceeded, a sum of the step saturated): "
                     + verdict + ".</p>")
        out.append(text)
    return "".join(out)


def read_csvs(out_dir, metrics):
    runs = {}
    for method in metrics or {}:
        path = os.path.join(out_dir, f"{method}.csv")
        if os.path.exists(path):
            with open(path, newline="") as f:
                reader = csv.reader(f)
                header = next(reader)
                cols = {h: [] for h in header}
                for row in reader:
                    for h, v in zip(header, row):
                        cols[h].append(float(v))
            runs[method] = cols
    return runs


PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>srpctl report: {title}</title>
<style>
body {{ font-family: sans-serif; max-width: 1100px; margin: 2em auto; color: #222; }}
table {{ border-collapse: collapse; margin: 1em 0; font-size: 0.85em; }}
td, th {{ border: 1px solid #bbb; padding: 0.25em 0.5em; text-align: left; vertical-align: top; }}
figure {{ margin: 1.5em 0; }} figure svg {{ max-width: 100%; height: auto; }}
figcaption {{ font-size: 0.85em; color: #444; }}
.row {{ display: flex; gap: 1.5em; }} .row figure {{ flex: 1 1 0; min-width: 0; }}
</style></head>
<body>
<h1>srpctl report: {title}</h1>
{summary}
{tables}
<h2>Figures</h2>
{figures}
<script>
// Marks the page for the headless-browser test: every figure present and rendered with a size.
(function () {{
  var figs = document.querySelectorAll("figure[data-figure]");
  var bad = [];
  figs.forEach(function (f) {{
    var svg = f.querySelector("svg");
    var box = svg ? svg.getBoundingClientRect() : null;
    if (!svg || !box || box.width < 10 || box.height < 10) bad.push(f.getAttribute("data-figure"));
  }});
  document.body.setAttribute("data-figures", String(figs.length));
  document.body.setAttribute("data-figures-broken", bad.join(","));
}})();
</script>
</body></html>
"""


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir")
    ap.add_argument("--design")
    ap.add_argument("--drift", help="an open-loop `hostsim run` of missions/srp-drift-24h.toml")
    ap.add_argument("--montecarlo", help="a `hostsim montecarlo` output directory")
    args = ap.parse_args(argv)
    out_dir = args.dir
    design_path = args.design or next((p for p in (os.path.join(out_dir, "design.json"),
                                                    os.path.join(out_dir, "gains", "design.json"))
                                       if os.path.exists(p)), None)
    if design_path is None:
        print(f"{out_dir}: error: no design.json (expected {out_dir}/design.json or {out_dir}/gains/design.json)",
              file=sys.stderr)
        return 2
    with open(design_path) as f:
        design = json.load(f)
    metrics = None
    truth = None
    link = None
    mpath = os.path.join(out_dir, "metrics.json")
    if os.path.exists(mpath):
        with open(mpath) as f:
            everything = json.load(f)
        # Per method, beside the keys that are not methods (docs/hostsim.md; hostsim hil's link, sil, error).
        metrics = {k: v for k, v in everything.items()
                   if k not in ("unavailable", "truth", "link", "sil", "error", "samples_flown")}
        truth = everything.get("truth")
        link = everything.get("link")
    report = Report(out_dir)
    pole_map(report, design)
    disturbance_steps(report, design)
    channel_loops(report, design)
    sigma(report, design)
    runs = read_csvs(out_dir, metrics)
    simulation_figures(report, runs)
    link_table = hil_timing(report, link)
    if args.drift:
        drift = read_csvs(args.drift, {"open-loop": None})
        if "open-loop" not in drift:
            print(f"{args.drift}: error: no open-loop.csv (run hostsim run ... --method open-loop)", file=sys.stderr)
            return 2
        srp_drift(report, drift["open-loop"])
    campaign_table = ""
    if args.montecarlo:
        try:
            campaign_table = montecarlo(report, args.montecarlo)
        except OSError as e:
            print(f"{args.montecarlo}: error: {e.strerror}: {e.filename} (a hostsim montecarlo output directory)",
                  file=sys.stderr)
            return 2

    name = design.get("mission", {}).get("name", "?")
    summary = (f"<p>Mission <b>{html.escape(name)}</b> ({html.escape(str(design.get('mission', {}).get('file', '')))}, "
               f"SHA-256 {html.escape(str(design.get('mission', {}).get('sha256', ''))[:16])}…), plant "
               f"{html.escape(str(design.get('plant', {}).get('model', '')))}, sample time "
               f"{design.get('discrete', {}).get('sample_time', '?')} s, controller "
               f"{html.escape(str(design.get('controller', {}).get('design', '')))}, observer "
               f"{html.escape(str(design.get('observer', {}).get('design', '')))}"
               f"{' with disturbance states' if design.get('observer', {}).get('disturbance') else ''}.</p>")
    k = design.get("controller", {}).get("K")
    if k:
        summary += "<p>Discrete gain flown K = [" + "; ".join(", ".join(f"{v:.6g}" for v in row) for row in k) + "]</p>"
    tables = (modes_table(design) + margins_table(design) + truth_table(truth, metrics) + metrics_table(metrics)
              + fixed_point_tables(metrics) + link_table + campaign_table)
    page = PAGE.format(title=html.escape(name), summary=summary, tables=tables, figures=report.html())
    write_atomically(os.path.join(out_dir, "report.html"), page)
    print(f"report: {os.path.join(out_dir, 'report.html')} ({len(report.figures)} figures)")
    return 0


def hil_timing(report, link):
    """hostsim hil's link timing (metrics.json link.timing, docs/hil.md): the round trip's (in real time also the
    response's, with the board's clock the board's step time and the commands' interval) histogram against the
    deadline or the period, and a table of the percentiles and the counters."""
    timing = (link or {}).get("timing")
    if not timing or not timing.get("round_trip_s", {}).get("count"):
        return ""
    fig, ax = plt.subplots(figsize=(7, 3.5))
    mode = timing.get("mode")
    names = [("round_trip_s", "round trip")] + ([("response_s", "response (release to command)")]
                                                 if mode == "realtime" else [])
    if mode == "board-clock":
        names += [("step_s", "the board's step (its clock)"), ("interval_s", "between commands")]
    for key, label in names:
        # Only the non-empty bins are stored; bin e spans 10^(e/10) to 10^((e+1)/10) s: the empty ones as zeros.
        held = {round(10 * math.log10(b[0])): b[2] for b in timing[key]["histogram"]}
        first, last = min(held), max(held)
        ax.stairs([held.get(e, 0) for e in range(first, last + 1)],
                  [10 ** (e / 10) for e in range(first, last + 2)], label=label)
    if timing.get("deadline_s"):
        ax.axvline(timing["deadline_s"], color="k", ls="--", label="deadline")
    elif mode == "board-clock":
        ax.axvline(timing["period_s"], color="k", ls="--", label="the board's period")
    ax.set_xscale("log")
    ax.set_yscale("symlog", linthresh=1)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("samples (log above 1)")
    ax.set_title("HIL link latency (%s)" % timing.get("mode", "?"))
    ax.legend(fontsize=7)
    report.save(fig, "hil_latency", "Per-sample latency over the HIL link (metrics.json link.timing, 10 bins a "
                "decade): the round trip, in real time the response from the sample's release to its command, with "
                "the board's clock the step time the board measured and the interval between its commands.")
    rows = ""
    lateness = {"realtime": [("release_lateness_s", "release lateness")],
                "board-clock": [("board_lateness_s", "the board's release lateness")]}.get(mode, [])
    for key, label in names + lateness:
        d = timing[key]
        rows += "<tr><td>%s</td><td>%d</td>%s</tr>" % (label, d["count"], "".join(
            "<td>%s µs</td>" % fmt(d[k] * 1e6) for k in ("median", "p99", "max")))
    counters = "%s B an exchange (lowest baud for the sample time: %s)" % (timing["exchange_bytes"],
                                                                           timing["lowest_baud"])
    if mode == "board-clock":
        counters += ("; the board's clock, period %s ms: %d overruns (%d after the grace period), %d measurements "
                     "after their release" % (fmt(timing["period_s"] * 1e3), timing["board_overruns"],
                                              timing["overruns"], timing["board_missed"]))
    if mode == "realtime":
        counters += ("; period %s ms, deadline %s ms: %d deadline misses (%d in the grace period), %d overruns"
                     % (fmt(timing["period_s"] * 1e3), fmt(timing["deadline_s"] * 1e3), timing["deadline_misses"],
                        timing["grace_misses"], timing["overruns"]))
    return ("<h2>HIL link timing</h2><p>%s, peer %s.</p><table><tr><th></th><th>samples</th><th>median</th>"
            "<th>p99</th><th>max</th></tr>%s</table>" % (html.escape(counters), html.escape(str(link.get("address", ""))),
                                                           rows))


def montecarlo(report, campaign_dir, metric="rms_error_m"):
    """A campaign (docs/montecarlo.md): per method the histogram of a metric over the runs and the metric
    against the drawn injection position error; returns the statistics table (HTML)."""
    with open(os.path.join(campaign_dir, "runs.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(campaign_dir, "statistics.json")) as f:
        stats = json.load(f)
    methods = list(dict.fromkeys(r["method"] for r in rows))
    fig, axes = plt.subplots(2, len(methods), figsize=(4.2 * len(methods), 6.4), squeeze=False)
    for i, m in enumerate(methods):
        mine = [r for r in rows if r["method"] == m and r[metric] not in ("", "nan", "inf", "-inf")]
        v = [float(r[metric]) for r in mine]
        dr = [math.sqrt(sum(float(r[f"dr_{c}_m"]) ** 2 for c in "xyz")) for r in mine]
        failed = sum(r["status"] == "failed" for r in rows if r["method"] == m)
        axes[0][i].hist(v, bins=30, color="tab:blue")
        axes[0][i].set_title(f"{m} ({len(v)} runs, {failed} failed)")
        axes[0][i].set_xlabel(f"{metric}")
        axes[0][i].set_ylabel("runs")
        axes[1][i].scatter(dr, v, s=6)
        axes[1][i].set_xlabel("|injection position dispersion| [m]")
        axes[1][i].set_ylabel(metric)
    fig.tight_layout()
    report.save(fig, "montecarlo_dispersion", f"Monte Carlo campaign ({len(rows) // max(1, len(methods))} runs): "
                f"{metric} per method, histogram and against the drawn injection position error.")
    keys = ["terminal_error_m", "rms_error_m", "control_energy", "settling_time_s", "steady_state_error_m"]
    out = ["<h2>Monte Carlo campaign</h2><table><tr><th>method</th><th>runs: ok / saturated / diverged / failed</th>"
           + "".join(f"<th>{k}: mean ± std, p99, worst (run)</th>" for k in keys) + "</tr>"]
    for m, st in stats["methods"].items():
        counts = st["status"]
        cells = []
        for k in keys:
            x = st["metrics"].get(k)
            cells.append(f"<td>{fmt(x['mean'])} ± {fmt(x['std'])}, {fmt(x['p99'])}, {fmt(x['worst'])} ({x['worst_run']})</td>"
                         if x and x.get("count") else "<td>–</td>")
        out.append(f"<tr><td>{html.escape(m)}</td><td>{counts['ok']} / {counts['saturated']} / {counts['diverged']} / "
                   f"{counts['failed']}</td>{''.join(cells)}</tr>")
    return "".join(out) + "</table>"


def srp_drift(report, cols):
    """The paper's figure 1: the uncontrolled deviation from the reference orbit under SRP."""
    t_h = [t / 3600.0 for t in cols["t_s"]]
    comps = [c for c in ("x_m", "y_m", "z_m") if c in cols]
    norm = [math.sqrt(sum(cols[c][k] ** 2 for c in comps)) for k in range(len(t_h))]
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for c in comps:
        axes[0].plot(t_h, cols[c], label=c.replace("_m", ""))
    axes[0].set_xlabel("t [h]")
    axes[0].set_ylabel("deviation [m] (inertial axes)")
    axes[0].set_title("SRP drift over 24 h, no control")
    axes[0].legend()
    axes[1].plot(t_h, norm)
    axes[1].set_xlabel("t [h]")
    axes[1].set_ylabel("|position error| [m]")
    axes[1].set_title("Position error from the drift")
    report.save(fig, "srp_drift_24h", "The paper's figure 1: 24 hours of SRP on an uncontrolled 500 kg, 20 m² "
                "satellite in a 500 km orbit (missions/srp-drift-24h.toml: cannonball, cr = 2, cylindrical shadow), "
                "the nonlinear orbit integrated as the deviation from the reference orbit.")


def simulation_figures(report, runs):
    """Figures from hostsim's CSVs (docs/hostsim.md): deviation from the guidance path, its norm against
    time, the estimation error and the commands, per method."""
    if not runs:
        return
    n = max(len(c["t_s"]) for c in runs.values())
    every = max(1, n // 4000)
    # Every sample of the first 2000 (the transient), then every `every`-th: about 6000 points per curve.
    keep = sorted(set(range(min(n, 2000))) | set(range(0, n, every)))

    def thin(v):
        return [v[k] for k in keep if k < len(v)]

    def position_columns(cols):
        return [c for c in ("x_m", "y_m", "z_m") if c in cols] or [c for c in cols if c.startswith("x") and c.endswith("_u")][:1]

    fig, ax = plt.subplots(figsize=(6, 5))
    for method, cols in runs.items():
        pos = position_columns(cols)
        if len(pos) >= 2:
            ax.plot(thin(cols[pos[0]]), thin(cols[pos[1]]), label=method)
    ax.plot([0], [0], "k+", ms=12, label="guidance path")
    ax.set_xlabel("deviation x [m]")
    ax.set_ylabel("deviation y [m]")
    ax.set_xscale("symlog", linthresh=1e-3)
    ax.set_yscale("symlog", linthresh=1e-3)
    ax.xaxis.set_major_locator(matplotlib.ticker.SymmetricalLogLocator(base=100, linthresh=1e-3))
    ax.yaxis.set_major_locator(matplotlib.ticker.SymmetricalLogLocator(base=100, linthresh=1e-3))
    ax.set_title("Trajectory relative to the guidance path (orbital plane)")
    ax.legend(fontsize=7)
    report.save(fig, "trajectory", "The spacecraft's deviation from the Lambert reference arc in the orbital plane, "
                "per method (the paper's trajectory figures); symmetric-log axes, linear within 1 mm.")

    def error_figure(curves, ylabel, title, name, caption):
        """|error| against time on log axes, one curve per method: (method, t, error) triples."""
        fig, ax = plt.subplots(figsize=(7, 4))
        for method, t, err in curves:
            ax.semilogy(thin(t), [max(e, 1e-12) for e in thin(err)], label=method)
        ax.set_xscale("symlog", linthresh=10.0)
        ax.set_xlabel("t [s] (linear below 10 s)")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.legend(fontsize=7)
        report.save(fig, name, caption)

    def distance(cols, a, b=None):
        return [math.sqrt(sum((cols[p][k] - (cols[q][k] if b else 0.0)) ** 2 for p, q in zip(a, b or a)))
                for k in range(len(cols["t_s"]))]

    # The orbital plane, absolute: Earth, the guidance path (the Lambert arc) and each method's trajectory.
    absolute = {m: c for m, c in runs.items() if "ref_x_m" in c and "ref_y_m" in c}
    if absolute:
        fig, ax = plt.subplots(figsize=(6, 6))
        earth = plt.Circle((0, 0), 6378.137, color="#9cc3e6", zorder=0)
        ax.add_patch(earth)
        first = next(iter(absolute.values()))
        ax.plot([v / 1e3 for v in thin(first["ref_x_m"])], [v / 1e3 for v in thin(first["ref_y_m"])], "k--", lw=1.5,
                label="guidance path (Lambert arc)", zorder=3)
        for method, cols in absolute.items():
            ax.plot([(r + d) / 1e3 for r, d in zip(thin(cols["ref_x_m"]), thin(cols["x_m"]))],
                    [(r + d) / 1e3 for r, d in zip(thin(cols["ref_y_m"]), thin(cols["y_m"]))], label=method, zorder=2)
        ax.plot([first["ref_x_m"][0] / 1e3], [first["ref_y_m"][0] / 1e3], "go", label="MECO")
        ax.plot([first["ref_x_m"][-1] / 1e3], [first["ref_y_m"][-1] / 1e3], "r*", ms=10, label="end of the arc")
        span = max(max(abs(v) for v in first["ref_x_m"]), max(abs(v) for v in first["ref_y_m"])) / 1e3 * 1.3
        ax.set_xlim(-span, span)
        ax.set_ylim(-span, span)
        ax.set_aspect("equal")
        ax.set_xlabel("x [km] (inertial)")
        ax.set_ylabel("y [km] (inertial)")
        ax.set_title("Trajectories against the guidance path")
        ax.legend(fontsize=7, loc="lower left")
        report.save(fig, "orbital_plane", "Trajectories of every method against the Lambert guidance path in the orbital "
                    "plane, Earth to scale (the paper's figures 3, 4, 6 and 8; diverging methods leave the frame).")

    # The four states of method C (the paper's figure 7).
    for method in ("observer-lqr", "observer-lqr-dob"):
        cols = runs.get(method)
        if not cols or "vx_m_s" not in cols:
            continue
        fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
        for c in ("x_m", "y_m", "z_m"):
            if c in cols:
                axes[0].plot(thin(cols["t_s"]), thin(cols[c]), label=c[:-2])
        for c in ("vx_m_s", "vy_m_s", "vz_m_s"):
            if c in cols:
                axes[1].plot(thin(cols["t_s"]), thin(cols[c]), label=c[:-4])
        for ax, unit in zip(axes, ("deviation [m]", "velocity deviation [m/s]")):
            ax.set_xscale("symlog", linthresh=10.0)
            ax.set_xlabel("t [s] (linear below 10 s)")
            ax.set_ylabel(unit)
            ax.legend()
        axes[0].set_title(f"State response, {method}")
        report.save(fig, f"states_{method}", f"The states of the closed loop {method} against time "
                    "(the paper's figure 7).")

    error_figure([(m, c["t_s"], distance(c, position_columns(c))) for m, c in runs.items()],
                 "|position error| [m]", "Position error against time", "position_error",
                 "Distance from the guidance path against time, per method (the paper's position-error figures).")
    estimated = []
    for method, cols in runs.items():
        pos = position_columns(cols)
        hats = [p.replace("_m", "hat_m") for p in pos]
        if all(h in cols for h in hats):
            estimated.append((method, cols["t_s"], distance(cols, hats, pos)))
    if estimated:
        error_figure(estimated, "|x̂ − x| position [m]", "State estimation error", "estimation_error",
                     "Position estimation error of the observer methods (the paper's figure 12).")

    controlled = {m: c for m, c in runs.items() if any(k.startswith("u") and k.endswith("_m_s2") for k in c)}
    if controlled:
        fig, ax = plt.subplots(figsize=(7, 4))
        for method, cols in controlled.items():
            us = [k for k in cols if k.startswith("u") and k.endswith("_m_s2")]
            if all(v == 0.0 for k in us for v in cols[k]):
                continue
            for k in us:
                ax.plot(thin(cols["t_s"]), thin(cols[k]), label=f"{method}: {k}")
        ax.set_xscale("symlog", linthresh=1.0)
        ax.set_xlabel("t [s] (linear below 1 s)")
        ax.set_ylabel("applied command [m/s²]")
        ax.set_title("Control inputs")
        ax.legend(fontsize=6, ncol=2)
        report.save(fig, "control_inputs", "Commanded accelerations actually applied, per method "
                    "(the paper's figure 13).")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
