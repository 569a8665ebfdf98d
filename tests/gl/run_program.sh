#!/usr/bin/env bash
# Runs an OpenGL program unchanged twice (with empty standard input: MuJoCo waits for Enter after
# an error), on Mesa's libOSMesa (the system's) and on vgpu's
# (vgpu exec), checks that the second run really ran on vgpu (it prints "GL_RENDERER: ..." on
# standard error, and the loader silently falls back to Mesa's library when vgpu's cannot be
# loaded), and compares the two images with `vgpu compare`.
#
# usage: run_program.sh VGPU OUTDIR NAME "COMPARE OPTIONS" PROGRAM [ARGS...]
#   PROGRAM is called as PROGRAM ARGS... OUT.png
set -uo pipefail
vgpu=$1 outdir=$2 name=$3 compare_options=$4
shift 4
mkdir -p "$outdir"
mesa_png=$outdir/$name-mesa.png vgpu_png=$outdir/$name-vgpu.png
if ! "$@" "$mesa_png" </dev/null 2>"$outdir/$name-mesa.log"; then
  echo "$name: the program failed on Mesa:"; cat "$outdir/$name-mesa.log"; exit 1
fi
grep -q '^GL_RENDERER: llvmpipe' "$outdir/$name-mesa.log" || { echo "$name: the Mesa run did not run on llvmpipe:"; cat "$outdir/$name-mesa.log"; exit 1; }
if ! "$vgpu" exec -- "$@" "$vgpu_png" </dev/null 2>"$outdir/$name-vgpu.log"; then
  echo "$name: the program failed on vgpu:"; cat "$outdir/$name-vgpu.log"; exit 1
fi
grep -q '^GL_RENDERER: vgpu' "$outdir/$name-vgpu.log" || { echo "$name: the vgpu run did not run on vgpu:"; cat "$outdir/$name-vgpu.log"; exit 1; }
if grep -q 'is not implemented' "$outdir/$name-vgpu.log"; then
  echo "$name: the program called functions vgpu lacks:"; cat "$outdir/$name-vgpu.log"; exit 1
fi
# shellcheck disable=SC2086
"$vgpu" compare "$mesa_png" "$vgpu_png" $compare_options --diff "$outdir/$name-diff.png"
