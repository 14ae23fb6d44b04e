# SPDX-License-Identifier: MIT
"""Stability map: where each time integrator and viscosity treatment fails. Runs
  - start-up Poiseuille (cases/validation/poiseuille_2d.yaml at L/20, sound speed lowered to
    2.5e-4 m/s so that the viscous limit sets the step) over time.cfl_viscous, symplectic and Verlet,
    explicit viscosity; and with implicit viscosity over the step as a multiple of the explicit
    viscous limit (time.max_step);
  - the hydrostatic column (cases/validation/hydrostatic_2d.yaml at H/40) over time.cfl_acoustic;
  - the 75 % stenosis (cases/validation/stenosis_lubrication_75_2d.yaml at R0/16, its quick variant) over
    time.cfl_acoustic, with Fourtakas density diffusion, without it, and with shifting;
  - the start-up Poiseuille over the kernel's h/dp, cubic spline against Wendland C2, and the
    lid-driven cavity (cases/examples, Re 100) likewise with the nearest-neighbour distance (pairing);
  - incompressible SPH (isph): the pressure solve's tolerance on the 75 % stenosis and a cylinder
    array, and the lid-driven cavity over the lid's Reynolds number and over time.cfl_advection;
and classifies each run: stable (completed, rows pass), inaccurate (completed, a row failed by
less than 10x its tolerance), stopped (the run's own checks stopped it, with the reason) or wrong
(completed with a row 10x or more off: an instability nobody caught).
Writes docs/stability.csv and the chart docs/stability.png.

Needs Debian's python3-matplotlib (/usr/bin/python3) and a built hemosph:
  /usr/bin/python3 tools/stability_map.py -o docs/stability.png      (about 5 min on 2 cores)
"""
import argparse
import csv
import json
import os
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def run(case, sets, out):
    cmd = ["build/hemosph", "run", case, "--out", out, "--overwrite"]
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    summary = os.path.join(out, "summary.json")
    rows = []
    if os.path.exists(summary):
        with open(summary) as f:
            rows = json.load(f).get("validation", {}).get("rows", [])
    if p.returncode == 3:
        err = [l for l in p.stderr.splitlines() + p.stdout.splitlines() if "run stopped" in l or "stopped" in l]
        reason = err[-1] if err else "stopped"
        kind = "instability" if "numerical instability" in reason else "density" if "density" in reason else "other"
        return "stopped", kind
    if p.returncode in (0, 1):
        ok = all(r.get("pass") or r.get("informational") for r in rows)
        if ok:
            return "stable", ""
        # A failed row within 10x its tolerance is accuracy (e.g. time resolution), not a blow-up.
        worst = max((r["value"] / r["tolerance"]) for r in rows if r.get("tolerance", 0) > 0 and not r.get("pass"))
        return ("inaccurate" if worst < 10 else "wrong"), f"worst row {worst:.3g} x tolerance"
    return "error", p.stderr.strip().splitlines()[-1] if p.stderr.strip() else str(p.returncode)


