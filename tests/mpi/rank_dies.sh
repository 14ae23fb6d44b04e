#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A rank that dies (issue 22): a run of the quick 75 % stenosis on 2 ranks, checkpointing every
# 100 steps, loses one rank to SIGKILL after its first checkpoint. The launcher ends the run at once
# with a message naming the rank and the signal, the run's exit status is not 0, and the last
# checkpoint is intact: the run continues from it on 3 ranks to its end.
# Usage: rank_dies.sh HEMOSPH SOURCE_DIR MPIEXEC
set -euo pipefail
hemosph="$1" src="$2" mpiexec="$3"
work="$(mktemp -d)"
trap 'kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
case_file="$src/cases/vessels/stenosis_75_quick.yaml"
"$mpiexec" -n 2 --oversubscribe "$hemosph" run "$case_file" --out "$work/run" --set "time.end=2 ms" \
  --set "output.checkpoint_steps=100" >"$work/run.log" 2>&1 &
launcher=$!
for _ in $(seq 600); do
  [ -f "$work/run/checkpoint.h5" ] && break
  sleep 0.1
done
[ -f "$work/run/checkpoint.h5" ] || { echo "no checkpoint within 60 s"; cat "$work/run.log"; exit 1; }
victim="$(pgrep -P "$launcher" -x hemosph | tail -n 1)"
[ -n "$victim" ] || { echo "no rank process found under the launcher"; exit 1; }
kill -9 "$victim"
set +e
wait "$launcher"
status=$?
set -e
[ "$status" -ne 0 ] || { echo "the run exited 0 after losing a rank"; cat "$work/run.log"; exit 1; }
grep -Eq "signal 9|Killed" "$work/run.log" || { echo "no message naming the lost rank"; cat "$work/run.log"; exit 1; }
# The checkpoint is whole: the run continues from it on another number of ranks to its end.
"$mpiexec" -n 3 --oversubscribe "$hemosph" run "$case_file" --restart "$work/run/checkpoint.h5" \
  --set "time.end=2 ms" --set "output.checkpoint_steps=100" >"$work/restart.log" 2>&1 ||
  { echo "the restart from the last checkpoint failed"; cat "$work/restart.log"; exit 1; }
grep -q "continuing from" "$work/restart.log" || { cat "$work/restart.log"; exit 1; }
grep -q "completed" "$work/restart.log" || { cat "$work/restart.log"; exit 1; }
echo "a rank killed: the launcher said so (exit $status), and the run continued from its last checkpoint on 3 ranks"
