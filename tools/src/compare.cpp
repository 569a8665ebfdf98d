// vgpu compare: one shader_test rendered by two backends, and how far apart the images are.
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

#include "vgpu/shader_test.h"
#include "vgpu/png.h"
#include "vgpu/device.h"
#include "vgpu/tools.h"

namespace vgpu {
namespace {

struct Rendering {
  shader_test::Execution exec;
  std::vector<uint8_t> pixels;  // RGBA, top row first
  std::string log;
};

bool render(const std::string& backend, const std::string& path, Rendering* r, std::ostream& out) {
  std::string err;
  auto device = createDevice(backend, &err);
  if (!device) {
    out << err << "\n";
    return false;
  }
  std::ostringstream log;
  r->exec = shader_test::executeFile(path, *device, log);
  r->log = log.str();
  if (!r->exec.drew) {
    out << backend << ": the test stopped before drawing (" << shader_test::resultName(r->exec.result) << ")\n"
        << r->log;
    return false;
  }
  r->pixels = readFramebuffer(*device, r->exec.width, r->exec.height);
  return true;
}

}  // namespace

int compareShaderTest(const std::string& path, const CompareOptions& o, std::ostream& out) {
  Rendering a, b;
  if (!render(o.first, path, &a, out) || !render(o.second, path, &b, out)) return 2;
  const int w = a.exec.width, h = a.exec.height;
  out << o.first << ": " << shader_test::resultName(a.exec.result) << "    " << o.second << ": "
      << shader_test::resultName(b.exec.result) << "    (" << w << "x" << h << ")\n";
  return compareImages(a.pixels, b.pixels, w, h, a.exec.tolerance, o, out);
}

ImageDifference measureImages(const uint8_t* a, const uint8_t* b, int w, int h, const int tol[4], int channels,
                              std::vector<uint8_t>* sideBySide) {
  ImageDifference r;
  double sq = 0;
  const size_t n = static_cast<size_t>(w) * h;
  r.pixels = n;
  if (sideBySide) sideBySide->assign(n * 3 * 4, 0);
  for (size_t i = 0; i < n; ++i) {
    bool differs = false, beyond = false;
    int pixelMax = 0;
    for (int k = 0; k < channels; ++k) {
      int d = std::abs(int(a[i * 4 + k]) - int(b[i * 4 + k]));
      sq += double(d) * d;
      if (d) differs = true;
      if (d > tol[k]) beyond = true;
      if (d > r.maxChannel[k]) r.maxChannel[k] = d;
      if (d > pixelMax) pixelMax = d;
    }
    if (pixelMax > r.maxDiff) r.maxDiff = pixelMax;
    r.differing += differs;
    r.beyond += beyond;
    if (!sideBySide) continue;
    // Side by side: a | b | difference (each channel's difference times 16, opaque).
    size_t y = i / w, x = i % w;
    uint8_t* row = &(*sideBySide)[y * static_cast<size_t>(w) * 3 * 4];
    for (int k = 0; k < 4; ++k) {
      row[x * 4 + k] = k == 3 ? 255 : a[i * 4 + k];
      row[(w + x) * 4 + k] = k == 3 ? 255 : b[i * 4 + k];
      int d = std::abs(int(a[i * 4 + k]) - int(b[i * 4 + k]));
      row[(2 * w + x) * 4 + k] = k == 3 ? 255 : static_cast<uint8_t>(std::min(255, d * 16));
    }
  }
  double mse = n ? sq / (double(n) * channels) : 0;
  r.psnr = mse == 0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / mse);
  return r;
}

int compareImages(const std::vector<uint8_t>& first, const std::vector<uint8_t>& second, int w, int h,
                  const float tolerance[4], const CompareOptions& o, std::ostream& out) {
  const size_t n = static_cast<size_t>(w) * h;
  if (first.size() != n * 4 || second.size() != n * 4) {
    out << "the images are not both " << w << "x" << h << " RGBA\n";
    return 2;
  }
  // The tolerance a probe of this test would allow, in bytes (piglit rounds it up).
  int tol[4];
  for (int k = 0; k < 4; ++k) tol[k] = static_cast<int>(std::ceil(tolerance[k] * 255.0f));
  std::vector<uint8_t> side;
  ImageDifference d = measureImages(first.data(), second.data(), w, h, tol, 4, &side);
  char line[256];
  std::snprintf(line, sizeof line, "max channel difference: %d (r %d, g %d, b %d, a %d)\n", d.maxDiff, d.maxChannel[0],
                d.maxChannel[1], d.maxChannel[2], d.maxChannel[3]);
  out << line;
  std::snprintf(line, sizeof line, "differing pixels: %zu of %zu (%.3f%%), %zu beyond the tolerance (%d %d %d %d)/255\n",
                d.differing, n, 100.0 * d.differing / n, d.beyond, tol[0], tol[1], tol[2], tol[3]);
  out << line;
  if (std::isinf(d.psnr)) std::snprintf(line, sizeof line, "PSNR: inf dB (identical)\n");
  else std::snprintf(line, sizeof line, "PSNR: %.2f dB\n", d.psnr);
  out << line;
  if (!o.diffPath.empty()) {
    std::string err;
    if (!writePng(o.diffPath, w * 3, h, side.data(), &err)) {
      out << err << "\n";
      return 2;
    }
    out << "wrote " << o.diffPath << " (" << o.first << " | " << o.second << " | difference x16)\n";
  }
  if (double(d.beyond) > o.allowedPercent / 100.0 * double(n)) {
    out << "the images differ beyond the tolerance\n";
    return 1;
  }
  out << "the images agree within the tolerance\n";
  return 0;
}

int comparePngFiles(const std::string& firstPath, const std::string& secondPath, float tolerance,
                    const CompareOptions& options, std::ostream& out) {
  int w1 = 0, h1 = 0, w2 = 0, h2 = 0;
  std::vector<uint8_t> a, b;
  std::string err;
  if (!readPng(firstPath, &w1, &h1, &a, &err) || !readPng(secondPath, &w2, &h2, &b, &err)) {
    out << err << "\n";
    return 2;
  }
  if (w1 != w2 || h1 != h2) {
    out << secondPath << " is " << w2 << "x" << h2 << ", " << firstPath << " " << w1 << "x" << h1 << "\n";
    return 2;
  }
  out << firstPath << " | " << secondPath << "    (" << w1 << "x" << h1 << ")\n";
  const float tol[4] = {tolerance, tolerance, tolerance, tolerance};
  return compareImages(a, b, w1, h1, tol, options, out);
}

}  // namespace vgpu
