// probe commands, with piglit's tolerances and messages (tests/util/piglit-util-gl.c):
// single pixels are read as floats and compared with the tolerance; rectangles on an RGBA8
// framebuffer are compared as bytes, the expected colour truncated to bytes and the tolerance
// rounded up to bytes.
#include <cmath>
#include <cstdio>
#include <vector>

#include "gl_constants.h"
#include "interpreter_impl.h"

namespace vgpu::shader_test {
namespace {

// What `GLubyte b = f * 255` gives in C on the machines piglit runs on: a truncation to int,
// then the low byte.
uint8_t toUbyte(float f) {
  float x = f * 255.0f;
  if (!(x > -2147483648.0f && x < 2147483648.0f)) return 0;
  return static_cast<uint8_t>(static_cast<int32_t>(x));
}

uint8_t toUbyteRoundUp(float f) {
  double x = std::ceil(static_cast<double>(f * 255.0f));
  if (!(x > -2147483648.0 && x < 2147483648.0)) return 255;
  return static_cast<uint8_t>(static_cast<int32_t>(x));
}

std::string formatFloats(const float* v, int n) {
  std::string s;
  char buf[64];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, " %f", v[i]);
    s += buf;
  }
  return s;
}

std::string formatBytes(const uint8_t* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += " " + std::to_string(v[i]);
  return s;
}

}  // namespace

bool Interpreter::probePixel(int x, int y, const float* expected, int components) {
  if (x < 0 || y < 0 || x >= exec_.width || y >= exec_.height) {
    out_ << where() << ": error: probe at (" << x << "," << y << ") is outside the " << exec_.width << "x"
         << exec_.height << " window\n";
    return false;
  }
  float probe[4] = {};
  gl_.ReadPixels(x, y, 1, 1, glc::RGBA, glc::FLOAT, probe);
  bool pass = true;
  for (int i = 0; i < components; ++i)
    if (std::fabs(probe[i] - expected[i]) > exec_.tolerance[i]) pass = false;
  if (pass) return true;
  out_ << "Probe color at (" << x << "," << y << ")\n";
  out_ << "  Expected:" << formatFloats(expected, components) << "\n";
  out_ << "  Observed:" << formatFloats(probe, components) << "\n";
  return false;
}

bool Interpreter::probeRect(int x, int y, int w, int h, const float* expected, int components) {
  if (x < 0 || y < 0 || w < 0 || h < 0 || x + w > exec_.width || y + h > exec_.height) {
    out_ << where() << ": error: probe rectangle (" << x << ", " << y << ", " << w << ", " << h
         << ") is not inside the " << exec_.width << "x" << exec_.height << " window\n";
    return false;
  }
  if (w == 0 || h == 0) return true;
  if (!floatFramebuffer_) {
    uint8_t tol[4], exp[4];
    for (int i = 0; i < 4; ++i) {
      tol[i] = toUbyteRoundUp(exec_.tolerance[i]);
      exp[i] = toUbyte(expected[i < components ? i : 0]);
    }
    std::vector<uint8_t> px(static_cast<size_t>(w) * h * 4);
    gl_.ReadPixels(x, y, w, h, glc::RGBA, glc::UNSIGNED_BYTE, px.data());
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const uint8_t* p = &px[(static_cast<size_t>(j) * w + i) * 4];
        bool ok = true;
        for (int k = 0; k < components; ++k)
          if (std::abs(int(p[k]) - int(exp[k])) > tol[k]) ok = false;
        if (ok) continue;
        out_ << "Probe color at (" << x + i << "," << y + j << ")\n";
        out_ << "  Expected:" << formatBytes(exp, components) << "\n";
        out_ << "  Observed:" << formatBytes(p, components) << "\n";
        return false;
      }
    return true;
  }
  std::vector<float> px(static_cast<size_t>(w) * h * 4);
  gl_.ReadPixels(x, y, w, h, glc::RGBA, glc::FLOAT, px.data());
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const float* p = &px[(static_cast<size_t>(j) * w + i) * 4];
      bool ok = true;
      for (int k = 0; k < components; ++k)
        if (std::fabs(p[k] - expected[k]) > exec_.tolerance[k]) ok = false;
      if (ok) continue;
      out_ << "Probe color at (" << x + i << "," << y + j << ")\n";
      out_ << "  Expected:" << formatFloats(expected, components) << "\n";
      out_ << "  Observed:" << formatFloats(p, components) << "\n";
      return false;
    }
  return true;
}

bool Interpreter::probeDepth(int x, int y, float expected) {
  if (x < 0 || y < 0 || x >= exec_.width || y >= exec_.height) {
    out_ << where() << ": error: depth probe at (" << x << "," << y << ") is outside the window\n";
    return false;
  }
  float d = 0;
  gl_.ReadPixels(x, y, 1, 1, glc::DEPTH_COMPONENT, glc::FLOAT, &d);
  if (std::fabs(d - expected) < 0.01f) return true;
  char buf[160];
  std::snprintf(buf, sizeof buf, "Probe depth at (%i,%i)\n  Expected: %f\n  Observed: %f\n", x, y, expected, d);
  out_ << buf;
  return false;
}

Result Interpreter::probe(Cursor& c, bool relative) {
  const int W = exec_.width, H = exec_.height;
  bool warn = !relative && c.keyword("warn");
  bool all = !relative && c.keyword("all");
  bool rect = !all && c.keyword("rect");
  bool depth = !all && !rect && !relative && c.keyword("depth");
  int components = 0;
  if (!depth) {
    if (c.keyword("rgba")) components = 4;
    else if (c.keyword("rgb")) components = 3;
    else error("expected rgb or rgba in the probe command");
  }
  if (warn && !all) error("'probe warn' takes 'all rgba'");
  bool ok;
  if (depth) {
    auto v = numbers(c, 3, "a depth probe value");
    expectEnd(c);
    ok = probeDepth(pixels(v[0], "a probe coordinate"), pixels(v[1], "a probe coordinate"), v[2]);
  } else if (all) {
    auto e = numbers(c, components, "an expected colour component", true);
    expectEnd(c);
    ok = probeRect(0, 0, W, H, e.data(), components);
  } else if (rect) {
    auto r = numbers(c, 4, "a rectangle coordinate", true);
    auto e = numbers(c, components, "an expected colour component", true);
    expectEnd(c);
    int x, y, w, h;
    if (relative) {
      const char* what = "a relative rectangle coordinate times the window size";
      x = pixels(r[0] * W, what), y = pixels(r[1] * H, what);
      w = pixels(r[2] * W, what), h = pixels(r[3] * H, what);
    } else {
      const char* what = "a rectangle coordinate";
      x = pixels(r[0], what), y = pixels(r[1], what), w = pixels(r[2], what), h = pixels(r[3], what);
    }
    ok = probeRect(x, y, w, h, e.data(), components);
  } else {
    auto p = numbers(c, 2, "a probe coordinate", true);
    auto e = numbers(c, components, "an expected colour component", true);
    expectEnd(c);
    int x, y;
    if (relative) {
      const char* what = "a relative probe coordinate times the window size";
      x = pixels(p[0] * W, what), y = pixels(p[1] * H, what);
      if (x >= W) x = W - 1;
      if (y >= H) y = H - 1;
    } else {
      x = pixels(p[0], "a probe coordinate"), y = pixels(p[1], "a probe coordinate");
    }
    ok = probePixel(x, y, e.data(), components);
  }
  if (ok) return Result::Pass;
  return warn ? Result::Warn : Result::Fail;
}

}  // namespace vgpu::shader_test