def nearest_neighbour_p1(out, dp):
    """1st percentile of the fluid particles' nearest-neighbour distance / dp in the last frame."""
    import h5py
    import numpy as np
    with h5py.File(os.path.join(out, "snapshots.h5"), "r") as f:
        frame = f["frames"][sorted(f["frames"].keys())[-1]]
        x = frame["position"][:][frame["kind"][:] == 0][:, :2]
    best = np.full(len(x), np.inf)
    for k in range(0, len(x), 512):  # blocks of rows of the distance matrix
        d = np.linalg.norm(x[k:k + 512, None, :] - x[None, :, :], axis=2)
        d[np.arange(d.shape[0]), np.arange(k, k + d.shape[0])] = np.inf
        best[k:k + 512] = d.min(axis=1)
    return float(np.percentile(best, 1)) / dp


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("-o", "--output", default="docs/stability.png")
    ap.add_argument("--runs", default="runs/stability_map")
    ap.add_argument("--replot", action="store_true", help="redraw the chart from the CSV beside it, no runs")
    args = ap.parse_args()
    if args.replot:
        with open(os.path.splitext(args.output)[0] + ".csv") as f:
            rows = [r for r in csv.reader(l for l in f if not l.startswith("#"))][1:]
        plot([(r[0], r[1], float(r[2]), r[3], r[4]) for r in rows], args.output)
        print(f"redrew {args.output}")
        return
    pois = ["particles.spacing=50um", "fluid.sound_speed=2.5e-4m/s", "time.end=0.3s"]
    hydro = ["particles.spacing=10mm", "time.end=1s"]
    table = []
    for integ in ("symplectic", "verlet"):
        for c in (0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0):
            out = os.path.join(args.runs, f"visc_{integ}_{c}")
            res, why = run("cases/validation/poiseuille_2d.yaml", pois + [f"methods.integrator={integ}", f"time.cfl_viscous={c}"], out)
            table.append(("explicit viscosity, cfl_viscous", integ, c, res, why))
            print(table[-1], flush=True)
        for c in (0.2, 0.4, 0.6, 0.8, 1.0):
            out = os.path.join(args.runs, f"acou_{integ}_{c}")
            res, why = run("cases/validation/hydrostatic_2d.yaml", hydro + [f"methods.integrator={integ}", f"time.cfl_acoustic={c}"], out)
            table.append(("acoustic, cfl_acoustic", integ, c, res, why))
            print(table[-1], flush=True)
    # Implicit viscosity: the step as a multiple k of the explicit viscous limit 0.125 h^2/nu.
    dt_visc = 0.125 * (50e-6) ** 2 / 1e-6
    for k in (1, 10, 100, 1000):
        out = os.path.join(args.runs, f"implicit_{k}")
        res, why = run("cases/validation/poiseuille_2d.yaml",
                       pois + ["methods.implicit_viscosity=true", f"time.max_step={k * dt_visc} s", "time.cfl_acoustic=1.0"], out)
        table.append(("implicit viscosity, dt / explicit viscous limit", "symplectic", k, res, why))
        print(table[-1], flush=True)
    # The 75 % stenosis (2D channel at R0/16 for 1 ms, its quick variant; R0/10 is 9 % off the
    # reference) over the acoustic factor: as shipped (Fourtakas density diffusion), without
    # density diffusion, and with Lind's shifting added.
    for label, sets in (("Fourtakas delta", []), ("no density diffusion", ["methods.density_diffusion=none"]),
                        ("Fourtakas + shifting", ["methods.shifting=lind_2012"])):
        for c in (0.2, 0.4, 0.6, 0.8, 1.0):
            out = os.path.join(args.runs, f"stenosis_{label.replace(' ', '_')}_{c}")
            res, why = run("cases/validation/stenosis_lubrication_75_2d.yaml",
                           ["particles.spacing=1.25um", "time.end=1ms", f"time.cfl_acoustic={c}"] + sets, out)
            table.append((f"75 % stenosis, cfl_acoustic, {label}", "symplectic", c, res, why))
            print(table[-1], flush=True)
    # Pairing: the kernel's support in spacings (h/dp) on the start-up Poiseuille, cubic spline
    # (whose Fourier transform turns negative: pairing at large h/dp, Dehnen & Aly 2012) against
    # Wendland C2 (positive transform: no pairing).
    for kernel in ("cubic_spline", "wendland_c2"):
        for r in (1.0, 1.3, 1.6, 2.0, 2.4):
            out = os.path.join(args.runs, f"pairing_{kernel}_{r}")
            res, why = run("cases/validation/poiseuille_2d.yaml",
                           ["particles.spacing=50um", "time.end=0.3s", f"particles.kernel={kernel}",
                            f"particles.smoothing_ratio={r}"], out)
            table.append((f"kernel h/dp, {kernel}", "symplectic", r, res, why))
            print(table[-1], flush=True)

    # Pairing needs disorder: the lid-driven cavity (Re 100) stirs the lattice. Reported with the
    # 1st percentile of the nearest-neighbour distance at the last frame (pairs: well under dp).
    for kernel in ("cubic_spline", "wendland_c2"):
        for r in (1.3, 2.0, 2.4):
            out = os.path.join(args.runs, f"cavity_{kernel}_{r}")
            res, why = run("cases/examples/lid_driven_cavity_2d.yaml",
                           [f"particles.kernel={kernel}", f"particles.smoothing_ratio={r}"], out)
            near = nearest_neighbour_p1(out, 20e-6)
            why = (why + "; " if why else "") + f"nearest-neighbour p1 {near:.2f} dp"
            table.append((f"lid cavity h/dp, {kernel}", "symplectic", r, res, why))
            print(table[-1], flush=True)

    # Incompressible SPH (methods.integrator: isph): the pressure solve's tolerance on the 75 %
    # stenosis and the cylinder array (phi = 0.3), quick variants; the lid-driven cavity (40 um,
    # nu = 1e-6) over the lid's Reynolds number at the shipped cfl_advection, and at Re = 10 over
    # cfl_advection.
    for case, quick in (("stenosis_lubrication_75_2d_isph", ["particles.spacing=1.25um", "time.end=1ms"]),
                        ("cylinder_array_phi030_2d_isph", ["particles.spacing=50um", "time.end=0.3s"])):
        for tol in (1e-2, 1e-3, 1e-4, 1e-6):
            out = os.path.join(args.runs, f"isph_tol_{case}_{tol}")
            res, why = run(f"cases/validation/{case}.yaml", quick + [f"methods.pressure_tolerance={tol}"], out)
            table.append((f"isph pressure tolerance, {case.split('_2d')[0]}", "isph", tol, res, why))
            print(table[-1], flush=True)
    cavity = ["particles.spacing=40um", "methods.integrator=isph", "methods.wall_model=dynamic",
              "methods.implicit_viscosity=true", "methods.shifting=lind_2012"]
    for re in (1, 5, 10, 20, 50, 100):
        out = os.path.join(args.runs, f"isph_cavity_re_{re}")
        res, why = run("cases/examples/lid_driven_cavity_2d.yaml", cavity + [f"walls[3].velocity=[{re} mm/s, 0]"], out)
        table.append(("isph lid cavity, Reynolds number", "isph", re, res, why))
        print(table[-1], flush=True)
    for c in (0.05, 0.1, 0.25, 0.5, 1.0):
        out = os.path.join(args.runs, f"isph_cavity_cfl_{c}")
        res, why = run("cases/examples/lid_driven_cavity_2d.yaml",
                       cavity + ["walls[3].velocity=[10 mm/s, 0]", f"time.cfl_advection={c}"], out)
        table.append(("isph lid cavity Re 10, cfl_advection", "isph", c, res, why))
        print(table[-1], flush=True)

    csv_path = os.path.splitext(args.output)[0] + ".csv"
    write_csv(table, csv_path)
    plot(table, args.output)
    print(f"wrote {args.output} and {csv_path}")


