#include <gtest/gtest.h>
#include <vgpu/frontend.h>

namespace fe = vgpu::frontend;

namespace {

std::shared_ptr<const fe::Shader> stage(fe::Stage s, const char* name, const char* text) {
  auto r = fe::compile(s, {{name, text}});
  EXPECT_TRUE(r.ok()) << r.log();
  return r.shader;
}

}  // namespace

TEST(Link, MissingVaryingNamesBothSides) {
  auto vs = stage(fe::Stage::Vertex, "v.vert", "varying vec4 a;\nvoid main() { a = vec4(1.0); gl_Position = gl_Vertex; }\n");
  auto fs = stage(fe::Stage::Fragment, "f.frag", "varying vec4 a;\nvarying vec4 b;\nvoid main() { gl_FragColor = a + b; }\n");
  ASSERT_TRUE(vs && fs);
  fe::LinkResult r = fe::link(vs.get(), fs.get());
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  const std::string msg = r.diagnostics[0].str();
  EXPECT_EQ(msg.rfind("f.frag:2: error: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("'b'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fragment shader (f.frag:2)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("vertex shader (v.vert"), std::string::npos) << msg;
}

TEST(Link, DeclaredButUnwrittenVaryingIsAnError) {
  // As Mesa links GLSL 1.10/1.20: the vertex shader must write what the fragment shader reads.
  auto vs = stage(fe::Stage::Vertex, "v.vert", "varying vec4 a;\nvoid main() { gl_Position = gl_Vertex; }\n");
  auto fs = stage(fe::Stage::Fragment, "f.frag", "varying vec4 a;\nvoid main() { gl_FragColor = a; }\n");
  ASSERT_TRUE(vs && fs);
  fe::LinkResult r = fe::link(vs.get(), fs.get());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.log().find("not written by the vertex shader (v.vert:1)"), std::string::npos) << r.log();
}

TEST(Link, VertexShaderMustWriteGlPosition) {
  auto vs = stage(fe::Stage::Vertex, "v.vert", "void main() { gl_FrontColor = vec4(1.0); }\n");
  ASSERT_TRUE(vs);
  fe::LinkResult r = fe::link(vs.get(), nullptr);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.log().find("gl_Position"), std::string::npos) << r.log();
}

TEST(Link, CompileOnlyAcceptsAUnitWithoutMain) {
  fe::Options o;
  o.compileOnly = true;
  auto r = fe::compile(fe::Stage::Fragment, {{"helper.frag", "vec4 color() { return vec4(1.0); }\n"}}, o);
  ASSERT_TRUE(r.ok()) << r.log();
  EXPECT_TRUE(r.shader->spirv.empty());
  auto bad = fe::compile(fe::Stage::Fragment, {{"helper.frag", "vec4 color() { return vec4(1.0) }\n"}}, o);
  EXPECT_FALSE(bad.ok());
}

TEST(Link, VaryingTypeMismatch) {
  auto vs = stage(fe::Stage::Vertex, "v.vert", "varying vec3 a;\nvoid main() { a = vec3(1.0); gl_Position = gl_Vertex; }\n");
  auto fs = stage(fe::Stage::Fragment, "f.frag", "varying vec4 a;\nvoid main() { gl_FragColor = a; }\n");
  ASSERT_TRUE(vs && fs);
  fe::LinkResult r = fe::link(vs.get(), fs.get());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.log().find("vec4 in the fragment shader"), std::string::npos) << r.log();
  EXPECT_NE(r.log().find("vec3 in the vertex shader"), std::string::npos) << r.log();
}

TEST(Link, UniformTypesMustAgree) {
  auto vs = stage(fe::Stage::Vertex, "v.vert", "uniform vec4 u;\nvoid main() { gl_Position = gl_Vertex + u; }\n");
  auto fs = stage(fe::Stage::Fragment, "f.frag", "uniform vec3 u;\nvoid main() { gl_FragColor = vec4(u, 1.0); }\n");
  ASSERT_TRUE(vs && fs);
  fe::LinkResult r = fe::link(vs.get(), fs.get());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.log().find("uniform 'u'"), std::string::npos) << r.log();
}

TEST(Link, BuiltInVaryingsNeedNoDeclaration) {
  auto vs = stage(fe::Stage::Vertex, "v.vert", "void main() { gl_Position = gl_Vertex; }\n");
  auto fs = stage(fe::Stage::Fragment, "f.frag", "void main() { gl_FragColor = gl_Color + gl_TexCoord[0]; }\n");
  ASSERT_TRUE(vs && fs);
  EXPECT_TRUE(fe::link(vs.get(), fs.get()).ok());
  EXPECT_TRUE(fe::link(nullptr, fs.get()).ok());
}

