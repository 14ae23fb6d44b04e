#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# The state of the fluid around red cells in a run folder, frame by frame (snapshots.h5 and
# cells.h5 of a `cells` run in a straight tube along x, taken as periodic along x):
#   - fluid particles inside a membrane (generalised winding number of the closed triangulated
#     surface, Jacobson et al. 2013), counted only when more than a quarter spacing from every
#     vertex (a particle touching the membrane may sit on either side of its chords); with a
#     cytoplasm the particles inside at the first frame are the cytoplasm, and the plasma inside
#     and the cytoplasm outside are counted apart;
#   - clumping: the fraction of fluid particles whose nearest fluid neighbour is closer than 0.7
#     spacings (0 on the start lattice; the continuity density does not see it);
#   - the fluid's reach: the largest distance of a fluid particle from the axis (on the lattice,
#     R - dp/2: a smaller value is fluid pulled away from the vessel wall).
# Usage: tools/suspension_diagnostics.py RUN_FOLDER SPACING_M [EVERY]
# Debian's numpy and h5py (python3-numpy, python3-h5py); no SciPy.
import sys

import h5py
import numpy as np


def winding(points, vertices, triangles):
    a = vertices[triangles[:, 0]][None] - points[:, None]
    b = vertices[triangles[:, 1]][None] - points[:, None]
    c = vertices[triangles[:, 2]][None] - points[:, None]
    la, lb, lc = (np.linalg.norm(q, axis=2) for q in (a, b, c))
    det = np.einsum("ijk,ijk->ij", a, np.cross(b, c))
    den = la * lb * lc + np.einsum("ijk,ijk->ij", a, b) * lc + np.einsum("ijk,ijk->ij", b, c) * la + \
        np.einsum("ijk,ijk->ij", c, a) * lb
    return (2.0 * np.arctan2(det, den)).sum(axis=1) / (4.0 * np.pi)


def images(x, period):
    return np.vstack([x + [s, 0.0, 0.0] for s in (-period, 0.0, period)]) if period > 0 else x


def nearest(x, y, skip_self):
    out = np.empty(len(x))
    for lo in range(0, len(x), 512):
        d2 = ((x[lo:lo + 512, None, :] - y[None, :, :]) ** 2).sum(axis=2)
        if skip_self:
            d2[d2 == 0.0] = np.inf
        out[lo:lo + 512] = np.sqrt(d2.min(axis=1))
    return out


def inside_any(x, vertices, cell, triangles, period):
    inside = np.zeros(len(x), bool)
    for c in range(cell.max() + 1):
        nodes = np.where(cell == c)[0]
        tri = triangles[np.all(np.isin(triangles, nodes), axis=1)]
        lo, hi = vertices[nodes].min(axis=0), vertices[nodes].max(axis=0)
        for s in ((-period, 0.0, period) if period > 0 else (0.0,)):
            p = x + [s, 0.0, 0.0]
            box = np.all((p >= lo) & (p <= hi), axis=1)
            if box.any():
                inside[np.where(box)[0][winding(p[box], vertices, tri) > 0.5]] = True
    return inside


def main():
    run, dp = sys.argv[1], float(sys.argv[2])
    every = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    snaps, cells = h5py.File(run + "/snapshots.h5", "r"), h5py.File(run + "/cells.h5", "r")
    triangles, cell = cells["triangles"][:], cells["cell"][:]
    frames = sorted(snaps["frames"].keys())
    first = snaps["frames"][frames[0]]
    x0 = first["position"][:]
    period = x0[:, 0].max() - x0[:, 0].min() + dp  # the lattice's extent along x (periodic tubes)
    kind0 = first["kind"][:]
    fluid0 = first["id"][kind0 == 0]
    cytoplasm = set(fluid0[inside_any(x0[kind0 == 0], cells["frames"][frames[0]]["positions"][:], cell, triangles,
                                      period)])
    print(f"{run}: {len(fluid0)} fluid particles, {len(cytoplasm)} inside the membranes at the start (cytoplasm)")
    print("frame  time_s     plasma_inside  cytoplasm_outside  clumped_fraction  fluid_reach_m")
    for k, name in enumerate(frames):
        if k % every:
            continue
        g = snaps["frames"][name]
        kind = g["kind"][:]
        x, ids = g["position"][kind == 0], g["id"][kind == 0]
        v = cells["frames"][name]["positions"][:]
        clear = nearest(x, images(v, period), False) > 0.25 * dp
        inside = inside_any(x, v, cell, triangles, period)
        is_cytoplasm = np.array([i in cytoplasm for i in ids], bool)
        plasma_in = int((inside & ~is_cytoplasm & clear).sum())
        cyto_out = int((~inside & is_cytoplasm & clear).sum())
        clumped = float((nearest(x, images(x, period), True) < 0.7 * dp).mean())
        reach = float(np.hypot(x[:, 1], x[:, 2]).max())
        print(f"{name}  {g.attrs.get('time', float('nan')):<9.4g}  {plasma_in:13d}  {cyto_out:17d}  "
              f"{clumped:16.3f}  {reach:.4g}")


if __name__ == "__main__":
    main()
