#include <gtest/gtest.h>
#include <vgpu/frontend.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace fe = vgpu::frontend;

namespace {

std::string readShader(const std::string& name) {
  std::ifstream f(std::string(VGPU_FRONTEND_TEST_DIR) + "/shaders/" + name);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

fe::CompileResult compileText(fe::Stage stage, const std::string& text, const std::string& name = "test.glsl") {
  return fe::compile(stage, {fe::Source{name, text}});
}

const fe::Uniform* findUniform(const fe::Shader& sh, const std::string& name) {
  for (const fe::Uniform& u : sh.iface.uniforms)
    if (u.name == name) return &u;
  return nullptr;
}

const fe::Variable* findVar(const std::vector<fe::Variable>& vars, const std::string& name) {
  for (const fe::Variable& v : vars)
    if (v.name == name) return &v;
  return nullptr;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

TEST(Frontend, LectureExampleCompilesAndValidates) {
  auto vs = fe::compile(fe::Stage::Vertex, {{"normals.vert", readShader("normals.vert")}});
  ASSERT_TRUE(vs.ok()) << vs.log();
  auto fs = fe::compile(fe::Stage::Fragment, {{"normals.frag", readShader("normals.frag")}});
  ASSERT_TRUE(fs.ok()) << fs.log();
  EXPECT_EQ(fe::validate(vs.shader->spirv), "");
  EXPECT_EQ(fe::validate(fs.shader->spirv), "");
  EXPECT_EQ(vs.shader->version, 110);
  // ftransform() is lowered to the fixed-function transform.
  EXPECT_TRUE(contains(vs.shader->iface.builtinsRead, "gl_ModelViewProjectionMatrix"));
  EXPECT_TRUE(contains(vs.shader->iface.builtinsRead, "gl_Vertex"));
  EXPECT_TRUE(contains(vs.shader->iface.builtinsRead, "gl_Normal"));
  EXPECT_TRUE(contains(vs.shader->iface.builtinsWritten, "gl_Position"));
  const fe::Variable* color = findVar(vs.shader->iface.outputs, "color");
  ASSERT_NE(color, nullptr);
  EXPECT_EQ(color->type.glsl(), "vec4");
  EXPECT_TRUE(fe::link(vs.shader.get(), fs.shader.get()).ok());
  EXPECT_TRUE(contains(fs.shader->iface.builtinsWritten, "gl_FragColor"));
}

TEST(Frontend, DebugInformationIsKept) {
  auto vs = fe::compile(fe::Stage::Vertex, {{"normals.vert", readShader("normals.vert")}});
  ASSERT_TRUE(vs.ok()) << vs.log();
  std::string dis = fe::disassemble(vs.shader->spirv);
  EXPECT_NE(dis.find("OpLine"), std::string::npos);
  EXPECT_NE(dis.find("OpSource GLSL 110"), std::string::npos);
  EXPECT_NE(dis.find("OpString \"normals.vert\""), std::string::npos);
  EXPECT_NE(dis.find("OpName %color \"color\""), std::string::npos);
}

TEST(Frontend, EveryBuiltInStateMemberReflects) {
  auto vs = fe::compile(fe::Stage::Vertex, {{"builtin_state.vert", readShader("builtin_state.vert")}});
  ASSERT_TRUE(vs.ok()) << vs.log();
  const fe::Shader& sh = *vs.shader;
  for (const char* member : {"ambient", "diffuse", "specular", "position", "halfVector", "spotDirection",
                             "spotExponent", "spotCutoff", "spotCosCutoff", "constantAttenuation",
                             "linearAttenuation", "quadraticAttenuation"}) {
    for (int light = 0; light < fe::limits().maxLights; ++light) {
      std::string name = "gl_LightSource[" + std::to_string(light) + "]." + member;
      const fe::Uniform* u = findUniform(sh, name);
      ASSERT_NE(u, nullptr) << name;
      EXPECT_TRUE(u->builtin);
    }
  }
  EXPECT_EQ(findUniform(sh, "gl_LightSource[8].ambient"), nullptr) << "GL 2.1 has 8 lights";
  const fe::Uniform* spot = findUniform(sh, "gl_LightSource[1].spotDirection");
  ASSERT_NE(spot, nullptr);
  EXPECT_EQ(spot->type.glsl(), "vec3");
  // 5 vec4 (ambient ... halfVector) + vec3 spotDirection + 6 floats = 29 scalars per light.
  EXPECT_EQ(findUniform(sh, "gl_LightSource[1].ambient")->scalarOffset, 29u);
  EXPECT_EQ(spot->scalarOffset, 29u + 20u);
  for (const char* m : {"emission", "ambient", "diffuse", "specular", "shininess"})
    EXPECT_NE(findUniform(sh, std::string("gl_FrontMaterial.") + m), nullptr) << m;
  EXPECT_NE(findUniform(sh, "gl_LightModel.ambient"), nullptr);
  const fe::Uniform* tm = findUniform(sh, "gl_TextureMatrix[0]");
  ASSERT_NE(tm, nullptr);
  EXPECT_EQ(tm->type.glsl(), "mat4");
  EXPECT_EQ(findUniform(sh, "gl_NormalMatrix")->type.glsl(), "mat3");
  for (const char* m : {"gl_ModelViewMatrix", "gl_ProjectionMatrix", "gl_ModelViewProjectionMatrix",
                        "gl_ModelViewMatrixInverse", "gl_ProjectionMatrixInverse",
                        "gl_ModelViewProjectionMatrixInverse", "gl_ModelViewMatrixTranspose",
                        "gl_ModelViewMatrixInverseTranspose", "gl_ModelViewProjectionMatrixInverseTranspose",
                        "gl_NormalScale"}) {
    EXPECT_NE(findUniform(sh, m), nullptr) << m;
    EXPECT_TRUE(contains(sh.iface.builtinsRead, m)) << m;
  }
  EXPECT_TRUE(contains(sh.iface.builtinsRead, "gl_LightSource"));
  EXPECT_TRUE(contains(sh.iface.builtinsRead, "gl_FrontMaterial"));
  EXPECT_TRUE(contains(sh.iface.builtinsRead, "gl_LightModel"));
}

TEST(Frontend, UserInterfaceReflectsGLNamesTypesAndInitializers) {
  auto vs = fe::compile(fe::Stage::Vertex, {{"user_interface.vert", readShader("user_interface.vert")}});
  ASSERT_TRUE(vs.ok()) << vs.log();
  const fe::Shader& sh = *vs.shader;
  EXPECT_EQ(sh.version, 120);
  const fe::Variable* pos = findVar(sh.iface.inputs, "position");
  ASSERT_NE(pos, nullptr);
  EXPECT_EQ(pos->type.glsl(), "vec3");
  EXPECT_FALSE(pos->builtin);
  ASSERT_NE(findVar(sh.iface.inputs, "uv"), nullptr);
  EXPECT_EQ(findVar(sh.iface.outputs, "v_color")->type.glsl(), "vec3");

  const fe::Uniform* mvp = findUniform(sh, "mvp");
  ASSERT_NE(mvp, nullptr);
  EXPECT_EQ(mvp->type.glsl(), "mat4");
  const fe::Uniform* l2 = findUniform(sh, "lights[2].color");
  ASSERT_NE(l2, nullptr);
  EXPECT_EQ(l2->type.glsl(), "vec3");
  EXPECT_EQ(l2->variable, "lights");
  EXPECT_EQ(l2->scalarOffset, 2u * 6u + 3u);
  const fe::Uniform* w = findUniform(sh, "weights[0]");
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->arraySize, 4);
  EXPECT_EQ(w->elementStride, 1u);
  const fe::Uniform* scale = findUniform(sh, "scale");
  ASSERT_NE(scale, nullptr);
  EXPECT_EQ(scale->initializer, (std::vector<double>{2.0, 3.0}));
  const fe::Uniform* enabled = findUniform(sh, "enabled");
  ASSERT_NE(enabled, nullptr);
  EXPECT_EQ(enabled->type.base, fe::BaseType::Bool) << "bool uniforms reflect as bool after lowering";

  auto fs = fe::compile(fe::Stage::Fragment, {{"user_interface.frag", readShader("user_interface.frag")}});
  ASSERT_TRUE(fs.ok()) << fs.log();
  const fe::Uniform* tex = findUniform(*fs.shader, "tex");
  ASSERT_NE(tex, nullptr);
  EXPECT_EQ(tex->type.base, fe::BaseType::Sampler2D);
  EXPECT_TRUE(fe::link(vs.shader.get(), fs.shader.get()).ok());
}

TEST(Frontend, BoolUniformsOfEveryShapeValidate) {
  auto r = compileText(fe::Stage::Fragment,
                       "#version 120\n"
                       "uniform bool b; uniform bvec3 bv; uniform bool arr[3];\n"
                       "uniform struct S { bool on; bvec2 two; float f; } s[2];\n"
                       "uniform struct T { bool b; float g; } t;\n"
                       "uniform bool init = true;\n"
                       "void main() {\n"
                       "  S copy = s[1];\n"
                       "  bool any3 = any(bv) || arr[2] || copy.on || s[0].two.y || init;\n"
                       "  gl_FragColor = vec4((b && any3 && t.b) ? 1.0 : 0.0, copy.f + s[0].f, t.g, 1.0);\n"
                       "}\n");
  ASSERT_TRUE(r.ok()) << r.log();
  EXPECT_EQ(fe::validate(r.shader->spirv), "");
  EXPECT_NE(findUniform(*r.shader, "s[1].two"), nullptr);
  EXPECT_EQ(findUniform(*r.shader, "s[1].two")->type.glsl(), "bvec2");
  EXPECT_EQ(findUniform(*r.shader, "init")->initializer, std::vector<double>{1.0});
}

TEST(Frontend, VersionsAndDefaults) {
  auto es = compileText(fe::Stage::Fragment,
                        "#version 100\nprecision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n");
  ASSERT_TRUE(es.ok()) << es.log();
  EXPECT_TRUE(es.shader->es);
  EXPECT_EQ(es.shader->version, 100);
  auto v130 = compileText(fe::Stage::Fragment, "#version 130\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  ASSERT_TRUE(v130.ok()) << v130.log();
  EXPECT_EQ(v130.shader->version, 130);
  fe::Options o;
  o.defaultVersion = 120;
  auto d = fe::compile(fe::Stage::Fragment, {{"x.frag", "void main() { gl_FragColor = vec4(1.0); }\n"}}, o);
  ASSERT_TRUE(d.ok()) << d.log();
  EXPECT_EQ(d.shader->version, 120);
}

TEST(Frontend, SeveralCompilationUnitsMakeOneStage) {
  auto r = fe::compile(fe::Stage::Fragment,
                       {{"a.frag", "vec4 color();\nvoid main() { gl_FragColor = color(); }\n"},
                        {"b.frag", "vec4 color() { return vec4(0.5); }\n"}});
  ASSERT_TRUE(r.ok()) << r.log();
  auto missing = fe::compile(fe::Stage::Fragment, {{"a.frag", "vec4 color();\nvoid main() { gl_FragColor = color(); }\n"}});
  EXPECT_FALSE(missing.ok());
}

TEST(Frontend, ErrorsCarryFileAndLine) {
  auto r = compileText(fe::Stage::Fragment, "void main() {\n  gl_FragColor = vec4(1.0);\n  float x = ;\n}\n",
                       "broken.frag");
  ASSERT_FALSE(r.ok());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].file, "broken.frag");
  EXPECT_EQ(r.diagnostics[0].line, 3);
  EXPECT_EQ(r.diagnostics[0].str().rfind("broken.frag:3: error: ", 0), 0u) << r.diagnostics[0].str();

  auto undeclared = compileText(fe::Stage::Vertex, "void main() {\n\n\n\n  gl_Position = nowhere;\n}\n", "u.vert");
  ASSERT_FALSE(undeclared.ok());
  EXPECT_EQ(undeclared.diagnostics[0].line, 5);
  EXPECT_NE(undeclared.diagnostics[0].message.find("nowhere"), std::string::npos);
}

TEST(Frontend, FirstLineOffsetsLocations) {
  fe::Source s{"test.shader_test", "void main() {\n  gl_FragColor = vec4(1.0)\n}\n", 40};
  auto r = fe::compile(fe::Stage::Fragment, {s});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].line, 42) << r.log();
}

