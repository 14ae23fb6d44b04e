#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set-up (packages + Release build), then the default test suite through ctest.
# Long validations carry the ctest label "full" and are excluded here: run them with
#   ctest --test-dir build -L full      or      build/hemosph validate --full
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
cd "$here"
ctest --test-dir build --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" -LE full "$@"
