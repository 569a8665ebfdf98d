// The trace reader against byte streams built here from the format's grammar (independently of
// the writer), the writer through the reader and through apitrace's own `apitrace dump`, and
// bad input of every kind the reader must refuse with an error naming the call.
#include <vgpu/trace.h>

#include <gtest/gtest.h>

#include "dependencies.h"
#include <snappy.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace vgpu::trace;

namespace {

// Raw (uncompressed) event bytes, assembled by hand from the grammar.
struct Raw {
  std::string b;
  Raw& byte(uint8_t v) { b += char(v); return *this; }
  Raw& uint(uint64_t v) {
    do {
      uint8_t c = v & 0x7f;
      v >>= 7;
      b += char(v ? c | 0x80 : c);
    } while (v);
    return *this;
  }
  Raw& str(const std::string& s) { uint(s.size()); b += s; return *this; }
  Raw& f32(float f) { b.append(reinterpret_cast<const char*>(&f), 4); return *this; }
  Raw& f64(double d) { b.append(reinterpret_cast<const char*>(&d), 8); return *this; }
  Raw& header(unsigned version = 6) {
    uint(version);
    if (version >= 6) uint(version).str("process.name").str("test").str("");
    return *this;
  }
};

// "at" + one snappy chunk per piece.
std::string file(const std::vector<std::string>& pieces) {
  std::string out = "at";
  for (auto& p : pieces) {
    std::string c;
    snappy::Compress(p.data(), p.size(), &c);
    uint32_t n = uint32_t(c.size());
    for (int i = 0; i < 4; ++i) out += char((n >> (8 * i)) & 0xff);
    out += c;
  }
  return out;
}

// The calls' signatures live as long as their reader: keep the last one.
std::unique_ptr<Reader> lastReader;

std::vector<Call> readAll(const std::string& bytes, std::string* error) {
  lastReader = std::make_unique<Reader>();
  Reader& r = *lastReader;
  std::vector<Call> calls;
  if (!r.openBytes(bytes, "t.trace")) {
    *error = r.error();
    return calls;
  }
  Call c;
  while (r.next(c)) calls.push_back(c);
  *error = r.error();
  return calls;
}

// A first call "glFoo(a = 5, b = 0.5f)" returning -3, then "glBar(x = 2.5)".
Raw twoCalls() {
  Raw r;
  r.header();
  r.byte(0).uint(0).uint(0).str("glFoo").uint(2).str("a").str("b");
  r.byte(1).uint(0).byte(4).uint(5);
  r.byte(1).uint(1).byte(5).f32(0.5f);
  r.byte(0);
  r.byte(1).uint(0).byte(2).byte(3).uint(3).byte(0);
  r.byte(0).uint(0).uint(1).str("glBar").uint(1).str("x");
  r.byte(1).uint(0).byte(6).f64(2.5).byte(0);
  r.byte(1).uint(1).byte(0);
  return r;
}

}  // namespace

TEST(TraceReader, ParsesCallsBuiltFromTheGrammar) {
  std::string error;
  auto calls = readAll(file({twoCalls().b}), &error);
  ASSERT_EQ(error, "");
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_EQ(calls[0].no, 0u);
  EXPECT_EQ(calls[0].name(), "glFoo");
  ASSERT_EQ(calls[0].args.size(), 2u);
  EXPECT_EQ(calls[0].args[0].type, Type::UInt);
  EXPECT_EQ(calls[0].args[0].u, 5u);
  EXPECT_EQ(calls[0].args[1].type, Type::Float);
  EXPECT_EQ(calls[0].args[1].f, 0.5f);
  ASSERT_TRUE(calls[0].hasRet);
  EXPECT_EQ(calls[0].ret.type, Type::SInt);
  EXPECT_EQ(calls[0].ret.i, -3);
  EXPECT_EQ(calls[1].no, 1u);
  EXPECT_EQ(calls[1].name(), "glBar");
  EXPECT_EQ(calls[1].args[0].d, 2.5);
  EXPECT_EQ(format(calls[0]), "0 glFoo(a = 5, b = 0.5) = -3");
}

