#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Chart of the fluid step's throughput: cost per particle-step against the particle count (one and
two threads, both benchmark scenes) and the time split by stage, from the CSV that
`bench_throughput --csv` writes (docs/performance.csv).

    /usr/bin/python3 tools/performance_chart.py [docs/performance.csv] [docs/performance.png]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else "docs/performance.csv"
    out = sys.argv[2] if len(sys.argv) > 2 else "docs/performance.png"
    with open(src, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{src}: no rows")

    fig, (ax_cost, ax_split) = plt.subplots(1, 2, figsize=(11, 4.2))
    styles = {("channel", "1"): ("C0", "o-"), ("channel", "2"): ("C0", "s--"),
              ("dam_break", "1"): ("C3", "o-"), ("dam_break", "2"): ("C3", "s--"),
              # the dam break run 0.1 s first (bench_throughput --settle 0.1): its particles move,
              # so the neighbour lists are rebuilt as in a run, not never as at rest
              ("dam_break@0.1s", "1"): ("C2", "o-"), ("dam_break@0.1s", "2"): ("C2", "s--")}
    for (scene, threads), (colour, style) in styles.items():
        sel = sorted((r for r in rows if r["scene"] == scene and r["threads"] == threads),
                     key=lambda r: int(r["particles"]))
        if not sel:
            continue
        n = [int(r["particles"]) for r in sel]
        ns = [1e9 / float(r["steps_per_s_median"]) for r in sel]
        ax_cost.plot(n, ns, style, color=colour, label=f"{scene}, {threads} thread{'s' if threads != '1' else ''}")
    # The target: 1.5e6 particle-steps/s with two threads (0.67 us per particle-step).
    ax_cost.axhline(1e9 / 1.5e6, color="k", lw=0.8, ls=":", label="target, 2 threads (1.5e6 /s)")
    ax_cost.set_xscale("log")
    ax_cost.set_xlabel("particles")
    ax_cost.set_ylabel("wall time per particle-step (ns)")
    ax_cost.set_ylim(bottom=0)
    ax_cost.set_title("Cost per particle-step (median of repeats)")
    ax_cost.legend(fontsize=8)

    labels, nb, ra, it = [], [], [], []
    for r in sorted(rows, key=lambda r: (r["scene"], int(r["particles"]), r["threads"])):
        labels.append(f"{r['scene'][:4]} {int(r['particles']) // 1000}k/{r['threads']}t")
        nb.append(100 * float(r["neighbour_share"]))
        ra.append(100 * float(r["rates_share"]))
        it.append(100 * float(r["integrate_share"]))
    x = range(len(labels))
    ax_split.bar(x, ra, color="C1", label="rates (pair loop)")
    ax_split.bar(x, nb, bottom=ra, color="C2", label="neighbour update")
    ax_split.bar(x, it, bottom=[a + b for a, b in zip(ra, nb)], color="C4", label="integration")
    ax_split.set_xticks(list(x))
    ax_split.set_xticklabels(labels, rotation=60, ha="right", fontsize=7)
    ax_split.set_ylabel("share of step time (%)")
    ax_split.set_ylim(0, 100)
    ax_split.set_title("Stage split")
    ax_split.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
