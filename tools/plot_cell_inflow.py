#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# Red cells through an inlet (cells.inflow): from a run folder's cell_inflow.csv, the cells in the
# vessel and the cumulative counts that entered and left over time (top), and the discharge
# haematocrit delivered at the inlet and measured at the outlet against the one asked (bottom).
#   tools/plot_cell_inflow.py RUN_DIR --out docs/cell_inflow.png
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "python"))
from hemosph import read_table  # noqa: E402


def column(table, name):
    return np.array([np.nan if v == "" else float(v) for v in table[name]])


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("run")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    path = os.path.join(a.run, "cell_inflow.csv")
    if not os.path.exists(path):
        sys.exit(f"plot_cell_inflow: {path} is missing (run a case with cells.inflow into {a.run})")
    t = read_table(path)
    summary = json.load(open(os.path.join(a.run, "summary.json")))
    asked = summary["cell_inflow"]["discharge_haematocrit_asked"]
    ms = 1e3 * column(t, "time_s")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6.4, 5.6), sharex=True)
    top.step(ms, column(t, "cells_in_vessel"), where="post", label="in the vessel")
    top.step(ms, column(t, "entered"), where="post", ls="--", label="entered")
    top.step(ms, column(t, "left"), where="post", ls=":", label="left")
    top.set_ylabel("cells")
    top.legend(loc="upper left")
    bottom.plot(ms, column(t, "discharge_haematocrit_in"), label="delivered at the inlet")
    bottom.plot(ms, column(t, "discharge_haematocrit_out"), label="measured at the outlet")
    bottom.axhline(asked, color="k", lw=0.8, ls="--", label=f"asked ({asked:g})")
    bottom.set_xlabel("t (ms)")
    bottom.set_ylabel("discharge haematocrit")
    bottom.set_ylim(0.0, 2.0 * asked)
    bottom.legend(loc="lower right")
    fig.suptitle(f"red cells through the inlet: {summary.get('case', os.path.basename(os.path.normpath(a.run)))}")
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"plot_cell_inflow: wrote {a.out}")


if __name__ == "__main__":
    main()
