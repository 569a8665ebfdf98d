#!/usr/bin/env bash
# Time per frame of the real OpenGL programs of tests/gl/programs (the PyOpenGL scene and the
# MuJoCo scene), each run unchanged on Mesa's libOSMesa (llvmpipe) and on vgpu's in one run,
# printed side by side with the ratio.
#
# usage: bench/gl_programs.sh [BUILD_DIR] [FRAMES]      (default: build, 20)
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
frames=${2:-20}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
programs=tests/gl/programs

time_of() {  # LIBRARY NAME COMMAND...: prints "12.345" (ms/frame) or the reason it did not run
  local lib=$1 name=$2
  shift 2
  local log=$out/$name-$lib.log
  if [ "$lib" = vgpu ]; then
    "$build/vgpu" exec -- "$@" >"$log" 2>&1 </dev/null
  else
    "$@" >"$log" 2>&1 </dev/null
  fi
  local ms
  ms=$(sed -n 's/^\([0-9.]*\) ms\/frame$/\1/p' "$log" | tail -1)
  if [ -n "$ms" ]; then echo "$ms"; else echo "failed: $(grep -v '^GL_RENDERER' "$log" | grep . | head -1)"; fi
}

gcc -O2 -o "$out/mujoco_scene" "$programs/mujoco_scene.c" -lmujoco -lOSMesa -lpng 2>"$out/cc.log" ||
  { echo "cannot build the MuJoCo program:"; cat "$out/cc.log"; }

printf '%-10s %-6s %14s %14s %8s\n' program frames "mesa ms/frame" "vgpu ms/frame" ratio
row() {
  local name=$1
  shift
  local mesa vgpu ratio
  mesa=$(time_of mesa "$name" "$@")
  vgpu=$(time_of vgpu "$name" "$@")
  if [[ $mesa =~ ^[0-9.]+$ && $vgpu =~ ^[0-9.]+$ ]]; then
    ratio=$(awk -v a="$vgpu" -v b="$mesa" 'BEGIN { printf "%.2fx", a / b }')
    printf '%-10s %-6s %14s %14s %8s\n' "$name" "$frames" "$mesa" "$vgpu" "$ratio"
  else
    printf '%-10s %-6s %14s %14s\n' "$name" "$frames" "${mesa:0:14}" "${vgpu:0:14}"
    [[ $mesa =~ ^[0-9.]+$ ]] || echo "  mesa: $mesa"
    [[ $vgpu =~ ^[0-9.]+$ ]] || echo "  vgpu: $vgpu"
  fi
}
row pyopengl env PYOPENGL_PLATFORM=osmesa /usr/bin/python3 "$programs/pyopengl_scene.py" --frames "$frames" "$out/py.png"
row mujoco "$out/mujoco_scene" "$programs/mujoco_scene.xml" --frames "$frames" "$out/mj.png"
