// The OSMesa API of <GL/osmesa.h> over vgpu's device: contexts, the caller's buffer, pixel
// store, queries and the function lookup.
#include <GL/osmesa.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>

#include "context.h"
#include "context/context.h"
#include "vgpu/gl.h"

namespace vgpu::gl {
namespace {

constexpr GLint kMaxSize = 16384;  // OSMESA_MAX_WIDTH / OSMESA_MAX_HEIGHT (GL_MAX_VIEWPORT_DIMS)

thread_local Context* tCurrent = nullptr;

bool isFormat(GLenum f) {
  return f == OSMESA_RGBA || f == OSMESA_BGRA || f == OSMESA_ARGB || f == OSMESA_RGB || f == OSMESA_BGR ||
         f == OSMESA_RGB_565;
}

// Bytes per pixel of a (format, type) pair the library accepts, 0 for the others (as Mesa:
// 8-bit for every format, 16-bit and float for RGBA, RGB_565 with GL_UNSIGNED_SHORT_5_6_5).
size_t pixelBytes(GLenum format, GLenum type) {
  if (format == OSMESA_RGB_565) return type == GL_UNSIGNED_SHORT_5_6_5 ? 2 : 0;
  const size_t channels = format == OSMESA_RGB || format == OSMESA_BGR ? 3 : 4;
  if (type == GL_UNSIGNED_BYTE) return channels;
  if (format != OSMESA_RGBA) return 0;
  if (type == GL_UNSIGNED_SHORT) return 8;
  if (type == GL_FLOAT) return 16;
  return 0;
}

// Whether [p, p + size) is mapped memory: a read through the kernel fails with EFAULT instead of
// faulting, so a buffer smaller than its claimed size is refused instead of crashing the program.
bool readable(const void* p, size_t size) {
  if (size == 0) return true;
  const long page = sysconf(_SC_PAGESIZE);
  uint8_t byte;
  const uintptr_t begin = reinterpret_cast<uintptr_t>(p), end = begin + size;
  for (uintptr_t a = begin; a < end; a = (a / uintptr_t(page) + 1) * uintptr_t(page)) {
    iovec local{&byte, 1}, remote{reinterpret_cast<void*>(a), 1};
    if (process_vm_readv(getpid(), &local, 1, &remote, 1, 0) != 1) return errno == ENOSYS || errno == EPERM;
  }
  iovec local{&byte, 1}, remote{reinterpret_cast<void*>(end - 1), 1};
  if (process_vm_readv(getpid(), &local, 1, &remote, 1, 0) != 1) return errno == ENOSYS || errno == EPERM;
  return true;
}

// The program's pack state set aside while the library reads the device for itself (tightly
// packed rows), put back when it is done.
class TightPack {
 public:
  explicit TightPack(GLApi& gl) : gl_(gl) {
    for (size_t i = 0; i < kNames.size(); ++i) {
      gl_.GetIntegerv(kNames[i], &saved_[i]);
      gl_.PixelStorei(kNames[i], kNames[i] == GL_PACK_ALIGNMENT ? 1 : 0);
    }
  }
  ~TightPack() {
    for (size_t i = 0; i < kNames.size(); ++i) gl_.PixelStorei(kNames[i], saved_[i]);
  }

