// libFuzzer target: the GL library's C API as a program calls it. The input is a sequence of
// calls, each a 16-bit index into the library's table (gl/src/gl_table.inc) followed by its
// arguments, decoded by their C types: GLenum-sized values mostly from the GL headers' enum
// values, sizes and counts small (-2..70, so that a call never asks for more client memory
// than the fuzzer's arena holds), floats as raw bits (NaN and infinities included), pointers
// into a zeroed 32 MiB arena or null. The calls run on an OSMesa context of 16x16 pixels.
//
// Left out: the calls whose memory safety the caller alone promises beyond their arguments
// (client vertex arrays, kept and read at draw time; glMultiDraw*'s count arrays; feedback and
// selection buffers). glShaderSource gets NUL-terminated strings.
#include <GL/osmesa.h>

#include <cstdint>
#include <cstring>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "api.h"

namespace {

constexpr GLenum kEnums[] = {
#include "gl_enums.inc"
};

constexpr size_t kArena = size_t(32) << 20;

class Input {
 public:
  Input(const uint8_t* data, size_t size) : p_(data), end_(data + size) {}
  bool empty() const { return p_ >= end_; }
  template <class T>
  T raw() {
    T v{};
    const size_t n = std::min(sizeof(T), size_t(end_ - p_));
    std::memcpy(&v, p_, n);
    p_ += n;
    return v;
  }

 private:
  const uint8_t* p_;
  const uint8_t* end_;
};

struct Arena {
  std::vector<uint8_t> bytes = std::vector<uint8_t>(kArena, 0);
  std::vector<const char*> strings;  // glShaderSource's
  void reset() {
    std::memset(bytes.data(), 0, 1 << 16);  // what a call may have written near the start
  }
};

Arena& arena() {
  static Arena a;
  return a;
}

template <class T>
T value(Input& in) {
  if constexpr (std::is_pointer_v<T>) {
    using Pointee = std::remove_cv_t<std::remove_pointer_t<T>>;
    const uint16_t choice = in.raw<uint16_t>();
    if ((choice & 7) == 0) return nullptr;
    if constexpr (std::is_pointer_v<Pointee> &&
                  std::is_same_v<std::remove_cv_t<std::remove_pointer_t<Pointee>>, GLchar>) {
      // An array of pointers: NUL-terminated strings from the input, in the arena.
      Arena& a = arena();
      a.strings.clear();
      size_t at = 1 << 20;
      for (int s = 0; s < 72; ++s) {  // one for every count a call can be given
        const uint8_t n = s < 4 ? in.raw<uint8_t>() & 63 : 0;
        char* text = reinterpret_cast<char*>(&a.bytes[at]);
        for (uint8_t i = 0; i < n; ++i) text[i] = char(in.raw<uint8_t>());
        text[n] = '\0';
        a.strings.push_back(text);
        at += 128;
      }
      return const_cast<T>(a.strings.data());
    } else {
      return reinterpret_cast<T>(&arena().bytes[size_t((choice >> 3) & 511) * 8]);  // aligned as GL requires
    }
  } else if constexpr (std::is_floating_point_v<T>) {
    return in.raw<T>();
  } else if constexpr (std::is_same_v<T, GLenum>) {  // also GLuint and GLbitfield
    const uint8_t kind = in.raw<uint8_t>() & 3;
    if (kind == 0) return GLenum(in.raw<uint8_t>() % 71);
    if (kind == 3) return in.raw<GLenum>();
    return kEnums[in.raw<uint16_t>() % (sizeof kEnums / sizeof kEnums[0])];
  } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T> && sizeof(T) >= 4) {
    return T(int(in.raw<uint8_t>() % 73) - 2);  // GLint, GLsizei, GLintptr, GLsizeiptr
  } else {
    return in.raw<T>();  // bytes and shorts as they come
  }
}

template <class R, class... A>
void call(Input& in, R (*f)(A...)) {
  std::tuple<A...> args{value<A>(in)...};  // braces: the arguments are read in order
  std::apply(f, args);
}

using Caller = void (*)(Input&);

struct Entry {
  const char* name;
  Caller caller;
};

// glShaderSource with lengths from the arena would read as far as they say: null lengths
// (NUL-terminated strings) instead. The two overloads match its two signatures (the ARB one's
// strings are not const); every other function is called as its types say.
template <class R, class... A>
void dispatch(Input& in, R (*f)(A...)) {
  call(in, f);
}
void dispatch(Input& in, void (*f)(GLuint, GLsizei, const GLchar* const*, const GLint*)) {
  const auto shader = value<GLuint>(in);
  const auto count = value<GLsizei>(in);
  f(shader, count, value<const GLchar* const*>(in), nullptr);
}
void dispatch(Input& in, void (*f)(GLuint, GLsizei, const GLchar**, const GLint*)) {
  const auto shader = value<GLuint>(in);
  const auto count = value<GLsizei>(in);
  f(shader, count, const_cast<const GLchar**>(value<const GLchar* const*>(in)), nullptr);
}

const Entry kEntries[] = {
#define VGPU_GL_FUNCTION(ret, name, params, args) {#name, [](Input& in) { dispatch(in, &vgpu_guarded_##name); }},
#define VGPU_GL_ALIAS(ret, name, params, args, target) VGPU_GL_FUNCTION(ret, name, params, args)
#include "gl_table.inc"
#undef VGPU_GL_FUNCTION
#undef VGPU_GL_ALIAS
};

bool leftOut(std::string_view name) {
  if (name.find("Pointer") != std::string_view::npos && name.rfind("glGet", 0) != 0) return true;  // client arrays
  for (std::string_view n : {"glInterleavedArrays", "glMultiDrawArrays", "glMultiDrawElements", "glFeedbackBuffer",
                             "glSelectBuffer"})
    if (name.rfind(n, 0) == 0) return true;
  return false;
}

std::vector<const Entry*> entries() {
  std::vector<const Entry*> e;
  for (const Entry& x : kEntries)
    if (!leftOut(x.name)) e.push_back(&x);
  return e;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::vector<const Entry*> table = entries();
  static uint8_t pixels[16 * 16 * 4];
  arena().reset();
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 16, 16)) __builtin_trap();
  Input in(data, size);
  for (int n = 0; n < 256 && !in.empty(); ++n) table[in.raw<uint16_t>() % table.size()]->caller(in);
  vgpu_guarded_glFinish();
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return 0;
}
