#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Hostile input under the sanitizers: a clang build with AddressSanitizer and UBSan in build-fuzz/
# runs the case-error corpus and the mutation replay, then libFuzzer on the case loader and the
# waveform reader for SECONDS (default 60), seeded with every case file of the project.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
"$here/scripts/setup.sh" >/dev/null
if ! command -v clang++ >/dev/null; then
  echo "installing clang (Debian) for the sanitizer and fuzzer build"
  apt-get install -y -qq clang >/dev/null
fi
cd "$here"
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
      -DHEMOSPH_FUZZ=ON -DCMAKE_CXX_FLAGS="$flags -fsanitize=fuzzer-no-link" \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target test_app test_hostile_input fuzz_case_loader hemosph >/dev/null
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 OMP_NUM_THREADS=1
echo "== sanitized: broken-case corpus, checkpoints, blow-ups, mutation replay"
build-fuzz/tests/test_app --gtest_filter='CaseErrors.*:Restart.Broken*:BlowUp.*' --gtest_brief=1
build-fuzz/tests/test_hostile_input --gtest_brief=1
tests/app/broken_cases_cli.sh build-fuzz/hemosph tests/cases_broken
echo "== libFuzzer for ${seconds} s"
corpus=$(mktemp -d); trap 'rm -rf "$corpus"' EXIT
k=0
for f in cases/*/*.yaml tests/cases_broken/*.yaml; do
  { printf '\x00'; cat "$f"; } >"$corpus/case$k"; k=$((k + 1))
done
for f in tests/cases_broken/*.csv; do { printf '\x01'; cat "$f"; } >"$corpus/csv$k"; k=$((k + 1)); done
# -timeout: a hang, not a slow seed: broken case 86 (a packing refused after 14 growth steps) loads in
# 9 s in the release build and several times that under the sanitizers.
build-fuzz/tests/fuzz_case_loader "$corpus" -max_total_time="$seconds" -max_len=8192 -timeout=300 -rss_limit_mb=4096 \
  -print_final_stats=1 2>&1 | grep -E "^#|stat::|ERROR|SUMMARY|Done" | tail -8