 private:
  static constexpr std::array<GLenum, 4> kNames = {GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS,
                                                   GL_PACK_SKIP_PIXELS};
  GLApi& gl_;
  std::array<GLint, 4> saved_{};
};

// The share group of `c`'s device, held while the library works on it outside a GL call.
std::unique_lock<std::recursive_mutex> lockObjects(Context* c) {
  if (!c || !c->device) return {};
  return std::unique_lock(static_cast<ctx::Context*>(c->device.get())->objectsMutex());
}

Context* create(GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits, OSMesaContext sharelist) {
  if (!isFormat(format)) return nullptr;
  if (depthBits < 0 || stencilBits < 0 || accumBits < 0) return nullptr;
  std::unique_ptr<Context> c;
  Context* share = reinterpret_cast<Context*>(sharelist);
  if (share && !share->device) return nullptr;
  try {
    c = std::make_unique<Context>();
    ContextOptions options;
    options.glPixelStoreDefaults = true;  // GL_PACK_ALIGNMENT and GL_UNPACK_ALIGNMENT start at 4
    // The new context joins `sharelist`'s share group: its textures, buffers, display lists,
    // shaders and programs, and renderbuffers.
    options.shareObjectsWith = share ? share->device.get() : nullptr;
    std::unique_lock<std::recursive_mutex> group = lockObjects(share);
    c->device = createContext(options);
  } catch (const std::exception&) {
    return nullptr;  // out of memory or threads: no context
  }
  c->format = format;
  c->depthBits = depthBits > 0 ? 24 : 0;
  c->stencilBits = stencilBits > 0 ? 8 : 0;
  c->accumBits = accumBits;
  if (!c->device) return nullptr;
  return c.release();
}

}  // namespace

Context* current() { return tCurrent; }

std::recursive_mutex* currentObjectsMutex() {
  if (!tCurrent || !tCurrent->device) return nullptr;
  return &static_cast<ctx::Context*>(tCurrent->device.get())->objectsMutex();
}

GLApi* device() { return tCurrent ? tCurrent->device.get() : nullptr; }

ctx::Context* vgpuContext() { return tCurrent ? static_cast<ctx::Context*>(tCurrent->device.get()) : nullptr; }

void recordError(GLenum error) {
  if (tCurrent && !tCurrent->error) tCurrent->error = error;
}

void makeCurrent(Context* c) { tCurrent = c; }

void Context::writeBack() {
  if (!buffer || !device) return;
  std::unique_lock<std::recursive_mutex> group = lockObjects(this);
  const size_t bpp = pixelBytes(format, type);
  const size_t stride = size_t(rowLength > 0 ? rowLength : width) * bpp;
  const size_t n = size_t(width) * size_t(height);
  GLenum pending = device->GetError();  // ReadPixels must not lose an error the program has not read
  TightPack tight(*device);
  auto* out = static_cast<uint8_t*>(buffer);
  auto rowOf = [&](int y) { return out + stride * size_t(yUp ? y : height - 1 - y); };
  if (type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT_5_6_5) {
    std::vector<uint8_t> rgba(n * 4);
    device->ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    for (int y = 0; y < height; ++y) {
      uint8_t* row = rowOf(y);
      const uint8_t* src = &rgba[size_t(y) * size_t(width) * 4];
      for (int x = 0; x < width; ++x, src += 4) {
        const uint8_t r = src[0], g = src[1], b = src[2], a = src[3];
        switch (format) {
          case OSMESA_RGBA: std::memcpy(row + x * 4, src, 4); break;
          case OSMESA_BGRA: row[x * 4] = b, row[x * 4 + 1] = g, row[x * 4 + 2] = r, row[x * 4 + 3] = a; break;
          case OSMESA_ARGB: row[x * 4] = a, row[x * 4 + 1] = r, row[x * 4 + 2] = g, row[x * 4 + 3] = b; break;
          case OSMESA_RGB: row[x * 3] = r, row[x * 3 + 1] = g, row[x * 3 + 2] = b; break;
          case OSMESA_BGR: row[x * 3] = b, row[x * 3 + 1] = g, row[x * 3 + 2] = r; break;
          case OSMESA_RGB_565: {
            // 8-bit to 5/6-bit with rounding, as Mesa's B5G6R5 packing.
            const uint16_t v = uint16_t(((r * 31 + 127) / 255) << 11 | ((g * 63 + 127) / 255) << 5 |
                                        ((b * 31 + 127) / 255));
            std::memcpy(row + x * 2, &v, 2);
            break;
          }
          default: break;
        }
      }
    }
  } else {
    std::vector<float> rgba(n * 4);
    device->ReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
    for (int y = 0; y < height; ++y) {
      uint8_t* row = rowOf(y);
      const float* src = &rgba[size_t(y) * size_t(width) * 4];
      for (int x = 0; x < width * 4; ++x) {
        float v = src[x];
        if (clampColor || type == GL_UNSIGNED_SHORT) v = std::clamp(v, 0.0f, 1.0f);
        if (type == GL_FLOAT) {
          std::memcpy(row + size_t(x) * 4, &v, 4);
        } else {
          const uint16_t s = uint16_t(std::lround(v * 65535.0f));
          std::memcpy(row + size_t(x) * 2, &s, 2);
        }
      }
    }
  }
  device->GetError();
  if (pending) device->GetError(), recordError(pending);
}

}  // namespace vgpu::gl

using vgpu::gl::Context;

namespace {

OSMesaContext handle(Context* c) { return reinterpret_cast<OSMesaContext>(c); }
Context* context(OSMesaContext c) { return reinterpret_cast<Context*>(c); }

}  // namespace

