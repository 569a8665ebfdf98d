// The capturing library's machinery: each exported GL or OSMesa function forwards to vgpu's real
// library (loaded from VGPU_CAPTURE_LIBRARY) and writes the call, its arguments and its result
// to the trace VGPU_CAPTURE_FILE names, in apitrace's format.
#pragma once

#include <vgpu/trace.h>

#include <cstdint>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

namespace vgpu::capture {

using Proc = void (*)();

// The real library's entry point `name` (null when it has none).
Proc real(const char* name);

// What a parameter holds, from its name and C type in the table.
struct ParamInfo {
  std::string name, type;
  bool string = false;   // const GLchar *: a NUL-terminated string
  bool pointer = false;
  bool output = false;
  bool isFloat = false;  // the pointee (pointer) or the value is float/double
  size_t elementSize = 0;
};

struct Signature {
  const trace::FunctionSig* sig = nullptr;
  std::string name;
  std::vector<ParamInfo> params;
};

// The trace being written (opened on first use), and the lock every call holds while it writes.
trace::Writer* writer();
std::mutex& lock();
Signature makeSignature(const char* name, const char* params);

// How many elements a pointer parameter points to, from the function and its other arguments
// (0 when not known: the pointer is recorded as an address, as apitrace does for what it
// cannot size).
size_t elementCount(const Signature& s, size_t param, const std::vector<trace::Value>& args);

template <class T>
trace::Value scalar(T v) {
  if constexpr (std::is_floating_point_v<T>) return trace::Value::real(v);
  else if constexpr (std::is_signed_v<T>) return trace::Value::sint(int64_t(v));
  else return trace::Value::uint(uint64_t(v));
}

template <class T>
trace::Value pointerValue(const Signature& s, size_t i, T p, const std::vector<trace::Value>& args) {
  using E = std::remove_cv_t<std::remove_pointer_t<T>>;
  if (!p) return trace::Value::null();
  const ParamInfo& info = s.params[i];
  if constexpr (std::is_same_v<E, char>) {
    if (info.string) return trace::Value::string(reinterpret_cast<const char*>(p));
  }
  if constexpr (std::is_pointer_v<E>) {
    // const GLchar *const *: glShaderSource's strings.
    if (s.name == "glShaderSource" || s.name == "glShaderSourceARB") {
      size_t n = size_t(args.size() > 1 ? args[1].toUInt() : 0);
      std::vector<trace::Value> items;
      for (size_t k = 0; k < n && k < 4096; ++k)
        items.push_back(p[k] ? trace::Value::string(reinterpret_cast<const char*>(p[k])) : trace::Value::null());
      return trace::Value::array(std::move(items));
    }
  } else if constexpr (std::is_arithmetic_v<E>) {
    size_t n = elementCount(s, i, args);
    if (n) {
      std::vector<trace::Value> items;
      for (size_t k = 0; k < n; ++k) items.push_back(scalar(p[k]));
      return trace::Value::array(std::move(items));
    }
  }
  return trace::Value::pointer(reinterpret_cast<uintptr_t>(p));
}

template <class F>
struct Function;
template <class R, class... A>
struct Function<R(A...)> {
  Signature s;
  R (*fn)(A...) = nullptr;
  Function(const char* name, const char* params) {
    s = makeSignature(name, params);
    fn = reinterpret_cast<R (*)(A...)>(real(name));
  }
  R operator()(A... a) {
    std::lock_guard<std::mutex> guard(lock());
    if constexpr (std::is_void_v<R>) {
      if (fn) fn(a...);
      record(nullptr, a...);
    } else {
      R r = fn ? fn(a...) : R();
      trace::Value rv;
      if constexpr (std::is_pointer_v<R>) rv = trace::Value::pointer(reinterpret_cast<uintptr_t>(r));
      else rv = scalar(r);
      record(&rv, a...);
      return r;
    }
  }
  void record(const trace::Value* ret, A... a) {
    trace::Writer* w = writer();
    if (!w || !s.sig) return;
    std::vector<trace::Value> args;
    args.reserve(sizeof...(A));
    // Scalars first (the counts the pointers need), then the pointers.
    size_t i = 0;
    ((args.push_back(std::is_pointer_v<A> ? trace::Value() : scalarOf(a)), ++i), ...);
    i = 0;
    ((std::is_pointer_v<A> ? void(args[i] = pointerOf(i, a, args)) : void(), ++i), ...);
    w->write(s.sig, args, ret);
  }
  template <class T>
  static trace::Value scalarOf(T v) {
    if constexpr (std::is_pointer_v<T>) return trace::Value();
    else return scalar(v);
  }
  template <class T>
  trace::Value pointerOf(size_t i, T v, const std::vector<trace::Value>& args) {
    if constexpr (std::is_pointer_v<T>) return pointerValue(s, i, v, args);
    else return trace::Value();
  }
};

}  // namespace vgpu::capture
