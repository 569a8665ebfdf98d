#!/usr/bin/env bash
# The long suite, beyond CI's time: every piglit corpus stage through the frontend and the VM
# under AddressSanitizer and UndefinedBehaviorSanitizer (the corpus coverage test of the
# sanitized build), then every libFuzzer target for VGPU_FUZZ_SECONDS (default 600) on its corpus.
# Needs build-asan (VGPU_SANITIZE=1 ./setup.sh); a missing corpus fails. What the fuzzers find
# lands in build-fuzz/fuzz-artifacts/ and, once fixed, in tests/bad_input/ or
# tests/fuzz/regressions/TARGET/, which CI replays.
set -euo pipefail
cd "$(dirname "$0")/.."
export VGPU_REQUIRE_DEPENDENCIES=1
cmake --build build-asan -j"$(nproc)" --target vm_corpus_tests
echo "== the piglit corpus through the frontend and the VM under ASan+UBSan"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$PWD/tests/lsan.supp":print_suppressions=0 \
  build-asan/tests/vm/vm_corpus_tests
echo "== every libFuzzer target for ${VGPU_FUZZ_SECONDS:-600} s"
tests/fuzz/run.sh --seconds "${VGPU_FUZZ_SECONDS:-600}"
