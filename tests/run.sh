#!/usr/bin/env bash
# The whole test suite: set-up, build (normal and sanitized), unit tests, the
# unit tests again under AddressSanitizer/UndefinedBehaviorSanitizer, then the
# piglit conformance corpus against the committed expectations.
set -euo pipefail
cd "$(dirname "$0")/.."
VGPU_SANITIZE=1 ./setup.sh
jobs=$(nproc)
echo "== unit tests"
ctest --test-dir build --output-on-failure -j"$jobs"
echo "== unit tests under ASan+UBSan"
# The Mesa-device cases are left to the run above: Mesa's driver is unloaded at exit, so
# LeakSanitizer cannot name (or suppress) what it keeps; vgpu's own code is all covered here.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$PWD/tests/lsan.supp":print_suppressions=0 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE "slow|mesa" -E "/mesa( |$)"
if build/vgpu conformance --help >/dev/null 2>&1; then
  echo "== conformance (piglit GLSL 1.10/1.20 corpus)"
  build/vgpu conformance -j"$jobs" --expectations conformance/expectations.tsv --json build/conformance.json
fi