TEST(Frontend, TypeNames) {
  EXPECT_EQ((fe::Type{fe::BaseType::Float, 2, 3}).glsl(), "mat2x3");
  EXPECT_EQ((fe::Type{fe::BaseType::Float, 3, 3}).glsl(), "mat3");
  EXPECT_EQ((fe::Type{fe::BaseType::Int, 1, 4}).glsl(), "ivec4");
  EXPECT_EQ((fe::Type{fe::BaseType::Bool, 1, 2}).glsl(), "bvec2");
  EXPECT_EQ((fe::Type{fe::BaseType::Sampler2DShadow, 1, 1}).glsl(), "sampler2DShadow");
}

TEST(Frontend, NestedScopesCompile) {
  // glslang's debug-scope path crashed on blocks inside selections; the frontend must not take it.
  auto r = compileText(fe::Stage::Vertex,
                       "#version 120\nuniform float a;\nvarying vec4 c;\n"
                       "void main() {\n  if (a > 0.0) {\n    { float t = max(a, 1.0); c = vec4(t); }\n  } else {\n"
                       "    do { float u = a; c = vec4(u); } while (false);\n  }\n  gl_Position = gl_Vertex;\n}\n");
  ASSERT_TRUE(r.ok()) << r.log();
}

TEST(Frontend, LineContinuationsAndFloatSuffixesAsMesaAcceptsThem) {
  auto r = compileText(fe::Stage::Fragment,
                       "#define RED \\\n  vec4(1.0f, 0.0, 0.0, 1.0)\n"
                       "void main() { float h = 0x1f == 31 ? 2.5e1F : .5f; gl_FragColor = RED * h; }\n"
                       "void broken() { float x = ; }\n",
                       "cont.frag");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].line, 4) << "a continuation must not shift later lines: " << r.log();
  auto ok = compileText(fe::Stage::Fragment,
                        "#define RED \\\n  vec4(1.0f, 0.0, 0.0, 1.0)\n"
                        "void main() { float h = 0x1f == 31 ? 2.5e1F : .5f; gl_FragColor = RED * h; }\n");
  EXPECT_TRUE(ok.ok()) << ok.log();
}

