// The trace reader: snappy chunks -> bytes -> events -> calls. Every read checks its bounds; a
// problem throws a BadTrace inside the reader, which next() turns into error().
#include <vgpu/trace.h>

#include <snappy.h>

#include <cstring>
#include <deque>
#include <stdexcept>
#include <unordered_set>

namespace vgpu::trace {
namespace {

constexpr unsigned kMaxVersion = 6;
// Limits far beyond what a real trace holds, so that a corrupt number is an error, not an
// allocation of gigabytes or a recursion that overflows the stack.
constexpr size_t kMaxCompressedChunk = 64u << 20;
constexpr size_t kMaxChunk = 256u << 20;
constexpr uint64_t kMaxSigId = 1u << 22;
constexpr uint64_t kMaxArgs = 1u << 12;
constexpr uint64_t kMaxSigEntries = 1u << 16;
constexpr int kMaxDepth = 64;

struct BadTrace : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum Event : uint8_t { kEnter = 0, kLeave = 1 };
enum Detail : uint8_t { kEnd = 0, kArg, kRet, kThread, kBacktrace, kFlags };

}  // namespace

struct Reader::Impl {
  std::string name;
  FILE* file = nullptr;
  std::string memory;     // openBytes: the whole (compressed) file
  size_t memoryPos = 0;
  uint64_t fileOffset = 0;  // bytes of the compressed file consumed
  uint64_t fileSize = 0;
  std::string chunk;      // the current decompressed chunk
  size_t pos = 0;
  std::string compressed;
  bool eof = false;

  unsigned version = 0;
  unsigned nextCallNo = 0;
  unsigned context = 0;  // the call being parsed, for messages
  std::vector<std::unique_ptr<FunctionSig>> functions;
  std::vector<std::unique_ptr<EnumSig>> enums;
  std::vector<std::unique_ptr<BitmaskSig>> bitmasks;
  std::vector<std::unique_ptr<StructSig>> structs;
  std::unordered_set<uint64_t> frames;
  std::deque<Call> pending;
  FunctionSig unknownSig;  // a leave for a call never entered is parsed into this

  ~Impl() {
    if (file) fclose(file);
  }

  // Raw bytes of the compressed file; returns how many were read.
  size_t raw(void* out, size_t n) {
    size_t got;
    if (file) {
      got = fread(out, 1, n, file);
    } else {
      got = std::min(n, memory.size() - memoryPos);
      memcpy(out, memory.data() + memoryPos, got);
      memoryPos += got;
    }
    fileOffset += got;
    return got;
  }

  // Loads the next chunk; false at the end of the file.
  bool loadChunk() {
    uint8_t len[4];
    uint64_t at = fileOffset;
    size_t got = raw(len, 4);
    if (got == 0) return false;
    if (got < 4) throw BadTrace("truncated trace: the file ends inside the length of a compressed chunk (byte " +
                                std::to_string(at) + ")");
    size_t n = size_t(len[0]) | size_t(len[1]) << 8 | size_t(len[2]) << 16 | size_t(len[3]) << 24;
    if (n > kMaxCompressedChunk)
      throw BadTrace("compressed chunk of " + std::to_string(n) + " bytes at byte " + std::to_string(at) +
                     " is larger than any trace writer makes (corrupt file?)");
    compressed.resize(n);
    if (raw(compressed.data(), n) < n)
      throw BadTrace("truncated trace: the file ends inside the compressed chunk at byte " + std::to_string(at));
    size_t size = 0;
    if (!snappy::GetUncompressedLength(compressed.data(), n, &size) || size > kMaxChunk ||
        !snappy::IsValidCompressedBuffer(compressed.data(), n))
      throw BadTrace("corrupt compressed chunk at byte " + std::to_string(at));
    chunk.resize(size);
    if (!snappy::RawUncompress(compressed.data(), n, chunk.data()))
      throw BadTrace("corrupt compressed chunk at byte " + std::to_string(at));
    pos = 0;
    return true;
  }

