#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Kill loop (ctest label "full"): N times, a run writing frames, probes and checkpoints often is
# killed with SIGKILL at a random moment; then its checkpoint must load and the run continue from
# it to the end, reading its own snapshot and CSV files back (restart opens and trims them). Prints
# how many kills landed before the first checkpoint, how many restarts completed, and fails on any
# file that could not be read back.
set -u
hemosph="$1"; src="$2"; n="${3:-20}"
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
case_file="$src/cases/examples/lid_driven_cavity_2d.yaml"
sets=(--set particles.spacing=25um --set time.end=20ms --set output.interval=0.2ms --set output.probe_interval=0.1ms
      --set output.checkpoint_steps=20)
early=0; resumed=0; fail=0
for k in $(seq "$n"); do
  out="$dir/run$k"
  "$hemosph" run "$case_file" --out "$out" "${sets[@]}" >/dev/null 2>&1 &
  pid=$!
  sleep "$(awk -v s="$k" 'BEGIN { srand(s); printf "%.2f", 0.2 + 2.0 * rand() }')"
  kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
  if [ ! -f "$out/checkpoint.h5" ]; then early=$((early + 1)); continue; fi
  if "$hemosph" run "$case_file" --restart "$out/checkpoint.h5" "${sets[@]}" >"$out.log" 2>&1; then
    resumed=$((resumed + 1))
  else
    echo "FAIL kill $k: $(tail -2 "$out.log")"; fail=$((fail + 1))
  fi
done
echo "kill loop: $n kills, $early before the first checkpoint, $resumed restarts completed, $fail failed"
[ "$fail" -eq 0 ]