namespace {

vgpu::frontend::CompileResult fs120(const std::string& body) {
  return vgpu::frontend::compile(vgpu::frontend::Stage::Fragment,
                                 {{"c.frag", "#version 120\nuniform mat2 u;\nvoid main() {\n" + body + "}\n"}});
}

}  // namespace

TEST(ConstInitializers, BuiltInCallsOnConstantsAreConstantExpressions) {
  // glslang cannot fold transpose or matrixCompMult; GLSL 1.20 and Mesa take them.
  auto r = fs120(
      "  const mat2 m = mat2(1.0, 2.0, 4.0, 8.0);\n  const mat2 t = transpose(m);\n"
      "  const mat2 c = matrixCompMult(t, transpose(t));\n  gl_FragColor = vec4(c[0], c[1]);\n");
  EXPECT_TRUE(r.ok()) << r.log();
}

TEST(ConstInitializers, NonConstantInitializerIsAnError) {
  auto r = fs120("  const mat2 t = transpose(u);\n  gl_FragColor = vec4(t[0], t[1]);\n");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.log().find("c.frag:4: error: 't': the initializer of a const variable must be a constant expression"),
            std::string::npos)
      << r.log();
  auto plain = fs120("  const float x = u[0][0];\n  gl_FragColor = vec4(x);\n");
  EXPECT_FALSE(plain.ok());
}

