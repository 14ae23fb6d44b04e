#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Accuracy against cost: runs validation cases over resolution x kernel x integrator x viscosity
model, and writes each run's error (the case's own metric against its analytical or published
reference, from summary.json) with its CPU seconds and peak memory to docs/accuracy_cost.csv; the
chart docs/accuracy_cost.png plots error against CPU seconds per case with the Pareto front (runs
that no other run beats on both) marked. Cases:
  - start-up Poiseuille (cases/validation/poiseuille_2d.yaml): largest L2 velocity error over the
    published times (Morris et al. 1997 series solution);
  - Womersley channel, alpha = 3 (womersley_channel_2d.yaml): largest amplitude error (centre
    velocity, flow rate, wall shear stress) against the exact solution;
  - 75 % stenosis, 2D channel (stenosis_lubrication_75_2d.yaml): excess pressure drop against
    the Stokes flow (lubrication theory extended to 4th order in the wall slope);
  - RBC stretching (cases/cells/rbc_stretch.yaml, no release) over the membrane mesh (252-1962
    vertices): the axial diameter at 193 pN against the finest mesh's (self-convergence: the model's
    own error against Mills et al. 2004 is in docs/cells.md);
  - a red blood cell in a capillary (cases/cells/rbc_capillary.yaml, 10 ms) over the plasma spacing
    (1-0.5 um) with a membrane mesh to match: the cell's speed over the mean flow, V/U, against the
    finest run's (self-convergence; about 1.5 h on one core).
Kernels go with their usual support: quintic at h = dp (Morris et al.), Wendland C2 at h = 1.3 dp.
Needs Debian's python3-matplotlib (/usr/bin/python3) and a built hemosph:
  /usr/bin/python3 tools/accuracy_cost.py -o docs/accuracy_cost.png     (about 1.5 h on 2 cores)
  --only TEXT reruns the cases whose label contains TEXT and keeps the other rows of the CSV.
