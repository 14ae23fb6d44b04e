#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set-up (packages + Release build), then runs the default case: the start-up plane Poiseuille
# flow of Morris, Fox & Zhu (1997), checked against its series solution.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
cd "$here"
case_file="${1:-cases/validation/poiseuille_2d.yaml}"
out="${2:-runs/$(basename "$case_file" .yaml)}"
build/hemosph run "$case_file" --out "$out"
cat <<MSG

Output is in $out/:
  snapshots.xdmf + snapshots.h5   particle frames (open snapshots.xdmf in ParaView, reader "XDMF Reader",
                                   then colour by "velocity"; use the "Point Gaussian" representation)
  probes.csv                       time series (kinetic energy, momentum, wall forces, ...)
  summary.json                     case, parameters, steps, wall time, particle-steps/s, validation result
MSG