TEST(ConstInitializers, FoldedConstStaysReadOnly) {
  auto r = fs120(
      "  const mat2 t = transpose(mat2(1.0));\n  vec4 c = vec4(t[0], t[1]);\n  t[0] = vec2(2.0);\n"
      "  gl_FragColor = c;\n");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.log().find("c.frag:6: error: "), std::string::npos) << r.log();
  EXPECT_NE(r.log().find("const"), std::string::npos) << r.log();
}

TEST(ConstantExpressions, ArraySizesFoldAsGlsl120AndMesaFoldThem) {
  // Each size is 1 when folded right: aggregate comparisons used in a further comparison,
  // built-ins glslang does not fold, a const struct's members, single-precision rounding.
  auto r = fs120(
      "  float[(vec2(-0.1, -1.2) == vec2(-0.1, -1.2)) == true ? 1 : -1] a0;\n"
      "  float[(mat2(1.6, 1.53, 0.76, -1.0) != mat2(1.6, 1.53, 0.76, -1.0)) == false ? 1 : -1] a1;\n"
      "  float[int(transpose(mat2(1.0, 2.0, 3.0, 4.0))[0][1]) - 2] a2;\n"
      "  float[matrixCompMult(mat2(2.0), mat2(0.5))[1][1] == 1.0 ? 1 : -1] a3;\n"
      "  float[int(16777216.0 + 1.0 - 16777216.0) + 1] a4;\n"
      "  gl_FragColor = vec4(a0.length() + a1.length() + a2.length() + a3.length() + a4.length());\n");
  EXPECT_TRUE(r.ok()) << r.log();
  auto structs = fe::compile(fe::Stage::Vertex, {{"s.vert",
      "#version 120\nstruct S { float a; vec2 b; };\nconst S s = S(1.0, vec2(2.0, 3.0));\n"
      "const S t = S(1.0, vec2(2, 3));\nuniform float u[s == t ? int(s.b.y) : -1];\n"
      "void main() { gl_Position = vec4(u[2]); }\n"}});
  EXPECT_TRUE(structs.ok()) << structs.log();
}

