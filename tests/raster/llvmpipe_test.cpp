// raster against Mesa's llvmpipe, pixel for pixel: the same primitives drawn by Mesa's
// fixed-function pipeline (EGL surfaceless, compatibility context, RGBA8 + D24S8 FBO) and by
// raster. Skipped where no Mesa device can be created.
#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include "dependencies.h"

#include <cmath>
#include <random>

#include "helpers.h"

using namespace rt;

namespace {

constexpr int W = 64, H = 64;

class Llvmpipe : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto getDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getDisplay) return;
    EGLDisplay dpy = getDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, nullptr, nullptr) || !eglBindAPI(EGL_OPENGL_API)) return;
    EGLContext ctx = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, nullptr);
    if (ctx == EGL_NO_CONTEXT || !eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) return;
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (!renderer || std::string(renderer).find("llvmpipe") == std::string::npos) return;
    GLuint fbo, color, depth;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, W, H);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, W, H);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) return;
    glViewport(0, 0, W, H);
    available_ = true;
  }
  void SetUp() override {
    if (!available_) VGPU_MISSING_DEPENDENCY("no llvmpipe device (EGL surfaceless)");
  }
  static inline bool available_ = false;

  struct Vertex {
    float pos[4];
    float color[4] = {1, 1, 1, 1};
  };

  // Mesa: clears, draws `mode` with per-vertex colours, returns RGBA8 pixels.
  static std::vector<uint8_t> mesa(GLenum mode, const std::vector<Vertex>& v, float size = 1, bool flat = false,
                                   bool first = false, bool sprite = false) {
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(size);
    glLineWidth(size);
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    glProvokingVertex(first ? GL_FIRST_VERTEX_CONVENTION : GL_LAST_VERTEX_CONVENTION);
    if (sprite) glEnable(GL_POINT_SPRITE);
    glBegin(mode);
    for (const Vertex& x : v) {
      glColor4fv(x.color);
      glVertex4fv(x.pos);
    }
    glEnd();
    glDisable(GL_POINT_SPRITE);
    std::vector<uint8_t> px(W * H * 4);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    return px;
  }

  static std::vector<uint8_t> ours(PrimitiveMode mode, const std::vector<Vertex>& v, float size = 1, bool flat = false,
                                   bool first = false, bool sprite = false) {
    Framebuffer fb(W, H);
    Pipeline p(1);
    DrawState st = stateFor(fb);
    st.lineWidth = st.pointSize = size;
    st.pointSprite = sprite;
    st.provoking = first ? ProvokingVertex::First : ProvokingVertex::Last;
    Vertices vx;
    vx.count = int(v.size());
    vx.position = {v[0].pos, 4, 8, 1};
    vx.varyings = {v[0].color, 4, 8, 1};
    vx.interpolation.assign(4, flat ? Interpolation::Flat : Interpolation::Smooth);
    p.draw(fb, st, mode, vx, nullptr, vx.count, varyingColor());
    std::vector<uint8_t> px(W * H * 4);
    fb.readColor(0, 0, 0, W, H, px.data());
    return px;
  }

  static int coverageDiff(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    int d = 0;
    for (int i = 0; i < W * H; ++i) d += (a[i * 4 + 3] != 0) != (b[i * 4 + 3] != 0);
    return d;
  }

  static int maxChannelDiff(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    int d = 0;
    for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(int(a[i]) - int(b[i])));
    return d;
  }

  std::mt19937 rng{12345};
  // Random window coordinate in NDC; `snap` puts it on pixel centres and edges, where the
  // fill rules decide.
  float coord(bool snap) {
    float x = std::uniform_real_distribution<float>(0, W)(rng);
    if (snap) x = std::round(x * 2) / 2;
    return x / W * 2 - 1;
  }
  Vertex vertex(bool snap) { return {{coord(snap), coord(snap), 0, 1}}; }
};

