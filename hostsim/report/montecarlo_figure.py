#!/usr/bin/python3
"""One figure of a `hostsim montecarlo` campaign (docs/montecarlo.md): per method, the histogram of a metric
over the runs, and that metric against the drawn injection position error |dr|.
Usage: montecarlo_figure.py DIR [--metric rms_error_m] [--out DIR/dispersion.png]"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("dir")
ap.add_argument("--metric", default="rms_error_m")
ap.add_argument("--out", default=None)
a = ap.parse_args()
with open(os.path.join(a.dir, "runs.csv")) as f:
    rows = list(csv.DictReader(f))
methods = list(dict.fromkeys(r["method"] for r in rows))
fig, axes = plt.subplots(2, len(methods), figsize=(4.2 * len(methods), 6.4), squeeze=False)
for i, m in enumerate(methods):
    mine = [r for r in rows if r["method"] == m and r[a.metric] not in ("", "nan", "inf", "-inf")]
    v = [float(r[a.metric]) for r in mine]
    dr = [math.sqrt(sum(float(r[f"dr_{c}_m"]) ** 2 for c in "xyz")) for r in mine]
    failed = sum(r["status"] == "failed" for r in rows if r["method"] == m)
    axes[0][i].hist(v, bins=30, color="tab:blue")
    axes[0][i].set_title(f"{m} ({len(v)} runs, {failed} failed)")
    axes[0][i].set_xlabel(a.metric)
    axes[1][i].scatter(dr, v, s=6)
    axes[1][i].set_xlabel("|injection position dispersion| [m]")
    axes[1][i].set_ylabel(a.metric)
fig.tight_layout()
out = a.out or os.path.join(a.dir, "dispersion.png")
fig.savefig(out, dpi=90)
print(out)
