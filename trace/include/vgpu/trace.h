// vgpu trace: apitrace's binary trace format (version 6, snappy-compressed chunks, as apitrace 11
// writes it): a streaming reader of calls with their signatures and values, and a writer whose
// files apitrace's own tools read.
//
// Errors: the reader never throws and never crashes on bad input; a failed read returns false
// and error() says what was wrong and where ("FILE: call N: ..."). The writer returns false with
// error() set when the file cannot be written.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace vgpu::trace {

// The value tags of the format (apitrace's TYPE_*), in their on-disk order.
enum class Type : uint8_t {
  Null = 0, False, True, SInt, UInt, Float, Double, String, Blob, Enum, Bitmask, Array, Struct, Opaque,
  Repr, WString,
};

struct FunctionSig {
  unsigned id = 0;
  std::string name;
  std::vector<std::string> args;
};
struct EnumSig {
  unsigned id = 0;
  std::vector<std::pair<std::string, int64_t>> values;
  const std::string* nameOf(int64_t value) const;  // null when the value has no name
};
struct BitmaskSig {
  unsigned id = 0;
  std::vector<std::pair<std::string, uint64_t>> flags;
};
struct StructSig {
  unsigned id = 0;
  std::string name;
  std::vector<std::string> members;
};

// One value of a call: its tag and payload. Arrays, structs (members in signature order) and
// representations ({human, machine}) hold their parts in `items`; strings and blobs hold their
// bytes in `bytes`; a wide string holds its code points in `items` as UInt values.
struct Value {
  Type type = Type::Null;
  union {
    int64_t i;   // SInt, Enum (the value)
    uint64_t u;  // UInt, Bitmask, Opaque (the address)
    float f;
    double d;
  };
  std::string bytes;
  std::vector<Value> items;
  const EnumSig* enumSig = nullptr;
  const BitmaskSig* bitmaskSig = nullptr;
  const StructSig* structSig = nullptr;

  Value() : u(0) {}
  static Value null() { return Value(); }
  static Value boolean(bool b);
  static Value sint(int64_t v);  // SInt when negative, UInt otherwise (as apitrace writes)
  static Value uint(uint64_t v);
  static Value real(float v);
  static Value real(double v);
  static Value string(const std::string& s);
  static Value blob(const void* data, size_t size);
  static Value enumeration(const EnumSig* sig, int64_t v);
  static Value bitmask(const BitmaskSig* sig, uint64_t v);
  static Value array(std::vector<Value> items);
  static Value structure(const StructSig* sig, std::vector<Value> members);
  static Value pointer(uint64_t address);  // Null for 0

  // Numeric views: integers, enums, bitmasks, booleans and reals convert as C does; a
  // representation converts its machine part; other kinds give 0.
  int64_t toSInt() const;
  uint64_t toUInt() const;
  double toDouble() const;
  bool isNumeric() const;
  // The address an Opaque value names (0 for Null and for other kinds).
  uint64_t address() const;
  // A representation's machine part, or the value itself.
  const Value& machine() const;
};

enum CallFlags : uint32_t {
  kFake = 1u << 0,        // apitrace's FLAG_FAKE: recorded for the retracer, not made by the program
  kIncomplete = 1u << 1,  // the trace ended before the call returned
};

struct Call {
  unsigned no = 0;      // 0-based call number
  unsigned thread = 0;
  const FunctionSig* sig = nullptr;
  std::vector<Value> args;  // by argument number; arguments never written stay Null
  bool hasRet = false;
  Value ret;
  uint32_t flags = 0;

  const std::string& name() const { return sig->name; }
  const Value& arg(size_t i) const;  // Null beyond the recorded ones
};

// Reads a trace call by call, in the order the calls returned (as apitrace's parser does). The
// signatures its calls and values point to live as long as the Reader.
class Reader {
 public:
  Reader();
  ~Reader();
  // Opens FILE and reads its header. False with error() on failure.
  bool open(const std::string& path);
  // Reads from memory instead (tests); `name` stands for the file in messages.
  bool openBytes(std::string bytes, const std::string& name);
  // The next call; false at the end of the trace (error() empty) or on bad input (error() set).
  bool next(Call& call);
  const std::string& error() const { return error_; }
  // How far the reading is, from 0 to 1 (bytes of the file read), for a progress bar.
  double progress() const;
  unsigned version() const { return version_; }
  unsigned semanticVersion() const { return semanticVersion_; }
  const std::map<std::string, std::string>& properties() const { return properties_; }

 private:
  struct Impl;
  bool start();
  std::unique_ptr<Impl> impl_;
  std::string error_;
  unsigned version_ = 0, semanticVersion_ = 0;
  std::map<std::string, std::string> properties_;
};

// Writes a trace that apitrace 11 reads (format version 6, snappy chunks of up to 1 MiB).
class Writer {
 public:
  Writer();
  ~Writer();  // closes (flushes) the file
  bool open(const std::string& path, const std::map<std::string, std::string>& properties = {});
  // The signature of a function by name, created on first use with these argument names.
  const FunctionSig* function(const std::string& name, const std::vector<std::string>& args);
  // An enum signature with these names and values (one per distinct list), for Value::enumeration.
  const EnumSig* enumSig(const std::vector<std::pair<std::string, int64_t>>& values);
  const BitmaskSig* bitmaskSig(const std::vector<std::pair<std::string, uint64_t>>& flags);
  const StructSig* structSig(const std::string& name, const std::vector<std::string>& members);
  // Writes the call as an enter event (its arguments) and a leave event (its return value),
  // numbering it with the next call number, which it returns.
  unsigned write(const FunctionSig* sig, const std::vector<Value>& args, const Value* ret = nullptr,
                 uint32_t flags = 0, unsigned thread = 0);
  bool close();
  const std::string& error() const { return error_; }

 private:
  void put(const void* data, size_t size);
  void putByte(uint8_t b) { put(&b, 1); }
  void putUInt(uint64_t v);
  void putString(const std::string& s);
  void putValue(const Value& v);
  void flushChunk();

  FILE* file_ = nullptr;
  std::string chunk_;
  std::string error_;
  unsigned nextCall_ = 0;
  std::vector<std::unique_ptr<FunctionSig>> functions_;
  std::vector<std::unique_ptr<EnumSig>> enums_;
  std::vector<std::unique_ptr<BitmaskSig>> bitmasks_;
  std::vector<std::unique_ptr<StructSig>> structs_;
  std::vector<bool> functionWritten_, enumWritten_, bitmaskWritten_, structWritten_;
};

// A value as `apitrace dump` prints it (enum names, {arrays}, blob(N), 0x pointers), for messages.
std::string format(const Value& v);
// A call as `apitrace dump` prints it: "N name(arg = value, ...) = ret".
std::string format(const Call& call);

}  // namespace vgpu::trace
