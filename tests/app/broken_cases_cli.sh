#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every broken case through the command line: `hemosph check` exits with status 2 and one
# "error: FILE:LINE:COL: ..." message containing the expected text; never a crash.
set -u
hemosph="$1"; corpus="$2"
fail=0
for f in "$corpus"/*.yaml; do
  expect=$(head -n1 "$f" | sed 's/^# expect: //')
  err=$("$hemosph" check "$f" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -ne 2 ]; then echo "FAIL $f: exit status $rc (want 2): $err"; fail=1; continue; fi
  case "$err" in
    *"$expect"*) ;;
    *) echo "FAIL $f: message lacks '$expect': $err"; fail=1 ;;
  esac
  case "$err" in error:*) ;; *) echo "FAIL $f: message does not start with 'error:': $err"; fail=1 ;; esac
done
err=$("$hemosph" check /nonexistent.yaml 2>&1); rc=$?
[ "$rc" -eq 2 ] || { echo "FAIL missing file: status $rc: $err"; fail=1; }
err=$("$hemosph" run 2>&1); rc=$?
[ "$rc" -eq 2 ] || { echo "FAIL missing argument: status $rc: $err"; fail=1; }
[ "$fail" -eq 0 ] && echo "all $(ls "$corpus"/*.yaml | wc -l) broken cases rejected with status 2"
exit $fail