def write_csv(table, csv_path):
    with open(csv_path, "w", newline="") as f:
        f.write("# Stability map (tools/stability_map.py): outcome of each run; stopped = the run's checks stopped it\n")
        w = csv.writer(f)
        w.writerow(["sweep", "integrator", "factor", "outcome", "stopped_by"])
        w.writerows(table)


def plot(table, output):
    colours = {"stable": "tab:green", "inaccurate": "tab:olive", "stopped": "tab:orange", "wrong": "tab:red", "error": "k"}
    sweeps = sorted({(t[0], t[1]) for t in table})
    fig, ax = plt.subplots(figsize=(10, 7.5))
    for y, (sweep, integ) in enumerate(sweeps):
        for t in table:
            if (t[0], t[1]) != (sweep, integ):
                continue
            ax.scatter(t[2], y, s=140, color=colours[t[3]], marker="o" if t[3] == "stable" else "X")
    ax.set_yticks(range(len(sweeps)))
    ax.set_yticklabels([f"{s} ({i})" for s, i in sweeps], fontsize=8)
    ax.set_xscale("log")
    ax.set_xlabel("time-step factor (implicit: x the explicit viscous limit; kernel: h/dp; "
                  "isph: solve tolerance, Re)")
    for k, c in colours.items():
        ax.scatter([], [], color=c, label=k, marker="o" if k == "stable" else "X")
    ax.legend(fontsize=8, loc="lower right")
    ax.set_title("stable (o) / stopped by the run's checks or wrong (x)")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(output, dpi=120)


if __name__ == "__main__":
    main()