TEST(TraceReader, ReadsSignaturesOnceAndValuesOfEveryKind) {
  Raw r;
  r.header();
  // call 0: glEnable(cap = GL_LIGHTING) with an enum signature {GL_LIGHTING = 0xb50}
  r.byte(0).uint(0).uint(7).str("glEnable").uint(1).str("cap");
  r.byte(1).uint(0).byte(9).uint(3).uint(1).str("GL_LIGHTING").byte(4).uint(0xb50).byte(4).uint(0xb50);
  r.byte(0).byte(1).uint(0).byte(0);
  // call 1: the same function and enum by id only; a bitmask, an array, a struct, a blob, a pointer
  r.byte(0).uint(0).uint(7);
  r.byte(1).uint(0).byte(9).uint(3).byte(4).uint(0xb50);
  r.byte(1).uint(1).byte(10).uint(2).uint(2).str("A").uint(1).str("B").uint(2).uint(3);
  r.byte(1).uint(2).byte(11).uint(2).byte(1).byte(2);
  r.byte(1).uint(3).byte(12).uint(4).str("S").uint(2).str("m").str("n").byte(7).str("hi").byte(0);
  r.byte(1).uint(4).byte(8).str(std::string("\0\1\2", 3));
  r.byte(1).uint(5).byte(13).uint(0x1234);
  r.byte(1).uint(6).byte(14).byte(7).str("GL_TRUE").byte(4).uint(1);
  r.byte(5).uint(1);  // fake flag
  r.byte(0).byte(1).uint(1).byte(0);
  std::string error;
  auto calls = readAll(file({r.b}), &error);
  ASSERT_EQ(error, "");
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_EQ(format(calls[0].args[0]), "GL_LIGHTING");
  EXPECT_EQ(calls[1].name(), "glEnable");
  EXPECT_EQ(calls[1].args[0].i, 0xb50);
  EXPECT_EQ(format(calls[1].args[0]), "GL_LIGHTING");
  EXPECT_EQ(format(calls[1].args[1]), "A | B");
  EXPECT_EQ(format(calls[1].args[2]), "{false, true}");
  EXPECT_EQ(format(calls[1].args[3]), "{m = \"hi\", n = NULL}");
  EXPECT_EQ(calls[1].args[4].bytes, std::string("\0\1\2", 3));
  EXPECT_EQ(calls[1].args[5].address(), 0x1234u);
  EXPECT_EQ(calls[1].args[6].toSInt(), 1);
  EXPECT_TRUE(calls[1].flags & kFake);
}

TEST(TraceReader, ReadsEventsAcrossChunks) {
  std::string raw = twoCalls().b;
  std::vector<std::string> pieces;
  for (size_t i = 0; i < raw.size(); i += 3) pieces.push_back(raw.substr(i, 3));
  std::string error;
  auto calls = readAll(file(pieces), &error);
  EXPECT_EQ(error, "");
  EXPECT_EQ(calls.size(), 2u);
}

TEST(TraceReader, OlderVersionsWithoutThreadNumbersOrProperties) {
  Raw r;
  r.header(3);
  r.byte(0).uint(0).str("glFlush").uint(0).byte(0).byte(1).uint(0).byte(0);
  std::string error;
  auto calls = readAll(file({r.b}), &error);
  ASSERT_EQ(error, "");
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0].name(), "glFlush");
}

TEST(TraceReader, AnEnterWithoutLeaveAtTheEndIsIncomplete) {
  Raw r;
  r.header();
  r.byte(0).uint(0).uint(0).str("glFinish").uint(0).byte(0);
  std::string error;
  auto calls = readAll(file({r.b}), &error);
  EXPECT_EQ(error, "");
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_TRUE(calls[0].flags & kIncomplete);
}

TEST(TraceReaderBadInput, TruncatedInsideACallNamesTheCall) {
  std::string raw = twoCalls().b;
  std::string full = Raw().header().b;
  // Every cut inside the second call's enter event.
  size_t second = raw.find(std::string("\0\0\1\5glBar", 9));
  ASSERT_NE(second, std::string::npos);
  for (size_t cut = second + 2; cut < raw.size() - 4; ++cut) {
    std::string error;
    auto calls = readAll(file({raw.substr(0, cut)}), &error);
    EXPECT_NE(error.find("t.trace: call 1: error: truncated trace"), std::string::npos) << cut << ": " << error;
    EXPECT_EQ(calls.size(), 1u) << cut;
  }
}

