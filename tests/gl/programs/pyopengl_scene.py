#!/usr/bin/python3
"""A lit scene and a GLSL shader drawn by PyOpenGL on an OSMesa context, with GLU's
gluPerspective, gluLookAt and gluSphere, written as a PNG. Runs unchanged on Mesa's libOSMesa
and on vgpu's (PYOPENGL_PLATFORM=osmesa; vgpu exec puts vgpu's library first).

usage: PYOPENGL_PLATFORM=osmesa /usr/bin/python3 pyopengl_scene.py [--frames N] OUT.png
(prints GL_RENDERER on stderr; --frames N draws the scene N times and prints the time per frame)
"""
import ctypes
import os
import struct
import sys
import time
import zlib

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
from OpenGL import GL, GLU  # noqa: E402
from OpenGL import osmesa  # noqa: E402

W, H = 320, 240

VS = """#version 120
varying vec3 n;
varying vec3 p;
void main() {
  n = gl_NormalMatrix * gl_Normal;
  p = vec3(gl_ModelViewMatrix * gl_Vertex);
  gl_Position = ftransform();
}
"""
FS = """#version 120
varying vec3 n;
varying vec3 p;
uniform vec3 base;
void main() {
  vec3 N = normalize(n);
  float rim = 1.0 - max(dot(N, normalize(-p)), 0.0);
  float stripes = step(0.5, fract(p.y * 4.0));
  gl_FragColor = vec4(base * (0.4 + 0.6 * stripes) + vec3(rim * rim), 1.0);
}
"""


def png(path, rgba, w, h):
    rows = b"".join(b"\0" + rgba[(h - 1 - y) * w * 4:(h - y) * w * 4] for y in range(h))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(rows, 6)) + chunk(b"IEND", b""))


def program():
    prog = GL.glCreateProgram()
    for kind, src in ((GL.GL_VERTEX_SHADER, VS), (GL.GL_FRAGMENT_SHADER, FS)):
        s = GL.glCreateShader(kind)
        GL.glShaderSource(s, src)
        GL.glCompileShader(s)
        if not GL.glGetShaderiv(s, GL.GL_COMPILE_STATUS):
            sys.exit("compile failed: %s" % GL.glGetShaderInfoLog(s))
        GL.glAttachShader(prog, s)
    GL.glLinkProgram(prog)
    if not GL.glGetProgramiv(prog, GL.GL_LINK_STATUS):
        sys.exit("link failed: %s" % GL.glGetProgramInfoLog(prog))
    return prog


def scene(prog, quadric):
    GL.glClearColor(0.15, 0.15, 0.2, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(45.0, W / H, 0.5, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0, 1.5, 6, 0, 0, 0, 0, 1, 0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (2.0, 3.0, 4.0, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.8, 0.3, 0.2, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 50.0)
    GL.glPushMatrix()
    GL.glTranslatef(-1.2, 0.0, 0.0)
    GLU.gluSphere(quadric, 1.0, 32, 24)
    GL.glPopMatrix()
    GL.glDisable(GL.GL_LIGHTING)
    GL.glUseProgram(prog)
    GL.glUniform3f(GL.glGetUniformLocation(prog, "base"), 0.2, 0.5, 0.9)
    GL.glPushMatrix()
    GL.glTranslatef(1.2, 0.0, 0.0)
    GLU.gluSphere(quadric, 1.0, 32, 24)
    GL.glPopMatrix()
    GL.glUseProgram(0)
    GL.glFinish()


def main():
    args = sys.argv[1:]
    frames = 0
    if len(args) == 3 and args[0] == "--frames":
        frames = int(args[1])
        args = args[2:]
    if len(args) != 1:
        sys.exit(__doc__)
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    buf = (ctypes.c_ubyte * (W * H * 4))()
    if not ctx or not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H):
        sys.exit("no OSMesa context")
    sys.stderr.write("GL_RENDERER: %s\n" % GL.glGetString(GL.GL_RENDERER).decode())
    prog = program()
    quadric = GLU.gluNewQuadric()
    GLU.gluQuadricNormals(quadric, GLU.GLU_SMOOTH)
    scene(prog, quadric)
    if frames:
        start = time.perf_counter()
        for _ in range(frames):
            scene(prog, quadric)
        print("%.3f ms/frame" % ((time.perf_counter() - start) * 1000.0 / frames))
    pixels = GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    png(args[0], bytes(pixels), W, H)
    err = GL.glGetError()
    osmesa.OSMesaDestroyContext(ctx)
    return 1 if err else 0


if __name__ == "__main__":
    sys.exit(main())
