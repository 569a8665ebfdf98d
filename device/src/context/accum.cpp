// The accumulation buffer (GL 2.1 section 4.2.4): RGBA floats the size of the window,
// allocated at first use, holding [-1, 1] as a fixed-point one does; glAccum's five operations inside the scissor box, GL_RETURN
// writing the colour buffer under the colour mask.
#include <algorithm>
#include <cmath>

#include "context.h"

namespace vgpu::ctx {

void Context::ClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  VGPU_COMPILED(ClearAccum(r, g, b, a));
  accumClear_ = {std::clamp(r, -1.0f, 1.0f), std::clamp(g, -1.0f, 1.0f), std::clamp(b, -1.0f, 1.0f),
                 std::clamp(a, -1.0f, 1.0f)};
}

void Context::clearAccumBuffer() {
  const size_t n = size_t(fb_->width()) * size_t(fb_->height());
  if (accum_.size() != n * 4) accum_.assign(n * 4, 0.0f);
  const raster::Rect r = draw_.scissorEnable ? draw_.scissor : raster::Rect{0, 0, fb_->width(), fb_->height()};
  for (int y = std::max(r.y, 0); y < std::min(r.y + r.height, fb_->height()); ++y)
    for (int x = std::max(r.x, 0); x < std::min(r.x + r.width, fb_->width()); ++x)
      std::copy(accumClear_.begin(), accumClear_.end(), &accum_[(size_t(y) * size_t(fb_->width()) + size_t(x)) * 4]);
}

void Context::Accum(GLenum op, GLfloat value) {
  VGPU_COMPILED(Accum(op, value));
  if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD)
    return record(GL_INVALID_ENUM);
  if (drawFbo_ != 0 || readFbo_ != 0) return record(GL_INVALID_OPERATION);  // no accumulation buffer there
  if (renderMode_ != GL_RENDER) return;  // selection and feedback write no pixels (as Mesa)
  const int W = fb_->width(), H = fb_->height();
  const size_t n = size_t(W) * size_t(H);
  if (accum_.size() != n * 4) accum_.assign(n * 4, 0.0f);
  const raster::Rect r = draw_.scissorEnable ? draw_.scissor : raster::Rect{0, 0, W, H};
  const int x0 = std::max(r.x, 0), y0 = std::max(r.y, 0);
  const int x1 = std::min(r.x + r.width, W), y1 = std::min(r.y + r.height, H);
  if (x0 >= x1 || y0 >= y1) return;
  const int cw = x1 - x0, ch = y1 - y0;
  std::vector<float> color(size_t(cw) * size_t(ch) * 4);
  if (op == GL_ACCUM || op == GL_LOAD || op == GL_RETURN) fb_->readColor(0, x0, y0, cw, ch, color.data());
  const auto& mask = draw_.colorMask[0];
  for (int y = 0; y < ch; ++y)
    for (int x = 0; x < cw; ++x) {
      float* a = &accum_[(size_t(y0 + y) * size_t(W) + size_t(x0 + x)) * 4];
      float* c = &color[(size_t(y) * size_t(cw) + size_t(x)) * 4];
      for (int k = 0; k < 4; ++k) {
        switch (op) {
          case GL_ACCUM: a[k] += value * c[k]; break;
          case GL_LOAD: a[k] = value * c[k]; break;
          case GL_MULT: a[k] *= value; break;
          case GL_ADD: a[k] += value; break;
          case GL_RETURN: c[k] = value * a[k]; break;
          default: break;
        }
        // A fixed-point accumulation buffer holds [-1, 1] (as Mesa's 16-bit one does).
        a[k] = std::clamp(a[k], -1.0f, 1.0f);
      }
    }
  if (op != GL_RETURN || !draw_.colorWrites) return;
  // GL_RETURN: the values are clamped to [0,1] for a fixed-point colour buffer and written
  // where the colour mask allows.
  for (int y = 0; y < ch; ++y)
    for (int x = 0; x < cw; ++x) {
      const size_t i = size_t(y0 + y) * size_t(W) + size_t(x0 + x);
      const float* c = &color[(size_t(y) * size_t(cw) + size_t(x)) * 4];
      if (fb_->format() == raster::ColorFormat::RGBA8) {
        uint8_t* px = reinterpret_cast<uint8_t*>(&fb_->color8(0)[i]);
        for (int k = 0; k < 4; ++k)
          if (mask[size_t(k)]) px[k] = uint8_t(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
      } else {
        float* px = &fb_->color32f(0)[i * 4];
        for (int k = 0; k < 4; ++k)
          if (mask[size_t(k)]) px[k] = c[k];
      }
    }
}

}  // namespace vgpu::ctx
