#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz/ on their corpora, niced (nice -n 19) so that builds
# and tests come first, two at a time (or -j N).
#
#   tests/fuzz/run.sh HOURS                 every target for HOURS hours (fractions allowed)
#   tests/fuzz/run.sh --seconds S           every target for S seconds
#   tests/fuzz/run.sh --replay              every target once over its committed inputs (CI): the
#                                           seeds of tests/fuzz/corpus/ and the inputs the fuzzers
#                                           found (tests/bad_input/, tests/fuzz/regressions/)
#   options: --build DIR (default build-fuzz), -j N (or -jN), --targets "fuzz_frontend fuzz_shader_test",
#            --seeds N (piglit files the corpora start from; default all of them for HOURS, 40 for
#            --seconds), --seed S (libFuzzer's random seed: the same corpus and S give the same
#            inputs in the same order, so a run is repeatable up to where its time ends; targets
#            that run the device's worker threads may take other paths after a while)
#
# Builds DIR first (CC=clang CXX=clang++, -DVGPU_FUZZ=ON) when it has no targets yet. Each target's
# corpus is DIR/corpus/TARGET: the committed seeds (tests/fuzz/corpus/), inputs made from the
# piglit corpus (the conformance list), and whatever the fuzzer adds; it is kept between runs.
# Crashes, leaks, timeouts and out-of-memory inputs land in DIR/fuzz-artifacts/TARGET/; each one
# found belongs in tests/bad_input/ once fixed. Ends with the CPU time spent and a line per
# target; the exit status is non-zero when any target left an artifact.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
hours=""
seconds=""
build=build-fuzz
jobs=$(nproc)
targets="fuzz_frontend fuzz_spirv_validated fuzz_spirv_raw fuzz_shader_test fuzz_trace fuzz_gl"
seeds=""
seed=""
replay=0
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --replay) replay=1; shift ;;
    --build) build=$2; shift 2 ;;
    -j) jobs=$2; shift 2 ;;
    -j[0-9]*) jobs=${1#-j}; shift ;;
    --targets) targets=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
    -*) echo "run.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) hours=$1; shift ;;
  esac
done
if [ "$replay" = 1 ]; then
  :
elif [ -z "$seconds" ]; then
  [ -n "$hours" ] || { echo "run.sh: give HOURS or --seconds S (see --help)" >&2; exit 2; }
  seconds=$(awk -v h="$hours" 'BEGIN { if (h !~ /^[0-9]*\.?[0-9]+$/) exit 1; printf "%d", h * 3600 }') ||
    { echo "run.sh: HOURS must be a number, not '$hours'" >&2; exit 2; }
  : "${seeds:=0}"
else
  : "${seeds:=40}"
fi
[ "$replay" = 1 ] || [ "$seconds" -gt 0 ] || { echo "run.sh: the run time must be positive" >&2; exit 2; }

