#!/bin/sh
# clang-tidy (the checks of .clang-tidy) over every C++ source file of the build; exit 1 on any
# finding. Installs clang-tidy from Debian if missing and needs a configured build/ (scripts/setup.sh).
# About 25 min on 2 cores.
set -eu
cd "$(dirname "$0")/.."
command -v clang-tidy >/dev/null 2>&1 || apt-get install -y --no-install-recommends clang-tidy
[ -f build/compile_commands.json ] || { echo "no build/compile_commands.json: run scripts/setup.sh first" >&2; exit 2; }
jobs=$(nproc)
/usr/bin/python3 -c "import json; [print(e['file']) for e in json.load(open('build/compile_commands.json'))]" |
  sort -u |
  xargs -P "$jobs" -n 1 clang-tidy -p build --quiet --extra-arg=-Wno-unknown-warning-option > build/tidy.log 2>&1 || true
if grep -E "(warning|error): " build/tidy.log | grep -v "warnings generated\|errors generated" | sort -u > build/tidy_findings.txt &&
   [ -s build/tidy_findings.txt ]; then
  cat build/tidy_findings.txt
  echo "clang-tidy: $(wc -l < build/tidy_findings.txt) findings (full log: build/tidy.log)" >&2
  exit 1
fi
echo "clang-tidy: no findings in $(/usr/bin/python3 -c "import json; print(len({e['file'] for e in json.load(open('build/compile_commands.json'))}))") files"