TEST(ConstantExpressions, ArraySizeOfAnotherTypeIsAnErrorOnItsLine) {
  auto r = fs120("  float x;\n  float[ivec2(1, 2)] a;\n  gl_FragColor = vec4(a.length());\n");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.log().find("c.frag:5: error: array size must be a constant integer expression, not ivec2"),
            std::string::npos)
      << r.log();
}

TEST(ConstantExpressions, NonConstantsAreLeftToTheCompiler) {
  // A local variable shadowing a const, a uniform, a user function: not constant expressions.
  auto shadow = fe::compile(fe::Stage::Fragment, {{"c.frag",
      "#version 120\nconst int n = 2;\nvoid main() {\n  int n = 3;\n  float a[n];\n  gl_FragColor = vec4(a[0]);\n}\n"}});
  EXPECT_FALSE(shadow.ok());
  EXPECT_NE(shadow.log().find("c.frag:5: error:"), std::string::npos) << shadow.log();
  auto uniform = fs120("  float a[int(u[0][0])];\n  gl_FragColor = vec4(a[0]);\n");
  EXPECT_FALSE(uniform.ok());
  // In GLSL 1.10 a built-in call is not a constant expression.
  auto old = fe::compile(fe::Stage::Fragment, {{"c.frag",
      "#version 110\nvoid main() {\n  float a[int(abs(-2.0))];\n  const float x = abs(-2.0);\n"
      "  gl_FragColor = vec4(a[0]);\n}\n"}});
  EXPECT_FALSE(old.ok());
  EXPECT_NE(old.log().find("c.frag:3: error: array size must be a constant integer expression"), std::string::npos)
      << old.log();
  EXPECT_NE(old.log().find("c.frag:4: error: 'x': the initializer of a const variable must be a constant"),
            std::string::npos)
      << old.log();
  // No implicit conversion of arrays.
  auto arrays = fe::compile(fe::Stage::Vertex, {{"c.vert",
      "#version 120\nuniform float a[] = int[](1, 2);\nvoid main() { gl_Position = vec4(a[0]); }\n"}});
  EXPECT_FALSE(arrays.ok());
}

