#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set-up (packages + Release build), then the default job: the quick 75 % stenosis run of the
# thrombus study (3D vessel of 40 um under the 0.8 s pulsatile forcing, a 2 ms window at peak flow), its
# 25 % twin, and the chart comparing their wall pressure. Pass a case file to run that instead.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
cd "$here"
if [ $# -ge 1 ]; then
  out="${2:-runs/$(basename "$1" .yaml)}"
  build/hemosph run "$1" --out "$out" --overwrite
  echo "Output is in $out/ (open snapshots.xdmf in ParaView; probes.csv, summary.json)."
  exit 0
fi
for a in 75 25; do
  build/hemosph run "cases/vessels/stenosis_${a}_quick.yaml" --out "runs/stenosis_${a}_quick" --overwrite
done
/usr/bin/python3 tools/plot_stenosis.py runs/stenosis_25_quick runs/stenosis_75_quick -o runs/stenosis_quick.png
cat <<MSG

Output is in runs/stenosis_75_quick/ (and runs/stenosis_25_quick/):
  snapshots.xdmf + snapshots.h5   particle frames: open snapshots.xdmf in ParaView (reader "XDMF Reader"),
                                   representation "Point Gaussian", colour by "pressure" or "velocity";
                                   kind = 1 are the wall particles
  vessel.csv                       flow rate, pressure drop, peak wall pressure over time
  wall_profile.csv                 wall pressure and wall shear stress along the vessel, per output interval
  probes.csv, summary.json         integral quantities; case, parameters, wall time, particle-steps/s
  runs/stenosis_quick.png          peak wall pressure vs time and wall pressure along the vessel, 25 % vs 75 %
MSG
