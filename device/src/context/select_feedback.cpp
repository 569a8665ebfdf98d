// Selection and feedback (GL 2.1 sections 5.2-5.3). In GL_SELECT and GL_FEEDBACK render modes a
// draw rasterizes nothing: raster hands its primitives after culling, polygon mode and clipping
// (Pipeline::feedback) to the sink below, which records selection hits (the window z range of
// each name's primitives, and of valid raster positions) or writes feedback tokens. The
// buffers are the application's; values past their size are counted, not written, and the
// overflow makes glRenderMode return -1.
#include <algorithm>
#include <cmath>

#include "context.h"

namespace vgpu::ctx {

namespace {

bool isFeedbackType(GLenum type) {
  return type == GL_2D || type == GL_3D || type == GL_3D_COLOR || type == GL_3D_COLOR_TEXTURE ||
         type == GL_4D_COLOR_TEXTURE;
}

}  // namespace

// The sink of a draw in selection or feedback mode. Varyings: colour at 0, texture coordinate
// 0 at kFeedbackTexCoord (see runDraw).
class RenderModeSink final : public raster::PrimitiveSink {
 public:
  explicit RenderModeSink(Context& c) : c_(c) {}
  void point(const raster::FeedbackVertex& v) override {
    if (c_.renderMode_ == GL_SELECT) return c_.selectHit(v.z);
    c_.feedbackToken(float(GL_POINT_TOKEN));
    vertex(v);
  }
  void line(const raster::FeedbackVertex& a, const raster::FeedbackVertex& b, bool reset) override {
    if (c_.renderMode_ == GL_SELECT) {
      c_.selectHit(a.z);
      return c_.selectHit(b.z);
    }
    c_.feedbackToken(float(reset ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN));
    vertex(a);
    vertex(b);
  }
  void polygon(const raster::FeedbackVertex* v, int n) override {
    if (c_.renderMode_ == GL_SELECT) {
      for (int i = 0; i < n; ++i) c_.selectHit(v[i].z);
      return;
    }
    c_.feedbackToken(float(GL_POLYGON_TOKEN));
    c_.feedbackToken(float(n));
    for (int i = 0; i < n; ++i) vertex(v[i]);
  }

 private:
  void vertex(const raster::FeedbackVertex& v) {
    const float window[4] = {float(v.x), float(v.y), float(v.z), float(v.w)};
    c_.feedbackVertex(window, v.varyings, v.varyings + Context::kFeedbackTexCoord);
  }
  Context& c_;
};

void Context::feedbackDraw(const raster::DrawState& state, GLenum mode, const raster::Vertices& vertices,
                           const uint32_t* indices, GLsizei count) {
  RenderModeSink sink(*this);
  pipeline_->feedback(state, raster::PrimitiveMode(mode), vertices, indices, count, sink);
}

// --- selection ----------------------------------------------------------------------------

void Context::SelectBuffer(GLsizei size, GLuint* buffer) {
  VGPU_NOT_IN_BEGIN();
  if (size < 0) return record(GL_INVALID_VALUE);
  if (renderMode_ == GL_SELECT) return record(GL_INVALID_OPERATION);
  if (!buffer && size > 0) return record(GL_INVALID_VALUE);
  select_ = SelectState{};
  select_.buffer = buffer;
  select_.size = size;
  select_.bufferSet = true;
}

void Context::selectHit(double z) {
  select_.hitFlag = true;
  select_.minZ = std::min(select_.minZ, z);
  select_.maxZ = std::max(select_.maxZ, z);
}

void Context::selectWord(GLuint v) {
  if (select_.count < uint64_t(select_.size)) select_.buffer[select_.count] = v;
  ++select_.count;
}

void Context::writeHitRecord() {
  // The z range in [0, 1] scaled to [0, 2^32 - 1] and rounded (GL 2.1 section 5.2).
  auto scaled = [](double z) { return GLuint(std::lround(std::clamp(z, 0.0, 1.0) * 4294967295.0)); };
  selectWord(GLuint(select_.names.size()));
  selectWord(scaled(select_.minZ));
  selectWord(scaled(select_.maxZ));
  for (GLuint name : select_.names) selectWord(name);
  ++select_.hits;
  select_.hitFlag = false;
  select_.minZ = 1.0;
  select_.maxZ = 0.0;
}

void Context::InitNames() {
  VGPU_COMPILED(InitNames());
  if (renderMode_ != GL_SELECT) return;
  if (select_.hitFlag) writeHitRecord();
  select_.names.clear();
}

void Context::LoadName(GLuint name) {
  VGPU_COMPILED(LoadName(name));
  if (renderMode_ != GL_SELECT) return;
  if (select_.names.empty()) return record(GL_INVALID_OPERATION);
  if (select_.hitFlag) writeHitRecord();
  select_.names.back() = name;
}

void Context::PushName(GLuint name) {
  VGPU_COMPILED(PushName(name));
  if (renderMode_ != GL_SELECT) return;
  if (select_.hitFlag) writeHitRecord();
  if (select_.names.size() >= size_t(kMaxNameStackDepth)) return record(GL_STACK_OVERFLOW);
  select_.names.push_back(name);
}

void Context::PopName() {
  VGPU_COMPILED(PopName());
  if (renderMode_ != GL_SELECT) return;
  if (select_.hitFlag) writeHitRecord();
  if (select_.names.empty()) return record(GL_STACK_UNDERFLOW);
  select_.names.pop_back();
}

// --- feedback -----------------------------------------------------------------------------

void Context::FeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  VGPU_NOT_IN_BEGIN();
  if (!isFeedbackType(type)) return record(GL_INVALID_ENUM);
  if (size < 0) return record(GL_INVALID_VALUE);
  if (renderMode_ == GL_FEEDBACK) return record(GL_INVALID_OPERATION);
  if (!buffer && size > 0) return record(GL_INVALID_VALUE);
  feedback_ = FeedbackState{};
  feedback_.buffer = buffer;
  feedback_.size = size;
  feedback_.type = type;
  feedback_.bufferSet = true;
}

