#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The vector pair loop's objects (fluid/vector_pair_loop_isa.cpp, compiled with AVX2 / AVX-512 flags)
# must not define a weak (inline or template) symbol that baseline code may also define: the linker
# keeps one copy of such a symbol, and if it keeps the AVX-512 one, a CPU without AVX-512 stops with
# an illegal instruction in code that never asked for the vector loop. Allowed: symbols that name
# an xsimd architecture or a VectorIsa (they exist only in these objects), and the C++ runtime's.
# Nor may they hold static initialisers (.init_array): those run at start-up on every CPU.
# Usage: isa_objects_share_no_code.sh OBJECT...
set -euo pipefail
status=0
for object in "$@"; do
  shared=$(nm -C --defined-only "$object" | awk '$2 == "W" || $2 == "V"' |
    grep -v -e 'xsimd::' -e 'VectorIsa' -e '__gxx_personality_v0' || true)
  if readelf -S "$object" | grep -q -e '\.init_array' -e '\.ctors'; then
    echo "$object has static initialisers, which would run with its instruction set on every CPU"
    status=1
  fi
  if [[ -n "$shared" ]]; then
    echo "$object defines weak symbols baseline code may share (inline them or give them internal linkage):"
    echo "$shared"
    status=1
  fi
done
[[ $status == 0 ]] && echo "no shared weak symbols or static initialisers in $# vector-loop objects"
exit $status
