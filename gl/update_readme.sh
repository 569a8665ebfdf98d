#!/usr/bin/env bash
# Rewrites the README's list of the GL functions vgpu's library does not implement yet, from the
# table as built: gl/update_readme.sh [BUILD_DIR]   (default build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
cmake --build "$build" --target vgpu_gl_functions >/dev/null
total=$("$build/gl/vgpu_gl_functions" | wc -l)
missing=$("$build/gl/vgpu_gl_functions" --missing)
count=$(printf '%s' "$missing" | grep -c . || true)
{
  echo "<!-- gl-missing:begin (written by gl/update_readme.sh) -->"
  echo "$count of the table's $total functions are not implemented yet:"
  echo
  if [ "$count" -gt 0 ]; then printf '%s\n' "$missing" | sed 's/.*/`&`/' | paste -sd' ' | fold -s -w 100 | sed 's/ $//'; fi
  echo "<!-- gl-missing:end -->"
} > "$build/gl-missing.md"
python3 - "$build/gl-missing.md" <<'PY'
import re, sys
block = open(sys.argv[1]).read().rstrip("\n")
text = open("README.md").read()
text, n = re.subn(r"<!-- gl-missing:begin.*?<!-- gl-missing:end -->", lambda m: block, text, flags=re.S)
if n != 1:
    sys.exit("README.md has no gl-missing block")
open("README.md", "w").write(text)
PY
echo "README.md: $count of $total functions listed as not implemented"