if [ ! -x "$build/fuzz/fuzz_frontend" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -DVGPU_FUZZ=ON -DVGPU_TESTS=OFF -DVGPU_BENCH=OFF \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
# shellcheck disable=SC2086
nice -n 19 cmake --build "$build" -j"$jobs" --target $targets >/dev/null

# The replay: each target runs every committed input once (libFuzzer with files as arguments);
# a crash, leak, sanitizer report or an input past the time or memory limit fails it.
if [ "$replay" = 1 ]; then
  failed=0
  for t in $targets; do
    case $t in
      fuzz_spirv_*) inputs=$(ls tests/fuzz/corpus/spirv/* tests/bad_input/spirv/*.spv 2>/dev/null) ;;
      fuzz_shader_test) inputs=$(ls tests/fuzz/corpus/shader_test/* tests/bad_input/*.shader_test samples/*.shader_test 2>/dev/null) ;;
      fuzz_frontend) inputs=$(ls tests/fuzz/corpus/frontend/* 2>/dev/null) ;;
      fuzz_trace) inputs=$(ls tests/trace/data/*.trace 2>/dev/null) ;;
      fuzz_gl) inputs=$(ls tests/fuzz/corpus/gl/* 2>/dev/null) ;;
      *) inputs="" ;;
    esac
    [ -d "tests/fuzz/regressions/$t" ] && inputs="$inputs $(ls "tests/fuzz/regressions/$t"/* 2>/dev/null)"
    n=$(echo $inputs | wc -w)
    [ "$n" -gt 0 ] || { echo "$t: no committed inputs to replay" >&2; failed=1; continue; }
    log=$build/replay-$t.log
    # shellcheck disable=SC2086
    if "$build/fuzz/$t" -timeout=120 -rss_limit_mb=4096 $inputs > "$log" 2>&1; then
      echo "$t: $n committed inputs replayed, none failed"
    else
      echo "$t: an input failed (whole log: $log):"
      grep -m1 -B2 -A12 -E '^==[0-9]+==ERROR|runtime error|ALARM|out-of-memory|Running: ' "$log" | tail -n 16 | sed 's/^/    /' || true
      failed=1
    fi
  done
  exit "$failed"
fi

# The piglit corpus: the conformance list from the checkout's shared/ (beside it in CI).
piglit=/usr/lib/x86_64-linux-gnu/piglit
list=""
for l in ../shared/conformance/piglit-legacy-glsl.tsv "$root/../shared/conformance/piglit-legacy-glsl.tsv"; do
  [ -f "$l" ] && { list=$l; break; }
done
piglit_files() {
  [ -n "$list" ] && [ -d "$piglit" ] || return 0
  if [ "$seeds" -gt 0 ]; then
    grep -v '^#' "$list" | cut -f1 | awk -v n="$seeds" 'NR % 13 == 0 && c < n { print; c++ }'
  else
    grep -v '^#' "$list" | cut -f1
  fi
}

# Seeds: committed ones, then the piglit files (shader_test), their shader sections (frontend:
# a first byte 'v' or 'f' picks the stage) and, where build/vgpu exists, their SPIR-V.
corpus=$build/corpus
mkdir -p "$corpus"
for t in $targets; do
  mkdir -p "$corpus/$t"
  case $t in fuzz_spirv_*) src=spirv ;; *) src=${t#fuzz_} ;; esac
  [ -d tests/fuzz/corpus/$src ] && cp -n tests/fuzz/corpus/$src/* "$corpus/$t/"
done
# The project's own inputs: its scenes and fixed-function tests, and apitrace captures.
if [ -d "$corpus/fuzz_shader_test" ]; then
  for f in samples/*.shader_test tests/device/fixed_function/*.shader_test; do
    [ -f "$f" ] && cp -n "$f" "$corpus/fuzz_shader_test/"
  done
fi
if [ -d "$corpus/fuzz_trace" ]; then
  for f in tests/trace/data/*.trace; do [ -f "$f" ] && cp -n "$f" "$corpus/fuzz_trace/"; done
fi
n=0
while IFS= read -r f; do
  n=$((n + 1))
  p=$piglit/$f
  [ -f "$p" ] || continue
  base=$(printf 'piglit-%05d' "$n")
  [ -d "$corpus/fuzz_shader_test" ] && cp -n "$p" "$corpus/fuzz_shader_test/$base.shader_test"
  if [ -d "$corpus/fuzz_frontend" ] || [ -d "$corpus/fuzz_spirv_raw" ] || [ -d "$corpus/fuzz_spirv_validated" ]; then
    awk -v dir="$build/corpus" -v base="$base" '
      /^\[/ { stage = ""; if ($0 ~ /^\[vertex shader\]/) stage = "v"; else if ($0 ~ /^\[fragment shader\]/) stage = "f";
              if (stage != "") { k++; file = dir "/sections/" base "-" k "." stage; printf "" > file } next }
      stage != "" { print >> file }' "$p" 2>/dev/null || true
  fi
done < <(mkdir -p "$corpus/sections"; piglit_files)
for s in "$corpus"/sections/*; do
  [ -f "$s" ] || continue
  stage=${s##*.}
  name=$(basename "$s")
  [ -d "$corpus/fuzz_frontend" ] && [ ! -f "$corpus/fuzz_frontend/$name" ] &&
    { printf '%s' "$stage"; cat "$s"; } > "$corpus/fuzz_frontend/$name"
  if [ -x build/vgpu ] && { [ -d "$corpus/fuzz_spirv_raw" ] || [ -d "$corpus/fuzz_spirv_validated" ]; }; then
    spv=$corpus/sections/$name.spv
    [ -f "$spv" ] || build/vgpu compile "$s" --stage "$([ "$stage" = v ] && echo vert || echo frag)" -o "$spv" >/dev/null 2>&1 || true
    for t in fuzz_spirv_raw fuzz_spirv_validated; do
      [ -f "$spv" ] && [ -d "$corpus/$t" ] && cp -n "$spv" "$corpus/$t/$name.spv"
    done
  fi
done
rm -rf "$corpus/sections.done"

dict_of() {
  case $1 in
    fuzz_frontend) echo tests/fuzz/dict/glsl.dict ;;
    fuzz_shader_test) echo tests/fuzz/dict/shader_test.dict ;;
    fuzz_spirv_*) echo tests/fuzz/dict/spirv.dict ;;
    fuzz_trace) echo tests/fuzz/dict/trace.dict ;;
    fuzz_gl) echo tests/fuzz/dict/glsl.dict ;;  # glShaderSource strings
  esac
}

echo "fuzzing: $targets, ${seconds}s each, $jobs at a time${seed:+, seed $seed}"
art=$build/fuzz-artifacts
logs=$build/fuzz-logs
mkdir -p "$art" "$logs"
start=$(date +%s)
running=0
for t in $targets; do
  mkdir -p "$art/$t"
  # -timeout: one input that runs this long (wall time, niced on a shared machine) is a hang;
  # -rss_limit_mb: vgpu's default memory limit.
  # The subshell's `times` gives the CPU time the fuzzer used (its children's line).
  (
    nice -n 19 "$build/fuzz/$t" "$corpus/$t" -dict="$(dict_of "$t")" -max_total_time="$seconds" ${seed:+-seed="$seed"} \
      -timeout=120 -report_slow_units=120 -rss_limit_mb=4096 -max_len=65536 -print_final_stats=1 \
      -artifact_prefix="$art/$t/" > "$logs/$t.log" 2>&1
    times > "$logs/$t.times"  # not in a pipeline: its subshell would have no children
    tail -n 1 "$logs/$t.times" > "$logs/$t.cpu"
  ) &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n || true; running=$((running - 1)); fi
done
wait || true
end=$(date +%s)

found=0
cpu=0
for t in $targets; do
  # "0m12.345s 0m1.234s": user and system seconds.
  c=$(awk '{ n = 0; for (i = 1; i <= 2; i++) { split($i, p, "m"); n += p[1] * 60 + p[2] } printf "%d", n }' "$logs/$t.cpu" 2>/dev/null || echo 0)
  cpu=$((cpu + c))
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$logs/$t.log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$logs/$t.log" | tail -1 | grep -o '[0-9]*' || echo "?")
  arts=$(find "$art/$t" -type f ! -name 'slow-unit-*' | wc -l)
  found=$((found + arts))
  echo "$t: ${execs} inputs run, ${c} s of CPU, coverage ${cov} edges, corpus $(ls "$corpus/$t" | wc -l) files, $arts artifacts"
  find "$art/$t" -type f ! -name 'slow-unit-*' -printf '  %p\n'
  if [ "$arts" -gt 0 ]; then grep -m1 -A12 -E '^==[0-9]+==ERROR|runtime error|ALARM|out-of-memory' "$logs/$t.log" | sed 's/^/    /' || true; fi
done
echo "wall time $((end - start)) s; CPU time $cpu s ($(awk -v c=$cpu 'BEGIN { printf "%.2f", c / 3600 }') CPU-hours) of fuzzing"
[ "$found" -eq 0 ]
