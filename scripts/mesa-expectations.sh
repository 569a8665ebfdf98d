#!/usr/bin/env bash
# Regenerates the mesa column of conformance/expectations.tsv by running Mesa's own piglit
# shader_runner on every shader_test (EGL surfaceless, -auto -fbo) and piglit's glslparsertest
# on every compiler test (.vert/.frag, with the arguments its [config] block gives, as piglit's
# framework passes them), in parallel, with a per-test timeout.
#
#   scripts/mesa-expectations.sh [LIST.tsv]
#
# LIST.tsv (paths in the first column) chooses the tests; tests it has that the expectations
# lack are added (with "-" in the vgpu column). Without it, the tests already listed are rerun.
# Environment: VGPU_PIGLIT_DIR (default /usr/lib/x86_64-linux-gnu/piglit), JOBS (default: the
# number of cores), TIMEOUT (seconds per test, default 120), EXPECTATIONS (the file to update).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
expectations=${EXPECTATIONS:-$here/conformance/expectations.tsv}
piglit=${VGPU_PIGLIT_DIR:-/usr/lib/x86_64-linux-gnu/piglit}
jobs=${JOBS:-$(nproc)}
timeout=${TIMEOUT:-120}
runner=$piglit/bin/shader_runner
parser=$piglit/bin/glslparsertest
list=${1:-$expectations}

[ -x "$runner" ] || { echo "mesa-expectations: no shader_runner at $runner (install Debian's piglit package)" >&2; exit 2; }
[ -r "$list" ] || { echo "mesa-expectations: cannot read $list" >&2; exit 2; }
export PIGLIT_PLATFORM=surfaceless_egl RUNNER=$runner PARSER=$parser TIMEOUT=$timeout

results=$(mktemp)
trap 'rm -f "$results" "$results.new"' EXIT

# One line per test: path<TAB>result. shader_runner's last line names the result; no line
# means it crashed; the timeout is reported as such.
# The arguments of glslparsertest from a compiler test's [config] block:
# FILE expect_result glsl_version [--check-link] require_extensions...
parser_args() {
  local expect version link extensions
  expect=$(sed -n 's#^\s*\(//\|/\*\|\*\)\s*expect_result:\s*\(\S*\).*#\2#p' "$1" | head -n 1)
  version=$(sed -n 's#^\s*\(//\|/\*\|\*\)\s*glsl_version:\s*\(\S*\).*#\2#p' "$1" | head -n 1)
  link=$(sed -n 's#^\s*\(//\|/\*\|\*\)\s*check_link:\s*\(\S*\).*#\2#p' "$1" | head -n 1)
  extensions=$(sed -n 's#^\s*\(//\|/\*\|\*\)\s*require_extensions:\s*\(.*\)#\2#p' "$1" | head -n 1)
  printf '%s\n' "$1" "$expect" "$version"
  case "$link" in true | True | TRUE) echo --check-link ;; esac
  for e in $extensions; do echo "$e"; done
}
export -f parser_args

run_one() {
  local out rc result
  case "$1" in
    *.vert | *.frag)
      mapfile -t args < <(parser_args "$1")
      out=$(timeout -s KILL "$TIMEOUT" "$PARSER" "${args[@]}" 2>&1) && rc=0 || rc=$? ;;
    *) out=$(timeout -s KILL "$TIMEOUT" "$RUNNER" "$1" -auto -fbo 2>&1) && rc=0 || rc=$? ;;
  esac
  result=$(printf '%s\n' "$out" | sed -n 's/^PIGLIT: {"result": "\([a-z]*\)" }$/\1/p' | tail -n 1)
  if [ "$rc" = 137 ] || [ "$rc" = 124 ]; then result=timeout; fi
  [ -n "$result" ] || result=crash
  printf '%s\t%s\n' "$1" "$result"
}
export -f run_one

total=$(grep -v '^#' "$list" | grep -c .)
echo "mesa-expectations: running $total tests with $runner, $jobs at a time" >&2
(cd "$piglit" && grep -v '^#' "$list" | cut -f1 | grep . | xargs -P "$jobs" -I{} bash -c 'run_one "$@"' _ {}) > "$results"

# Merge: keep the order and the vgpu column of the expectations, add new tests at the end.
touch "$expectations"
awk -F'\t' -v OFS='\t' '
  FNR == NR { mesa[$1] = $2; next }
  /^#/ { if (!header++) print "# path\tmesa\tvgpu"; next }
  NF >= 3 { seen[$1] = 1; if ($1 in mesa) $2 = mesa[$1]; print $1, $2, $3 }
  END { for (p in mesa) if (!(p in seen)) print p, mesa[p], "-" }
' "$results" "$expectations" > "$results.new"
{
  echo "# path	mesa	vgpu"
  echo "# Expected result of each piglit test (paths relative to piglit's directory) on each backend."
  echo "# The mesa column comes from Mesa's own shader_runner (shader_test files) and glslparsertest"
  echo "# (the .vert/.frag compiler tests) through scripts/mesa-expectations.sh;"
  echo "# the vgpu column from 'vgpu conformance --update-expectations'."
  grep -v '^#' "$results.new"
} > "$expectations"
echo "mesa-expectations: $(cut -f2 "$results" | sort | uniq -c | tr '\n' ' ')" >&2
echo "mesa-expectations: updated $expectations" >&2