TEST(Frontend, MixedIntFloatBuiltInCallsIn120OnlyAndNoSpuriousEndif) {
  const std::string body =
      "varying float x;\nvarying vec3 v;\nvoid main() {\n"
      "  gl_FragColor = vec4(min(x, 1), max(v, 0).x, clamp(x, 0, 1), clamp(v, 0.0, 1).y);\n}\n";
  auto ok = compileText(fe::Stage::Fragment, "#version 120\n" + body);
  EXPECT_TRUE(ok.ok()) << ok.log();
  // GLSL 1.10 has no implicit conversions: an error, as Mesa gives.
  auto old = compileText(fe::Stage::Fragment, "#version 110\n" + body);
  EXPECT_FALSE(old.ok());
  EXPECT_NE(old.log().find("test.glsl:5: error: 'min': no matching overloaded function"), std::string::npos)
      << old.log();
  // An error inside an #if block is the only one reported (no "missing #endif" after it).
  auto inIf = compileText(fe::Stage::Fragment, "#version 120\n#if 1\nvoid main() { gl_FragColor = vec4(y); }\n#endif\n");
  EXPECT_FALSE(inIf.ok());
  EXPECT_NE(inIf.log().find("test.glsl:3: error: 'y': undeclared identifier"), std::string::npos) << inIf.log();
  EXPECT_EQ(inIf.log().find("#endif"), std::string::npos) << inIf.log();
}

namespace {

// Compiles one unit without linking; the log when it fails, "" when it compiles.
std::string unitErrors(fe::Stage stage, const std::string& text) {
  fe::Options o;
  o.compileOnly = true;
  auto r = fe::compile(stage, {{"u.glsl", text}}, o);
  return r.ok() ? "" : r.log();
}

}  // namespace

