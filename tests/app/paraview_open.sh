#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Opens a short run's particles (snapshots.xdmf) and a stretched cell's surfaces (cells.xdmf) in
# ParaView's own XDMF 3 reader and renders one picture of each under a virtual display
# (tools/paraview_open.py, offscreen under xvfb). ParaView is installed here when missing (Debian's paraview,
# python3-paraview and xvfb, about 0.5 GB, once per machine; as root or through sudo); the test is
# skipped (status 77) only where it cannot be installed (no root, no package archive).
set -eu
hemosph="$1"; src="$2"
packages=(paraview python3-paraview xvfb xauth)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo -n)
  echo "installing ${missing[*]} (once per machine)"
  if ! { DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" \
         >/dev/null 2>&1 ||
       { "${sudo_cmd[@]}" apt-get update -qq >/dev/null 2>&1 &&
         DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
           "${missing[@]}" >/dev/null 2>&1; }; }; then
    echo "ParaView cannot be installed here (no root or no package archive): skipped"; exit 77
  fi
fi
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
"$hemosph" run "$src/cases/validation/couette_2d.yaml" --set particles.spacing=50um --set time.end=0.1s \
  --set output.interval=0.05s --out "$out/fluid" >/dev/null 2>&1
levels="$out/levels.csv"; printf 'force_pN\n0\n100\n' > "$levels"
"$hemosph" run "$src/cases/cells/rbc_stretch.yaml" --set cell.vertices=252 --set stretch.release=false \
  --set stretch.forces="$levels" --out "$out/cells" >/dev/null 2>&1
for x in "$out/fluid/snapshots.xdmf" "$out/cells/cells.xdmf"; do
  # Up to three tries: on a loaded machine (the suite runs two tests at a time) ParaView sometimes
  # finds the fresh virtual display not yet accepting ("bad X server connection"); that is xvfb's
  # start, not what this test checks, and the other failures repeat on every try.
  for try in 1 2 3; do
    rm -f "$x.png"
    if timeout 300 xvfb-run -a -s "-screen 0 800x600x24" pvpython --force-offscreen-rendering \
         "$src/tools/paraview_open.py" "$x" --picture "$x.png"; then break; fi
    [ "$try" -lt 3 ] || exit 1
    echo "pvpython failed (try $try of 3); again in 2 s"; sleep 2
  done
  # The picture shows the data: more than 1 % of its pixels differ from the background (the
  # orientation axes alone cover 0.1 %).
  /usr/bin/python3 - "$x.png" <<'PY'
import sys
import matplotlib.image as image
img = image.imread(sys.argv[1])[..., :3]
drawn = float((abs(img - img[0, 0]).sum(axis=2) > 0.05).mean())
print(f"picture {sys.argv[1]}: {img.shape[1]}x{img.shape[0]}, {100 * drawn:.1f} % of the pixels drawn")
sys.exit(0 if img.shape[0] >= 100 and drawn > 0.01 else 1)
PY
done
