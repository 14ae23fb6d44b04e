# SPDX-License-Identifier: MIT
"""Time compression, measured: runs cases/validation/womersley_channel_compressed_2d.yaml (a
microvessel pulse at alpha = 0.05) with the pulse compressed K = 1 ... 256 times, reads each run's
validation rows (amplitude and phase of the flow rate and wall shear stress, and the profile error,
all against the exact flow at the PHYSICAL alpha) from summary.json, and charts them against the
compression factor next to the exact change of the Womersley response (the compression's own
error; the SPH error at K = 1 is the floor). Also writes the table as CSV.

Needs Debian's python3-matplotlib and python3-numpy (/usr/bin/python3) and a built hemosph:
  /usr/bin/python3 tools/compression_chart.py -o runs/compression.png
"""
import argparse
import cmath
import csv
import json
import math
import os
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

CASE = "cases/validation/womersley_channel_compressed_2d.yaml"
ALPHA = 0.05  # the case's physical Womersley number


def channel_response(alpha):
    """Womersley channel flow rate and wall shear stress per unit steady value (Womersley 1955):
    Z_q = 3/(i a^2) (1 - tanh(L)/L), Z_t = tanh(L)/L, L = sqrt(i) a."""
    lam = cmath.sqrt(1j) * alpha
    t = cmath.tanh(lam) / lam
    return 3.0 / (1j * alpha * alpha) * (1.0 - t), t


def exact_change(K):
    q0, t0 = channel_response(ALPHA)
    q1, t1 = channel_response(ALPHA * math.sqrt(K))
    deg = 180.0 / math.pi
    return {
        "flow_amp": abs(abs(q1) / abs(q0) - 1.0),
        "flow_phase": abs(cmath.phase(q1 / q0)) * deg,
        "wss_amp": abs(abs(t1) / abs(t0) - 1.0),
        "wss_phase": abs(cmath.phase(t1 / t0)) * deg,
    }


def run(hemosph, K, out_root):
    out = os.path.join(out_root, f"K{K:g}")
    period = 0.8 / K
    cmd = [hemosph, "run", CASE, "--out", out, "--overwrite",
           "--set", f"body_force.time_compression={K:g}",
           "--set", "body_force.max_compressed_womersley=1",
           "--set", f"time.end={2.0 * period:.9g} s",
           "--set", f"output.interval={period / 4.0:.9g} s"]
    # Exit status 1 is a failed validation row: expected where the compression's error is large.
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if done.returncode not in (0, 1):
        raise SystemExit(f"hemosph run failed (exit {done.returncode}): {' '.join(cmd)}")
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    rows = {r["metric"]: r["value"] for r in summary["validation"]["rows"]}

    def pick(prefix):
        return next(v for k, v in rows.items() if k.startswith(prefix))

    return {
        "flow_amp": pick("flow rate amplitude"),
        "flow_phase": pick("flow rate phase"),
        "wss_amp": pick("wall shear stress amplitude"),
        "wss_phase": pick("wall shear stress phase"),
        "profile": pick("velocity profile"),
        "wall_s": summary["wall_seconds"],
        "steps": summary["steps"],
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", "--output", default="runs/compression.png")
    ap.add_argument("--hemosph", default="build/hemosph")
    ap.add_argument("--factors", default="1,4,16,64,256")
    args = ap.parse_args()
    factors = [float(k) for k in args.factors.split(",")]
    out_root = os.path.join(os.path.dirname(args.output) or ".", "compression_runs")
    table = []
    for K in factors:
        r = run(args.hemosph, K, out_root)
        e = exact_change(K)
        table.append((K, ALPHA * math.sqrt(K), r, e))
        print(f"K = {K:6g}  alpha' = {ALPHA * math.sqrt(K):.3f}  steps {r['steps']:6d}  wall {r['wall_s']:6.2f} s  "
              f"flow amp {100 * r['flow_amp']:.3f} % (exact change {100 * e['flow_amp']:.3f} %)  "
              f"flow phase {r['flow_phase']:.3f} deg ({e['flow_phase']:.3f})  "
              f"wss amp {100 * r['wss_amp']:.3f} % ({100 * e['wss_amp']:.3f} %)  "
              f"wss phase {r['wss_phase']:.3f} deg ({e['wss_phase']:.3f})  profile {100 * r['profile']:.3f} %")
    with open(os.path.splitext(args.output)[0] + ".csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["K", "alpha_compressed", "steps", "wall_s", "flow_amp_err", "flow_phase_err_deg", "wss_amp_err",
                    "wss_phase_err_deg", "profile_err", "exact_flow_amp_change", "exact_flow_phase_change_deg",
                    "exact_wss_amp_change", "exact_wss_phase_change_deg"])
        for K, a, r, e in table:
            w.writerow([K, a, r["steps"], r["wall_s"], r["flow_amp"], r["flow_phase"], r["wss_amp"], r["wss_phase"],
                        r["profile"], e["flow_amp"], e["flow_phase"], e["wss_amp"], e["wss_phase"]])

    Ks = [t[0] for t in table]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
    fine = [2.0 ** (k / 4.0) for k in range(0, 4 * int(math.log2(max(Ks))) + 1)]
    for key, label, color in (("flow_amp", "flow rate", "C0"), ("wss_amp", "wall shear stress", "C1")):
        ax1.plot(Ks, [100 * t[2][key] for t in table], "o", color=color, label=f"SPH {label}")
        ax1.plot(fine, [100 * exact_change(K)[key] for K in fine], "-", color=color, label=f"exact change, {label}")
    ax1.plot(Ks, [100 * t[2]["profile"] for t in table], "s", color="C2", label="SPH profile (L2, worst phase)")
    ax1.set_xscale("log", base=2)
    ax1.set_xlabel("compression factor K (alpha' = 0.05 sqrt K)")
    ax1.set_ylabel("amplitude error vs the physical flow (%)")
    ax1.axhline(1.0, color="gray", lw=0.5)
    ax1.legend(fontsize=8)
    for key, label, color in (("flow_phase", "flow rate", "C0"), ("wss_phase", "wall shear stress", "C1")):
        ax2.plot(Ks, [t[2][key] for t in table], "o", color=color, label=f"SPH {label}")
        ax2.plot(fine, [exact_change(K)[key] for K in fine], "-", color=color, label=f"exact change, {label}")
    ax2.set_xscale("log", base=2)
    ax2.set_xlabel("compression factor K")
    ax2.set_ylabel("phase error vs the physical flow (deg)")
    ax2.legend(fontsize=8)
    fig.suptitle("Time compression of a microvessel pulse (channel, alpha = 0.05 at T = 0.8 s)")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print("wrote", args.output, "and", os.path.splitext(args.output)[0] + ".csv")


if __name__ == "__main__":
    main()
