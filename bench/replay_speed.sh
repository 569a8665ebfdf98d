#!/usr/bin/env bash
# Replay speed beside apitrace's own retracer, in one run: each trace replayed by `vgpu replay`
# on vgpu's GL library and on Mesa's libOSMesa (llvmpipe), and by eglretrace on llvmpipe
# (surfaceless EGL), with the replay time each reports and vgpu's ratio to eglretrace.
# Usage: bench/replay_speed.sh [BUILD_DIR] [TRACE...]   (default: build, tests/trace/data/*.trace)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
traces=("$@")
[ ${#traces[@]} -gt 0 ] || traces=(tests/trace/data/*.trace)
command -v eglretrace >/dev/null || { echo "eglretrace (Debian package apitrace) is not installed" >&2; exit 2; }

seconds_of_replay() {  # vgpu replay's "... replayed on B in S s"
  "$build/vgpu" replay --no-progress --backend "$1" "$2" 2>/dev/null | sed -n 's/.* in \([0-9.]*\) s$/\1/p' | tail -1 || true
}
printf "%-22s %7s %12s %12s %12s %10s\n" trace frames "vgpu (s)" "mesa (s)" "eglretrace" "vgpu/egl"
for t in "${traces[@]}"; do
  frames=$("$build/vgpu" replay --no-progress --backend mesa "$t" 2>/dev/null | sed -n 's/.*: \([0-9]*\) frames.*/\1/p' || true)
  v=$(seconds_of_replay vgpu "$t")
  m=$(seconds_of_replay mesa "$t")
  e=$(WAFFLE_PLATFORM=surfaceless_egl eglretrace "$t" 2>/dev/null | sed -n 's/^Rendered [0-9]* frames in \([0-9.]*\) secs.*/\1/p' || true)
  ratio=$(awk -v a="$v" -v b="$e" 'BEGIN { if (b > 0 && a != "") printf "%.2f", a / b; else print "-" }')
  printf "%-22s %7s %12s %12s %12s %10s\n" "$(basename "$t")" "$frames" "${v:--}" "${m:--}" "${e:--}" "$ratio"
done