TEST(TraceReaderBadInput, TruncatedFileAtEveryByteNeverCrashes) {
  std::string bytes = file({twoCalls().b});
  for (size_t cut = 0; cut < bytes.size(); ++cut) {
    std::string error;
    auto calls = readAll(bytes.substr(0, cut), &error);
    EXPECT_NE(error, "") << cut;
    EXPECT_EQ(calls.size(), 0u) << cut;
  }
}

TEST(TraceReaderBadInput, OtherFormatVersions) {
  std::string error;
  readAll(file({Raw().uint(7).uint(7).str("").b}), &error);
  EXPECT_EQ(error, "t.trace: error: unsupported trace format version 7 (this reader knows 0 to 6)");
  readAll(std::string("\x1f\x8b\x08\0", 4), &error);
  EXPECT_NE(error.find("gzip"), std::string::npos) << error;
  readAll("PK\3\4", &error);
  EXPECT_NE(error.find("not a snappy-compressed apitrace trace"), std::string::npos) << error;
}

TEST(TraceReaderBadInput, CorruptCompressedChunk) {
  std::string bytes = file({twoCalls().b});
  // The chunk's first bytes are snappy's varint of the uncompressed length; make it claim more.
  std::string bad = bytes;
  bad[6] = char(0xff);
  bad[7] = char(0x7f);
  std::string error;
  readAll(bad, &error);
  EXPECT_NE(error.find("corrupt compressed chunk at byte 2"), std::string::npos) << error;
  // Garbage of the chunk's length.
  bad = bytes;
  for (size_t i = 6; i < bad.size(); ++i) bad[i] = char(0xa5 ^ i);
  readAll(bad, &error);
  EXPECT_NE(error, "");
  // A chunk length no writer makes.
  readAll(std::string("at\xff\xff\xff\xff", 6), &error);
  EXPECT_NE(error.find("larger than any trace writer makes"), std::string::npos) << error;
}

TEST(TraceReaderBadInput, AbsurdSizesAreErrorsNotAllocations) {
  auto expect = [](Raw r, const std::string& want) {
    std::string error;
    readAll(file({r.b}), &error);
    EXPECT_NE(error.find(want), std::string::npos) << error;
  };
  Raw enter = Raw().header();
  enter.byte(0).uint(0).uint(0).str("glFoo").uint(1).str("a").byte(1).uint(0);
  expect(Raw(enter).byte(7).uint(1ull << 40), "call 0: error: truncated trace: the file ends inside a string");
  expect(Raw(enter).byte(8).uint(1ull << 62), "call 0: error: truncated trace: the file ends inside a blob");
  expect(Raw(enter).byte(11).uint(1ull << 62), "call 0: error: truncated trace");
  expect(Raw(enter).byte(9).uint(1ull << 40), "absurd enum signature id");
  expect(Raw().header().byte(0).uint(0).uint(1ull << 50), "call 0: error: absurd function signature id");
  expect(Raw().header().byte(0).uint(0).uint(0).str("f").uint(1ull << 33), "absurd count");
  Raw huge(enter);
  huge.byte(4);
  for (int i = 0; i < 10; ++i) huge.byte(0xff);
  expect(huge.byte(0x7f), "variable-length number too large");
  Raw deep(enter);
  for (int i = 0; i < 1000; ++i) deep.byte(11).uint(1);
  expect(deep, "nested more than");
  expect(Raw(enter).byte(0x42), "call 0: error: unknown value type 66");
  expect(Raw().header().byte(9), "call 0: error: unknown event 9");
}