extern "C" {

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist) {
  return handle(vgpu::gl::create(format, 24, 8, 0, sharelist));
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                                      GLint accumBits, OSMesaContext sharelist) {
  return handle(vgpu::gl::create(format, depthBits, stencilBits, accumBits, sharelist));
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int* attribList, OSMesaContext sharelist) {
  GLenum format = OSMESA_RGBA;
  GLint depth = 0, stencil = 0, accum = 0, major = 1, minor = 0;
  bool core = false;
  for (int i = 0; attribList && attribList[i]; i += 2) {
    const int value = attribList[i + 1];
    switch (attribList[i]) {
      case OSMESA_FORMAT: format = GLenum(value); break;
      case OSMESA_DEPTH_BITS: depth = value; break;
      case OSMESA_STENCIL_BITS: stencil = value; break;
      case OSMESA_ACCUM_BITS: accum = value; break;
      case OSMESA_PROFILE:
        if (value == OSMESA_CORE_PROFILE) core = true;
        else if (value != OSMESA_COMPAT_PROFILE) return nullptr;
        break;
      case OSMESA_CONTEXT_MAJOR_VERSION: major = value; break;
      case OSMESA_CONTEXT_MINOR_VERSION: minor = value; break;
      default: return nullptr;
    }
  }
  // vgpu is OpenGL 2.1 compatibility: a core profile or a later version cannot be given.
  if (core || major < 1 || minor < 0 || major > 2 || (major == 2 && minor > 1)) return nullptr;
  return handle(vgpu::gl::create(format, depth, stencil, accum, sharelist));
}

GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx) {
  Context* c = context(ctx);
  if (!c) return;
  if (vgpu::gl::current() == c) vgpu::gl::makeCurrent(nullptr);
  // The group outlives the lock: it goes with its last context.
  std::shared_ptr<vgpu::ctx::SharedObjects> group =
      c->device ? static_cast<vgpu::ctx::Context*>(c->device.get())->shareGroup() : nullptr;
  std::unique_lock<std::recursive_mutex> lock = group ? std::unique_lock(group->mutex) : std::unique_lock<std::recursive_mutex>();
  delete c;
}

static GLboolean makeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width, GLsizei height) {
  Context* c = context(ctx);
  if (!c && !buffer) {  // release the thread's context
    if (Context* old = vgpu::gl::current()) old->writeBack();
    vgpu::gl::makeCurrent(nullptr);
    return GL_TRUE;
  }
  if (!c || !buffer || width < 1 || height < 1 || width > vgpu::gl::kMaxSize || height > vgpu::gl::kMaxSize)
    return GL_FALSE;
  const size_t bpp = vgpu::gl::pixelBytes(c->format, type);
  if (!bpp) return GL_FALSE;
  const size_t rowPixels = size_t(std::max<GLint>(c->rowLength, width));
  if (!vgpu::gl::readable(buffer, rowPixels * bpp * size_t(height - 1) + size_t(width) * bpp)) return GL_FALSE;

  Context* old = vgpu::gl::current();
  if (old && old != c) old->writeBack();
  const bool floatColor = type == GL_FLOAT || type == GL_UNSIGNED_SHORT;
  std::unique_lock<std::recursive_mutex> group = vgpu::gl::lockObjects(c);
  if (c->width != width || c->height != height || c->floatFramebuffer != floatColor) {
    GLint viewport[4], scissor[4];
    c->device->GetIntegerv(GL_VIEWPORT, viewport);
    c->device->GetIntegerv(GL_SCISSOR_BOX, scissor);
    c->device->createFramebuffer(width, height, floatColor);
    if (c->viewportSet) {  // GL sets the viewport when a context is first made current only
      c->device->Viewport(viewport[0], viewport[1], viewport[2], viewport[3]);
      c->device->Scissor(scissor[0], scissor[1], scissor[2], scissor[3]);
    }
    c->floatFramebuffer = floatColor;
  }
  c->viewportSet = true;
  c->buffer = buffer;
  c->type = type;
  c->width = width;
  c->height = height;
  vgpu::gl::makeCurrent(c);
  return GL_TRUE;
}

GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width,
                                             GLsizei height) {
  try {
    return makeCurrent(ctx, buffer, type, width, height);
  } catch (const std::exception&) {
    return GL_FALSE;  // a framebuffer of that size could not be allocated
  }
}

GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) { return handle(vgpu::gl::current()); }

GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value) {
  Context* c = vgpu::gl::current();
  if (!c) return;
  switch (pname) {
    case OSMESA_ROW_LENGTH:
      if (value < 0) return vgpu::gl::recordError(GL_INVALID_VALUE);
      c->rowLength = value;
      return;
    case OSMESA_Y_UP: c->yUp = value != 0; return;
    default: vgpu::gl::recordError(GL_INVALID_ENUM);
  }
}

GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint* value) {
  if (!value) return;
  Context* c = vgpu::gl::current();
  switch (pname) {
    case OSMESA_WIDTH: *value = c ? c->width : 0; return;
    case OSMESA_HEIGHT: *value = c ? c->height : 0; return;
    case OSMESA_FORMAT: *value = c ? GLint(c->format) : 0; return;
    case OSMESA_TYPE: *value = c ? GLint(c->type) : 0; return;
    case OSMESA_ROW_LENGTH: *value = c ? c->rowLength : 0; return;
    case OSMESA_Y_UP: *value = c ? c->yUp : 0; return;
    case OSMESA_MAX_WIDTH: case OSMESA_MAX_HEIGHT: *value = vgpu::gl::kMaxSize; return;
    default: vgpu::gl::recordError(GL_INVALID_ENUM);
  }
}

GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext ctx, GLint* width, GLint* height,
                                                GLint* bytesPerValue, void** buffer) {
  Context* c = context(ctx);
  auto none = [&] {
    if (width) *width = 0;
    if (height) *height = 0;
    if (bytesPerValue) *bytesPerValue = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  };
  if (!c || !c->buffer || c->depthBits == 0) return none();
  // A copy of the device's depth and stencil in the layout of Mesa's Z24_UNORM_S8_UINT: depth in
  // the low 24 bits, stencil in the high 8, rows bottom to top.
  const size_t n = size_t(c->width) * size_t(c->height);
  std::unique_lock<std::recursive_mutex> group = vgpu::gl::lockObjects(c);
  std::vector<float> depth(n);
  std::vector<uint8_t> stencil(n);
  GLenum pending = c->device->GetError();
  vgpu::gl::TightPack tight(*c->device);
  c->device->ReadPixels(0, 0, c->width, c->height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  c->device->ReadPixels(0, 0, c->width, c->height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil.data());
  c->device->GetError();
  if (pending && c == vgpu::gl::current()) vgpu::gl::recordError(pending);
  c->depthCopy.resize(n);
  for (size_t i = 0; i < n; ++i)
    c->depthCopy[i] = uint32_t(std::lround(std::clamp(depth[i], 0.0f, 1.0f) * 16777215.0)) |
                      (c->stencilBits ? uint32_t(stencil[i]) << 24 : 0);
  if (width) *width = c->width;
  if (height) *height = c->height;
  if (bytesPerValue) *bytesPerValue = 4;
  if (buffer) *buffer = c->depthCopy.data();
  return GL_TRUE;
}

GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext ctx, GLint* width, GLint* height, GLint* format,
                                                void** buffer) {
  Context* c = context(ctx);
  if (!c || !c->buffer) {
    if (width) *width = 0;
    if (height) *height = 0;
    if (format) *format = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  }
  if (width) *width = c->width;
  if (height) *height = c->height;
  if (format) *format = GLint(c->format);
  if (buffer) *buffer = c->buffer;
  return GL_TRUE;
}

GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean enable) {
  if (Context* c = vgpu::gl::current()) c->clampColor = enable != 0;
}

GLAPI void GLAPIENTRY OSMesaPostprocess(OSMesaContext, const char* filter, unsigned enableValue) {
  // Gallium's post-process filters (pp_*) belong to Mesa; vgpu has none to enable.
  if (enableValue)
    std::fprintf(stderr, "vgpu: OSMesaPostprocess: no post-process filter '%s' in vgpu\n", filter ? filter : "");
}

GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* funcName);

}  // extern "C"

namespace {

struct OSMesaEntry {
  const char* name;
  OSMESAproc proc;
};

const OSMesaEntry kOSMesaFunctions[] = {
    {"OSMesaColorClamp", reinterpret_cast<OSMESAproc>(&OSMesaColorClamp)},
    {"OSMesaCreateContext", reinterpret_cast<OSMESAproc>(&OSMesaCreateContext)},
    {"OSMesaCreateContextAttribs", reinterpret_cast<OSMESAproc>(&OSMesaCreateContextAttribs)},
    {"OSMesaCreateContextExt", reinterpret_cast<OSMESAproc>(&OSMesaCreateContextExt)},
    {"OSMesaDestroyContext", reinterpret_cast<OSMESAproc>(&OSMesaDestroyContext)},
    {"OSMesaGetColorBuffer", reinterpret_cast<OSMESAproc>(&OSMesaGetColorBuffer)},
    {"OSMesaGetCurrentContext", reinterpret_cast<OSMESAproc>(&OSMesaGetCurrentContext)},
    {"OSMesaGetDepthBuffer", reinterpret_cast<OSMESAproc>(&OSMesaGetDepthBuffer)},
    {"OSMesaGetIntegerv", reinterpret_cast<OSMESAproc>(&OSMesaGetIntegerv)},
    {"OSMesaGetProcAddress", reinterpret_cast<OSMESAproc>(&OSMesaGetProcAddress)},
    {"OSMesaMakeCurrent", reinterpret_cast<OSMESAproc>(&OSMesaMakeCurrent)},
    {"OSMesaPixelStore", reinterpret_cast<OSMESAproc>(&OSMesaPixelStore)},
    {"OSMesaPostprocess", reinterpret_cast<OSMESAproc>(&OSMesaPostprocess)},
};

}  // namespace

extern "C" GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* funcName) {
  if (!funcName) return nullptr;
  for (const OSMesaEntry& e : kOSMesaFunctions)
    if (std::strcmp(e.name, funcName) == 0) return e.proc;
  return reinterpret_cast<OSMESAproc>(vgpu::gl::lookup(funcName));
}