TEST_F(Llvmpipe, TrianglesCoverTheSamePixels) {
  int bad = 0;
  for (int t = 0; t < 200; ++t) {
    std::vector<Vertex> v = {vertex(t & 1), vertex(t & 1), vertex(t & 1)};
    bad += coverageDiff(mesa(GL_TRIANGLES, v), ours(PrimitiveMode::Triangles, v));
  }
  EXPECT_EQ(bad, 0);
}

// Vertices with w != 1 land between subpixels: llvmpipe computes window coordinates in single
// precision (1/w, then the viewport's scale and offset), and snapping what double precision
// gives instead moves some edges across pixel centres that lie within a subpixel of them.
TEST_F(Llvmpipe, PerspectiveTrianglesCoverTheSamePixels) {
  int bad = 0;
  std::uniform_real_distribution<float> clip(-0.95f, 0.95f), depth(0.3f, 4.0f);  // inside the viewport: no clipping
  for (int t = 0; t < 400; ++t) {
    std::vector<Vertex> v;
    for (int k = 0; k < 3; ++k) {
      const float w = depth(rng);
      v.push_back({{clip(rng) * w, clip(rng) * w, 0, w}});
    }
    bad += coverageDiff(mesa(GL_TRIANGLES, v), ours(PrimitiveMode::Triangles, v));
  }
  EXPECT_EQ(bad, 0);
}

TEST_F(Llvmpipe, LinesCoverTheSamePixels) {
  int bad = 0;
  for (int t = 0; t < 300; ++t) {
    std::vector<Vertex> v = {vertex(t & 1), vertex(t & 1)};
    float width = float(1 + (t % 3));
    bad += coverageDiff(mesa(GL_LINES, v, width), ours(PrimitiveMode::Lines, v, width));
  }
  EXPECT_EQ(bad, 0);
}

TEST_F(Llvmpipe, PointsAndSpritesCoverTheSamePixels) {
  int bad = 0;
  for (int t = 0; t < 300; ++t) {
    std::vector<Vertex> v = {vertex(t & 1)};
    float size = 1.0f + float(t % 6) * 0.75f;
    bool sprite = (t / 2) % 2;
    bad += coverageDiff(mesa(GL_POINTS, v, size, false, false, sprite),
                        ours(PrimitiveMode::Points, v, size, false, false, sprite));
  }
  EXPECT_EQ(bad, 0);
}

TEST_F(Llvmpipe, QuadsAndStripsInterpolateAlike) {
  std::uniform_real_distribution<float> c01(0, 1);
  for (int first = 0; first < 2; ++first)
    for (int flat = 0; flat < 2; ++flat) {
      int worst = 0;
      for (int t = 0; t < 20; ++t) {
        std::vector<Vertex> q;
        for (int i = 0; i < 4; ++i) {
          float a = 6.2831853f * float(i) / 4 + 0.3f;
          q.push_back({{0.9f * std::cos(a), 0.9f * std::sin(a), 0, 1}, {c01(rng), c01(rng), c01(rng), 1}});
        }
        worst = std::max(worst, maxChannelDiff(mesa(GL_QUADS, q, 1, flat, first),
                                               ours(PrimitiveMode::Quads, q, 1, flat, first)));
        std::vector<Vertex> strip = q;
        std::swap(strip[2], strip[3]);
        worst = std::max(worst, maxChannelDiff(mesa(GL_QUAD_STRIP, strip, 1, flat, first),
                                               ours(PrimitiveMode::QuadStrip, strip, 1, flat, first)));
        worst = std::max(worst, maxChannelDiff(mesa(GL_POLYGON, q, 1, flat, first),
                                               ours(PrimitiveMode::Polygon, q, 1, flat, first)));
      }
      EXPECT_LE(worst, 1) << "first " << first << " flat " << flat;
    }
}