TEST(TraceWriter, RoundTripsThroughTheReader) {
  char path[] = "/tmp/vgpu-trace-XXXXXX";
  int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  close(fd);
  {
    Writer w;
    ASSERT_TRUE(w.open(path, {{"process.name", "test"}}));
    auto* e = w.enumSig({{"GL_TRIANGLES", 4}, {"GL_QUADS", 7}});
    auto* s = w.structSig("S", {"a", "b"});
    auto* clear = w.function("glClearColor", {"red", "green", "blue", "alpha"});
    w.write(clear, {Value::real(0.25f), Value::real(0.5f), Value::real(1.0f), Value::real(1.0f)});
    auto* f = w.function("glFoo", {"mode", "v", "s", "blob", "p", "n"});
    Value ret = Value::sint(-7);
    std::string big(3 << 20, 'x');  // several chunks
    w.write(f, {Value::enumeration(e, 7), Value::array({Value::sint(-1), Value::real(2.0)}),
                Value::structure(s, {Value::string("str"), Value::boolean(true)}),
                Value::blob(big.data(), big.size()), Value::pointer(0xdead), Value::null()},
            &ret, kFake);
    w.write(clear, {Value::real(0.f), Value::real(0.f), Value::real(0.f), Value::real(0.f)});
    ASSERT_TRUE(w.close()) << w.error();
  }
  Reader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  EXPECT_EQ(r.version(), 6u);
  EXPECT_EQ(r.properties().at("process.name"), "test");
  Call c;
  ASSERT_TRUE(r.next(c)) << r.error();
  EXPECT_EQ(format(c), "0 glClearColor(red = 0.25, green = 0.5, blue = 1, alpha = 1)");
  ASSERT_TRUE(r.next(c)) << r.error();
  EXPECT_EQ(c.no, 1u);
  EXPECT_EQ(format(c.args[0]), "GL_QUADS");
  EXPECT_EQ(format(c.args[1]), "{-1, 2}");
  EXPECT_EQ(format(c.args[2]), "{a = \"str\", b = true}");
  EXPECT_EQ(c.args[3].bytes.size(), size_t(3 << 20));
  EXPECT_EQ(c.args[4].address(), 0xdeadu);
  EXPECT_EQ(c.args[5].type, Type::Null);
  EXPECT_EQ(c.ret.i, -7);
  EXPECT_TRUE(c.flags & kFake);
  ASSERT_TRUE(r.next(c)) << r.error();
  EXPECT_EQ(c.no, 2u);
  EXPECT_EQ(c.sig->name, "glClearColor");
  EXPECT_FALSE(r.next(c));
  EXPECT_EQ(r.error(), "");

  // apitrace's own reader, where installed (CI installs it).
  if (access("/usr/bin/apitrace", X_OK) != 0) VGPU_MISSING_DEPENDENCY("apitrace (Debian package apitrace)");
  {
    std::string cmd = std::string("apitrace dump --color=never ") + path + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::string out;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    EXPECT_EQ(pclose(p), 0) << out;
    EXPECT_NE(out.find("0 glClearColor(red = 0.25, green = 0.5, blue = 1, alpha = 1)\n"), std::string::npos) << out;
    EXPECT_NE(out.find("1 glFoo(mode = GL_QUADS, v = {-1, 2}, s = {a = \"str\", b = true}, blob = blob(3145728), "
                       "p = 0xdead, n = NULL) = -7 // fake\n"),
              std::string::npos)
        << out;
    EXPECT_NE(out.find("2 glClearColor(red = 0, green = 0, blue = 0, alpha = 0)\n"), std::string::npos) << out;
  }
  unlink(path);
}

TEST(TraceReader, ReadsApitraceCapturesAsApitraceDumpListsThem) {
  if (access("/usr/bin/apitrace", X_OK) != 0) VGPU_MISSING_DEPENDENCY("apitrace (Debian package apitrace)");
  for (const char* name : {"glxgears", "superquadrics", "morph3d"}) {
    std::string path = std::string(VGPU_TEST_SOURCE_DIR) + "/tests/trace/data/" + name + ".trace";
    std::string cmd = "apitrace dump -v --color=never --arg-names=no " + path + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::vector<std::pair<unsigned, std::string>> expected;
    char line[1 << 16];
    while (fgets(line, sizeof line, p)) {
      unsigned no;
      char fn[256];
      if (sscanf(line, "%u %255[A-Za-z0-9_](", &no, fn) == 2) expected.emplace_back(no, fn);
    }
    pclose(p);
    ASSERT_GT(expected.size(), 100u) << name;
    Reader r;
    ASSERT_TRUE(r.open(path)) << r.error();
    Call c;
    size_t i = 0, mismatches = 0;
    while (r.next(c)) {
      ASSERT_LT(i, expected.size()) << name;
      if (c.no != expected[i].first || c.name() != expected[i].second) ++mismatches;
      ++i;
    }
    EXPECT_EQ(r.error(), "") << name;
    EXPECT_EQ(i, expected.size()) << name;
    EXPECT_EQ(mismatches, 0u) << name;
  }
}
