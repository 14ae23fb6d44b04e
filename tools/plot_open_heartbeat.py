#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# A heartbeat of vessels with a real inlet and outlet (cases/vessels/*_open_heartbeat.yaml), from
# their run folders' vessel.csv and wall_profile.csv, against the phase of the physical cycle (time
# compression undone from summary.json): the mean speed the inlet prescribes and the one measured
# along the vessel (top), the peak wall pressure above the outlet's absolute pressure (the largest
# axial bin mean, and faint the largest single wall particle; middle), and
# the wall pressure along the axis at the output frames nearest peak and trough inflow (bottom).
# Prints, per run, the flow's lag behind the inflow and how far the pressure drop strays from
# quasi-steady (drop proportional to the flow, fitted over the cycle after the start-up).
#   tools/plot_open_heartbeat.py runs/tube_open_heartbeat runs/stenosis_75_open_heartbeat --out docs/open_heartbeat.png
import argparse
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def table(path):
    if not os.path.exists(path):
        sys.exit(f"plot_open_heartbeat: {path} is missing (run a case with open ends and a vessel there)")
    with open(path) as f:
        comment = f.readline()
    return comment, np.genfromtxt(path, delimiter=",", names=True, skip_header=1)


def run(folder):
    summary = json.load(open(os.path.join(folder, "summary.json")))
    par = summary["parameters"]
    K, T = par.get("time_compression", 1.0), par.get("physical_period_s", 0.8)
    comment, v = table(os.path.join(folder, "vessel.csv"))
    if "inlet_mean_speed_m_s" not in v.dtype.names:
        sys.exit(f"plot_open_heartbeat: {folder}/vessel.csv has no inlet_mean_speed_m_s: not a vessel with open ends")
    m = re.search(r"outlet bin at ([0-9.eE+-]+) Pa", comment)
    reference = float(m.group(1)) if m else 0.0
    _, w = table(os.path.join(folder, "wall_profile.csv"))
    return dict(name=summary.get("case", os.path.basename(os.path.normpath(folder))), K=K, T=T, v=v, w=w,
                ref=reference)


def phase(r, t):
    return 360.0 * ((r["K"] * t / r["T"]) % 1.0)


def report(r):
    v = r["v"]
    t, u_in, u = v["time_s"], v["inlet_mean_speed_m_s"], v["mean_velocity_m_s"]
    keep = t > 0.1 * t[-1]  # past the start from rest (R^2 / nu is 4 % of the compressed period)
    omega = 2.0 * np.pi * r["K"] / r["T"]
    # Lag of the measured mean speed behind the inflow: the phase of the fundamental of each.
    def fundamental(y):
        return np.sum((y - y[keep].mean())[keep] * np.exp(-1j * omega * t[keep]))
    lag = np.degrees(np.angle(fundamental(u_in) / fundamental(u)))
    drop = v["pressure_drop_Pa"]
    k = np.sum(drop[keep] * u[keep]) / np.sum(u[keep] ** 2)
    stray = np.sqrt(np.mean((drop[keep] - k * u[keep]) ** 2)) / np.max(np.abs(drop[keep]))
    bins = v["peak_bin_wall_pressure_Pa"] - r["ref"]
    kb = np.sum(bins[keep] * u[keep]) / np.sum(u[keep] ** 2)
    stray_b = np.sqrt(np.mean((bins[keep] - kb * u[keep]) ** 2)) / np.max(np.abs(bins[keep]))
    print(f"{r['name']}: K = {r['K']:g}; mean speed lags the inflow by {lag:.2f} deg, swing "
          f"{abs(fundamental(u) / fundamental(u_in)):.4f} of the inflow's; pressure drop = {k:.4g} Pa per m/s "
          f"of mean speed, RMS off quasi-steady {100 * stray:.2f} % of its peak; largest bin-mean wall pressure "
          f"{np.nanmax(bins):.2f} Pa above the outlet ({kb:.4g} Pa per m/s, RMS off quasi-steady "
          f"{100 * stray_b:.2f} %); largest single wall particle {np.nanmax(v['peak_wall_pressure_Pa']) - r['ref']:.2f} Pa")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    runs = [run(f) for f in a.runs]
    fig, (top, mid, bottom) = plt.subplots(3, 1, figsize=(6.6, 8.4))
    for i, r in enumerate(runs):
        c = f"C{i}"
        v = r["v"]
        ph = phase(r, v["time_s"])
        order = np.argsort(ph)
        if i == 0:
            top.plot(ph[order], 1e3 * v["inlet_mean_speed_m_s"][order], "k--", lw=1.0, label="prescribed at the inlet")
        top.plot(ph[order], 1e3 * v["mean_velocity_m_s"][order], c, lw=1.0, label=f"{r['name']}: along the vessel")
        mid.plot(ph[order], (v["peak_wall_pressure_Pa"] - r["ref"])[order], c, lw=0.5, alpha=0.35,
                 label=f"{r['name']}: largest single wall particle")
        mid.plot(ph[order], (v["peak_bin_wall_pressure_Pa"] - r["ref"])[order], c, lw=1.6,
                 label=f"{r['name']}: largest axial bin mean")
        w = r["w"]
        frames = np.unique(w["time_s"])
        for target, ls in ((90.0, "-"), (270.0, ":")):
            best = frames[np.argmin(np.abs(((phase(r, frames) - target + 180.0) % 360.0) - 180.0))]
            rows = w["time_s"] == best
            bottom.plot(1e6 * w["x_m"][rows], w["wall_pressure_mean_Pa"][rows] - r["ref"], c, ls=ls,
                        label=f"{r['name']}, {phase(r, best):.0f} deg")
        report(r)
    top.set_xlabel("phase of the physical cycle (deg)")
    top.set_ylabel("mean speed (mm/s)")
    top.legend(fontsize=7)
    mid.set_xlabel("phase of the physical cycle (deg)")
    mid.set_ylabel("peak wall pressure - outlet (Pa)")
    mid.legend(fontsize=7)
    bottom.set_xlabel("x (um)")
    bottom.set_ylabel("wall pressure - outlet (Pa)")
    bottom.legend(fontsize=7)
    fig.suptitle(f"a heartbeat with open ends, outlet at {runs[0]['ref']:.0f} Pa absolute")
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"plot_open_heartbeat: wrote {a.out}")


if __name__ == "__main__":
    main()
