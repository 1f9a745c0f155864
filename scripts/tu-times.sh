#!/usr/bin/env bash
# Per-translation-unit compile cost, insensitive to other load on the machine: a compiler
# launcher that records each compile's user+system CPU seconds and its object file.
#
#   cmake -S . -B build-times -DCMAKE_BUILD_TYPE=Release \
#         -DCMAKE_CXX_COMPILER_LAUNCHER="$PWD/scripts/tu-times.sh"
#   TU_TIMES_LOG=$PWD/build-times/tu-times.log cmake --build build-times -j2
#   scripts/tu-times.sh --report build-times/tu-times.log      # slowest first, and the total
#
# (no ccache in that build: a cache hit would hide the compile's cost.)
set -euo pipefail
if [[ "${1:-}" == "--report" ]]; then
  sort -k1,1 -gr "$2" | awk '{ t += $1; printf "%7.2f s  %s\n", $1, $2 } END { printf "%7.2f s  total CPU, %d compiles\n", t, NR }'
  exit 0
fi
log=${TU_TIMES_LOG:-/dev/null}
out=unknown
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  if [[ "${args[i]}" == "-o" ]]; then out=${args[i+1]}; fi
done
tmp=$(mktemp)
status=0
/usr/bin/time -f "%U %S" -o "$tmp" "$@" || status=$?
read -r user sys < "$tmp" || true
rm -f "$tmp"
echo "$(awk -v u="${user:-0}" -v s="${sys:-0}" 'BEGIN { print u + s }') ${out#CMakeFiles/}" >> "$log"
exit $status
