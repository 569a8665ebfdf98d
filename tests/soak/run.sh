#!/usr/bin/env bash
# The soak of vgpu's device: THREADS threads, each with its own context, FRAMES frames each
# (tests/soak/device_soak.cpp), built with ThreadSanitizer in build-tsan/ and run niced. Prints
# the resident memory every 1000 frames of thread 0 (first and last lines: whether it stays flat)
# and fails on a wrong pixel, a GL error or a ThreadSanitizer report.
#   tests/soak/run.sh [THREADS] [FRAMES]       (defaults 8 and 10000)
set -euo pipefail
cd "$(dirname "$0")/../.."
threads=${1:-8}
frames=${2:-10000}
if [ ! -f build-tsan/CMakeCache.txt ]; then
  cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVGPU_TSAN=ON -DVGPU_BENCH=OFF >/dev/null
fi
nice -n 19 cmake --build build-tsan -j"$(nproc)" --target device_soak >/dev/null
log=build-tsan/soak.log
set +e
TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1" nice -n 19 build-tsan/tests/soak/device_soak "$threads" "$frames" 1000 \
  > "$log" 2>&1
rc=$?
set -e
grep -E '^frame|failures' "$log"
if grep -q 'WARNING: ThreadSanitizer' "$log"; then
  echo "ThreadSanitizer reports (first):"
  grep -m1 -A30 'WARNING: ThreadSanitizer' "$log"
fi
exit $rc
