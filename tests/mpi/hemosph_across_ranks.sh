#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `mpirun -np N hemosph run` (issue 22): the quick 75 % stenosis (its flow-rate controller sums
# the flux over the ranks) for 0.2 ms on 1, 2 and 3 ranks writes the same probes.csv, vessel.csv
# and wall_profile.csv to round-off, and the same snapshot frames; so does the quick stenosis with
# 3 red cells, and the same cells.csv, cell_traffic.csv and suspension.csv, and the incompressible
# 2D stenosis to its solves' bound; a case that does not
# run across ranks yet (cells flowing in and out) is refused with exit status 2 and a message that
# says so, a broken case with exit 2 and its message once; a 2-rank checkpoint continues on 3 ranks and on one process as the
# uninterrupted run does.
# Usage: hemosph_across_ranks.sh HEMOSPH SOURCE_DIR MPIEXEC
set -euo pipefail
hemosph="$1" src="$2" mpiexec="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
# Every numeric column of each file agrees to 1e-9 of its largest magnitude, a vector's component
# of its vector's (the transverse momentum is round-off about zero; the neighbour sums' order moves
# it: tests/mpi/test_rank_exchange.cpp measures 1e-14 on the states); text columns exactly; the
# last snapshot frame's fields likewise, particle by particle. --tol T: T instead of 1e-9, where
# a linear solve's summation order moves the states by more than round-off (the incompressible
# step below); the solves' iteration counts are then not compared (near the solves' round-off
# floor they differ by up to a quarter between the rank counts).
# compare.py [--tol T] ONE_DIR FILES... -- OTHER_DIRS...
cat >"$work/compare.py" <<'PY'
import csv, re, sys, h5py
args = sys.argv[1:]
tol = 1e-9
if args[0] == "--tol":
    tol, args = float(args[1]), args[2:]
one, files, others = args[0], args[1:args.index("--")], args[args.index("--") + 1:]
def family(name):  # momentum_y_kg_m_s -> momentum_?_kg_m_s, z_m -> ?_m, vz_m_s -> v?_m_s
    return re.sub(r"(^|_)(v?)[xyz](_|$)", r"\1\2?\3", name)
def rows(path):
    return [r for r in csv.reader(open(path)) if r and not r[0].startswith("#")]
bad = 0
# The ledger's residual is itself round-off (equal and opposite pair forces): below 1e-12 everywhere.
ROUND_OFF = {"ledger_residual": 1e-12}
for f in files:
    a = rows(f"{one}/{f}")
    for other in others:
        b = rows(f"{other}/{f}")
        if len(a) != len(b) or a[0] != b[0]:
            print(f"{f}: {len(a)} rows in {one}, {len(b)} in {other}"); bad += 1; continue
        scales = {}
        for k, name in enumerate(a[0]):
            try:
                m = max(abs(float(r[k])) for r in a[1:])
            except ValueError:
                continue
            scales[family(name)] = max(scales.get(family(name), 0.0), m)
        for k, name in enumerate(a[0]):
            if name in ROUND_OFF:
                top = max(abs(float(r[k])) for r in a[1:] + b[1:])
                if top > ROUND_OFF[name]:
                    print(f"{f} {name}: {top:.3g} in {one} or {other}"); bad += 1
                continue
            if tol > 1e-9 and name.endswith("_iterations"):
                continue
            try:
                x = [float(r[k]) for r in a[1:]]; y = [float(r[k]) for r in b[1:]]
            except ValueError:
                if [r[k] for r in a[1:]] != [r[k] for r in b[1:]]:
                    print(f"{f} {name}: text differs in {other}"); bad += 1
                continue
            scale = max(scales[family(name)], 1e-300)
            worst = max(abs(u - v) for u, v in zip(x, y)) / scale
            if worst > tol:
                print(f"{f} {name}: {worst:.3g} of its largest value apart in {other}"); bad += 1
for other in others:
    a = h5py.File(f"{one}/snapshots.h5"); b = h5py.File(f"{other}/snapshots.h5")
    fa, fb = sorted(a["frames"].keys()), sorted(b["frames"].keys())
    if fa != fb:
        print(f"snapshots: frames {fa} vs {fb} in {other}"); bad += 1; continue
    last = fa[-1]
    for field in ("id", "position", "velocity", "density"):
        if field not in a["frames"][last]: continue
        u, v = a["frames"][last][field][()], b["frames"][last][field][()]
        ia, ib = a["frames"][last]["id"][()].argsort(), b["frames"][last]["id"][()].argsort()
        d = abs(u[ia] - v[ib]).max() / max(abs(u).max(), 1e-300)
        if d > tol:
            print(f"snapshots {last} {field}: {d:.3g} apart in {other}"); bad += 1
