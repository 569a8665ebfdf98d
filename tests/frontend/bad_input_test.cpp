// The bad-input corpus: each input gets an error with a location, never a crash or a hang.
#include <gtest/gtest.h>
#include <vgpu/frontend.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fe = vgpu::frontend;

namespace {

fe::CompileResult compileFile(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return fe::compile(fe::Stage::Fragment, {{p.filename().string(), ss.str()}});
}

// The line of each corpus file's first error, read off the file: where the bad byte, token or
// end of input is. 0: the error is about the whole stage (it is empty or has no main), and names
// the file alone.
const std::map<std::string, int> kFirstErrorLine = {
    {"binary_garbage.frag", 1},      // the first byte is not UTF-8
    {"elf_header.frag", 1},          // \x7fELF then control bytes on line 1
    {"empty.frag", 0},
    {"invalid_utf8.frag", 1},
    {"invariant_struct_member.frag", 4},  // glslang continues this error on a blank line
    {"line_overflow.frag", 0},            // #line 4294967295: a line past int is unknown
    {"missing_semicolon.frag", 3},   // the '}' after line 2's statement without ';'
    {"no_main.frag", 0},
    {"syntax_error_line3.frag", 3},
    {"trailing_nul.frag", 2},        // the NUL after line 1's newline
    {"undeclared.frag", 2},
    {"unterminated_block.frag", 3},  // the end of input after line 2's newline
    {"unterminated_comment.frag", 3},
    {"version_overflow.frag", 0},         // glslang gives the #version error no line
    {"whitespace_only.frag", 0},
};

void expectError(const fe::CompileResult& r, const std::string& file) {
  ASSERT_FALSE(r.ok()) << file;
  ASSERT_FALSE(r.diagnostics.empty()) << file;
  auto line = kFirstErrorLine.find(file);
  ASSERT_NE(line, kFirstErrorLine.end()) << file << ": give the line of its first error in kFirstErrorLine";
  const fe::Diagnostic* first = nullptr;
  for (const fe::Diagnostic& d : r.diagnostics) {
    if (d.kind == fe::Diagnostic::Kind::Warning) continue;
    if (!first) first = &d;
    EXPECT_EQ(d.file, file) << d.str();
    EXPECT_FALSE(d.message.empty());
    EXPECT_EQ(d.kind, fe::Diagnostic::Kind::Error) << d.str();
  }
  ASSERT_TRUE(first) << file;
  EXPECT_EQ(first->line, line->second) << first->str();
  // The printed form leads with the location: "file:line: error: " (or "file: error: ").
  const std::string where = line->second ? file + ":" + std::to_string(line->second) + ": error: " : file + ": error: ";
  EXPECT_EQ(first->str().rfind(where, 0), 0u) << first->str();
}

}  // namespace

TEST(BadInput, EveryCorpusFileIsRejectedWithALocation) {
  std::filesystem::path dir = std::filesystem::path(VGPU_FRONTEND_TEST_DIR) / "bad_input";
  size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(entry.path().string());
    expectError(compileFile(entry.path()), entry.path().filename().string());
    ++count;
  }
  EXPECT_EQ(count, kFirstErrorLine.size());
}

TEST(BadInput, InvalidUtf8NamesTheLine) {
  auto r = fe::compile(fe::Stage::Fragment, {{"u.frag", "void main() {\n  gl_FragColor = vec4(1.0);\n}\n// \xff\n"}});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].line, 4);
  EXPECT_NE(r.diagnostics[0].message.find("UTF-8"), std::string::npos);
}

TEST(BadInput, ValidUtf8InCommentsIsAccepted) {
  auto r = fe::compile(fe::Stage::Fragment, {{"u.frag", "// caf\xc3\xa9\nvoid main() { gl_FragColor = vec4(1.0); }\n"}});
  EXPECT_TRUE(r.ok()) << r.log();
}

TEST(BadInput, TenThousandNestedParentheses) {
  std::string text = "void main() { float x = " + std::string(10000, '(') + "1.0" + std::string(10000, ')') +
                     "; gl_FragColor = vec4(x); }\n";
  auto r = fe::compile(fe::Stage::Fragment, {{"deep.frag", text}});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].line, 1);
  EXPECT_NE(r.diagnostics[0].message.find("nested"), std::string::npos);
}

TEST(BadInput, ModerateNestingStillCompiles) {
  std::string text = "void main() { float x = " + std::string(100, '(') + "1.0" + std::string(100, ')') +
                     "; gl_FragColor = vec4(x); }\n";
  auto r = fe::compile(fe::Stage::Fragment, {{"deep.frag", text}});
  EXPECT_TRUE(r.ok()) << r.log();
}

TEST(BadInput, TenMegabyteSource) {
  std::string text = "void main() { float x = 0.0;\n";
  while (text.size() < 10u << 20) text += "x = x + 1.0;\n";
  text += "gl_FragColor = vec4(x); }\n";
  auto r = fe::compile(fe::Stage::Fragment, {{"huge.frag", text}});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.diagnostics[0].message.find("MiB"), std::string::npos);
}

TEST(BadInput, UnterminatedComment) {
  auto r = fe::compile(fe::Stage::Fragment, {{"c.frag", "void main() { gl_FragColor = vec4(1.0); }\n/* open\n\n"}});
  ASSERT_FALSE(r.ok());
  EXPECT_GE(r.diagnostics[0].line, 2);
  EXPECT_NE(r.diagnostics[0].message.find("comment"), std::string::npos);
}

TEST(BadInput, NoSources) {
  auto r = fe::compile(fe::Stage::Vertex, {});
  ASSERT_FALSE(r.ok());
  EXPECT_FALSE(r.diagnostics.empty());
}

namespace {

std::string repeated(const std::string& statement, int n) {
  std::string body;
  for (int i = 0; i < n; ++i) body += statement;
  return "uniform float u;\nvoid main() {\n  float x = 0.0;\n" + body + "  gl_FragColor = vec4(x);\n}\n";
}

}  // namespace

TEST(BadInput, TooManyLoopsAreRefusedWithTheLine) {
  // 90,000 sequential loops would take SPIRV-Tools' validator hours.
  auto r = fe::compile(fe::Stage::Fragment, {{"l.frag", repeated("  do x += 1.5; while (x < u);\n", 90000)}});
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 1u) << r.log();
  EXPECT_EQ(r.diagnostics[0].line, 3 + fe::limits().maxLoops + 1);
  EXPECT_NE(r.diagnostics[0].message.find("loops"), std::string::npos);
}

TEST(BadInput, TooManyBranchesAreRefused) {
  auto r = fe::compile(fe::Stage::Fragment, {{"b.frag", repeated("  x += (x > u || u < 1.0) ? 1.0 : 2.0;\n", 3000)}});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.log().find("branches"), std::string::npos) << r.log();
}

TEST(BadInput, ManyBranchesWithinTheLimitsCompile) {
  // Just under the branch limit; and words in comments and directives do not count.
  auto r = fe::compile(fe::Stage::Fragment, {{"ok.frag", repeated("  if (x > u) x = x + 1.5;\n", 4000)}});
  EXPECT_TRUE(r.ok()) << r.log();
  auto words = fe::compile(fe::Stage::Fragment, {{"w.frag", "#if 1\n// for while if ? && ||\n#endif\n" +
                                                                repeated("  x += 1.0; // if while\n", 10)}});
  EXPECT_TRUE(words.ok()) << words.log();
}