  // The next byte, or -1 at the end of the trace.
  int peekByte() {
    while (pos == chunk.size()) {
      if (eof || !loadChunk()) {
        eof = true;
        return -1;
      }
    }
    return uint8_t(chunk[pos]);
  }
  uint8_t byte(const char* what) {
    int c = peekByte();
    if (c < 0) throw BadTrace(std::string("truncated trace: the file ends inside ") + what);
    ++pos;
    return uint8_t(c);
  }
  void bytes(void* out, size_t n, const char* what) {
    auto* o = static_cast<char*>(out);
    while (n) {
      if (peekByte() < 0) throw BadTrace(std::string("truncated trace: the file ends inside ") + what);
      size_t k = std::min(n, chunk.size() - pos);
      memcpy(o, chunk.data() + pos, k);
      pos += k;
      o += k;
      n -= k;
    }
  }
  uint64_t uint(const char* what = "a number") {
    uint64_t v = 0;
    for (int shift = 0;; shift += 7) {
      uint8_t b = byte(what);
      if (shift > 63 || (shift == 63 && (b & 0x7e)))
        throw BadTrace(std::string("variable-length number too large in ") + what);
      v |= uint64_t(b & 0x7f) << shift;
      if (!(b & 0x80)) return v;
    }
  }
  std::string string(const char* what = "a string") {
    uint64_t n = uint(what);
    std::string s;
    // Grow as the bytes arrive: an absurd length ends at the end of the file, not in malloc.
    while (n) {
      size_t k = size_t(std::min<uint64_t>(n, 1u << 20));
      size_t old = s.size();
      s.resize(old + k);
      bytes(s.data() + old, k, what);
      n -= k;
    }
    return s;
  }
  uint64_t sigId(const char* what) {
    uint64_t id = uint(what);
    if (id >= kMaxSigId) throw BadTrace(std::string("absurd ") + what + " id " + std::to_string(id));
    return id;
  }
  uint64_t count(const char* what, uint64_t max) {
    uint64_t n = uint(what);
    if (n > max)
      throw BadTrace(std::string("absurd count ") + std::to_string(n) + " in " + what + " (at most " +
                     std::to_string(max) + ")");
    return n;
  }
  const FunctionSig* functionSig() {
    uint64_t id = sigId("function signature");
    if (id >= functions.size()) functions.resize(id + 1);
    if (!functions[id]) {
      auto sig = std::make_unique<FunctionSig>();
      sig->id = unsigned(id);
      sig->name = string("a function name");
      uint64_t n = count("a function signature", kMaxArgs);
      for (uint64_t i = 0; i < n; ++i) sig->args.push_back(string("an argument name"));
      functions[id] = std::move(sig);
    }
    return functions[id].get();
  }
  const EnumSig* enumSig() {
    uint64_t id = sigId("enum signature");
    if (id >= enums.size()) enums.resize(id + 1);
    if (!enums[id]) {
      auto sig = std::make_unique<EnumSig>();
      sig->id = unsigned(id);
      uint64_t n = count("an enum signature", kMaxSigEntries);
      for (uint64_t i = 0; i < n; ++i) {
        std::string name = string("an enum name");
        Value v = value(1);
        sig->values.emplace_back(std::move(name), v.toSInt());
      }
      enums[id] = std::move(sig);
    }
    return enums[id].get();
  }
  const BitmaskSig* bitmaskSig() {
    uint64_t id = sigId("bitmask signature");
    if (id >= bitmasks.size()) bitmasks.resize(id + 1);
    if (!bitmasks[id]) {
      auto sig = std::make_unique<BitmaskSig>();
      sig->id = unsigned(id);
      uint64_t n = count("a bitmask signature", kMaxSigEntries);
      for (uint64_t i = 0; i < n; ++i) {
        std::string name = string("a bitmask flag name");
        sig->flags.emplace_back(std::move(name), uint("a bitmask flag"));
      }
      bitmasks[id] = std::move(sig);
    }
    return bitmasks[id].get();
  }
  const StructSig* structSig() {
    uint64_t id = sigId("struct signature");
    if (id >= structs.size()) structs.resize(id + 1);
    if (!structs[id]) {
      auto sig = std::make_unique<StructSig>();
      sig->id = unsigned(id);
      sig->name = string("a struct name");
      uint64_t n = count("a struct signature", kMaxSigEntries);
      for (uint64_t i = 0; i < n; ++i) sig->members.push_back(string("a struct member name"));
      structs[id] = std::move(sig);
    }
    return structs[id].get();
  }

