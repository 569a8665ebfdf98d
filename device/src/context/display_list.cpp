// Display lists (GL 2.1 section 5.4): a list is the sequence of commands recorded between
// glNewList and glEndList, each a closure over its arguments (pointer arguments are copied
// when the command is recorded, as GL dereferences them at compile time). Commands GL
// executes immediately (queries, object creation, client state, pixel store) never reach
// listSave. Lists run nested up to GL_MAX_LIST_NESTING deep; deeper calls are ignored. One
// outermost glCallList runs at most kMaxListCommands commands (GL_OUT_OF_MEMORY past them).
#include <cstring>

#include "context.h"

namespace vgpu::ctx {

struct DisplayList {
  std::vector<ListCommand> commands;
};

bool Context::listSave(ListCommand command) {
  if (!recordingList()) return false;
  compiling_->commands.push_back(command);
  if (compileMode_ == GL_COMPILE_AND_EXECUTE) {
    ++replaying_;
    command(*this);
    --replaying_;
  }
  return true;
}

void Context::NewList(GLuint list, GLenum mode) {
  VGPU_NOT_IN_BEGIN();
  if (list == 0) return record(GL_INVALID_VALUE);
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return record(GL_INVALID_ENUM);
  if (compiling_) return record(GL_INVALID_OPERATION);
  compiling_ = std::make_shared<DisplayList>();
  compilingName_ = list;
  compileMode_ = mode;
}

void Context::EndList() {
  VGPU_NOT_IN_BEGIN();
  if (!compiling_) return record(GL_INVALID_OPERATION);
  // The list replaces one of the same name only now (a list may call its old self).
  lists_[compilingName_] = std::move(compiling_);
  compiling_.reset();
  compilingName_ = 0;
  compileMode_ = 0;
}

void Context::CallList(GLuint list) {
  if (listSave([list](Context& c) { c.CallList(list); })) return;
  if (listNesting_ >= kMaxListNesting) return;
  auto it = lists_.find(list);
  if (it == lists_.end() || !it->second) return;
  // Held by a reference of its own: the list may delete or redefine itself while it runs.
  std::shared_ptr<DisplayList> keep = it->second;
  if (listNesting_ == 0) listCommands_ = 0;
  ++listNesting_;
  ++replaying_;
  for (const ListCommand& command : keep->commands) {
    if (listCommands_ >= kMaxListCommands) break;
    if (++listCommands_ == kMaxListCommands) {
      record(GL_OUT_OF_MEMORY);
      messages_.push_back("error: display list " + std::to_string(list) + " ran " + std::to_string(kMaxListCommands) +
                          " commands (lists that call themselves more than once run 2^64); the rest is not run");
    }
    command(*this);
  }
  --replaying_;
  --listNesting_;
}

void Context::CallLists(GLsizei n, GLenum type, const void* lists) {
  if (n < 0) return record(GL_INVALID_VALUE);
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_INT:
    case GL_UNSIGNED_INT: case GL_FLOAT: case GL_2_BYTES: case GL_3_BYTES: case GL_4_BYTES: break;
    default: return record(GL_INVALID_ENUM);
  }
  if (n > 0 && !lists) return record(GL_INVALID_VALUE);
  // The names are read now; GL_LIST_BASE is added when the lists run.
  std::vector<GLuint> offsets(static_cast<size_t>(n));
  const uint8_t* p = static_cast<const uint8_t*>(lists);
  for (size_t i = 0; i < offsets.size(); ++i) {
    switch (type) {
      case GL_BYTE: offsets[i] = GLuint(int8_t(p[i])); break;
      case GL_UNSIGNED_BYTE: offsets[i] = p[i]; break;
      case GL_SHORT: { int16_t v; std::memcpy(&v, p + 2 * i, 2); offsets[i] = GLuint(v); break; }
      case GL_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p + 2 * i, 2); offsets[i] = v; break; }
      case GL_INT: { int32_t v; std::memcpy(&v, p + 4 * i, 4); offsets[i] = GLuint(v); break; }
      case GL_UNSIGNED_INT: std::memcpy(&offsets[i], p + 4 * i, 4); break;
      case GL_FLOAT: { float v; std::memcpy(&v, p + 4 * i, 4); offsets[i] = GLuint(int64_t(v)); break; }
      case GL_2_BYTES: offsets[i] = GLuint(p[2 * i]) << 8 | p[2 * i + 1]; break;
      case GL_3_BYTES: offsets[i] = GLuint(p[3 * i]) << 16 | GLuint(p[3 * i + 1]) << 8 | p[3 * i + 2]; break;
      case GL_4_BYTES:
        offsets[i] = GLuint(p[4 * i]) << 24 | GLuint(p[4 * i + 1]) << 16 | GLuint(p[4 * i + 2]) << 8 | p[4 * i + 3];
        break;
      default: break;
    }
  }
  auto run = [offsets = std::move(offsets)](Context& c) {
    for (GLuint o : offsets) c.CallList(c.listBase_ + o);
  };
  if (listSave(run)) return;
  run(*this);
}

void Context::ListBase(GLuint base) {
  VGPU_COMPILED(ListBase(base));
  listBase_ = base;
}

GLuint Context::GenLists(GLsizei range) {
  VGPU_NOT_IN_BEGIN(0);
  if (range < 0) {
    record(GL_INVALID_VALUE);
    return 0;
  }
  if (range == 0) return 0;
  // The first run of `range` unused names.
  GLuint first = 1;
  // The name of the list being compiled is taken too, though it is defined only at EndList.
  auto taken = [this](GLuint name) { return lists_.count(name) || (compiling_ && compilingName_ == name); };
  for (GLuint n = first; uint64_t(n) < uint64_t(first) + uint64_t(range);) {
    if (!taken(n)) {
      ++n;
      continue;
    }
    first = n + 1;
    n = first;
    if (first == 0) break;  // wrapped: no room
  }
  if (first == 0) {
    record(GL_OUT_OF_MEMORY);
    return 0;
  }
  if (uint64_t(first) + uint64_t(range) - 1 > UINT32_MAX) {
    record(GL_OUT_OF_MEMORY);
    return 0;
  }
  for (GLuint i = 0; i < GLuint(range); ++i) lists_[first + i] = std::make_shared<DisplayList>();
  return first;
}

void Context::DeleteLists(GLuint list, GLsizei range) {
  VGPU_NOT_IN_BEGIN();
  if (range < 0) return record(GL_INVALID_VALUE);
  const uint64_t end = uint64_t(list) + uint64_t(range);
  lists_.erase(lists_.lower_bound(list), end > UINT32_MAX ? lists_.end() : lists_.lower_bound(GLuint(end)));
}

GLboolean Context::IsList(GLuint list) {
  VGPU_NOT_IN_BEGIN(0);
  return lists_.count(list) ? 1 : 0;
}

}  // namespace vgpu::ctx
