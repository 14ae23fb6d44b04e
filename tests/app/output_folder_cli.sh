#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The output folder's lock and the refusal of a reused folder (app/output/output_folder.hpp; issue
# 24 item 1). Before them, a second run into the folder of a running one exited 0 with torn
# probes.csv rows and frames of both runs, and a reused folder was overwritten silently.
#   - a run, and a validation, into a folder another run holds: exit 2, naming the holder's pid;
#     the holder's probes.csv is then the same as an undisturbed run's;
#   - a second run into a finished run's folder: exit 2, files untouched; with --overwrite: exit 0,
#     the old output files gone (a stale cells.h5), a user's other file kept; --restart continues;
#   - a holder killed with SIGKILL leaves no stale lock: the next --restart takes the folder.
set -u
hemosph="$1"; src="$2"
dir=$(mktemp -d); trap '[ "$holder" -gt 0 ] && kill "$holder" 2>/dev/null; rm -rf "$dir"' EXIT
cavity="$src/cases/examples/lid_driven_cavity_2d.yaml"
short=(--set particles.spacing=40um --set time.end=2ms --set output.interval=1ms)
long=(--set particles.spacing=25um --set time.end=40ms --set output.interval=10ms --set output.probe_interval=1ms)
fail=0
holder=0
ok() { echo "ok   $1"; }
bad() { echo "FAIL $1"; fail=1; }

# A run that holds a folder for a few seconds, and an undisturbed twin for comparison.
"$hemosph" run "$cavity" --out "$dir/twin" "${long[@]}" >/dev/null 2>&1 || bad "the undisturbed run"
"$hemosph" run "$cavity" --out "$dir/held" "${long[@]}" >/dev/null 2>&1 &
holder=$!
for _ in $(seq 100); do grep -q "pid $holder" "$dir/held/.hemosph.lock" 2>/dev/null && break; sleep 0.05; done
err=$("$hemosph" run "$cavity" --out "$dir/held" --overwrite "${short[@]}" 2>&1); rc=$?
if [ "$rc" -eq 2 ] && grep -qF "in use by another hemosph command (pid $holder" <<<"$err"; then ok "second run into a held folder: exit 2, holder's pid named"
else bad "second run into a held folder: exit $rc: $err"; fi
err=$("$hemosph" validate --cases "$src/cases/validation" --out "$dir/held" --overwrite 2>&1); rc=$?
if [ "$rc" -eq 2 ] && grep -qF "pid $holder" <<<"$err"; then ok "validate into a held folder: exit 2"
else bad "validate into a held folder: exit $rc: $err"; fi
wait $holder; rc=$?; holder=0
[ "$rc" -eq 0 ] && ok "the holder finished (exit 0)" || bad "the holder exited $rc"
if cmp -s "$dir/twin/probes.csv" "$dir/held/probes.csv"; then ok "the holder's probes.csv equals the undisturbed run's"
else bad "the holder's probes.csv differs from the undisturbed run's"; fi

# A finished run's folder.
before=$(md5sum "$dir/held/probes.csv")
err=$("$hemosph" run "$cavity" --out "$dir/held" "${short[@]}" 2>&1); rc=$?
if [ "$rc" -eq 2 ] && grep -qF "holds an earlier run (summary.json" <<<"$err" && grep -qF -- "--overwrite" <<<"$err" &&
   [ "$(md5sum "$dir/held/probes.csv")" = "$before" ]; then ok "run into a finished run's folder: exit 2, files untouched"
else bad "run into a finished run's folder: exit $rc: $err"; fi
touch "$dir/held/cells.h5" "$dir/held/notes.txt"
"$hemosph" run "$cavity" --out "$dir/held" --overwrite "${short[@]}" >/dev/null 2>&1; rc=$?
if [ "$rc" -eq 0 ] && [ ! -e "$dir/held/cells.h5" ] && [ -e "$dir/held/notes.txt" ] &&
   [ "$(grep -c . "$dir/held/probes.csv")" -lt "$(grep -c . "$dir/twin/probes.csv")" ]; then
  ok "--overwrite: exit 0, the earlier run's files replaced, a user's file kept"
else bad "--overwrite: exit $rc"; fi
"$hemosph" run "$cavity" --restart "$dir/held/checkpoint.h5" "${short[@]}" --set time.end=3ms >/dev/null 2>&1; rc=$?
[ "$rc" -eq 0 ] && ok "--restart continues a finished run's folder" || bad "--restart: exit $rc"
err=$("$hemosph" validate --cases "$src/cases/validation" --out "$dir/held" 2>&1); rc=$?
if [ "$rc" -eq 2 ] && grep -qF "holds an earlier run" <<<"$err"; then ok "validate into a run's folder: exit 2"
else bad "validate into a run's folder: exit $rc: $err"; fi

# SIGKILL leaves no stale lock.
"$hemosph" run "$cavity" --out "$dir/killed" "${long[@]}" --set output.checkpoint_steps=20 >/dev/null 2>&1 &
holder=$!
for _ in $(seq 200); do [ -e "$dir/killed/checkpoint.h5" ] && break; sleep 0.05; done
kill -9 $holder; wait $holder 2>/dev/null; holder=0
"$hemosph" run "$cavity" --restart "$dir/killed/checkpoint.h5" "${long[@]}" >/dev/null 2>&1; rc=$?
[ "$rc" -eq 0 ] && ok "after SIGKILL of the holder, --restart takes the folder" || bad "after SIGKILL: exit $rc"

exit $fail