  Value value(int depth) {
    if (depth > kMaxDepth) throw BadTrace("values nested more than " + std::to_string(kMaxDepth) + " deep");
    uint8_t tag = byte("a value");
    Value v;
    switch (tag) {
      case uint8_t(Type::Null): break;
      case uint8_t(Type::False): v.type = Type::False; break;
      case uint8_t(Type::True): v.type = Type::True; break;
      case uint8_t(Type::SInt): {
        uint64_t m = uint("an integer");
        v.type = Type::SInt;
        v.i = m > uint64_t(INT64_MAX) ? INT64_MIN : -int64_t(m);
        break;
      }
      case uint8_t(Type::UInt): v.type = Type::UInt; v.u = uint("an integer"); break;
      case uint8_t(Type::Float): v.type = Type::Float; bytes(&v.f, 4, "a float"); break;
      case uint8_t(Type::Double): v.type = Type::Double; bytes(&v.d, 8, "a double"); break;
      case uint8_t(Type::String): v.type = Type::String; v.bytes = string("a string"); break;
      case uint8_t(Type::Blob): v.type = Type::Blob; v.bytes = string("a blob"); break;
      case uint8_t(Type::Enum): {
        v.type = Type::Enum;
        if (version >= 3) {
          v.enumSig = enumSig();
          v.i = value(depth + 1).toSInt();
        } else {
          // Before version 3 an enum carried its one name inline; keep it as a one-entry signature.
          auto sig = std::make_unique<EnumSig>();
          std::string name = string("an enum name");
          v.i = value(depth + 1).toSInt();
          sig->values.emplace_back(std::move(name), v.i);
          v.enumSig = sig.get();
          enums.push_back(std::move(sig));
        }
        break;
      }
      case uint8_t(Type::Bitmask):
        v.type = Type::Bitmask;
        v.bitmaskSig = bitmaskSig();
        v.u = uint("a bitmask");
        break;
      case uint8_t(Type::Array): {
        v.type = Type::Array;
        uint64_t n = uint("an array length");
        // Each element takes at least one byte, so a false length ends at the end of the file.
        v.items.reserve(size_t(std::min<uint64_t>(n, 4096)));
        for (uint64_t i = 0; i < n; ++i) v.items.push_back(value(depth + 1));
        break;
      }
      case uint8_t(Type::Struct): {
        v.type = Type::Struct;
        v.structSig = structSig();
        for (size_t i = 0; i < v.structSig->members.size(); ++i) v.items.push_back(value(depth + 1));
        break;
      }
      case uint8_t(Type::Opaque): v.type = Type::Opaque; v.u = uint("a pointer"); break;
      case uint8_t(Type::Repr):
        v.type = Type::Repr;
        v.items.push_back(value(depth + 1));
        v.items.push_back(value(depth + 1));
        break;
      case uint8_t(Type::WString): {
        v.type = Type::WString;
        uint64_t n = uint("a wide string length");
        for (uint64_t i = 0; i < n; ++i) v.items.push_back(Value::uint(uint("a wide string")));
        break;
      }
      default: throw BadTrace("unknown value type " + std::to_string(tag));
    }
    return v;
  }

  void backtrace() {
    uint64_t n = uint("a backtrace");
    for (uint64_t i = 0; i < n; ++i) {
      uint64_t id = uint("a backtrace frame");
      if (frames.count(id)) continue;
      frames.insert(id);
      for (;;) {
        uint8_t d = byte("a backtrace frame");
        if (d == 0) break;
        if (d >= 1 && d <= 3) string("a backtrace frame");
        else if (d == 4 || d == 5) uint("a backtrace frame");
        else throw BadTrace("unknown backtrace detail " + std::to_string(d));
      }
    }
  }

