// What objects are and hold: glIs*, a shader's source and a program's shaders, uniform values
// as the program holds them, and buffer objects' parameters, contents and mapping.
#include <algorithm>
#include <cstring>

#include "context.h"

namespace vgpu::ctx {

namespace fe = vgpu::frontend;

GLboolean Context::IsBuffer(GLuint buffer) {
  VGPU_NOT_IN_BEGIN(GL_FALSE);
  return buffer && buffers_.count(buffer) ? GL_TRUE : GL_FALSE;
}
GLboolean Context::IsTexture(GLuint texture) {
  VGPU_NOT_IN_BEGIN(GL_FALSE);
  return texture && textures_.count(texture) ? GL_TRUE : GL_FALSE;
}
GLboolean Context::IsProgram(GLuint p) {
  VGPU_NOT_IN_BEGIN(GL_FALSE);
  return p && programs_.count(p) ? GL_TRUE : GL_FALSE;
}
GLboolean Context::IsShader(GLuint s) {
  VGPU_NOT_IN_BEGIN(GL_FALSE);
  return s && shaders_.count(s) ? GL_TRUE : GL_FALSE;
}

void Context::GetShaderSource(GLuint id, GLsizei bufSize, GLsizei* length, GLchar* source) {
  VGPU_NOT_IN_BEGIN();
  if (bufSize < 0) return record(GL_INVALID_VALUE);
  ShaderObject* s = shader(id);
  if (!s) return record(programs_.count(id) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
  std::string all;
  for (const std::string& part : s->strings) all += part;
  const size_t n = bufSize > 0 ? std::min(all.size(), size_t(bufSize) - 1) : 0;
  if (source && bufSize > 0) {
    std::memcpy(source, all.data(), n);
    source[n] = '\0';
  }
  if (length) *length = GLsizei(n);
}

void Context::GetAttachedShaders(GLuint id, GLsizei maxCount, GLsizei* count, GLuint* out) {
  VGPU_NOT_IN_BEGIN();
  if (maxCount < 0) return record(GL_INVALID_VALUE);
  ProgramObject* p = program(id);
  if (!p) return record(shaders_.count(id) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
  const size_t n = std::min(p->attached.size(), size_t(maxCount));
  if (out) std::copy_n(p->attached.begin(), n, out);
  if (count) *count = GLsizei(out ? n : 0);
}

namespace {

// The scalars of a uniform's one element, as the program holds them (null: none).
template <class T>
void getUniform(ProgramObject* p, GLint location, T* params,
                const std::function<void(GLenum)>& error) {
  if (!p) return error(GL_INVALID_VALUE);
  if (!p->linked) return error(GL_INVALID_OPERATION);
  if (location < 0 || size_t(location) >= p->slots.size()) return error(GL_INVALID_OPERATION);
  const UniformSlot& slot = p->slots[size_t(location)];
  const fe::Type& t = slot.type;
  const int n = std::max(1, t.columns) * std::max(1, t.rows);
  for (const UniformSlot::Target& target : slot.targets) {
    const uint32_t* storage = p->stage[target.stage] ? p->stage[target.stage]->storage(target.id) : nullptr;
    if (!storage) continue;
    for (int i = 0; i < n; ++i) {
      const uint32_t w = storage[target.offset + uint32_t(i)];
      float f;
      std::memcpy(&f, &w, 4);
      switch (t.base) {
        case fe::BaseType::Float: params[i] = T(f); break;
        case fe::BaseType::Bool: params[i] = T(w != 0); break;
        case fe::BaseType::UInt: params[i] = T(w); break;
        default: params[i] = T(int32_t(w)); break;  // int and sampler (its unit)
      }
    }
    return;
  }
  // A location no stage reads (optimised away after linking): its value was never stored.
  for (int i = 0; i < n; ++i) params[i] = T(0);
}

}  // namespace

void Context::GetUniformfv(GLuint id, GLint location, GLfloat* params) {
  VGPU_NOT_IN_BEGIN();
  getUniform(program(id), location, params, [this](GLenum e) { record(e); });
}

void Context::GetUniformiv(GLuint id, GLint location, GLint* params) {
  VGPU_NOT_IN_BEGIN();
  getUniform(program(id), location, params, [this](GLenum e) { record(e); });
}

// --- buffers ----------------------------------------------------------------------------

bool Context::bufferMapped(GLenum target) {
  auto it = bufferState_.find(boundBufferName(target));
  if (it == bufferState_.end() || !it->second.mapAccess) return false;
  record(GL_INVALID_OPERATION);
  return true;
}

uint8_t* Context::pixelBufferRange(GLenum target, const void* pointer, size_t bytes, bool* failed) {
  *failed = false;
  const GLuint name = boundBufferName(target);
  // A command run from a display list reads the copy made when it was compiled.
  if (!name || replaying_ > 0) return static_cast<uint8_t*>(const_cast<void*>(pointer));
  std::vector<uint8_t>* b = boundBuffer(target);
  const uintptr_t offset = reinterpret_cast<uintptr_t>(pointer);
  auto state = bufferState_.find(name);
  const bool mapped = state != bufferState_.end() && state->second.mapAccess != 0;
  if (!b || mapped || offset > b->size() || bytes > b->size() - offset) {
    record(GL_INVALID_OPERATION);
    *failed = true;
    return nullptr;
  }
  static uint8_t empty;  // an empty buffer's data may be null, which means "no pixels"
  return b->empty() ? &empty : b->data() + offset;
}

void Context::GetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  VGPU_NOT_IN_BEGIN();
  if (!bufferBinding(target)) return record(GL_INVALID_ENUM);
  std::vector<uint8_t>* b = boundBuffer(target);
  if (!b) return record(GL_INVALID_OPERATION);
  const BufferState& s = bufferState_[boundBufferName(target)];
  switch (pname) {
    case GL_BUFFER_SIZE: *params = GLint(std::min<size_t>(b->size(), 0x7fffffff)); break;
    case GL_BUFFER_USAGE: *params = GLint(s.usage); break;
    case GL_BUFFER_ACCESS: *params = GLint(s.mapAccess ? s.mapAccess : GL_READ_WRITE); break;
    case GL_BUFFER_MAPPED: *params = s.mapAccess ? GL_TRUE : GL_FALSE; break;
    default: return record(GL_INVALID_ENUM);
  }
}

void Context::GetBufferPointerv(GLenum target, GLenum pname, void** params) {
  VGPU_NOT_IN_BEGIN();
  if (!bufferBinding(target)) return record(GL_INVALID_ENUM);
  if (pname != GL_BUFFER_MAP_POINTER) return record(GL_INVALID_ENUM);
  std::vector<uint8_t>* b = boundBuffer(target);
  if (!b) return record(GL_INVALID_OPERATION);
  *params = bufferState_[boundBufferName(target)].mapAccess ? static_cast<void*>(b->data()) : nullptr;
}

void Context::GetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data) {
  VGPU_NOT_IN_BEGIN();
  std::vector<uint8_t>* b = bufferRange(target, offset, size);
  if (b && size && data) std::memcpy(data, b->data() + offset, size_t(size));
}

void* Context::MapBuffer(GLenum target, GLenum access) {
  VGPU_NOT_IN_BEGIN(nullptr);
  if (access != GL_READ_ONLY && access != GL_WRITE_ONLY && access != GL_READ_WRITE) {
    record(GL_INVALID_ENUM);
    return nullptr;
  }
  std::vector<uint8_t>* b = bufferRange(target, 0, 0);
  if (!b) return nullptr;
  // The program writes the buffer's own bytes: vertex data is read from them at each draw.
  bufferState_[boundBufferName(target)].mapAccess = access;
  static uint8_t empty;  // a zero-sized buffer still maps to a pointer that is not null
  return b->empty() ? static_cast<void*>(&empty) : static_cast<void*>(b->data());
}

GLboolean Context::UnmapBuffer(GLenum target) {
  VGPU_NOT_IN_BEGIN(GL_FALSE);
  if (!bufferBinding(target)) {
    record(GL_INVALID_ENUM);
    return GL_FALSE;
  }
  if (!boundBuffer(target)) {
    record(GL_INVALID_OPERATION);
    return GL_FALSE;
  }
  BufferState& s = bufferState_[boundBufferName(target)];
  if (!s.mapAccess) {
    record(GL_INVALID_OPERATION);
    return GL_FALSE;
  }
  s.mapAccess = 0;
  return GL_TRUE;  // the contents never become undefined here
}

}  // namespace vgpu::ctx
