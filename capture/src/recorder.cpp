// The trace the capturing library writes, the real library it forwards to, and the sizes of the
// arrays GL 2.1 functions read.
#include "recorder.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace vgpu::capture {
namespace {

void* realHandle() {
  static void* handle = [] {
    const char* path = getenv("VGPU_CAPTURE_LIBRARY");
    void* h = path ? dlopen(path, RTLD_NOW | RTLD_LOCAL) : nullptr;
    if (!h) fprintf(stderr, "vgpu capture: cannot load vgpu's library (%s): %s\n", path ? path : "VGPU_CAPTURE_LIBRARY unset",
                    dlerror());
    return h;
  }();
  return handle;
}

struct Trace {
  trace::Writer writer;
  bool ok = false;
  Trace() {
    const char* path = getenv("VGPU_CAPTURE_FILE");
    if (!path) return;
    std::map<std::string, std::string> props;
    FILE* f = fopen("/proc/self/cmdline", "rb");
    if (f) {
      char buf[4096];
      size_t n = fread(buf, 1, sizeof buf - 1, f);
      buf[n] = 0;
      props["process.name"] = buf;
      fclose(f);
    }
    ok = writer.open(path, props);
    if (!ok) fprintf(stderr, "vgpu capture: %s\n", writer.error().c_str());
  }
  ~Trace() {
    if (ok && !writer.close()) fprintf(stderr, "vgpu capture: %s\n", writer.error().c_str());
  }
};

Trace& theTrace() {
  static Trace t;
  return t;
}

bool contains(const std::string& s, const char* p) { return s.find(p) != std::string::npos; }

size_t sizeOfType(const std::string& base, bool* isFloat) {
  *isFloat = base == "GLfloat" || base == "GLdouble" || base == "GLclampf" || base == "GLclampd";
  if (base == "GLdouble" || base == "GLclampd" || base == "GLint64" || base == "GLuint64") return 8;
  if (base == "GLshort" || base == "GLushort") return 2;
  if (base == "GLbyte" || base == "GLubyte" || base == "GLboolean" || base == "GLchar" || base == "GLcharARB")
    return 1;
  if (base == "void" || base.empty()) return 0;
  return 4;
}

// Values a pname of the glLight/glMaterial/glFog/glTexEnv/glTexGen/glTexParameter/glLightModel/
// glPointParameter families takes.
size_t pnameCount(uint64_t pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE: case GL_LIGHT_MODEL_AMBIENT: case GL_FOG_COLOR: case GL_TEXTURE_ENV_COLOR:
    case GL_OBJECT_PLANE: case GL_EYE_PLANE: case GL_TEXTURE_BORDER_COLOR:
      return 4;
    case GL_SPOT_DIRECTION: case GL_COLOR_INDEXES: case GL_POINT_DISTANCE_ATTENUATION:
      return 3;
    default: return 1;
  }
}

}  // namespace

Proc real(const char* name) {
  void* h = realHandle();
  return h ? reinterpret_cast<Proc>(dlsym(h, name)) : nullptr;
}

trace::Writer* writer() {
  Trace& t = theTrace();
  return t.ok ? &t.writer : nullptr;
}

std::mutex& lock() {
  static std::mutex m;
  return m;
}

Signature makeSignature(const char* name, const char* paramText) {
  std::lock_guard<std::mutex> guard(lock());
  Signature s;
  s.name = name;
  std::string params = paramText;
  if (params.size() >= 2 && params.front() == '(') params = params.substr(1, params.size() - 2);
  std::vector<std::string> names;
  size_t start = 0;
  while (!params.empty() && params != "void") {
    size_t comma = params.find(',', start);
    std::string p = params.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    while (!p.empty() && p.front() == ' ') p.erase(0, 1);
    size_t cut = p.find_last_of(" *");
    ParamInfo info;
    info.name = cut == std::string::npos ? p : p.substr(cut + 1);
    if (!info.name.empty() && info.name.back() == '_') info.name.pop_back();
    info.type = cut == std::string::npos ? "" : p.substr(0, cut + 1);
    info.pointer = contains(info.type, "*");
    info.output = info.pointer && !contains(info.type, "const");
    std::string base = info.type;
    for (const char* q : {"const", "*", " "}) {
      size_t k;
      while ((k = base.find(q)) != std::string::npos) base.erase(k, strlen(q));
    }
    info.elementSize = sizeOfType(base, &info.isFloat);
    info.string = (base == "GLchar" || base == "GLcharARB") && info.type.find('*') == info.type.rfind('*') &&
                  !info.output;
    names.push_back(info.name);
    s.params.push_back(std::move(info));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (writer()) s.sig = writer()->function(name, names);
  return s;
}

size_t elementCount(const Signature& s, size_t param, const std::vector<trace::Value>& args) {
  const std::string& n = s.name;
  auto arg = [&](const char* pname) -> uint64_t {
    for (size_t k = 0; k < s.params.size() && k < args.size(); ++k)
      if (s.params[k].name == pname) return args[k].toUInt();
    return 0;
  };
  const ParamInfo& p = s.params[param];
  if (contains(n, "Matrix") && (n.rfind("glLoad", 0) == 0 || n.rfind("glMult", 0) == 0)) return 16;
  if (n.rfind("glUniformMatrix", 0) == 0) {
    // glUniformMatrix{2,3,4}fv and {2x3,...}fv
    size_t at = strlen("glUniformMatrix");
    int c = n[at] - '0', r = n.size() > at + 2 && n[at + 1] == 'x' ? n[at + 2] - '0' : c;
    return size_t(c * r) * std::min<uint64_t>(arg("count"), 1u << 16);
  }
  if (n.rfind("glUniform", 0) == 0 && n.back() == 'v') {
    int c = n[strlen("glUniform")] - '0';
    return size_t(c) * std::min<uint64_t>(arg("count"), 1u << 16);
  }
  if ((n.rfind("glGen", 0) == 0 || n.rfind("glDelete", 0) == 0) && p.name != "range")
    return std::min<uint64_t>(arg("n"), 1u << 16);
  if (n == "glClipPlane") return 4;
  for (const char* family : {"glLight", "glMaterial", "glFog", "glTexEnv", "glTexGen", "glTexParameter",
                             "glPointParameter"})
    if (n.rfind(family, 0) == 0 && n.back() == 'v' && !p.output) return pnameCount(arg("pname"));
  // glVertex3fv, glColor4ubv, glMultiTexCoord2fv, glVertexAttrib4fv...: the digit before the type.
  if (n.back() == 'v' && !p.output && n.rfind("glGet", 0) != 0) {
    for (size_t k = n.size() - 1; k > 2; --k)
      if (n[k] >= '1' && n[k] <= '4') return size_t(n[k] - '0');
  }
  return 0;
}

}  // namespace vgpu::capture
