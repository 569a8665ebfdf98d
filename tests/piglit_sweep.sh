#!/usr/bin/env bash
# Runs every .shader_test file of the piglit package through `vgpu run` and sorts the outcomes:
# pass, skip (requirements vgpu does not meet), fail (a clean failure), and the ones that must
# never happen: crash (killed by a signal or an unexpected exit status), hang (the per-test
# timeout) and sanitizer reports (ASan/UBSan/LSan output, from a build with VGPU_SANITIZE=ON).
# Too long for CI (~35,000 files); every test runs under nice -n 19.
#
#   tests/piglit_sweep.sh [--vgpu PATH] [-j N] [--timeout SECONDS] [--out DIR] [--piglit DIR] [--limit N]
#                         [--list FILE]
#
# --list runs only the files FILE names (one path per line, as results.tsv's third column gives
# them): to finish an interrupted sweep, list the files its part.*.tsv do not have.
# Defaults: build-asan/vgpu when it exists, else build/vgpu; -j nproc; 300 s (wall time, niced); build/piglit-sweep.
# The summary line is "N pass, N fail, N skip, N crash, N hang, N sanitizer"; the exit status is
# non-zero when any crash, hang or sanitizer report was seen. DIR holds one list per outcome and
# the output of every test that did not pass, fail or skip cleanly.
set -euo pipefail
cd "$(dirname "$0")/.."
vgpu=""
jobs=$(nproc)
timeout=300
out=build/piglit-sweep
piglit=/usr/lib/x86_64-linux-gnu/piglit
limit=0
list=""
while [ $# -gt 0 ]; do
  case "$1" in
    --vgpu) vgpu=$2; shift 2 ;;
    -j) jobs=$2; shift 2 ;;
    --timeout) timeout=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --piglit) piglit=$2; shift 2 ;;
    --limit) limit=$2; shift 2 ;;
    --list) list=$2; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    *) echo "piglit_sweep.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if [ -z "$vgpu" ]; then
  if [ -x build-asan/vgpu ]; then vgpu=build-asan/vgpu; else vgpu=build/vgpu; fi
fi
[ -x "$vgpu" ] || { echo "piglit_sweep.sh: no vgpu executable at $vgpu (build first)" >&2; exit 2; }
if [ -n "$list" ]; then
  [ -r "$list" ] || { echo "piglit_sweep.sh: cannot read the list $list" >&2; exit 2; }
  list=$(realpath "$list")
fi
[ -d "$piglit" ] || { echo "piglit_sweep.sh: no piglit tree at $piglit (the piglit package)" >&2; exit 2; }
vgpu=$(realpath "$vgpu")
rm -rf "$out"
mkdir -p "$out/logs"
out=$(realpath "$out")

if [ -n "$list" ]; then
  grep -v '^[[:space:]]*$' "$list" > "$out/all.txt" || true
  while IFS= read -r f; do
    [ -f "$f" ] || { echo "piglit_sweep.sh: $list names $f, which is not a file" >&2; exit 2; }
  done < "$out/all.txt"
else
  find "$piglit" -name '*.shader_test' | sort > "$out/all.txt"
fi
if [ "$limit" -gt 0 ]; then head -n "$limit" "$out/all.txt" > "$out/list.txt"; else cp "$out/all.txt" "$out/list.txt"; fi
echo "piglit sweep: $(wc -l < "$out/list.txt") files, $vgpu, -j $jobs, timeout ${timeout}s"

# A worker: runs its share of the list, one line per test (outcome, exit status, file) in its
# results file; the output of a test that did not pass, fail or skip cleanly is kept in logs/.
export vgpu timeout out
worker() {
  local part=$1 f rc kind log="$1.log"
  while IFS= read -r f; do
    set +e
    ASAN_OPTIONS=detect_leaks=1:exitcode=99 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=99 \
      LSAN_OPTIONS=exitcode=99 timeout -k 5 "$timeout" "$vgpu" run "$f" > "$log" 2>&1 < /dev/null
    rc=$?
    set -e
    case $rc in
      0) kind=pass ;;
      77) kind=skip ;;
      1) kind=fail ;;
      124|137) kind=hang ;;
      99) kind=sanitizer ;;
      *) kind=crash ;;
    esac
    case $kind in
      pass|skip|fail) ;;
      *) cp "$log" "$out/logs/$(echo "${f#"$piglit"/}" | tr / _).log" ;;
    esac
    printf '%s\t%s\t%s\n' "$kind" "$rc" "$f"
  done < "$part" > "$part.tsv"
  rm -f "$log"
}
export -f worker
export piglit
start=$(date +%s)
# Every test runs niced, so that builds and interactive work come first.
split -n "r/$jobs" -d "$out/list.txt" "$out/part."
for part in "$out"/part.[0-9]*; do
  case $part in *.tsv|*.log) continue ;; esac
  nice -n 19 bash -c 'worker "$1"' _ "$part" &
done
wait
cat "$out"/part.*.tsv > "$out/results.tsv"
rm -f "$out"/part.*
end=$(date +%s)
for k in pass fail skip crash hang sanitizer; do
  awk -F'\t' -v k=$k '$1 == k { print $3 }' "$out/results.tsv" > "$out/$k.txt"
done
count() { wc -l < "$out/$1.txt"; }
echo "wall time $((end - start)) s; logs of crashes, hangs and sanitizer reports in $out/logs"
echo "$(count pass) pass, $(count fail) fail, $(count skip) skip, $(count crash) crash, $(count hang) hang, $(count sanitizer) sanitizer"
[ "$(count crash)" -eq 0 ] && [ "$(count hang)" -eq 0 ] && [ "$(count sanitizer)" -eq 0 ]
