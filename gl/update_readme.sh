#!/usr/bin/env bash
# Rewrites the README's list of the GL functions vgpu's library does not implement yet, from the
# table as built: gl/update_readme.sh [--check] [BUILD_DIR]   (default build)
# With --check it changes nothing and exits 1 when the README's list is not the table's (ctest
# runs it so).
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
if [ "${1:-}" = --check ]; then check=1; shift; fi
build=${1:-build}
if [ "$check" = 0 ]; then cmake --build "$build" --target vgpu_gl_functions >/dev/null; fi
total=$("$build/gl/vgpu_gl_functions" | wc -l)
missing=$("$build/gl/vgpu_gl_functions" --missing)
count=$(printf '%s' "$missing" | grep -c . || true)
block=$(mktemp)
trap 'rm -f "$block"' EXIT
{
  echo "<!-- gl-missing:begin (written by gl/update_readme.sh) -->"
  echo "$count of the table's $total functions are not implemented yet:"
  echo
  if [ "$count" -gt 0 ]; then printf '%s\n' "$missing" | sed 's/.*/`&`/' | paste -sd' ' | fold -s -w 100 | sed 's/ $//'; fi
  echo "<!-- gl-missing:end -->"
} > "$block"
python3 - "$block" "$check" <<'PY'
import re, sys
block = open(sys.argv[1]).read().rstrip("\n")
check = sys.argv[2] == "1"
text = open("README.md").read()
new, n = re.subn(r"<!-- gl-missing:begin.*?<!-- gl-missing:end -->", lambda m: block, text, flags=re.S)
if n != 1:
    sys.exit("README.md: no gl-missing block")
if check:
    if new != text:
        sys.exit("README.md: the list of GL functions not implemented is not the table's; run gl/update_readme.sh")
    sys.exit(0)
open("README.md", "w").write(new)
PY
if [ "$check" = 0 ]; then echo "README.md: $count of $total functions listed as not implemented"; fi
