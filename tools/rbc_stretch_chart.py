# SPDX-License-Identifier: MIT
"""Optical-tweezers stretching, charted: runs cases/cells/rbc_stretch.yaml (no release) at mesh
resolutions 252, 492, 1002, 1962 vertices and, at 492 vertices, for shear moduli 5-10 uN/m; plots
the axial and transverse diameters against force next to both digitisations of Mills et al. (2004)
(mean and error bars) and the DPD model curve of Fedosov et al. (2010); writes the table of RMS
deviations from the set A mean as CSV.

Needs Debian's python3-matplotlib (/usr/bin/python3) and a built hemosph:
  /usr/bin/python3 tools/rbc_stretch_chart.py -o docs/rbc_stretch.png
(--reuse skips runs whose stretch.csv exists). About 6 min on 2 cores.
"""
import argparse
import csv
import json
import math
import os
import subprocess
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

CASE = "cases/cells/rbc_stretch.yaml"
REF = "cases/validation/reference"


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def run(out, sets, reuse):
    if not (reuse and os.path.exists(os.path.join(out, "stretch.csv"))):
        cmd = ["build/hemosph", "run", CASE, "--out", out, "--overwrite", "--set", "stretch.release=false"]
        for s in sets:
            cmd += ["--set", s]
        # Exit status 1 is a failed validation row (a stiff modulus leaves the band): data here.
        rc = subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode
        if rc not in (0, 1):
            raise RuntimeError(f"{' '.join(cmd)} failed with status {rc}")
    return [{k: float(v) for k, v in r.items()} for r in rows(os.path.join(out, "stretch.csv"))]


def rms(sim, ref, key_sim, key_ref):
    s = 0.0
    for a, b in zip(sim, ref):
        s += (a[key_sim] - float(b[key_ref])) ** 2
    return math.sqrt(s / len(sim))


def in_band(sim, set_a, set_b):
    """Force levels whose D_A and D_T both lie in the union of the two data sets' error bars."""
    n = 0
    for s, a, b in zip(sim, set_a, set_b):
        ok = True
        for key in ("DA", "DT"):
            lo = min(float(a[f"{key}_lo_um"]), float(b[f"{key}_lo_um"]))
            hi = max(float(a[f"{key}_hi_um"]), float(b[f"{key}_hi_um"]))
            ok = ok and lo <= s[f"{key}_um"] <= hi
        n += ok
    return n


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("-o", "--output", default="docs/rbc_stretch.png")
    ap.add_argument("--runs", default="runs/rbc_stretch_chart")
    ap.add_argument("--reuse", action="store_true")
    args = ap.parse_args()
    set_a = rows(os.path.join(REF, "rbc_stretch_exp_setA_hemocell.csv"))
    set_b = rows(os.path.join(REF, "rbc_stretch_exp_setB_korali_mills2004.csv"))
    fedosov = [r for r in rows(os.path.join(REF, "rbc_stretch_model_curves.csv")) if r["curve"] == "fedosov2010_DPD"]

    meshes = [252, 492, 1002, 1962]
    moduli = [5.0, 5.5, 6.3, 8.0, 10.0]
    jobs = {("n", n): (os.path.join(args.runs, f"n{n}"), [f"cell.vertices={n}"]) for n in meshes}
    for mu in moduli:
        jobs[("mu", mu)] = (os.path.join(args.runs, f"mu{mu}"), ["cell.vertices=492", f"cell.shear_modulus={mu} uN/m"])
    with ThreadPoolExecutor(max_workers=2) as pool:
        futures = {k: pool.submit(run, out, sets, args.reuse) for k, (out, sets) in jobs.items()}
        results = {k: f.result() for k, f in futures.items()}

    table = []
    for (kind, value), sim in results.items():
        table.append({"variant": kind, "value": value,
                      "rms_DA_setA_um": rms(sim, set_a, "DA_um", "DA_mean_um"),
                      "rms_DT_setA_um": rms(sim, set_a, "DT_um", "DT_mean_um"),
                      "DA_193pN_um": sim[-1]["DA_um"], "DT_193pN_um": sim[-1]["DT_um"],
                      "max_area_dev": max(abs(r["area_ratio"] - 1) for r in sim),
                      "max_volume_dev": max(abs(r["volume_ratio"] - 1) for r in sim),
                      "levels_in_band": in_band(sim, set_a, set_b), "levels": len(sim)})
    csv_path = os.path.splitext(args.output)[0] + ".csv"
    with open(csv_path, "w", newline="") as f:
        f.write("# Optical-tweezers stretching: RMS deviation from the Mills 2004 set A means, by mesh (n, at 5.5 uN/m) and shear modulus (mu, uN/m, at 492 vertices)\n")
        w = csv.DictWriter(f, fieldnames=list(table[0].keys()))
        w.writeheader()
        for r in table:
            w.writerow({k: (f"{v:.4f}" if isinstance(v, float) else v) for k, v in r.items()})

    fig, axes = plt.subplots(1, 2, figsize=(12, 5))
    for ax, (title, runs) in zip(axes, [("mesh resolution (mu0 = 5.5 uN/m)", [("n", n) for n in meshes]),
                                         ("shear modulus (492 vertices)", [("mu", m) for m in moduli])]):
        for data, label, fmt, shift in [(set_a, "Mills 2004, set A (HemoCell)", "o", 0.0), (set_b, "Mills 2004, set B (Korali)", "s", 1.5)]:
            f = [float(r["force_pN"]) + shift for r in data]
            for key, c in [("DA", "tab:blue"), ("DT", "tab:red")]:
                m = [float(r[f"{key}_mean_um"]) for r in data]
                lo = [float(r[f"{key}_lo_um"]) for r in data]
                hi = [float(r[f"{key}_hi_um"]) for r in data]
                ax.errorbar(f, m, yerr=[[a - b for a, b in zip(m, lo)], [b - a for a, b in zip(m, hi)]], fmt=fmt, color=c,
                            mfc="none" if shift else c, alpha=0.55, capsize=2, label=f"{label}" if key == "DA" else None)
        ax.plot([float(r["force_pN"]) for r in fedosov], [float(r["DA_um"]) for r in fedosov], "k:", label="Fedosov 2010 DPD model")
        ax.plot([float(r["force_pN"]) for r in fedosov], [float(r["DT_um"]) for r in fedosov], "k:")
        for i, k in enumerate(runs):
            sim = results[k]
            lab = f"hemosph {k[1]} vertices" if k[0] == "n" else f"hemosph mu0 = {k[1]} uN/m"
            shade = 0.25 + 0.75 * i / max(1, len(runs) - 1)
            ax.plot([r["force_pN"] for r in sim], [r["DA_um"] for r in sim], "-", color=(0, 0, shade), label=lab)
            ax.plot([r["force_pN"] for r in sim], [r["DT_um"] for r in sim], "-", color=(shade, 0, 0))
        ax.set_xlabel("stretching force on each bead (pN)")
        ax.set_ylabel("diameter (um): axial (blue), transverse (red)")
        ax.set_title(title)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="center right")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output} and {csv_path}")
    for r in table:
        print(r)


if __name__ == "__main__":
    main()
