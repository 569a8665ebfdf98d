#!/bin/sh
# Time to stop at a breakpoint for one pixel of a 1024x1024 full-window draw (the debugger's
# target is under 200 ms), next to a plain `vgpu run` of the same test for scale.
# usage: samples/debug/benchmark.sh [path/to/vgpu] [runs]
set -e
VGPU=${1:-build/vgpu}
RUNS=${2:-5}
DIR=$(mktemp -d)
trap 'rm -rf "$DIR"' EXIT
cat > "$DIR/full.shader_test" <<'TEST'
[require]
GLSL >= 1.10
SIZE 1024 1024

[vertex shader]
varying vec3 n;
varying vec2 uv;
void main()
{
	gl_Position = gl_Vertex;
	n = vec3(gl_Vertex.xy, 1.0);
	uv = gl_Vertex.xy * 0.5 + 0.5;
}

[fragment shader]
uniform vec3 light;
varying vec3 n;
varying vec2 uv;
float spec(vec3 nn, vec3 l)
{
	vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));
	return pow(max(dot(nn, h), 0.0), 16.0);
}
void main()
{
	vec3 nn = normalize(n);
	float d = max(dot(nn, normalize(light)), 0.0);
	float s = spec(nn, normalize(light));
	vec3 c = vec3(uv, 0.5) * d + vec3(s);
	gl_FragColor = vec4(c, 1.0);
}

[test]
uniform vec3 light 0.3 0.4 1.0
draw rect -1 -1 2 2
TEST
printf 'break 28\nrun\nquit\n' > "$DIR/cmds"
now() { date +%s%N; }
ms() { echo $(( ($2 - $1) / 1000000 )); }
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
: > "$DIR/debug.times"
: > "$DIR/run.times"
i=0
while [ $i -lt "$RUNS" ]; do
  t0=$(now); "$VGPU" debug "$DIR/full.shader_test" --pixel 512,512 --script "$DIR/cmds" > "$DIR/out"; t1=$(now)
  ms "$t0" "$t1" >> "$DIR/debug.times"
  t0=$(now); "$VGPU" run "$DIR/full.shader_test" > /dev/null || true; t1=$(now)
  ms "$t0" "$t1" >> "$DIR/run.times"
  i=$((i + 1))
done
grep -q "Breakpoint 1, main" "$DIR/out" || { echo "the session did not stop at the breakpoint:"; cat "$DIR/out"; exit 1; }
echo "stop at a breakpoint, pixel (512,512) of a 1024x1024 draw: median $(median < "$DIR/debug.times") ms over $RUNS runs (whole process)"
echo "vgpu run of the same test:                                median $(median < "$DIR/run.times") ms"
