#!/bin/sh
# Wall time of the piglit corpus on vgpu and on Mesa's llvmpipe, one after the other
# with the same options, and the ratio. Extra arguments go to both runs (for example
# --filter built-in-functions for a part of the corpus, or -j1).
#   bench/corpus_time.sh [BUILD_DIR] [vgpu conformance options...]
set -eu
build=${1:-build}
[ $# -gt 0 ] && shift
vgpu="$build/vgpu"
[ -x "$vgpu" ] || { echo "corpus_time: no $vgpu (build first)" >&2; exit 2; }
now() { date +%s.%N; }
run() {
  b=$1
  shift
  start=$(now)
  "$vgpu" conformance --no-progress --backend "$b" "$@" >"$build/corpus_$b.log" 2>&1 || true
  end=$(now)
  awk -v s="$start" -v e="$end" 'BEGIN { printf "%.2f", e - s }'
}
t_vgpu=$(run vgpu "$@")
summary_vgpu=$(tail -n 1 "$build/corpus_vgpu.log")
t_mesa=$(run mesa "$@")
summary_mesa=$(tail -n 1 "$build/corpus_mesa.log")
printf 'corpus wall time (%s)\n' "${*:-the whole corpus}"
printf 'vgpu:  %8.1f s   %s\n' "$t_vgpu" "$summary_vgpu"
printf 'mesa:  %8.1f s   %s\n' "$t_mesa" "$summary_mesa"
awk -v a="$t_vgpu" -v b="$t_mesa" 'BEGIN { printf "ratio: %8.2f (vgpu / mesa)\n", a / b }'
