#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs a short case and opens its XDMF in ParaView's reader (tools/paraview_open.py). Skipped
# (status 77) where ParaView's pvpython is not installed; it is not part of scripts/setup.sh (0.5 GB).
set -eu
hemosph="$1"; src="$2"
command -v pvpython >/dev/null || { echo "pvpython not installed: skipped"; exit 77; }
out=$(mktemp -d)
"$hemosph" run "$src/cases/validation/couette_2d.yaml" --set particles.spacing=50um --set time.end=0.1s \
  --set output.interval=0.05s --out "$out" >/dev/null 2>&1
timeout 300 pvpython "$src/tools/paraview_open.py" "$out/snapshots.xdmf"
# and the cell surfaces of the stretching case (a few force levels)
levels=$(mktemp); printf 'force_pN\n0\n100\n' > "$levels"
"$hemosph" run "$src/cases/cells/rbc_stretch.yaml" --set cell.vertices=252 --set stretch.release=false \
  --set stretch.forces="$levels" --out "$out/cells" >/dev/null 2>&1 || true
timeout 300 pvpython "$src/tools/paraview_open.py" "$out/cells/cells.xdmf"