sys.exit(1 if bad else 0)
PY
# run_on LABEL CASE SETTINGS...: one process into $work/LABEL1, 2 and 3 ranks into LABEL2, LABEL3.
run_on() {
  local label="$1" file="$2"
  shift 2
  "$hemosph" run "$file" --out "$work/${label}1" "$@" >"$work/${label}1.log" 2>&1 || { cat "$work/${label}1.log"; exit 1; }
  for n in 2 3; do
    "$mpiexec" -n "$n" --oversubscribe "$hemosph" run "$file" --out "$work/$label$n" "$@" \
      >"$work/$label$n.log" 2>&1 || { cat "$work/$label$n.log"; exit 1; }
    grep -q "running on $n ranks" "$work/$label$n.log" || { echo "no note of the $n ranks"; cat "$work/$label$n.log"; exit 1; }
  done
}
case_file="$src/cases/vessels/stenosis_75_quick.yaml"
run_on r "$case_file" --set "time.end=0.2 ms"
mv "$work/r1" "$work/one"
/usr/bin/python3 "$work/compare.py" "$work/one" probes.csv vessel.csv wall_profile.csv -- "$work/r2" "$work/r3"
# Red cells across ranks (every rank holds every cell and advances it from every rank's marker
# forces): the quick 75 % stenosis with 3 cells, 230 steps; the cells' files too.
run_on cells "$src/cases/vessels/stenosis_75_cells_quick.yaml" --set "time.end=0.05 ms" \
  --set "output.interval=0.025 ms" --set "output.probe_interval=0.01 ms"
/usr/bin/python3 "$work/compare.py" "$work/cells1" probes.csv vessel.csv cells.csv cell_traffic.csv suspension.csv \
  -- "$work/cells2" "$work/cells3"
# The incompressible step across ranks (the pressure equation's BiCGSTAB over the ranks): the 2D
# 75 % stenosis at R0/16, 50 steps, both solves to 1e-12; the summation order moves the pressure
# solution by round-off times the equation's condition number (tests/mpi/test_rank_exchange.cpp:
# 2e-9..1e-8 of the states): measured 1e-8 of the columns here, held at 5e-8.
run_on isph "$src/cases/validation/stenosis_lubrication_75_2d_isph.yaml" --set "time.end=0.5 ms" \
  --set "particles.spacing=1.25 um" --set "output.interval=0.1 ms" --set "methods.pressure_tolerance=1e-12" \
  --set "methods.implicit_tolerance=1e-12"
/usr/bin/python3 "$work/compare.py" --tol 5e-8 "$work/isph1" probes.csv vessel.csv wall_profile.csv \
  -- "$work/isph2" "$work/isph3"
# A checkpoint of 2 ranks continues on 3 ranks and on one process: 0.1 ms, then to 0.2 ms, against
# the uninterrupted run above (the same tolerance: the lists are built afresh, round-off).
for n in 1 3; do
  "$mpiexec" -n 2 --oversubscribe "$hemosph" run "$case_file" --out "$work/c$n" --set "time.end=0.1 ms" \
    >"$work/c$n.log" 2>&1 || { cat "$work/c$n.log"; exit 1; }
  "$mpiexec" -n "$n" --oversubscribe "$hemosph" run "$case_file" --restart "$work/c$n/checkpoint.h5" \
    --set "time.end=0.2 ms" >>"$work/c$n.log" 2>&1 || { cat "$work/c$n.log"; exit 1; }
done
/usr/bin/python3 - "$work" <<'PY'
import csv, re, sys
work = sys.argv[1]
def rows(path):
    return [r for r in csv.reader(open(path)) if r and not r[0].startswith("#")]
def family(name):
    return re.sub(r"_[xyz](_|$)", r"_?\1", name)
bad = 0
for f in ["probes.csv", "vessel.csv"]:
    a = rows(f"{work}/one/{f}")
    scales = {}
    for k, name in enumerate(a[0]):
        try:
            scales[family(name)] = max(scales.get(family(name), 0.0), max(abs(float(r[k])) for r in a[1:]))
        except ValueError:
            pass
    for n in (1, 3):
        b = rows(f"{work}/c{n}/{f}")
        if len(a) != len(b):
            print(f"restart on {n}: {f} has {len(b)} rows, the uninterrupted run {len(a)}"); bad += 1; continue
        for k, name in enumerate(a[0]):
            if family(name) not in scales: continue
            worst = max(abs(float(x[k]) - float(y[k])) for x, y in zip(a[1:], b[1:])) / max(scales[family(name)], 1e-300)
            if worst > 1e-9:
                print(f"restart on {n}: {f} {name} {worst:.3g} apart"); bad += 1
sys.exit(1 if bad else 0)
PY
# refused LABEL CASE: `mpiexec -n 2 hemosph run CASE` exits with status 2 (its log: $work/LABEL.log).
refused() {
  local label="$1" file="$2" status=0
  "$mpiexec" -n 2 --oversubscribe "$hemosph" run "$file" --out "$work/$label" >"$work/$label.log" 2>&1 || status=$?
  [ "$status" -eq 2 ] || { echo "$label across ranks exited $status, not 2"; cat "$work/$label.log"; exit 1; }
}
# Cells that flow in and out are refused across ranks, before anything runs.
refused inflow "$src/cases/cells/rbc_capillary_inflow.yaml"
grep -q "does not run across ranks yet" "$work/inflow.log" || { cat "$work/inflow.log"; exit 1; }
# A broken case is every rank's error: exit 2, and its located message once (rank 0 says it).
refused broken "$src/tests/cases_broken/01_syntax_error.yaml"
[ "$(grep -c "01_syntax_error.yaml:6:11" "$work/broken.log")" -eq 1 ] ||
  { echo "the broken case's message is not printed exactly once"; cat "$work/broken.log"; exit 1; }
echo "hemosph across ranks: 1, 2 and 3 ranks agree (the stenosis, the stenosis with cells, the incompressible stenosis), restarts 2 -> 3 and 2 -> 1 too; a cell inflow and a broken case are refused"
