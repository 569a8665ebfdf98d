#!/usr/bin/env bash
# The soaks: THREADS threads, each with its own context, FRAMES frames each, of vgpu's device
# (tests/soak/device_soak.cpp) and of the GL library through its C API (gl_soak.cpp: OSMesa
# contexts, one current per thread), built with ThreadSanitizer in build-tsan/ and run niced.
# Prints the resident memory every 1000 frames of thread 0 (first and last lines: whether it
# stays flat) and fails on a wrong pixel, a GL error or a ThreadSanitizer report.
#   tests/soak/run.sh [THREADS] [FRAMES] [SOAKS]   (defaults 8, 10000, "device_soak gl_soak")
set -euo pipefail
cd "$(dirname "$0")/../.."
threads=${1:-8}
frames=${2:-10000}
soaks=${3:-device_soak gl_soak}
if [ ! -f build-tsan/CMakeCache.txt ]; then
  cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVGPU_TSAN=ON -DVGPU_BENCH=OFF >/dev/null
fi
# shellcheck disable=SC2086
nice -n 19 cmake --build build-tsan -j"$(nproc)" --target $soaks >/dev/null
status=0
for soak in $soaks; do
  log=build-tsan/$soak.log
  echo "== $soak: $threads threads x $frames frames under ThreadSanitizer"
  set +e
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1" nice -n 19 build-tsan/tests/soak/$soak "$threads" "$frames" 1000 \
    > "$log" 2>&1
  rc=$?
  set -e
  grep -E '^frame|failures' "$log" || true
  if grep -q 'WARNING: ThreadSanitizer' "$log"; then
    echo "ThreadSanitizer reports (first):"
    grep -m1 -A30 'WARNING: ThreadSanitizer' "$log"
  fi
  [ "$rc" -eq 0 ] || status=$rc
done
exit $status