"""
import argparse
import csv
import itertools
import json
import os
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KERNELS = {"quintic": 1.0, "wendland_c2": 1.3}
WOMERSLEY_H = 1.07047e-3  # m, the case's half-width


def poiseuille_error(rows):
    return max(r["value"] for r in rows if "L2 velocity error" in r["metric"])


def womersley_error(rows):
    return max(r["value"] for r in rows if "amplitude" in r["metric"])


def stenosis_error(rows):
    return max(r["value"] for r in rows if "pressure drop" in r["metric"])


def stretch_axial(rows):
    return next(r["value"] for r in rows if r["metric"].startswith("D_A at 193"))


def capillary_speed(rows):
    return next(r["value"] for r in rows if r["metric"].startswith("V/U"))


def sweeps():
    """(case label, case file, error function, list of (label, --set list))."""
    out = []
    runs = []
    for dp, (k, ratio), integ, visc in itertools.product((100, 50, 25), KERNELS.items(), ("symplectic", "verlet"),
                                                        ("morris_1997", "monaghan_2005")):
        runs.append((dict(resolution=f"L/{1000 // dp}", kernel=k, integrator=integ, viscosity=visc),
                     [f"particles.spacing={dp}um", f"particles.kernel={k}", f"particles.smoothing_ratio={ratio}",
                      f"methods.integrator={integ}", f"methods.viscosity={visc}"]))
    out.append(("Poiseuille (start-up, 2D)", "cases/validation/poiseuille_2d.yaml", poiseuille_error, runs))
    runs = []
    for n, (k, ratio), visc in itertools.product((5, 10, 20), KERNELS.items(), ("morris_1997", "monaghan_2005")):
        dp = WOMERSLEY_H / n
        runs.append((dict(resolution=f"h/{n}", kernel=k, integrator="symplectic", viscosity=visc),
                     [f"particles.spacing={dp:.9g}m", f"vessel.length={6 * dp:.9g}m", f"particles.kernel={k}",
                      f"particles.smoothing_ratio={ratio}", f"methods.viscosity={visc}"]))
    out.append(("Womersley, alpha = 3 (2D)", "cases/validation/womersley_channel_2d.yaml", womersley_error, runs))
    runs = []
    for dp, (k, ratio) in itertools.product((4, 2, 1), KERNELS.items()):
        runs.append((dict(resolution=f"R0/{20 // dp}", kernel=k, integrator="symplectic", viscosity="morris_1997"),
                     [f"particles.spacing={dp}um", f"particles.kernel={k}", f"particles.smoothing_ratio={ratio}"]))
    out.append(("75 % stenosis, pressure drop (2D)", "cases/validation/stenosis_lubrication_75_2d.yaml", stenosis_error, runs))
    runs = []
    for n in (252, 492, 1002, 1962):
        runs.append((dict(resolution=f"{n} v", kernel="membrane", integrator="relaxation", viscosity="none"),
                     [f"cell.vertices={n}", "stretch.release=false"]))
    out.append((STRETCH, "cases/cells/rbc_stretch.yaml", stretch_axial, runs))
    runs = []
    # The coupled case: plasma spacing with a membrane mesh of about its edge length (252 vertices:
    # edge ~0.8 um; 492: ~0.57 um), so that the markers stay closer than the fluid's spacing.
    # Spacings divide the 16 um segment: 16, 20, 24, 32 across it.
    for across, n in ((16, 252), (20, 252), (24, 492), (32, 492)):
        dp = 16.0 / across
        runs.append((dict(resolution=f"{dp:.3g} um / {n} v", kernel="wendland_c2", integrator="symplectic",
                          viscosity="morris_1997"),
                     [f"particles.spacing={dp:.9g}um", f"cell.vertices={n}", f"time.end={CAPILLARY_END_MS}ms"]))
    out.append((CAPILLARY, "cases/cells/rbc_capillary.yaml", capillary_speed, runs))
    return out


STRETCH = "RBC stretching, D_A at 193 pN vs finest mesh"
CAPILLARY = "RBC in a capillary, V/U vs finest (coupled)"
CAPILLARY_END_MS = 10


def self_convergence(table):
    """The stretching and capillary rows carry the measured value (D_A, V/U); their error is the
    difference from the finest resolution's (the stretching: most vertices; the capillary: the
    smallest plasma spacing)."""
    for case, fineness in ((STRETCH, lambda t: int(t["resolution"].split()[0])),
                           (CAPILLARY, lambda t: -float(t["resolution"].split()[0]))):
        rows = [t for t in table if t["case"] == case and t.get("fresh") and t["error"] == t["error"]]
        if not rows:
            continue
        finest = max(rows, key=fineness)
        ref = finest["error"]
        for t in rows:
            t["error"] = abs(t["error"] - ref) / ref if t is not finest else float("nan")
        finest["status"] = "reference"


def run(case, sets, out_dir, threads, hemosph):
    """Runs hemosph; returns (status, rows, CPU seconds, peak memory in MiB) of that child alone."""
    cmd = [hemosph, "run", case, "--out", out_dir, "--overwrite"] + (["--threads", str(threads)] if threads else [])
    for s in sets + ["output.snapshots=false"]:
        cmd += ["--set", s]
    with open(os.devnull, "w") as null:
        p = subprocess.Popen(cmd, stdout=null, stderr=null)
        _, status, usage = os.wait4(p.pid, 0)
    code = os.waitstatus_to_exitcode(status)
    rows = []
    summary = os.path.join(out_dir, "summary.json")
    if os.path.exists(summary):
        with open(summary) as f:
            v = json.load(f).get("validation", {})
            rows = v if isinstance(v, list) else v.get("rows", [])  # the stretch case lists its rows directly
    return code, rows, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024.0


def pareto(points):
    """Indices of the points (cost, error) that no other point beats on both."""
    front = []
    for i, (c, e) in enumerate(points):
        if not any((c2 <= c and e2 <= e) and (c2 < c or e2 < e) for c2, e2 in points):
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("-o", "--output", default="docs/accuracy_cost.png")
    ap.add_argument("--runs", default="runs/accuracy_cost")
    ap.add_argument("--hemosph", default="build/hemosph", help="the hemosph binary (a copy keeps a long sweep apart from rebuilds)")
    ap.add_argument("--threads", type=int, default=0, help="OpenMP threads per run (default: all cores)")
    ap.add_argument("--only", default="", help="rerun only the cases whose label contains this; keep the other rows")
    args = ap.parse_args()
    csv_path = os.path.splitext(args.output)[0] + ".csv"
    table = []
    if args.only and os.path.exists(csv_path):
        with open(csv_path, newline="") as f:
            kept = [r for r in csv.DictReader(line for line in f if not line.startswith("#")) if args.only not in r["case"]]
        for r in kept:
            r.pop("pareto", None)
            for k in ("error", "cpu_seconds", "peak_memory_mib"):
                r[k] = float(r[k])
        table += kept
    for label, case, error_of, runs in sweeps():
        if args.only and args.only not in label:
            continue
        for k, (params, sets) in enumerate(runs):
            out = os.path.join(args.runs, os.path.splitext(os.path.basename(case))[0], str(k))
            code, rows, cpu, mib = run(case, sets, out, args.threads, args.hemosph)
            error = error_of(rows) if code in (0, 1) and rows else float("nan")
            table.append(dict(case=label, **params, status="completed" if code in (0, 1) else f"stopped ({code})",
                              error=error, cpu_seconds=cpu, peak_memory_mib=mib, fresh=True))
            print(table[-1], flush=True)
    self_convergence(table)
    with open(csv_path, "w", newline="") as f:
        f.write("# Accuracy against cost (tools/accuracy_cost.py): the case's error metric, CPU seconds (user + system) "
                "and peak memory of each run; pareto = on the front\n")
        cases = list(dict.fromkeys(t["case"] for t in table))
        for c in cases:
            done = [t for t in table if t["case"] == c and t["error"] == t["error"]]
            for i in pareto([(t["cpu_seconds"], t["error"]) for t in done]):
                done[i]["pareto"] = True
        w = csv.DictWriter(f, fieldnames=["case", "resolution", "kernel", "integrator", "viscosity", "status", "error",
                                          "cpu_seconds", "peak_memory_mib", "pareto"])
        w.writeheader()
        for t in table:
            w.writerow({**{k: v for k, v in t.items() if k != "fresh"}, "pareto": t.get("pareto", False)})
    fig, axes = plt.subplots(1, len(cases), figsize=(4.6 * len(cases), 4.4))
    colours = {"quintic": "tab:blue", "wendland_c2": "tab:orange", "membrane": "tab:green"}
    markers = {("symplectic", "morris_1997"): "o", ("verlet", "morris_1997"): "s",
               ("symplectic", "monaghan_2005"): "^", ("verlet", "monaghan_2005"): "D", ("relaxation", "none"): "P"}
    for ax, c in zip(axes, cases):
        done = [t for t in table if t["case"] == c and t["error"] == t["error"]]
        for t in done:
            ax.scatter(t["cpu_seconds"], t["error"], color=colours[t["kernel"]],
                       marker=markers[(t["integrator"], t["viscosity"])], s=40)
            ax.annotate(t["resolution"], (t["cpu_seconds"], t["error"]), fontsize=6, xytext=(3, 3),
                        textcoords="offset points")
        front = sorted([t for t in done if t.get("pareto")], key=lambda t: t["cpu_seconds"])
        ax.step([t["cpu_seconds"] for t in front], [t["error"] for t in front], where="post", color="k", lw=1,
                label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("CPU seconds")
        ax.set_ylabel("error (relative)")
        ax.set_title(c, fontsize=10)
        ax.grid(alpha=0.3, which="both")
    for k, col in colours.items():
        axes[0].scatter([], [], color=col, label=k)
    for (i, v), m in markers.items():
        axes[0].scatter([], [], color="0.4", marker=m, label=f"{i}, {v}")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output} and {csv_path}")


if __name__ == "__main__":
    main()
