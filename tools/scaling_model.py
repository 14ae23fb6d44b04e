#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The strong- and weak-scaling model of a run across nodes (issue 22, docs/scaling.md).

Inputs, all measured here (2 cores) except the network and the threads of a node:
  * docs/scaling_inputs.csv (build/bench/bench_rank_costs): the 2 mm vessel's step on one process
    with 1 and 2 threads (the rate of a core and the threads' efficiency), and on 2 ranks the halo
    bytes and messages per step and the packing time per byte;
  * `build/hemosph check CASE --ranks ...`: the particles, the largest rank's excess over the mean
    and its halo for each rank count (the slab decomposition of the real vessel);
  * assumed: a node of 32 cores running one rank of 32 threads at 0.8 of linear speed-up (0.965 is
    measured at 2 threads here), and an InfiniBand HDR100 network: 12.5 GB/s per node, 1.5 us per
    message (latency), each of the 8 reductions of a step 2 log2(N) latencies.
A step on N nodes then takes
  T(N) = P (1 + imbalance) / (N r_core 32 e)      compute of the largest rank
       + 2 c_pack b H                            packing and unpacking its halo (measured, one thread)
       + m alpha + b H / beta                    its messages (m per step) and their bytes
       + 8 * 2 alpha log2 N                      the reductions (8 a step: see REDUCTIONS)
with b the halo bytes per halo particle and step and H the largest halo. Strong scaling: the 2 mm
vessel at its spacing on 1..64 nodes; weak scaling: a vessel growing with the nodes (2 mm per 16
nodes' worth of particles per node, the halo per rank constant). The heartbeat estimate: one
compressed period (K = 40, the cells' bound in stenosis_75_cells.yaml) at 0.8 um, the spacing the
cell cases need, particle counts and halo scaled from 1.6 um (fluid ~ dp^-3, walls and halo ~ dp^-2,
the acoustic step ~ dp), cells at the measured 0.28 ms per cell-step on one core
(docs/performance.md) spread over the node's cores.

Usage: /usr/bin/python3 tools/scaling_model.py [--hemosph build/hemosph] [--out docs/scaling.png]
Prints the tables docs/scaling.md quotes and draws the chart.
"""
import argparse
import csv
import math
import re
import statistics
import subprocess

CORES, OMP_EFFICIENCY = 32, 0.8          # a node (assumed)
BETA, ALPHA = 12.5e9, 1.5e-6             # HDR100 InfiniBand: bytes/s per node, s per message (assumed)
# Reductions per step: the solver's rebuild-and-stop decision at each of the 2 evaluations and the
# step's limits; the run loop's error agreement, signal and checkpoint decision; the flow-rate
# controller's flux and the growth check's top speed.
REDUCTIONS = 8
CELL_STEP_S = 0.28e-3                    # one cell of 492 vertices, one core, in a population (docs/performance.md)
RBC_VOLUME = 94e-18                      # m^3
RANKS = [2, 4, 8, 16, 32, 64]


def measured(path):
    rows = list(csv.DictReader(open(path)))
    one = [float(r["step_s"]) for r in rows if r["ranks"] == "1" and r["threads"] == "1"]
    two = [float(r["step_s"]) for r in rows if r["ranks"] == "1" and r["threads"] == "2"]
    split = [r for r in rows if r["ranks"] == "2"]
    particles = float(next(r for r in rows if r["ranks"] == "1")["particles"])
    halo = statistics.median(float(r["halo"]) for r in split)
    bytes_step = statistics.median(float(r["halo_bytes_per_step"]) for r in split)
    pack = statistics.median(float(r["pack_s"]) for r in split)
    messages = statistics.median(float(r["messages_per_step"]) for r in split)
    return {
        "case": rows[0]["case"],
        "particles": particles,
        "r_core": particles / statistics.median(one),
        "omp2": statistics.median(one) / (2 * statistics.median(two)),
        "b": bytes_step / halo,                       # bytes per halo particle per step
        "c_pack": pack / (2 * bytes_step),            # s per byte packed or unpacked
        "messages_per_neighbour": messages,           # per step (2 ranks: one neighbour)
        "step_2ranks": statistics.median(float(r["step_s"]) for r in split),
        "exchange_2ranks": statistics.median(float(r["exchange_s"]) for r in split),
    }


def plan(hemosph, case):
    text = subprocess.run([hemosph, "check", case, "--ranks", ",".join(map(str, RANKS))], capture_output=True,
                          text=True, check=True).stdout
    total = int(re.search(r"= (\d+) \(\d+ wall layers\)", text).group(1))
    dt = float(re.search(r"<- dominates", text) and re.search(r"(\d\.\d+e[-+]\d+) s +<- dominates", text).group(1))
    table = {}
    for m in re.finditer(r"^\s+(\d+)\s+(\d+) \(\s*\+?([-\d.]+) %\)\s+(\d+)", text, re.M):
        table[int(m.group(1))] = (int(m.group(2)), float(m.group(3)) / 100.0, int(m.group(4)))
    fluid = int(re.search(r"particles: (\d+) fluid", text).group(1))
    return total, fluid, dt, table


def step_time(n, p, imbalance, halo, m, beta=BETA, alpha=ALPHA):
    compute = p * (1 + imbalance) / (n * m["r_core"] * CORES * OMP_EFFICIENCY)
    if n == 1:
        return compute, 0.0
    neighbours = 1 if n == 2 else 2
    bytes_ = m["b"] * halo
    comm = (2 * m["c_pack"] * bytes_ + neighbours * m["messages_per_neighbour"] * alpha + bytes_ / beta +
            REDUCTIONS * 2 * alpha * math.log2(n))
    return compute, comm


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hemosph", default="build/hemosph")
    ap.add_argument("--inputs", default="docs/scaling_inputs.csv")
    ap.add_argument("--out", default="docs/scaling.png")
    a = ap.parse_args()
    m = measured(a.inputs)
    total, fluid, dt, table = plan(a.hemosph, m["case"])
    print(f"inputs: {m['case']}: {total} particles; a core {m['r_core']:.4g} particle-steps/s, 2 threads at "
          f"{m['omp2']:.3f} of linear; halo {m['b']:.0f} B per halo particle and step, packing "
          f"{m['c_pack'] * 1e9:.2f} ns/B, {m['messages_per_neighbour']:.0f} messages per neighbour and step; "
          f"2 ranks here: {m['step_2ranks']:.3f} s a step, {m['exchange_2ranks'] * 1e3:.1f} ms in the exchange")
    print(f"assumed: {CORES} cores per node at {OMP_EFFICIENCY} of linear, {BETA / 1e9:g} GB/s and "
          f"{ALPHA * 1e6:g} us per message")
    t1, _ = step_time(1, total, 0.0, 0, m)
    strong = []
    print("\nstrong scaling, the 2 mm vessel (one rank of 32 threads per node):")
    print(f"{'nodes':>5} {'halo':>6} {'compute ms':>11} {'comm ms':>9} {'step ms':>9} {'efficiency':>10}")
    print(f"{1:>5} {0:>6} {t1 * 1e3:>11.2f} {0:>9.2f} {t1 * 1e3:>9.2f} {1:>10.3f}")
    strong.append((1, 1.0))
    for n in RANKS:
        _, imb, halo = table[n]
        c, x = step_time(n, total, imb, halo, m)
        e = t1 / (n * (c + x))
        strong.append((n, e))
        print(f"{n:>5} {halo:>6} {c * 1e3:>11.2f} {x * 1e3:>9.3f} {(c + x) * 1e3:>9.2f} {e:>10.3f}")
    # How the 16-node efficiency moves with the two inputs this machine cannot measure.
    _, imb16, h16 = table[16]
    for label, pack, beta, alpha in (("the packing threaded 4x faster", m["c_pack"] / 4, BETA, ALPHA),
                                     ("10 Gb/s Ethernet (1.25 GB/s, 10 us)", m["c_pack"], 1.25e9, 10e-6)):
        c, x = step_time(16, total, imb16, h16, dict(m, c_pack=pack), beta, alpha)
        print(f"  16 nodes with {label}: efficiency {t1 / (16 * (c + x)):.3f}")
    # Weak: each node keeps the particles of the 16-node split and its halo (slabs of a longer vessel).
    per_node, halo16 = total / 16, table[16][2]
    weak = []
    print("\nweak scaling (each node the particles of a 16-node share of the 2 mm vessel, the vessel growing):")
    for n in [1] + RANKS:
        c, x = step_time(n, per_node * n, table[16][1] if n > 1 else 0.0, halo16 if n > 1 else 0, m)
        c1, _ = step_time(1, per_node, 0.0, 0, m)
        weak.append((n, c1 / (c + x)))
        print(f"{n:>5} nodes: step {(c + x) * 1e3:.2f} ms, efficiency {c1 / (c + x):.3f}")
    # The heartbeat with cells at the cells' spacing.
    dp0, dp = 1.6e-6, 0.8e-6
    walls = total - fluid
    p08 = fluid * (dp0 / dp) ** 3 + walls * (dp0 / dp) ** 2
    halo08 = halo16 * (dp0 / dp) ** 2
    dt08 = dt * dp / dp0
    k = 40
    steps = 0.8 / k / dt08
    cells = 0.2 * math.pi * (20e-6) ** 2 * 2e-3 / RBC_VOLUME
    print(f"\none compressed heartbeat (K = {k}) at {dp * 1e6:g} um: {p08 / 1e6:.2f} M particles, dt {dt08:.3g} s, "
          f"{steps:.3g} steps, {cells:.0f} red cells (tube haematocrit 0.2)")
    for n in (16, 32, 64):
        c, x = step_time(n, p08, table[n][1], halo08, m)
        cell = cells * CELL_STEP_S / (n * CORES * OMP_EFFICIENCY)
        hours = steps * (c + x + cell) / 3600
        print(f"{n:>5} nodes: fluid {c * 1e3:.1f} + exchange {x * 1e3:.2f} + cells {cell * 1e3:.2f} ms a step: "
              f"{hours:.2f} h (efficiency of the fluid {c / (c + x):.3f})")
    # As built, every rank holds every cell (replicated) and steps its share of the membranes (cell c
    # on rank c mod N); after the step the ranks add their states, each with the others' cells
    # zeroed: an allreduce of the whole population's state (9 doubles a node, 492 nodes a cell),
    # about twice its bytes through each node's link (ring), every step. The contact search over all
    # nodes, every rank's, is not in the model.
    c, x = step_time(16, p08, table[16][1], halo08, m)
    cell = cells * CELL_STEP_S / (16 * CORES * OMP_EFFICIENCY)
    state = 2 * cells * 492 * 9 * 8 / BETA
    print(f"   16 nodes, cells replicated (as built): membranes {cell * 1e3:.1f} ms + their state {state * 1e3:.1f} ms a "
          f"step: {steps * (c + x + cell + state) / 3600:.1f} h; the target needs each cell's state on its owner only")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ns = [s[0] for s in strong]
    ax[0].plot(ns, [s[1] for s in strong], "o-", label="strong: the 2 mm vessel, 0.95 M particles")
    ax[0].plot([w[0] for w in weak], [w[1] for w in weak], "s--", label="weak: 59 k particles per node")
    ax[0].axhline(0.8, color="grey", lw=0.8, ls=":")
    ax[0].set_xscale("log", base=2)
    ax[0].set_ylim(0, 1.05)
    ax[0].set_xlabel("nodes (32 cores, one rank each)")
    ax[0].set_ylabel("parallel efficiency (model)")
    ax[0].legend(fontsize=8)
    ax[0].set_title("model from measured inputs, HDR100 network", fontsize=9)
    comp = [step_time(n, total, table[n][1] if n > 1 else 0, table[n][2] if n > 1 else 0, m) for n in ns]
    ax[1].loglog(ns, [c[0] * 1e3 for c in comp], "o-", label="compute (largest rank)")
    ax[1].loglog(ns[1:], [c[1] * 1e3 for c in comp[1:]], "s-", label="exchange: pack + messages + reductions")
    ax[1].set_xlabel("nodes")
    ax[1].set_ylabel("ms per step")
    ax[1].legend(fontsize=8)
    ax[1].set_title("a step of the 2 mm vessel", fontsize=9)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"\nchart: {a.out}")


if __name__ == "__main__":
    main()
