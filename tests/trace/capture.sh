#!/usr/bin/env bash
# Recaptures the traces in tests/trace/data/ from Debian's programs with apitrace itself, on
# Mesa's llvmpipe under Xvfb: glxgears (mesa-utils, GLX) and two xscreensaver-gl hacks (EGL),
# each trimmed to its first frames so that the files stay small.
# Usage: tests/trace/capture.sh [OUTDIR]   (default: tests/trace/data)
set -euo pipefail
out=${1:-$(dirname "$0")/data}
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'kill "$xvfb" 2>/dev/null || true; rm -rf "$tmp"' EXIT
display=:$((90 + RANDOM % 100))
Xvfb "$display" -screen 0 640x480x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
sleep 1
export DISPLAY=$display LIBGL_ALWAYS_SOFTWARE=1

# NAME API FRAMES PROGRAM ARGS...: trace the program for two seconds, keep frames 0..FRAMES-1.
capture() {
  local name=$1 api=$2 frames=$3
  shift 3
  timeout -s TERM 2 apitrace trace --api "$api" -o "$tmp/$name.full.trace" "$@" >/dev/null 2>&1 || true
  apitrace trim --frames=0-$((frames - 1)) -o "$out/$name.trace" "$tmp/$name.full.trace" >/dev/null 2>&1
  echo "$out/$name.trace: $(apitrace dump "$out/$name.trace" | grep -c SwapBuffers) frames"
}
capture glxgears gl 5 glxgears -geometry 300x300
capture superquadrics egl 3 /usr/libexec/xscreensaver/superquadrics -window -geometry 320x240
capture morph3d egl 3 /usr/libexec/xscreensaver/morph3d -window -geometry 320x240
