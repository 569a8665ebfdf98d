#!/usr/bin/env bash
# The whole test suite: set-up, build (normal and sanitized, warnings as errors), a Release build
# of the vgpu executable as a user makes it (no -Werror) with a smoke test, unit tests, the unit tests again
# under AddressSanitizer/UndefinedBehaviorSanitizer, every libFuzzer target over its committed
# inputs (seeds and every input a fuzzer found) and then for 60 s with a fixed seed, the VS Code
# extension's debug adapter tests and its package, then the piglit conformance corpus against the
# committed expectations; tests/long.sh adds the piglit corpus under the sanitizers and longer
# fuzzing. A missing dependency (piglit, Mesa's device, Node.js, the corpus list in
# ../shared) is an error here, not a skipped test.
set -euo pipefail
cd "$(dirname "$0")/.."
export VGPU_REQUIRE_DEPENDENCIES=1
corpus=../shared/conformance/piglit-legacy-glsl.tsv
if [ ! -r "$corpus" ]; then
  echo "tests/run.sh: $corpus is missing: the corpus list comes from the shared repository, checked out beside this one" >&2
  exit 1
fi
VGPU_SANITIZE=1 VGPU_FUZZ=1 VGPU_WERROR=1 ./setup.sh
piglit=${VGPU_PIGLIT_DIR:-/usr/lib/x86_64-linux-gnu/piglit}
if [ ! -d "$piglit/tests/spec" ] || [ ! -d "$piglit/generated_tests/spec" ]; then
  echo "tests/run.sh: piglit's corpus is not in $piglit (setup.sh installs Debian's piglit package)" >&2
  exit 1
fi
jobs=$(nproc)
echo "== Release build (as a user builds it) and a smoke test"
cmake -S . -B build-rel -DCMAKE_BUILD_TYPE=Release -DVGPU_TESTS=OFF -DVGPU_BENCH=OFF >/dev/null
cmake --build build-rel -j"$jobs" --target vgpu
build-rel/vgpu run samples/normals.shader_test
echo "== unit tests"
ctest --test-dir build --output-on-failure -j"$jobs"
echo "== unit tests under ASan+UBSan"
# The Mesa-device cases are left to the run above: Mesa's driver is unloaded at exit, so
# LeakSanitizer cannot name (or suppress) what it keeps; vgpu's own code is all covered here.
# The corpus coverage test (label slow) takes minutes under the sanitizers: tests/long.sh runs it.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$PWD/tests/lsan.supp":print_suppressions=0 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE "slow|mesa" -E "/mesa( |$)"
echo "== the libFuzzer targets over their committed inputs (tests/fuzz/run.sh --replay)"
tests/fuzz/run.sh --replay
# Then each target for a minute on the committed seeds and 40 piglit files, with a fixed seed:
# the inputs tried are the same on every run of a commit, so a fault found here is found again by
# the same command, and once fixed its input is committed (tests/bad_input/,
# tests/fuzz/regressions/) and replayed above. tests/long.sh fuzzes longer.
echo "== every libFuzzer target for 60 s (tests/fuzz/run.sh --seconds 60 --seed 1)"
tests/fuzz/run.sh --seconds 60 -j"$jobs" --seed 1
echo "== VS Code extension: vgpu dap under @vscode/debugadapter-testsupport, and the .vsix"
(cd editors/vscode && npm ci --no-audit --no-fund --loglevel=error && VGPU="$PWD/../../build/vgpu" npm test &&
  npm run package --silent)
echo "== conformance (piglit GLSL 1.10/1.20 corpus)"
build/vgpu conformance -j"$jobs" --root "$piglit" --expectations conformance/expectations.tsv --json build/conformance.json
