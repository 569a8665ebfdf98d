// Calling a GL entry point with a trace call's values: one row per function of the GL library's
// table (gl/src/gl_table.inc), each with a thunk that converts every value to the C type of its
// parameter, and what each parameter means for the replay (an object name to map, an output).
#pragma once

#include <vgpu/replay.h>
#include <vgpu/trace.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vgpu::replay {

// The object namespaces a replay maps from the trace's names to the library's.
enum class NameKind : uint8_t { None, Texture, Buffer, Handle, List, Query, Framebuffer, Renderbuffer, Uniform };

struct Param {
  std::string name;
  std::string type;  // the C type as the table writes it ("const GLfloat *")
  NameKind kind = NameKind::None;
  bool pointer = false;
  bool output = false;  // a non-const pointer: the GL writes through it
};

class Invocation;
using Thunk = void (*)(Proc, Invocation&);

struct Entry {
  const char* name;
  const char* params;  // "(GLenum target, GLuint texture)"
  Thunk thunk;
  std::vector<Param> info;  // parsed from `params`
  bool returnsValue = false;
};

// The row for a GL function, or null when the table has none.
const Entry* findEntry(const std::string& name);

// What the conversions need from the replay.
class Mapper {
 public:
  virtual ~Mapper() = default;
  virtual uint64_t mapName(NameKind kind, uint64_t traceName) = 0;
  // Stable storage for a client array the GL keeps a pointer to until a later draw.
  virtual const void* persist(const trace::Call& call, size_t arg, const std::string& bytes) = 0;
};

// One call's conversion state: the temporary arrays its pointers point into, its outputs and
// its return value. Lives for the duration of the call.
class Invocation {
 public:
  Invocation(const trace::Call& call, const Entry& entry, Mapper& mapper, bool persistArrays)
      : call_(call), entry_(entry), mapper_(mapper), persist_(persistArrays) {}

  template <class T>
  T get(size_t i);
  template <class T>
  void setReturn(T v) {
    hasReturn = true;
    if constexpr (std::is_pointer_v<T>) returnValue = reinterpret_cast<uintptr_t>(v);
    else returnValue = uint64_t(int64_t(v));
  }

  // Output pointers are the traced values (offsets into a bound pixel pack buffer), not buffers.
  void outputsAreOffsets() { outputsAreOffsets_ = true; }
  // The buffer an output parameter pointed to (null when it had none).
  const uint8_t* output(size_t i) const { return i < outputs_.size() && outputs_[i] ? outputs_[i]->data() : nullptr; }
  bool hasReturn = false;
  uint64_t returnValue = 0;

 private:
  const void* input(size_t i, const trace::Value& v, size_t elementSize, bool floatElements, bool pointerElements);
  void* outputBuffer(size_t i);
  uint64_t integer(size_t i, const trace::Value& v);

  const trace::Call& call_;
  const Entry& entry_;
  Mapper& mapper_;
  bool persist_;
  bool outputsAreOffsets_ = false;
  std::vector<std::unique_ptr<std::vector<uint8_t>>> temps_;
  std::vector<std::unique_ptr<std::vector<uint8_t>>> outputs_;
};

template <class T>
T Invocation::get(size_t i) {
  const trace::Value& v = call_.arg(i);
  if constexpr (std::is_floating_point_v<T>) {
    return T(v.toDouble());
  } else if constexpr (std::is_integral_v<T>) {
    return T(integer(i, v));
  } else {
    static_assert(std::is_pointer_v<T>);
    using U = std::remove_pointer_t<T>;
    if constexpr (std::is_const_v<U>) {
      using E = std::remove_const_t<U>;
      constexpr bool isVoid = std::is_void_v<E>;
      constexpr size_t size = isVoid ? 0 : sizeof(std::conditional_t<isVoid, char, E>);
      return reinterpret_cast<T>(input(i, v, size, std::is_floating_point_v<E>, std::is_pointer_v<E>));
    } else {
      return reinterpret_cast<T>(outputBuffer(i));
    }
  }
}

template <class F>
struct Caller;
template <class R, class... A>
struct Caller<R(A...)> {
  static void thunk(Proc p, Invocation& inv) { run(p, inv, std::index_sequence_for<A...>{}); }
  template <size_t... I>
  static void run(Proc p, Invocation& inv, std::index_sequence<I...>) {
    auto fn = reinterpret_cast<R (*)(A...)>(p);
    // Braced initialization converts the arguments left to right.
    std::tuple<A...> args{inv.get<A>(I)...};
    if constexpr (std::is_void_v<R>) std::apply(fn, args);
    else inv.setReturn(std::apply(fn, args));
  }
};
template <class R, class... A>
constexpr bool returnsValue(R (*)(A...)) {
  return !std::is_void_v<R>;
}

}  // namespace vgpu::replay
