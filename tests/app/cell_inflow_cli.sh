#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Cells through the inlet and out of the outlet (cells.inflow, label full: ~7 min on 2 cores): the
# open capillary shortened to 12 um over 20 ms. At 1 mm/s the conveyor delivers a cell per 5.8 um
# of inflow on average (the reservoir's spacing varies), so 3 or 4 enter; the first has its leading
# node at the outlet after about 3 ms and leaves there (its place refilled with fluid), as do the
# next ones. The discharge haematocrit delivered at the inlet and measured at the outlet is the
# reservoir's 0.2 within the spread of 2-3 intervals' reservoir spacings (+-0.05; the 16 um case:
# 0.224 and 0.198), no cell waited, the counts add up, and the fluid's mass balance with the cells'
# bookings closes to round-off.
set -u
hemosph="$1"; src="$2"
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
"$hemosph" run "$src/cases/cells/rbc_capillary_inflow.yaml" --out "$dir/run" --set "vessel.length=12 um" \
  --set "time.end=20 ms" >"$dir/log" 2>&1 || { echo "FAIL: the run failed: $(tail -3 "$dir/log")"; exit 1; }
[ -s "$dir/run/cell_inflow.csv" ] || { echo "FAIL: no cell_inflow.csv"; exit 1; }
/usr/bin/python3 - "$dir/run/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))["cell_inflow"]
print(json.dumps(s, indent=1))
ok = s["entered"] >= 3 and s["left"] >= 2 and s["in_vessel_at_end"] == s["entered"] - s["left"]
ok = ok and abs(s["discharge_haematocrit_in"] - 0.2) < 0.05 and abs(s["discharge_haematocrit_out"] - 0.2) < 0.05
ok = ok and s["waited_s"] == 0.0 and abs(s["fluid_mass_balance_residual"]) < 1e-12
sys.exit(0 if ok else 1)
PY