TEST(Link, DeclaredButUnreadVaryingNeedsNoWriter) {
  auto vs = stage(fe::Stage::Vertex, "v.vert", "varying vec4 a;\nvoid main() { gl_Position = gl_Vertex; }\n");
  auto fs = stage(fe::Stage::Fragment, "f.frag", "varying vec4 a;\nvoid main() { gl_FragColor = vec4(1.0); }\n");
  ASSERT_TRUE(vs && fs);
  EXPECT_TRUE(fe::link(vs.get(), fs.get()).ok()) << fe::link(vs.get(), fs.get()).log();
}

namespace {

fe::CompileResult twoUnits(const char* a, const char* b) {
  return fe::compile(fe::Stage::Vertex, {{"a.vert", a}, {"b.vert", b}});
}

const char* kMain = "void main() { gl_Position = gl_Vertex * g; }\n";

}  // namespace

TEST(Link, SharedGlobalWithEqualConstantInitializers) {
  auto r = twoUnits("float g = 1.0;\nvoid f() {}\n", (std::string("float g = 1.0;\n") + kMain).c_str());
  EXPECT_TRUE(r.ok()) << r.log();
}

TEST(Link, SharedGlobalInitializedInOneUnitOnly) {
  auto r = twoUnits("float g;\nvoid f() {}\n", (std::string("float g = 2.0;\n") + kMain).c_str());
  EXPECT_TRUE(r.ok()) << r.log();
}

TEST(Link, SharedGlobalWithDifferentConstantInitializers) {
  auto r = twoUnits("float g = 1.0;\nvoid f() {}\n", (std::string("\nfloat g = 2.0;\n") + kMain).c_str());
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 1u) << r.log();
  const std::string msg = r.diagnostics[0].str();
  EXPECT_EQ(msg.rfind("b.vert:2: error: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("different values"), std::string::npos) << msg;
  EXPECT_NE(msg.find("a.vert:1"), std::string::npos) << msg;
}

TEST(Link, SharedGlobalWithNonConstantInitializers) {
  // Even equal expressions: a non-constant initializer may appear in one unit only.
  auto r = twoUnits("uniform float u;\nfloat g = sin(u);\nvoid f() {}\n",
                    (std::string("uniform float u;\nfloat g = sin(u);\n") + kMain).c_str());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.log().find("non-constant initializer"), std::string::npos) << r.log();
}

TEST(Link, LocalAssignmentsAreNotInitializers) {
  auto r = twoUnits("float g = 1.0;\nvoid f() { g = 3.0; }\n",
                    "float g;\nvoid main() { float g2 = 2.0; g = g2; gl_Position = gl_Vertex * g; }\n");
  EXPECT_TRUE(r.ok()) << r.log();
}

TEST(Link, IntegerBuiltInsInSeveralUnitsAreDefinedOnce) {
  // Each unit calls integer min before 1.30; one definition must reach the linker.
  auto r = fe::compile(fe::Stage::Vertex,
                       {{"a.vert", "uniform int u;\nint f() { return min(u, 2) + clamp(u, 0, 1); }\n"},
                        {"b.vert", "uniform int u;\nint f();\nvoid main() { gl_Position = gl_Vertex * float(min(f(), u)); }\n"}});
  EXPECT_TRUE(r.ok()) << r.log();
}

TEST(Link, UndefinedFunctionCalledOnlyFromFoldedBranches) {
  // As Mesa folds `if (false)` and constant built-in comparisons away before linking.
  auto r = fe::compile(fe::Stage::Fragment,
                       {{"f.frag",
                         "void never();\nvec2 neither(float x);\nvoid main() {\n  gl_FragColor = vec4(1.0);\n"
                         "  if (false) never();\n  else if (sqrt(4.0) != 2.0) gl_FragColor.xy = neither(1.0);\n}\n"}});
  EXPECT_TRUE(r.ok()) << r.log();
}

TEST(Link, UndefinedFunctionCalledFromLiveCodeIsAnError) {
  auto r = fe::compile(fe::Stage::Fragment,
                       {{"f.frag", "uniform bool u;\nvoid never();\nvoid main() {\n  gl_FragColor = vec4(1.0);\n"
                                   "  if (u) never();\n  if (false) never();\n}\n"}});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.log().find("never"), std::string::npos) << r.log();
}
