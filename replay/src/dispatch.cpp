// The dispatch table: every row of the GL library's table with its thunk, and the conversions
// from trace values to C arguments.
#include "dispatch.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstring>
#include <mutex>

namespace vgpu::replay {
namespace {

Entry kEntries[] = {
#define VGPU_GL_FUNCTION(ret, name, params, args) {#name, #params, &Caller<ret params>::thunk, {}, !std::is_void_v<ret>},
#define VGPU_GL_ALIAS(ret, name, params, args, target) VGPU_GL_FUNCTION(ret, name, params, args)
#include "gl_table.inc"
#undef VGPU_GL_FUNCTION
#undef VGPU_GL_ALIAS
};

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

bool contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

// What a parameter of `function` called `name` of C type `type` names.
NameKind kindOf(const std::string& function, const std::string& name, const std::string& type) {
  std::string base = type;
  for (const char* q : {"const", "*"}) {
    size_t p;
    while ((p = base.find(q)) != std::string::npos) base.erase(p, strlen(q));
  }
  base = trim(base);
  bool uintName = base == "GLuint" || base == "GLhandleARB";
  if (base == "GLint" && name == "location") return NameKind::Uniform;
  if (!uintName) return NameKind::None;
  if (name == "texture" || name == "textures") return NameKind::Texture;
  if (name == "buffer" || name == "buffers") return NameKind::Buffer;
  if (name == "program" || name == "programObj" || name == "containerObj" || name == "shader" ||
      name == "shaders" || name == "obj" || name == "attachedObj")
    return NameKind::Handle;
  if ((name == "list" || name == "lists") && function != "glCallLists") return NameKind::List;
  if ((name == "id" || name == "ids") && contains(function, "Quer")) return NameKind::Query;
  if (name == "framebuffer" || name == "framebuffers") return NameKind::Framebuffer;
  if (name == "renderbuffer" || name == "renderbuffers") return NameKind::Renderbuffer;
  return NameKind::None;
}

void parse(Entry& e) {
  std::string params = e.params;
  if (params.size() >= 2 && params.front() == '(' && params.back() == ')') params = params.substr(1, params.size() - 2);
  params = trim(params);
  if (params.empty() || params == "void") return;
  size_t start = 0;
  for (;;) {
    size_t comma = params.find(',', start);
    std::string p = trim(params.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    size_t nameStart = p.find_last_of(" *");
    Param info;
    info.name = nameStart == std::string::npos ? p : p.substr(nameStart + 1);
    info.type = nameStart == std::string::npos ? "" : trim(p.substr(0, nameStart + 1));
    if (!info.name.empty() && info.name.back() == '_') info.name.pop_back();  // C++ keywords renamed
    info.pointer = contains(info.type, "*");
    info.output = info.pointer && !contains(info.type, "const");
    info.kind = kindOf(e.name, info.name, info.type);
    e.info.push_back(std::move(info));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
}

}  // namespace

const Entry* findEntry(const std::string& name) {
  static std::once_flag once;
  std::call_once(once, [] {
    for (Entry& e : kEntries) parse(e);
  });
  auto less = [](const Entry& e, const std::string& n) { return strcmp(e.name, n.c_str()) < 0; };
  Entry* end = kEntries + sizeof(kEntries) / sizeof(kEntries[0]);
  Entry* it = std::lower_bound(kEntries, end, name, less);
  return it != end && name == it->name ? it : nullptr;
}

uint64_t Invocation::integer(size_t i, const trace::Value& v) {
  uint64_t x = v.toUInt();
  NameKind kind = i < entry_.info.size() ? entry_.info[i].kind : NameKind::None;
  return kind == NameKind::None ? x : mapper_.mapName(kind, x);
}

// The size in bytes of the elements of an array given for a `const void *` parameter, from the
// call's `type` argument (glCallLists, glDrawElements with client indices written as arrays).
static size_t elementSizeFromType(const trace::Call& call, bool* isFloat) {
  for (size_t k = 0; k < call.args.size() && call.sig && k < call.sig->args.size(); ++k) {
    if (call.sig->args[k] != "type") continue;
    switch (call.args[k].toUInt()) {
      case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
      case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_2_BYTES: return 2;
      case GL_FLOAT: *isFloat = true; return 4;
      case GL_DOUBLE: *isFloat = true; return 8;
      case GL_3_BYTES: return 3;
      default: return 4;
    }
  }
  return 4;
}

const void* Invocation::input(size_t i, const trace::Value& value, size_t elementSize, bool floatElements,
                              bool pointerElements) {
  const trace::Value& v = value.machine();
  switch (v.type) {
    case trace::Type::Null: return nullptr;
    case trace::Type::Blob:
    case trace::Type::String:
      if (persist_) return mapper_.persist(call_, i, v.bytes);
      return v.bytes.c_str();
    case trace::Type::Opaque:
    case trace::Type::UInt:
    case trace::Type::SInt:
      return reinterpret_cast<const void*>(uintptr_t(v.toUInt()));  // an offset into a bound buffer
    case trace::Type::Array: {
      auto buf = std::make_unique<std::vector<uint8_t>>();
      if (pointerElements) {
        // An array of strings or blobs (glShaderSource): pointers to each item's bytes.
        buf->resize(v.items.size() * sizeof(void*));
        auto* out = reinterpret_cast<const void**>(buf->data());
        for (size_t k = 0; k < v.items.size(); ++k) {
          const trace::Value& item = v.items[k].machine();
          out[k] = item.type == trace::Type::Null ? nullptr
                   : (item.type == trace::Type::String || item.type == trace::Type::Blob)
                       ? static_cast<const void*>(item.bytes.c_str())
                       : reinterpret_cast<const void*>(uintptr_t(item.toUInt()));
        }
      } else {
        if (elementSize == 0) elementSize = elementSizeFromType(call_, &floatElements);
        NameKind kind = i < entry_.info.size() ? entry_.info[i].kind : NameKind::None;
        buf->resize(std::max<size_t>(v.items.size(), 1) * elementSize + 16, 0);
        uint8_t* out = buf->data();
        for (size_t k = 0; k < v.items.size(); ++k, out += elementSize) {
          const trace::Value& item = v.items[k];
          if (floatElements && elementSize == 4) {
            float f = float(item.toDouble());
            memcpy(out, &f, 4);
          } else if (floatElements && elementSize == 8) {
            double d = item.toDouble();
            memcpy(out, &d, 8);
          } else {
            uint64_t x = item.toUInt();
            if (kind != NameKind::None) x = mapper_.mapName(kind, x);
            memcpy(out, &x, std::min<size_t>(elementSize, 8));  // little endian: the low bytes
          }
        }
      }
      if (persist_) {
        std::string bytes(reinterpret_cast<const char*>(buf->data()), buf->size());
        return mapper_.persist(call_, i, bytes);
      }
      temps_.push_back(std::move(buf));
      return temps_.back()->data();
    }
    default: {
      // A single number where a pointer to one is expected.
      auto buf = std::make_unique<std::vector<uint8_t>>(16, 0);
      if (floatElements) {
        float f = float(v.toDouble());
        memcpy(buf->data(), &f, 4);
      } else {
        uint64_t x = v.toUInt();
        memcpy(buf->data(), &x, 8);
      }
      temps_.push_back(std::move(buf));
      return temps_.back()->data();
    }
  }
}

void* Invocation::outputBuffer(size_t i) {
  if (outputsAreOffsets_) return reinterpret_cast<void*>(uintptr_t(call_.arg(i).machine().toUInt()));
  // Large enough for what a GL 2.1 query writes (a 4x4 matrix, a name array of the call's count,
  // an info log): the call's count or size argument, if any, times 16 bytes, and at least 64 KiB.
  size_t size = 64 << 10;
  if (call_.sig)
    for (size_t k = 0; k < call_.args.size() && k < call_.sig->args.size(); ++k) {
      const std::string& n = call_.sig->args[k];
      if (n == "n" || n == "count" || n == "bufSize" || n == "maxCount" || n == "maxLength" || n == "size")
        size = std::max<size_t>(size, size_t(std::min<uint64_t>(call_.args[k].toUInt(), 1u << 24)) * 16);
    }
  // The GL writes selection and feedback records later (glRenderMode): storage that stays.
  if (!strcmp(entry_.name, "glSelectBuffer") || !strcmp(entry_.name, "glFeedbackBuffer"))
    return const_cast<void*>(mapper_.persist(call_, i, std::string(size, '\0')));
  if (outputs_.size() <= i) outputs_.resize(i + 1);
  outputs_[i] = std::make_unique<std::vector<uint8_t>>(size, 0);
  return outputs_[i]->data();
}

}  // namespace vgpu::replay
