// The replayer: reads the trace call by call and makes each GL call on the library, with the
// window system interpreted as apitrace's retracers interpret it (contexts become OSMesa contexts
// on buffers of the drawable's size, which the trace's fake glViewport gives).
#include <vgpu/png.h>
#include <vgpu/replay.h>
#include <vgpu/trace.h>

#include <GL/gl.h>
#include <GL/glext.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <ostream>
#include <set>
#include <unordered_map>

#include "dispatch.h"

namespace vgpu::replay {
namespace {

constexpr GLenum kOSMesaRGBA = GL_RGBA;
using OSMesaContext = void*;
using CreateContextExt = OSMesaContext (*)(GLenum, GLint, GLint, GLint, OSMesaContext);
using MakeCurrent = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using DestroyContext = void (*)(OSMesaContext);

bool startsWith(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

// Functions whose results a replay does not need and whose outputs would go nowhere: queries.
bool isQuery(const std::string& n) {
  if (n == "glGetUniformLocation" || n == "glGetUniformLocationARB" || n == "glGetAttribLocation" ||
      n == "glGetAttribLocationARB")
    return false;
  return startsWith(n, "glGet") || startsWith(n, "glIs") || startsWith(n, "glAre") || n == "glReadPixels";
}

// The queries that write pixels: into a bound pixel pack buffer they change the GL's state (the
// buffer, read later as an unpack buffer), so a replay runs them then.
bool packsPixels(const std::string& n) {
  return n == "glReadPixels" || n == "glGetTexImage" || n == "glGetCompressedTexImage" ||
         n == "glGetCompressedTexImageARB" || n == "glGetPolygonStipple" || startsWith(n, "glGetPixelMap");
}

bool isArrayPointer(const std::string& n) {
  return n.find("Pointer") != std::string::npos || n == "glInterleavedArrays";
}

class Replayer : public Mapper {
 public:
  Replayer(Library& lib, const Options& o, std::ostream& log) : lib_(lib), o_(o), log_(log) {}
  Result run(const std::string& path);

  uint64_t mapName(NameKind kind, uint64_t name) override;
  const void* persist(const trace::Call& call, size_t arg, const std::string& bytes) override;

 private:
  struct Drawable {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels;  // RGBA, bottom row first (OSMesa's Y_UP)
  };
  struct GLContext {
    OSMesaContext handle = nullptr;
  };

  void process(const trace::Call& c);
  void windowSystem(const trace::Call& c);
  void osmesa(const trace::Call& c);
  void glCall(const trace::Call& c, const Entry& e);
  void createContext(const trace::Call& c, uint64_t share);
  void makeCurrent(uint64_t drawable, uint64_t context);
  void bindDrawable(int width, int height);
  void endFrame(const trace::Call& c);
  Proc proc(const Entry& e);
  void incomplete(const std::string& what);
  void warnOnce(const std::string& key, const std::string& message);
  void progress(bool last);

  Library& lib_;
  const Options& o_;
  std::ostream& log_;
  Result result_;
  trace::Reader reader_;
  bool stop_ = false;

  CreateContextExt createContextExt_ = nullptr;
  MakeCurrent makeCurrent_ = nullptr;
  DestroyContext destroyContext_ = nullptr;
  std::map<uint64_t, GLContext> contexts_;
  std::map<uint64_t, Drawable> drawables_;
  uint64_t currentContext_ = 0, currentDrawable_ = 0;
  bool bound_ = false;  // the current context is made current on the current drawable

  std::unordered_map<const Entry*, Proc> procs_;
  std::map<NameKind, std::unordered_map<uint64_t, uint64_t>> names_;
  std::map<std::pair<uint64_t, uint64_t>, uint64_t> uniforms_;  // (trace program, trace location)
  uint64_t currentProgram_ = 0;
  GLuint arrayBuffer_ = 0, elementBuffer_ = 0, unpackBuffer_ = 0, packBuffer_ = 0;
  GLenum clientTexture_ = GL_TEXTURE0;
  std::map<std::string, std::string> kept_;  // client arrays the GL points into
  std::set<std::string> warned_;

  int frame_ = 0;
  unsigned frameFirstCall_ = 0;
  std::map<std::string, int> frameIncomplete_;
  bool progressBar_ = false;
  double lastProgress_ = -1;
  std::chrono::steady_clock::duration startSkew_{};
};

void Replayer::warnOnce(const std::string& key, const std::string& message) {
  if (warned_.insert(key).second) {
    if (progressBar_) fputs("\r\033[K", stderr);
    log_ << message << "\n";
    log_.flush();
  }
}

void Replayer::incomplete(const std::string& what) { frameIncomplete_[what]++; }

uint64_t Replayer::mapName(NameKind kind, uint64_t name) {
  if (kind == NameKind::Uniform) {
    auto it = uniforms_.find({currentProgram_, name});
    return it == uniforms_.end() ? name : it->second;
  }
  auto& m = names_[kind];
  auto it = m.find(name);
  return it == m.end() ? name : it->second;  // a name the program never generated: used as is
}

const void* Replayer::persist(const trace::Call& c, size_t arg, const std::string& bytes) {
  std::string key = c.name() + ":" + std::to_string(arg);
  if (c.name() == "glVertexAttribPointer" || c.name() == "glVertexAttribPointerARB")
    key += ":" + std::to_string(c.arg(0).toUInt());
  if (startsWith(c.name(), "glTexCoordPointer")) key += ":" + std::to_string(clientTexture_);
  if (c.name() == "glSelectBuffer" || c.name() == "glFeedbackBuffer") key = c.name();
  std::string& slot = kept_[key];
  slot = bytes;
  return slot.data();
}

Proc Replayer::proc(const Entry& e) {
  auto it = procs_.find(&e);
  if (it != procs_.end()) return it->second;
  Proc p = lib_.lookup(e.name);
  procs_[&e] = p;
  return p;
}

void Replayer::createContext(const trace::Call& c, uint64_t share) {
  if (!createContextExt_) return;
  OSMesaContext shared = nullptr;
  if (share) {
    auto it = contexts_.find(share);
    if (it != contexts_.end()) shared = it->second.handle;
  }
  OSMesaContext ctx = createContextExt_(kOSMesaRGBA, 24, 8, 0, shared);
  if (!ctx) {
    warnOnce("context:" + std::to_string(c.no),
             "call " + std::to_string(c.no) + ": " + c.name() + ": " + lib_.name + " could not create an OSMesa context");
    return;
  }
  contexts_[c.ret.address() ? c.ret.address() : c.ret.toUInt()].handle = ctx;
}

void Replayer::makeCurrent(uint64_t drawable, uint64_t context) {
  currentContext_ = context;
  currentDrawable_ = drawable;
  bound_ = false;
  if (!context) return;
  Drawable& d = drawables_[drawable];
  if (d.width > 0) bindDrawable(d.width, d.height);
}

// Makes the current context current on the current drawable, (re)sized to width x height.
void Replayer::bindDrawable(int width, int height) {
  auto it = contexts_.find(currentContext_);
  if (it == contexts_.end() || !makeCurrent_) return;
  Drawable& d = drawables_[currentDrawable_];
  if (d.width != width || d.height != height || d.pixels.empty()) {
    d.width = width;
    d.height = height;
    d.pixels.assign(size_t(width) * height * 4, 0);
  }
  if (!makeCurrent_(it->second.handle, d.pixels.data(), GL_UNSIGNED_BYTE, width, height)) {
    warnOnce("makecurrent", lib_.name + ": OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
                                std::to_string(height) + " drawable");
    return;
  }
  bound_ = true;
}

void Replayer::windowSystem(const trace::Call& c) {
  const std::string& n = c.name();
  if (n == "glXCreateContext" || n == "glXCreateNewContext") {
    createContext(c, c.arg(n == "glXCreateContext" ? 2 : 3).toUInt());
  } else if (n == "glXCreateContextAttribsARB" || n == "eglCreateContext") {
    const trace::Value& attribs = c.arg(n == "eglCreateContext" ? 3 : 4);
    for (size_t k = 0; k + 1 < attribs.items.size(); k += 2) {
      uint64_t key = attribs.items[k].toUInt(), value = attribs.items[k + 1].toUInt();
      // GLX_CONTEXT_MAJOR_VERSION_ARB and EGL_CONTEXT_MAJOR_VERSION share 0x2091/0x3098.
      if ((key == 0x2091 || key == 0x3098) && value >= 3)
        warnOnce("version", "call " + std::to_string(c.no) + ": " + n + " asks for OpenGL " + std::to_string(value) +
                                ".x; the replay makes a GL 2.1 compatibility context, later calls may be skipped");
    }
    createContext(c, c.arg(2).toUInt());
  } else if (n == "glXMakeCurrent") {
    makeCurrent(c.arg(1).toUInt(), c.arg(2).toUInt());
  } else if (n == "glXMakeContextCurrent" || n == "eglMakeCurrent") {
    makeCurrent(c.arg(1).toUInt(), c.arg(3).toUInt());
  } else if (n == "glXSwapBuffers" || n == "eglSwapBuffers") {
    endFrame(c);
  } else if (n == "glXDestroyContext" || n == "eglDestroyContext") {
    uint64_t ctx = c.arg(1).toUInt();
    auto it = contexts_.find(ctx);
    if (it != contexts_.end() && ctx != currentContext_) {
      if (destroyContext_) destroyContext_(it->second.handle);
      contexts_.erase(it);
    }
  } else if (n == "eglBindAPI") {
    if (c.arg(0).toUInt() != 0x30A2 /* EGL_OPENGL_API */)
      warnOnce("api", "call " + std::to_string(c.no) + ": eglBindAPI(" + trace::format(c.arg(0)) +
                          "): only desktop OpenGL traces replay; GL ES calls will fail");
  }
  // Every other GLX/EGL call (displays, configs, surfaces, queries, proc addresses) needs nothing.
}

void Replayer::osmesa(const trace::Call& c) {
  const std::string& n = c.name();
  if (n == "OSMesaCreateContext") createContext(c, c.arg(1).toUInt());
  else if (n == "OSMesaCreateContextExt") createContext(c, c.arg(4).toUInt());
  else if (n == "OSMesaCreateContextAttribs") createContext(c, c.arg(1).toUInt());
  else if (n == "OSMesaMakeCurrent") {
    // The program's buffer stands for the drawable; the replay renders into its own of that size.
    makeCurrent(c.arg(1).toUInt(), c.arg(0).toUInt());
    int w = int(c.arg(3).toSInt()), h = int(c.arg(4).toSInt());
    if (currentContext_ && w > 0 && h > 0 && w <= 16384 && h <= 16384) bindDrawable(w, h);
  } else if (n == "OSMesaDestroyContext") {
    auto it = contexts_.find(c.arg(0).toUInt());
    if (it != contexts_.end() && it->first != currentContext_) {
      if (destroyContext_) destroyContext_(it->second.handle);
      contexts_.erase(it);
    }
  }
}

void Replayer::endFrame(const trace::Call& c) {
  bool keep = frame_ >= o_.firstFrame && (o_.lastFrame < 0 || frame_ <= o_.lastFrame);
  if (keep) {
    FrameReport report;
    report.index = frame_;
    report.firstCall = frameFirstCall_;
    report.lastCall = c.no;
    for (auto& [what, count] : frameIncomplete_)
      report.incomplete.push_back(what + (count > 1 ? " (" + std::to_string(count) + " calls)" : ""));
    Image img;
    auto d = drawables_.find(currentDrawable_);
    if (bound_ && d != drawables_.end()) {
      if (const Entry* finish = findEntry("glFinish"))
        if (Proc p = proc(*finish)) reinterpret_cast<void (*)()>(p)();
      img.width = d->second.width;
      img.height = d->second.height;
      img.rgba.resize(d->second.pixels.size());
      size_t row = size_t(img.width) * 4;
      for (int y = 0; y < img.height; ++y)
        memcpy(&img.rgba[y * row], &d->second.pixels[(img.height - 1 - y) * row], row);
    } else {
      report.incomplete.push_back("no current context at the swap");
    }
    report.width = img.width;
    report.height = img.height;
    result_.frames.push_back(report);
    auto t0 = std::chrono::steady_clock::now();
    if (!o_.pngDir.empty() && img.width > 0) {
      char file[64];
      snprintf(file, sizeof file, "/frame-%04d.png", frame_);
      // Opaque, as a window shows the frame (apitrace's snapshots drop alpha too).
      std::vector<uint8_t> opaque = img.rgba;
      for (size_t k = 3; k < opaque.size(); k += 4) opaque[k] = 255;
      std::string err;
      if (!writePng(o_.pngDir + file, img.width, img.height, opaque.data(), &err)) {
        result_.error = err;
        stop_ = true;
      }
    }
    if (o_.onFrame) o_.onFrame(result_.frames.back(), img);
    // Writing the images is not part of the replay's time.
    startSkew_ += std::chrono::steady_clock::now() - t0;
  }
  frameIncomplete_.clear();
  frameFirstCall_ = c.no + 1;
  ++frame_;
  if (o_.lastFrame >= 0 && frame_ > o_.lastFrame) stop_ = true;
}

void Replayer::glCall(const trace::Call& c, const Entry& e) {
  const std::string& n = c.name();
  const bool intoPackBuffer = packBuffer_ && packsPixels(n);
  if (isQuery(n) && !intoPackBuffer) return;
  if (!currentContext_) {
    warnOnce("nocontext", "call " + std::to_string(c.no) + ": " + n + " with no current context; skipped");
    incomplete(n + " with no current context");
    return;
  }
  if (c.flags & trace::kFake && n == "glViewport") {
    // apitrace records the drawable's size this way after a context is made current.
    int w = int(c.arg(2).toSInt()), h = int(c.arg(3).toSInt());
    if (w > 0 && h > 0 && w <= 16384 && h <= 16384) {
      Drawable& d = drawables_[currentDrawable_];
      if (!bound_ || d.width != w || d.height != h) bindDrawable(w, h);
    }
  }
  if (!bound_) {
    // No size yet: glretrace's first guess, a 32x32 drawable.
    bindDrawable(32, 32);
    if (!bound_) return;
  }
  // A client pointer the trace recorded only as an address: the data comes with a later fake
  // call of the same function (apitrace records user arrays at the draw) or is lost.
  for (size_t i = 0; i < c.args.size() && i < e.info.size(); ++i) {
    const trace::Value& v = c.args[i].machine();
    if (!e.info[i].pointer || e.info[i].output || v.type != trace::Type::Opaque) continue;
    bool offset = (isArrayPointer(n) && arrayBuffer_) ||
                  (startsWith(n, "glDraw") && n.find("Elements") != std::string::npos && elementBuffer_) ||
                  (startsWith(n, "glMultiDraw") && elementBuffer_) ||
                  ((startsWith(n, "glTex") || startsWith(n, "glCompressedTex") || n == "glDrawPixels" ||
                    n == "glBitmap" || n == "glPolygonStipple") && unpackBuffer_);
    if (offset) continue;
    if (!isArrayPointer(n)) {
      warnOnce("pointer:" + n, "call " + std::to_string(c.no) + ": " + n +
                                   ": the trace holds only the address of its client memory; skipped");
      incomplete(n + " with unrecorded client memory");
    }
    return;
  }
  Proc p = proc(e);
  if (!p) {
    warnOnce("missing:" + n, "call " + std::to_string(c.no) + ": " + lib_.name + " has no " + n + "; skipped");
    incomplete(n + " missing");
    return;
  }
  if (lib_.implemented && !lib_.implemented(e.name)) {
    warnOnce("unimplemented:" + n, "call " + std::to_string(c.no) + ": " + n + " is not implemented by " + lib_.name +
                                       "'s library");
    incomplete(n + " not implemented");
  }
  if (o_.beforeCall && !o_.beforeCall(c)) return;

  Invocation inv(c, e, *this, isArrayPointer(n));
  if (intoPackBuffer) inv.outputsAreOffsets();  // the traced pointer is an offset into the buffer
  e.thunk(p, inv);
  if (o_.afterCall) o_.afterCall(c);

  // Names the library chose for the trace's names, and the state the conversions need.
  if (startsWith(n, "glGen") && n != "glGenLists" && n != "glGenerateMipmap" && n != "glGenerateMipmapEXT") {
    for (size_t i = 0; i < e.info.size(); ++i) {
      if (!e.info[i].output || e.info[i].kind == NameKind::None || !inv.output(i)) continue;
      const trace::Value& traced = c.arg(i);
      auto* made = reinterpret_cast<const GLuint*>(inv.output(i));
      for (size_t k = 0; k < traced.items.size() && k < (64u << 10) / 4; ++k)
        names_[e.info[i].kind][traced.items[k].toUInt()] = made[k];
    }
  } else if (n == "glGenLists" && inv.hasReturn) {
    uint64_t range = c.arg(0).toUInt(), traced = c.ret.toUInt();
    for (uint64_t k = 0; k < range && k < (1u << 20); ++k) names_[NameKind::List][traced + k] = inv.returnValue + k;
  } else if ((n == "glCreateProgram" || n == "glCreateShader" || n == "glCreateProgramObjectARB" ||
              n == "glCreateShaderObjectARB") && inv.hasReturn) {
    names_[NameKind::Handle][c.ret.toUInt()] = uint32_t(inv.returnValue);
  } else if ((n == "glGetUniformLocation" || n == "glGetUniformLocationARB") && inv.hasReturn) {
    uniforms_[{c.arg(0).toUInt(), c.ret.toUInt()}] = uint32_t(inv.returnValue);
  } else if (n == "glUseProgram" || n == "glUseProgramObjectARB") {
    currentProgram_ = c.arg(0).toUInt();
  } else if (n == "glBindBuffer" || n == "glBindBufferARB") {
    GLuint b = GLuint(mapName(NameKind::Buffer, c.arg(1).toUInt()));
    switch (c.arg(0).toUInt()) {
      case GL_ARRAY_BUFFER: arrayBuffer_ = b; break;
      case GL_ELEMENT_ARRAY_BUFFER: elementBuffer_ = b; break;
      case GL_PIXEL_UNPACK_BUFFER: unpackBuffer_ = b; break;
      case GL_PIXEL_PACK_BUFFER: packBuffer_ = b; break;
    }
  } else if (n == "glClientActiveTexture" || n == "glClientActiveTextureARB") {
    clientTexture_ = GLenum(c.arg(0).toUInt());
  }
}

void Replayer::process(const trace::Call& c) {
  const std::string& n = c.name();
  if (startsWith(n, "OSMesa")) {
    osmesa(c);
    return;
  }
  if (startsWith(n, "glX") || startsWith(n, "egl") || startsWith(n, "wgl") || startsWith(n, "CGL")) {
    windowSystem(c);
    return;
  }
  if (const Entry* e = findEntry(n)) {
    glCall(c, *e);
    return;
  }
  if (startsWith(n, "gl")) {
    warnOnce("beyond:" + n, "call " + std::to_string(c.no) + ": " + n +
                                " is beyond OpenGL 2.1 and the extensions vgpu offers; skipped");
    incomplete(n + " beyond GL 2.1");
    return;
  }
  warnOnce("unknown:" + n, "call " + std::to_string(c.no) + ": warning: unknown function " + n + "; skipped");
}

void Replayer::progress(bool last) {
  if (!progressBar_) return;
  double p = reader_.progress();
  if (!last && p - lastProgress_ < 0.005) return;
  lastProgress_ = p;
  int filled = int(p * 30);
  fprintf(stderr, "\r[%.*s%*s] %3d%%  frame %d  call %u", filled, "##############################", 30 - filled, "",
          int(p * 100), frame_, result_.calls);
  if (last) fputs("\r\033[K", stderr);
  fflush(stderr);
}

Result Replayer::run(const std::string& path) {
  auto start = std::chrono::steady_clock::now();
  progressBar_ = o_.progress == 1 || (o_.progress < 0 && isatty(2));
  createContextExt_ = reinterpret_cast<CreateContextExt>(lib_.lookup("OSMesaCreateContextExt"));
  makeCurrent_ = reinterpret_cast<MakeCurrent>(lib_.lookup("OSMesaMakeCurrent"));
  destroyContext_ = reinterpret_cast<DestroyContext>(lib_.lookup("OSMesaDestroyContext"));
  if (!createContextExt_ || !makeCurrent_) {
    result_.error = lib_.name + ": the library has no OSMesaCreateContextExt/OSMesaMakeCurrent";
    return result_;
  }
  if (!reader_.open(path)) {
    result_.error = reader_.error();
    return result_;
  }
  trace::Call c;
  unsigned lastNo = 0;
  while (!stop_ && reader_.next(c)) {
    ++result_.calls;
    if (c.no > o_.lastCall) break;
    lastNo = c.no;
    process(c);
    if ((result_.calls & 255) == 0) progress(false);
  }
  // A program that never swaps (OSMesa): what it drew by the end is its one frame.
  if (!stop_ && reader_.error().empty() && o_.lastCall == ~0u && bound_ && frame_ == 0 && result_.calls) {
    trace::Call end;
    end.no = lastNo;
    endFrame(end);
  }
  progress(true);
  if (result_.error.empty()) result_.error = reader_.error();
  for (auto& [name, ctx] : contexts_)
    if (destroyContext_) destroyContext_(ctx.handle);
  contexts_.clear();
  result_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start - startSkew_).count();
  return result_;
}

}  // namespace

Result replay(const std::string& path, Library& lib, const Options& options, std::ostream& log) {
  Replayer r(lib, options, log);
  return r.run(path);
}

bool parseFrameRange(const std::string& text, int* first, int* last) {
  int a = 0, b = -1;
  char dash = 0;
  int consumed = 0;
  if (sscanf(text.c_str(), "%d%n", &a, &consumed) != 1 || a < 0) return false;
  std::string rest = text.substr(consumed);
  if (rest.empty()) {
    b = a;
  } else if (rest == "-") {
    b = -1;
  } else if (sscanf(rest.c_str(), "%c%d%n", &dash, &b, &consumed) == 2 && dash == '-' &&
             size_t(consumed) == rest.size() && b >= a) {
  } else {
    return false;
  }
  *first = a;
  *last = b;
  return true;
}

}  // namespace vgpu::replay
