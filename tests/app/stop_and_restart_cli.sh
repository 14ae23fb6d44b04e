#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Clean stops through the command line. A run interrupted by SIGINT finishes its step, writes a
# checkpoint and exits with status 5; a run killed with SIGKILL keeps its last periodic
# checkpoint, its snapshots and probes readable. Either, continued with --restart, writes exactly
# the probe rows of an uninterrupted run (no row duplicated or missing), and `hemosph run` of a
# broken checkpoint is an error, not a crash.
set -u
hemosph="$1"; src="$2"
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
case_file="$src/cases/examples/lid_driven_cavity_2d.yaml"
sets=(--set particles.spacing=25um --set time.end=60ms --set output.interval=5ms --set output.probe_interval=1ms
      --set output.checkpoint_steps=100)
fail=0
rows() { grep -v '^#' "$1/probes.csv"; }

"$hemosph" run "$case_file" --out "$dir/straight" "${sets[@]}" >/dev/null 2>&1 || { echo "FAIL straight run"; exit 1; }

for how in INT KILL; do
  out="$dir/$how"
  "$hemosph" run "$case_file" --out "$out" "${sets[@]}" >"$dir/$how.log" 2>&1 &
  pid=$!
  # Wait for the first periodic checkpoint, then a little more, then stop the run.
  for _ in $(seq 100); do [ -f "$out/checkpoint.h5" ] && break; sleep 0.1; done
  sleep 0.5
  kill -s "$how" "$pid"; wait "$pid"; rc=$?
  if [ "$how" = INT ] && [ "$rc" -ne 5 ] && [ "$rc" -ne 0 ]; then echo "FAIL SIGINT: exit status $rc (want 5)"; fail=1; fi
  if [ "$how" = INT ] && [ "$rc" -eq 5 ] && ! grep -q "interrupted by signal" "$dir/$how.log"; then
    echo "FAIL SIGINT: no message"; fail=1
  fi
  [ -f "$out/checkpoint.h5" ] || { echo "FAIL $how: no checkpoint"; fail=1; continue; }
  "$hemosph" run "$case_file" --restart "$out/checkpoint.h5" "${sets[@]}" >"$dir/$how.restart.log" 2>&1; rc=$?
  [ "$rc" -eq 0 ] || { echo "FAIL $how: restart exit status $rc: $(tail -3 "$dir/$how.restart.log")"; fail=1; continue; }
  if ! diff <(rows "$dir/straight") <(rows "$out") >/dev/null; then
    echo "FAIL $how: probes after the restart differ from the straight run"; fail=1
  fi
  grep -q "completed" "$out/summary.json" || { echo "FAIL $how: summary not completed"; fail=1; }
done

printf 'not a checkpoint\n' >"$dir/foreign.h5"
err=$("$hemosph" run "$case_file" --restart "$dir/foreign.h5" --out "$dir/foreign" "${sets[@]}" 2>&1); rc=$?
[ "$rc" -eq 4 ] || { echo "FAIL foreign checkpoint: status $rc: $err"; fail=1; }
case "$err" in *"not an HDF5 file"*) ;; *) echo "FAIL foreign checkpoint message: $err"; fail=1 ;; esac
[ "$fail" -eq 0 ] && echo "stop and restart: SIGINT, SIGKILL and a foreign checkpoint all handled"
exit "$fail"