  void details(Call& call) {
    for (;;) {
      uint8_t d = byte("the details of a call");
      switch (d) {
        case kEnd: return;
        case kArg: {
          uint64_t i = uint("an argument number");
          if (i >= kMaxArgs) throw BadTrace("absurd argument number " + std::to_string(i));
          if (i >= call.args.size()) call.args.resize(i + 1);
          call.args[i] = value(0);
          break;
        }
        case kRet:
          call.ret = value(0);
          call.hasRet = true;
          break;
        case kThread: call.thread = unsigned(uint("a thread number")); break;
        case kBacktrace: backtrace(); break;
        case kFlags: {
          uint64_t f = uint("call flags");
          if (f & 1) call.flags |= kFake;
          break;
        }
        default: throw BadTrace("unknown call detail " + std::to_string(d));
      }
    }
  }
};

const std::string* EnumSig::nameOf(int64_t value) const {
  for (auto& [name, v] : values)
    if (v == value) return &name;
  return nullptr;
}

const Value& Call::arg(size_t i) const {
  static const Value null;
  return i < args.size() ? args[i] : null;
}

Reader::Reader() = default;
Reader::~Reader() = default;

bool Reader::open(const std::string& path) {
  impl_ = std::make_unique<Impl>();
  impl_->name = path;
  impl_->file = fopen(path.c_str(), "rb");
  if (!impl_->file) {
    error_ = path + ": error: cannot open: " + strerror(errno);
    return false;
  }
  if (fseek(impl_->file, 0, SEEK_END) == 0) {
    long size = ftell(impl_->file);
    impl_->fileSize = size > 0 ? uint64_t(size) : 0;
  }
  rewind(impl_->file);
  return start();
}

double Reader::progress() const {
  if (!impl_ || impl_->fileSize == 0) return 0;
  return std::min(1.0, double(impl_->fileOffset) / double(impl_->fileSize));
}

bool Reader::openBytes(std::string bytes, const std::string& name) {
  impl_ = std::make_unique<Impl>();
  impl_->name = name;
  impl_->memory = std::move(bytes);
  impl_->fileSize = impl_->memory.size();
  return start();
}

bool Reader::start() {
  Impl& m = *impl_;
  const std::string& name = m.name;
  error_.clear();
  uint8_t magic[2] = {0, 0};
  size_t got = m.raw(magic, 2);
  auto fail = [&](const std::string& msg) {
    error_ = name + ": error: " + msg;
    return false;
  };
  if (got < 2) return fail("not a trace: the file is " + std::to_string(got) + " bytes long");
  if (magic[0] == 0x1f && magic[1] == 0x8b)
    return fail("gzip-compressed trace (an older apitrace's); convert it with `apitrace repack`");
  if (magic[0] != 'a' || magic[1] != 't')
    return fail("not a snappy-compressed apitrace trace (it does not start with \"at\")");
  try {
    version_ = unsigned(std::min<uint64_t>(m.uint("the header"), UINT32_MAX));
    if (version_ > kMaxVersion)
      return fail("unsupported trace format version " + std::to_string(version_) + " (this reader knows 0 to " +
                  std::to_string(kMaxVersion) + ")");
    m.version = version_;
    semanticVersion_ = version_;
    if (version_ >= 6) {
      semanticVersion_ = unsigned(std::min<uint64_t>(m.uint("the header"), UINT32_MAX));
      if (semanticVersion_ > version_)
        return fail("semantic version " + std::to_string(semanticVersion_) + " above the format version " +
                    std::to_string(version_));
      for (;;) {
        std::string key = m.string("the properties");
        if (key.empty()) break;
        properties_[key] = m.string("the properties");
      }
    }
  } catch (const BadTrace& e) {
    return fail(std::string("in the header: ") + e.what());
  }
  return true;
}

bool Reader::next(Call& call) {
  if (!impl_ || !error_.empty()) return false;
  Impl& m = *impl_;
  try {
    for (;;) {
      m.context = m.nextCallNo;
      int c = m.peekByte();
      if (c < 0) {
        if (m.pending.empty()) return false;
        call = std::move(m.pending.front());
        m.pending.pop_front();
        call.flags |= kIncomplete;
        return true;
      }
      m.pos++;
      if (c == kEnter) {
        Call entered;
        entered.no = m.nextCallNo++;
        if (m.version >= 4) entered.thread = unsigned(m.uint("a thread number"));
        entered.sig = m.functionSig();
        m.details(entered);
        m.pending.push_back(std::move(entered));
      } else if (c == kLeave) {
        uint64_t no = m.uint("a call number");
        m.context = unsigned(std::min<uint64_t>(no, UINT32_MAX));
        auto it = m.pending.begin();
        while (it != m.pending.end() && it->no != no) ++it;
        if (it == m.pending.end()) {
          Call orphan;  // a leave without an enter: parse and drop, as apitrace does
          orphan.sig = &m.unknownSig;
          m.details(orphan);
          continue;
        }
        m.details(*it);
        call = std::move(*it);
        m.pending.erase(it);
        return true;
      } else {
        throw BadTrace("unknown event " + std::to_string(c));
      }
    }
  } catch (const BadTrace& e) {
    error_ = m.name + ": call " + std::to_string(m.context) + ": error: " + e.what();
    return false;
  }
}

}  // namespace vgpu::trace
