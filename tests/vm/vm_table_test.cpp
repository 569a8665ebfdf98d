// The instruction table (vm/src/handlers.def) against what is expanded from it:
// every row's handler exists under its name and family, every SPIR-V row routes
// to its handler, every handler is reached by some row, and the bytecode printer
// names handlers with the source lines they came from.
#include <spirv/unified1/GLSL.std.450.h>
#include <spirv/unified1/spirv.hpp>

#include <regex>
#include <set>
#include <string>

#include "handlers.h"
#include "vm_test_util.h"

namespace vgpu::vm {
const char* opName(uint32_t op);
}

using namespace vgpu::vm;

namespace {

struct Row {
  const char* name;
  Family family;
  HandlerId id;
};

const Row kRows[] = {
#define VGPU_HANDLER(name, family, operands, meaning) {#name, Family::family, HandlerId::name},
#include "handlers.def"
};

struct SpirvRow {
  uint32_t op;
  const char* spelled;
  Family family;
  HandlerId handler;
  Lowering lowering;
};

const SpirvRow kSpirv[] = {
#define VGPU_SPIRV(op, family, handler, lowering) \
  {uint32_t(spv::op), #op, Family::family, HandlerId::handler, Lowering::lowering},
#include "handlers.def"
};

struct GlslRow {
  uint32_t inst;
  HandlerId handler;
  Lowering lowering;
};

const GlslRow kGlsl[] = {
#define VGPU_GLSL(inst, handler, lowering) {GLSLstd450##inst, HandlerId::handler, Lowering::lowering},
#include "handlers.def"
};

}  // namespace

TEST(VmTable, EveryHandlerHasItsNameFamilyAndCode) {
  std::set<std::string> names;
  std::set<Handler> code;
  ASSERT_EQ(sizeof kRows / sizeof kRows[0], size_t(HandlerId::Count));
  for (const Row& r : kRows) {
    const HandlerInfo& h = handlerInfo(r.id);
    EXPECT_STREQ(h.name, r.name);
    EXPECT_EQ(h.family, r.family) << r.name;
    EXPECT_NE(std::string(h.operands), "") << r.name;
    EXPECT_NE(std::string(h.meaning), "") << r.name;
    EXPECT_TRUE(names.insert(r.name).second) << "two rows named " << r.name;
    Handler fn = kDispatch[uint32_t(r.id)];
    EXPECT_NE(fn, nullptr) << r.name;
    EXPECT_TRUE(code.insert(fn).second) << r.name << " shares its code with another row";
  }
}

TEST(VmTable, EverySpirvRowRoutesToItsHandler) {
  std::set<uint32_t> seen;
  for (const SpirvRow& s : kSpirv) {
    EXPECT_TRUE(seen.insert(s.op).second) << s.spelled << " has two rows";
    // The header-generated opcode names agree with the table's spelling.
    EXPECT_STREQ(opName(s.op), s.spelled);
    Route r = spirvRoute(s.op);
    EXPECT_EQ(r.family, s.family) << s.spelled;
    EXPECT_EQ(r.handler, s.handler) << s.spelled;
    EXPECT_EQ(r.lowering, s.lowering) << s.spelled;
    // A row's handler is of its family, except Copy, which several families run.
    if (s.handler != HandlerId::None && s.handler != HandlerId::Copy) {
      EXPECT_EQ(handlerInfo(s.handler).family, s.family) << s.spelled;
    }
    // Value lowerings need a handler; control flow has none.
    EXPECT_EQ(s.lowering == Lowering::None || s.lowering == Lowering::ExtInst, s.handler == HandlerId::None)
        << s.spelled;
  }
  EXPECT_EQ(spirvRoute(spv::OpImageGather).family, Family::None);
  EXPECT_EQ(spirvRoute(spv::OpTypeFloat).family, Family::None);
  for (const GlslRow& g : kGlsl) {
    Route r = glslRoute(g.inst);
    EXPECT_EQ(r.handler, g.handler) << g.inst;
    EXPECT_EQ(r.lowering, g.lowering) << g.inst;
  }
  EXPECT_EQ(glslRoute(GLSLstd450PackDouble2x32).family, Family::None);
}

TEST(VmTable, EveryHandlerIsReachedByARow) {
  // Variants a lowering picks instead of the row's handler (their rows say when).
  std::set<HandlerId> reached = {HandlerId::SelectScalar, HandlerId::LoadUniform, HandlerId::LoadDynamic,
                                 HandlerId::LoadParam,    HandlerId::StoreDynamic, HandlerId::StoreParam,
                                 HandlerId::DerivativeZero, HandlerId::PowInt, HandlerId::VectorDivScalar};
  for (const SpirvRow& s : kSpirv) reached.insert(s.handler);
  for (const GlslRow& g : kGlsl) reached.insert(g.handler);
  for (const Row& r : kRows) EXPECT_TRUE(reached.count(r.id)) << r.name << " is reached by no row";
}

TEST(VmTable, BytecodeNamesHandlersAndSourceLines) {
  std::string err;
  auto p = vmtest::loadFS(
      "uniform vec3 k;\n"
      "varying vec3 n;\n"
      "void main() {\n"
      "  vec3 m = n * k;\n"
      "  gl_FragColor = vec4(normalize(m), dFdx(m.x));\n"
      "}\n",
      &err);
  ASSERT_TRUE(p) << err;
  std::string text = formatBytecode(*p);
  // Each instruction line: location, handler name, operands, "; OpName %id".
  EXPECT_TRUE(std::regex_search(text, std::regex(R"(test\.glsl:4 +FMul +%(\d+) = %\d+, %\d+, n=3 +; OpFMul %\1\n)"))) << text;
  EXPECT_TRUE(std::regex_search(text, std::regex(R"(:4 +LoadUniform +%\S+ = k, off=0, n=3 +; OpLoad)"))) << text;
  EXPECT_TRUE(std::regex_search(text, std::regex(R"(:5 +Normalize +%\d+ = %\d+, n=3 +; OpExtInst)"))) << text;
  EXPECT_TRUE(std::regex_search(text, std::regex(R"(:5 +DPdxFine +%\S+ = %\S+, n=1 +; OpDPdx)"))) << text;
  EXPECT_TRUE(std::regex_search(text, std::regex(R"(StoreStatic +m, off=0, %\d+, n=3)"))) << text;
  EXPECT_TRUE(std::regex_search(text, std::regex(R"(Construct +%\d+ = \(%\d+, %\d+, %\d+, %\d+\))"))) << text;
  EXPECT_NE(text.find("function main (entry point)"), std::string::npos) << text;
  EXPECT_NE(text.find("return"), std::string::npos) << text;
}

TEST(VmTable, LoweringErrorsNameTheInstructionAndLine) {
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment,
                                   {{"bad.frag", "varying vec3 n;\nvoid main() {\n  vec3 m = n * n;\n  gl_FragColor = vec4(m, 1.0);\n}\n"}});
  ASSERT_TRUE(c.ok()) << c.log();
  std::vector<uint32_t> w = c.shader->spirv;
  // Make the OpFMul's first operand its result type, which has no value: a module the
  // validator would reject, loaded without it.
  bool edited = false;
  for (size_t i = 5; i < w.size(); i += w[i] >> 16) {
    if ((w[i] & 0xffff) == spv::OpFMul) {
      w[i + 3] = w[i + 1];
      edited = true;
      break;
    }
  }
  ASSERT_TRUE(edited);
  auto r = Program::load(w, {.validate = false});
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(std::regex_match(r.error, std::regex(R"(bad\.frag:3: error: OpFMul: id \d+ is used as a value but has none)")))
      << r.error;
}