TEST_F(Llvmpipe, BlendingMatchesBitForBit) {
  const BlendFactor factors[] = {BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, BlendFactor::DstColor,
                                 BlendFactor::One, BlendFactor::ConstantColor, BlendFactor::OneMinusDstAlpha};
  std::uniform_real_distribution<float> c01(0, 1);
  int channels = 0, off = 0;
  for (BlendFactor fs : factors)
    for (BlendFactor fd : factors)
      for (int t = 0; t < 20; ++t) {
        float dst[4] = {c01(rng), c01(rng), c01(rng), c01(rng)};
        std::vector<Vertex> v = {{{-1, -1, 0, 1}}, {{3, -1, 0, 1}}, {{-1, 3, 0, 1}}};
        float src[4] = {c01(rng), c01(rng), c01(rng), c01(rng)};
        for (Vertex& x : v) std::copy(src, src + 4, x.color);
        glClearColor(dst[0], dst[1], dst[2], dst[3]);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(GL_BLEND);
        glBlendFunc(GLenum(fs), GLenum(fd));
        glBlendColor(0.3f, 0.6f, 0.2f, 0.7f);
        glBegin(GL_TRIANGLES);
        for (Vertex& x : v) {
          glColor4fv(x.color);
          glVertex4fv(x.pos);
        }
        glEnd();
        glDisable(GL_BLEND);
        uint8_t a[4];
        glReadPixels(5, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, a);

        Framebuffer fb(W, H);
        fb.clearColor(0, dst);
        Pipeline p(1);
        DrawState st = stateFor(fb);
        st.blend.enable = true;
        st.blend.srcRGB = st.blend.srcAlpha = fs;
        st.blend.dstRGB = st.blend.dstAlpha = fd;
        st.blendColor = {0.3f, 0.6f, 0.2f, 0.7f};
        Vertices vx;
        vx.count = 3;
        vx.position = {v[0].pos, 4, 8, 1};
        vx.varyings = {v[0].color, 4, 8, 1};
        p.draw(fb, st, PrimitiveMode::Triangles, vx, nullptr, 3, varyingColor());
        auto b = pixel8(fb, 5, 5);
        for (int c = 0; c < 4; ++c) {
          ++channels;
          int d = std::abs(int(a[c]) - int(b[c]));
          EXPECT_LE(d, 1);
          off += d != 0;
        }
      }
  // Mesa's fixed-function colour path rounds a few sources differently; the blend itself is exact.
  EXPECT_LE(off, channels / 200);
}

TEST_F(Llvmpipe, PolygonOffsetDepths) {
  const float cases[][3] = {{0, 1, 0}, {0, 4, 0}, {0, -3, 0}, {2, 0, 1}, {1, 1, 1}, {-1, 0, 1}};
  for (const auto& c : cases) {
    std::vector<Vertex> v = {{{-1, -1, 0, 1}}, {{3, -1, c[2] * 3, 1}}, {{-1, 3, 0, 1}}};
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(c[0], c[1]);
    mesa(GL_TRIANGLES, v);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_DEPTH_TEST);
    std::vector<uint32_t> a(W * H);
    glReadPixels(0, 0, W, H, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, a.data());

    Framebuffer fb(W, H);
    Pipeline p(1);
    DrawState st = stateFor(fb);
    st.depthTest = true;
    st.depthFunc = CompareFunc::Always;
    st.offsetFill = true;
    st.offsetFactor = c[0];
    st.offsetUnits = c[1];
    Vertices vx;
    vx.count = 3;
    vx.position = {v[0].pos, 4, 8, 1};
    p.draw(fb, st, PrimitiveMode::Triangles, vx, nullptr, 3, solid(1, 1, 1));
    int differ = 0, worst = 0;
    for (int i = 0; i < W * H; ++i) {
      int d = std::abs(int(a[i] >> 8) - int(fb.depthStencil()[i] & 0xffffff));
      differ += d != 0;
      worst = std::max(worst, d);
    }
    // Constant depth matches exactly; on a slope llvmpipe's float interpolation is off by one
    // unit here and there.
    EXPECT_LE(worst, c[2] == 0 ? 0 : 1) << "factor " << c[0] << " units " << c[1];
    EXPECT_LE(differ, c[2] == 0 ? 0 : W * H / 4) << "factor " << c[0] << " units " << c[1];
  }
}

}  // namespace
