// Occlusion queries (GL 2.1 section 4.1.7, GL_ARB_occlusion_query): query objects, one active
// GL_SAMPLES_PASSED query, and its count of the fragments every draw, bitmap and pixel rectangle
// passes the depth test with (raster counts them after the scissor, alpha, stencil and depth
// tests). Results are ready when glEndQuery returns: vgpu draws synchronously.
#include <limits>

#include "context.h"

namespace vgpu::ctx {

void Context::GenQueries(GLsizei n, GLuint* ids) {
  VGPU_NOT_IN_BEGIN();
  if (n < 0) return record(GL_INVALID_VALUE);
  if (!ids) return;
  for (GLsizei i = 0; i < n; ++i) {
    while (nextQueryName_ == 0 || queryNames_.count(nextQueryName_) || queries_.count(nextQueryName_)) ++nextQueryName_;
    queryNames_.insert(nextQueryName_);
    ids[i] = nextQueryName_++;
  }
}

void Context::DeleteQueries(GLsizei n, const GLuint* ids) {
  VGPU_NOT_IN_BEGIN();
  if (n < 0) return record(GL_INVALID_VALUE);
  if (!ids) return;
  for (GLsizei i = 0; i < n; ++i) {
    // An active query that is deleted ends (as Mesa does); its count goes nowhere.
    if (ids[i] != 0 && ids[i] == activeQuery_) activeQuery_ = 0;
    queryNames_.erase(ids[i]);
    queries_.erase(ids[i]);
  }
}

GLboolean Context::IsQuery(GLuint id) {
  VGPU_NOT_IN_BEGIN(GL_FALSE);
  // A name from glGenQueries names a query object only once glBeginQuery made it one.
  return id != 0 && queries_.count(id) ? GL_TRUE : GL_FALSE;
}

void Context::BeginQuery(GLenum target, GLuint id) {
  VGPU_COMPILED(BeginQuery(target, id));
  if (target != GL_SAMPLES_PASSED) return record(GL_INVALID_ENUM);
  if (activeQuery_ != 0 || id == 0) return record(GL_INVALID_OPERATION);
  // An unused name becomes a query object (GL 2.1 section 4.1.7), as a generated one does.
  queryNames_.insert(id);
  queries_[id].result = 0;
  activeQuery_ = id;
  samplesPassed_ = 0;
}

void Context::EndQuery(GLenum target) {
  VGPU_COMPILED(EndQuery(target));
  if (target != GL_SAMPLES_PASSED) return record(GL_INVALID_ENUM);
  if (activeQuery_ == 0) return record(GL_INVALID_OPERATION);
  queries_[activeQuery_].result = samplesPassed_;
  activeQuery_ = 0;
}

void Context::GetQueryiv(GLenum target, GLenum pname, GLint* params) {
  VGPU_NOT_IN_BEGIN();
  if (target != GL_SAMPLES_PASSED) return record(GL_INVALID_ENUM);
  GLint value;
  switch (pname) {
    case GL_CURRENT_QUERY: value = GLint(activeQuery_); break;
    case GL_QUERY_COUNTER_BITS: value = 64; break;
    default: return record(GL_INVALID_ENUM);
  }
  if (params) *params = value;
}

bool Context::queryResult(GLuint id, GLenum pname, uint64_t* value) {
  VGPU_NOT_IN_BEGIN(false);
  auto it = queries_.find(id);
  if (it == queries_.end() || id == activeQuery_) {
    record(GL_INVALID_OPERATION);
    return false;
  }
  switch (pname) {
    case GL_QUERY_RESULT: *value = it->second.result; return true;
    case GL_QUERY_RESULT_AVAILABLE: *value = GL_TRUE; return true;
    default: record(GL_INVALID_ENUM); return false;
  }
}

void Context::GetQueryObjectiv(GLuint id, GLenum pname, GLint* params) {
  uint64_t v = 0;
  if (!queryResult(id, pname, &v) || !params) return;
  // A count past the type's range is clamped to its largest value (as Mesa does).
  *params = GLint(std::min<uint64_t>(v, uint64_t(std::numeric_limits<GLint>::max())));
}

void Context::GetQueryObjectuiv(GLuint id, GLenum pname, GLuint* params) {
  uint64_t v = 0;
  if (!queryResult(id, pname, &v) || !params) return;
  *params = GLuint(std::min<uint64_t>(v, uint64_t(std::numeric_limits<GLuint>::max())));
}

}  // namespace vgpu::ctx
