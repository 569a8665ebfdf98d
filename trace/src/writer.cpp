// The trace writer: the same events the reader parses, buffered into 1 MiB chunks that are
// snappy-compressed and written with their little-endian length (apitrace's file layout).
#include <vgpu/trace.h>

#include <snappy.h>

#include <cerrno>
#include <cstring>

namespace vgpu::trace {
namespace {
constexpr size_t kChunk = 1u << 20;
constexpr unsigned kVersion = 6;
}  // namespace

Writer::Writer() = default;
Writer::~Writer() { close(); }

bool Writer::open(const std::string& path, const std::map<std::string, std::string>& properties) {
  close();
  file_ = fopen(path.c_str(), "wb");
  if (!file_) {
    error_ = path + ": error: cannot write: " + strerror(errno);
    return false;
  }
  error_.clear();
  fwrite("at", 1, 2, file_);
  nextCall_ = 0;
  putUInt(kVersion);
  putUInt(kVersion);  // semantic version
  for (auto& [key, value] : properties) {
    if (key.empty()) continue;
    putString(key);
    putString(value);
  }
  putUInt(0);
  return true;
}

const FunctionSig* Writer::function(const std::string& name, const std::vector<std::string>& args) {
  for (auto& f : functions_)
    if (f->name == name) return f.get();
  auto sig = std::make_unique<FunctionSig>();
  sig->id = unsigned(functions_.size());
  sig->name = name;
  sig->args = args;
  functions_.push_back(std::move(sig));
  functionWritten_.push_back(false);
  return functions_.back().get();
}

const EnumSig* Writer::enumSig(const std::vector<std::pair<std::string, int64_t>>& values) {
  for (auto& e : enums_)
    if (e->values == values) return e.get();
  auto sig = std::make_unique<EnumSig>();
  sig->id = unsigned(enums_.size());
  sig->values = values;
  enums_.push_back(std::move(sig));
  enumWritten_.push_back(false);
  return enums_.back().get();
}

const BitmaskSig* Writer::bitmaskSig(const std::vector<std::pair<std::string, uint64_t>>& flags) {
  for (auto& b : bitmasks_)
    if (b->flags == flags) return b.get();
  auto sig = std::make_unique<BitmaskSig>();
  sig->id = unsigned(bitmasks_.size());
  sig->flags = flags;
  bitmasks_.push_back(std::move(sig));
  bitmaskWritten_.push_back(false);
  return bitmasks_.back().get();
}

const StructSig* Writer::structSig(const std::string& name, const std::vector<std::string>& members) {
  for (auto& s : structs_)
    if (s->name == name && s->members == members) return s.get();
  auto sig = std::make_unique<StructSig>();
  sig->id = unsigned(structs_.size());
  sig->name = name;
  sig->members = members;
  structs_.push_back(std::move(sig));
  structWritten_.push_back(false);
  return structs_.back().get();
}

void Writer::put(const void* data, size_t size) {
  auto* p = static_cast<const char*>(data);
  while (size) {
    size_t k = std::min(size, kChunk - chunk_.size());
    chunk_.append(p, k);
    p += k;
    size -= k;
    if (chunk_.size() == kChunk) flushChunk();
  }
}

void Writer::flushChunk() {
  if (chunk_.empty() || !file_) return;
  std::string out;
  snappy::Compress(chunk_.data(), chunk_.size(), &out);
  uint8_t len[4] = {uint8_t(out.size()), uint8_t(out.size() >> 8), uint8_t(out.size() >> 16),
                    uint8_t(out.size() >> 24)};
  if (fwrite(len, 1, 4, file_) != 4 || fwrite(out.data(), 1, out.size(), file_) != out.size())
    error_ = std::string("error: writing the trace failed: ") + strerror(errno);
  chunk_.clear();
}

void Writer::putUInt(uint64_t v) {
  uint8_t buf[10];
  size_t n = 0;
  do {
    buf[n++] = uint8_t(0x80 | (v & 0x7f));
    v >>= 7;
  } while (v);
  buf[n - 1] &= 0x7f;
  put(buf, n);
}

void Writer::putString(const std::string& s) {
  putUInt(s.size());
  put(s.data(), s.size());
}

void Writer::putValue(const Value& v) {
  switch (v.type) {
    case Type::Null: case Type::False: case Type::True: putByte(uint8_t(v.type)); return;
    case Type::SInt:
      if (v.i < 0) {
        putByte(uint8_t(Type::SInt));
        putUInt(uint64_t(0) - uint64_t(v.i));
      } else {
        putByte(uint8_t(Type::UInt));
        putUInt(uint64_t(v.i));
      }
      return;
    case Type::UInt: putByte(uint8_t(Type::UInt)); putUInt(v.u); return;
    case Type::Float: putByte(uint8_t(Type::Float)); put(&v.f, 4); return;
    case Type::Double: putByte(uint8_t(Type::Double)); put(&v.d, 8); return;
    case Type::String: case Type::Blob: putByte(uint8_t(v.type)); putString(v.bytes); return;
    case Type::Enum: {
      putByte(uint8_t(Type::Enum));
      const EnumSig* sig = v.enumSig;
      putUInt(sig ? sig->id : 0);
      if (sig && !enumWritten_[sig->id]) {
        putUInt(sig->values.size());
        for (auto& [name, value] : sig->values) {
          putString(name);
          putValue(Value::sint(value));
        }
        enumWritten_[sig->id] = true;
      }
      putValue(Value::sint(v.i));
      return;
    }
    case Type::Bitmask: {
      putByte(uint8_t(Type::Bitmask));
      const BitmaskSig* sig = v.bitmaskSig;
      putUInt(sig ? sig->id : 0);
      if (sig && !bitmaskWritten_[sig->id]) {
        putUInt(sig->flags.size());
        for (auto& [name, bits] : sig->flags) {
          putString(name);
          putUInt(bits);
        }
        bitmaskWritten_[sig->id] = true;
      }
      putUInt(v.u);
      return;
    }
    case Type::Array:
      putByte(uint8_t(Type::Array));
      putUInt(v.items.size());
      for (auto& item : v.items) putValue(item);
      return;
    case Type::Struct: {
      putByte(uint8_t(Type::Struct));
      const StructSig* sig = v.structSig;
      putUInt(sig ? sig->id : 0);
      if (sig && !structWritten_[sig->id]) {
        putString(sig->name);
        putUInt(sig->members.size());
        for (auto& m : sig->members) putString(m);
        structWritten_[sig->id] = true;
      }
      size_t n = sig ? sig->members.size() : 0;
      for (size_t i = 0; i < n; ++i) putValue(i < v.items.size() ? v.items[i] : Value());
      return;
    }
    case Type::Opaque:
      if (!v.u) {
        putByte(uint8_t(Type::Null));
        return;
      }
      putByte(uint8_t(Type::Opaque));
      putUInt(v.u);
      return;
    case Type::Repr:
      putByte(uint8_t(Type::Repr));
      putValue(v.items.size() > 0 ? v.items[0] : Value());
      putValue(v.items.size() > 1 ? v.items[1] : Value());
      return;
    case Type::WString:
      putByte(uint8_t(Type::WString));
      putUInt(v.items.size());
      for (auto& c : v.items) putUInt(c.u);
      return;
  }
}

unsigned Writer::write(const FunctionSig* sig, const std::vector<Value>& args, const Value* ret, uint32_t flags,
                       unsigned thread) {
  unsigned no = nextCall_++;
  putByte(0);  // enter
  putUInt(thread);
  putUInt(sig->id);
  if (!functionWritten_[sig->id]) {
    putString(sig->name);
    putUInt(sig->args.size());
    for (auto& a : sig->args) putString(a);
    functionWritten_[sig->id] = true;
  }
  for (size_t i = 0; i < args.size(); ++i) {
    putByte(1);
    putUInt(i);
    putValue(args[i]);
  }
  if (flags & kFake) {
    putByte(5);
    putUInt(1);
  }
  putByte(0);
  putByte(1);  // leave
  putUInt(no);
  if (ret) {
    putByte(2);
    putValue(*ret);
  }
  putByte(0);
  return no;
}

bool Writer::close() {
  if (!file_) return error_.empty();
  flushChunk();
  if (fclose(file_) != 0 && error_.empty()) error_ = std::string("error: closing the trace failed: ") + strerror(errno);
  file_ = nullptr;
  return error_.empty();
}

}  // namespace vgpu::trace