void Context::PassThrough(GLfloat token) {
  VGPU_COMPILED(PassThrough(token));
  if (renderMode_ != GL_FEEDBACK) return;
  feedbackToken(float(GL_PASS_THROUGH_TOKEN));
  feedbackToken(token);
}

void Context::feedbackToken(float v) {
  if (feedback_.count < uint64_t(feedback_.size)) feedback_.buffer[feedback_.count] = v;
  ++feedback_.count;
}

void Context::feedbackVertex(const float window[4], const float color[4], const float texCoord[4]) {
  const GLenum t = feedback_.type;
  feedbackToken(window[0]);
  feedbackToken(window[1]);
  if (t == GL_2D) return;
  feedbackToken(window[2]);
  if (t == GL_4D_COLOR_TEXTURE) feedbackToken(window[3]);
  if (t == GL_3D) return;
  for (int c = 0; c < 4; ++c) feedbackToken(color[c]);
  if (t == GL_3D_COLOR) return;
  for (int c = 0; c < 4; ++c) feedbackToken(texCoord[c]);
}

bool Context::rasterPositionOnly(GLenum feedbackTokenValue) {
  if (renderMode_ == GL_RENDER) return false;
  if (renderMode_ == GL_FEEDBACK && rasterPos_.valid) {
    feedbackToken(float(feedbackTokenValue));
    feedbackVertex(rasterPos_.window.data(), rasterPos_.color.data(), rasterPos_.texCoord[0].data());
  }
  return true;
}

// --- the render mode ------------------------------------------------------------------------

GLint Context::RenderMode(GLenum mode) {
  VGPU_NOT_IN_BEGIN(0);
  if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK) {
    record(GL_INVALID_ENUM);
    return 0;
  }
  // Selection and feedback need their buffers first (GL 2.1 section 5.2, 5.3).
  if ((mode == GL_SELECT && !select_.bufferSet) || (mode == GL_FEEDBACK && !feedback_.bufferSet)) {
    record(GL_INVALID_OPERATION);
    return 0;
  }
  GLint result = 0;
  if (renderMode_ == GL_SELECT) {
    if (select_.hitFlag) writeHitRecord();
    result = select_.count > uint64_t(select_.size) ? -1 : select_.hits;
    select_.count = 0;
    select_.hits = 0;
    select_.names.clear();
  } else if (renderMode_ == GL_FEEDBACK) {
    result = feedback_.count > uint64_t(feedback_.size) ? -1 : GLint(feedback_.count);
    feedback_.count = 0;
  }
  select_.hitFlag = false;
  select_.minZ = 1.0;
  select_.maxZ = 0.0;
  renderMode_ = mode;
  return result;
}

}  // namespace vgpu::ctx