TEST(Glsl110Rules, ErrorsGlslangLeavesOutHaveTheirLine) {
  const auto frag = fe::Stage::Fragment, vert = fe::Stage::Vertex;
  struct Case {
    fe::Stage stage;
    const char* text;
    const char* error;
  } cases[] = {
      {vert, "struct gl_Thing { vec4 a; };\nvoid main() { gl_Position = vec4(0.0); }\n",
       "u.glsl:1: error: 'gl_Thing': names starting with gl_ are reserved"},
      {frag, "struct S { float x; sampler2D t; };\nvoid f(out S p) {}\nvoid main() {}\n",
       "u.glsl:2: error: 'f': a structure containing a sampler can only be an in parameter"},
      {frag, "struct S { float x; sampler2D t; };\nvoid f(inout S p) {}\nvoid main() {}\n",
       "u.glsl:2: error: 'f': a structure containing a sampler can only be an in parameter"},
      {frag, "struct S { sampler2D t; };\nstruct T { S s; };\nuniform T u;\nT f() { return u; }\nvoid main() {}\n",
       "u.glsl:4: error: 'f': a function cannot return a structure containing a sampler"},
      {vert, "#version 110\nvoid f(out float x[2]) {}\nvoid main() { gl_Position = vec4(0.0); }\n",
       "u.glsl:2: error: 'f': an array cannot be an out or inout parameter before GLSL 1.20"},
      {vert, "void main() {\n  gl_Position = gl_Vertex;\n  gl_TexCoord[gl_MaxTextureCoords] = vec4(1.0);\n}\n",
       "u.glsl:3: error: gl_TexCoord[8] is past gl_MaxTextureCoords (8)"},
      {frag, "void main() {\n  if (false)\n    gl_FragColor = vec4(1.0);\n  gl_FragData[0] = vec4(1.0);\n}\n",
       "u.glsl:4: error: a fragment shader may write gl_FragColor or gl_FragData, not both"},
      {frag, "#define S(a) vec4(#a)\nvoid main() {}\n",
       "u.glsl:1: error: '#': the stringification operator is not part of GLSL's preprocessor"},
      {vert, "void f(void) {}\nvoid main() {\n  +f();\n}\n",
       "u.glsl:3: error: '+': unary + takes a number, a vector or a matrix, not void"},
      {vert, "#version 120\nuniform vec4 a[2];\nuniform vec4 b[2];\nvoid main() {\n  gl_Position = vec4(+a == b);\n}\n",
       "u.glsl:5: error: '+': unary + takes a number"},
      {vert, "#version 120\nvoid main() {\n  float[] x;\n  x[2] = 2.0;\n  float[2] x;\n  gl_Position = vec4(x[0]);\n}\n",
       "u.glsl:5: error: 'x': array sized 2, but element 2 was used before"},
      {vert, "#version 120\nfloat x[];\nvoid foo() { x[3] = 2.; }\nfloat x[] = float[2](1., 2.);\n"
             "void main() { foo(); gl_Position = vec4(x[0]); }\n",
       "u.glsl:4: error: 'x': array sized 2, but element 3 was used before"},
      {vert, "#version 120\nvoid main() {\n  float[ivec3(1, 2, 3)] a;\n  gl_Position = vec4(a.length());\n}\n",
       "u.glsl:3: error: array size must be a constant integer expression, not ivec3"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    std::string log = unitErrors(c.stage, c.text);
    EXPECT_NE(log.find(c.error), std::string::npos) << log;
  }
}

TEST(Glsl110Rules, WhatTheRulesAllowStillCompiles) {
  const auto frag = fe::Stage::Fragment, vert = fe::Stage::Vertex;
  const char* valid[][2] = {
      {"f", "struct S { float x; sampler2D t; };\nvec4 f(in S p) { return texture2D(p.t, vec2(p.x)); }\nvoid main() {}\n"},
      {"v", "#version 120\nvoid f(out float x[2]) { x[0] = 1.0; x[1] = 2.0; }\nvoid main() { gl_Position = vec4(0.0); }\n"},
      {"v", "#version 120\nvarying vec4 gl_TexCoord[gl_MaxTextureCoords];\n"
            "void main() { gl_TexCoord[gl_MaxTextureCoords - 1] = vec4(1.0); gl_Position = vec4(+1.0, +2.0, -(+3.0), 1.0); }\n"},
      {"f", "void main() { gl_FragData[0] = vec4(1.0); gl_FragData[1] = vec4(0.5); }\n"},
      {"f", "#ifdef NOT_DEFINED\n#define S(a) vec4(#a)\n#endif\n#define CAT(a, b) a ## b\nvoid main() {}\n"},
      {"v", "#version 120\nvoid main() {\n  float[] x;\n  x[1] = 2.0;\n  float[2] x;\n  gl_Position = vec4(x[0]);\n}\n"},
      {"f", "#if !defined __VERSION__ || !defined(__LINE__) || !defined __FILE__\n#error not defined\n#endif\n"
            "#if __VERSION__ != 110\n#error wrong version\n#endif\nvoid main() {}\n"},
  };
  for (const auto& v : valid) {
    SCOPED_TRACE(v[1]);
    EXPECT_EQ(unitErrors(v[0][0] == 'f' ? frag : vert, v[1]), "");
  }
}
