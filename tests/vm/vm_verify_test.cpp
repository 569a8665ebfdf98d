// The loader's last check (vm/src/verify.cpp) on hand-built code: an instruction whose registers,
// variable accesses or scratch space reach past what an executor allocates is refused, whatever
// lowering made it, and code that stays inside is let through.
#include <gtest/gtest.h>

#include "internal.h"

namespace vm = vgpu::vm;
using vm::HandlerId;
using vm::W;

namespace {

vm::Insn insn(HandlerId op, uint32_t d, uint32_t a, uint32_t b, uint32_t c, uint32_t n, uint32_t aux = 0) {
  vm::Insn i;
  i.op = op;
  i.fn = vm::kDispatch[uint32_t(op)];
  i.d = d; i.a = a; i.b = b; i.c = c; i.n = n; i.aux = aux;
  return i;
}

// The verdict on one instruction in a module of `regs` registers (and the error it gave).
struct Verdict {
  bool ok;
  std::string error;
};

Verdict check(vm::Module& m) {
  vm::Lowerer L{m, &m.code};
  bool ok = vm::verifyCode(L);
  EXPECT_EQ(ok, L.errors.empty());
  return {ok, L.errors.empty() ? "" : L.errors[0]};
}

vm::Module withRegisters(uint32_t regs) {
  vm::Module m;
  m.regWords = uint64_t(regs) * W;
  return m;
}

}  // namespace

TEST(VmVerify, AnOperandPastTheRegistersIsRefused) {
  vm::Module m = withRegisters(6);
  m.code.push_back(insn(HandlerId::FAdd, 0, 2 * W, 4 * W, 0, 2));  // registers 0-1 = 2-3 + 4-5
  EXPECT_TRUE(check(m).ok);
  m.code[0].n = 3;  // 4-6: one past the six registers
  Verdict v = check(m);
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.error.find("operand b spans 3 components past the module's values"), std::string::npos) << v.error;
}

TEST(VmVerify, AHandlerOfFixedSizesIsCheckedAtThoseSizes) {
  vm::Module m = withRegisters(7);
  // cross(a, b) moves three components whatever n says; a dot product writes one.
  m.code.push_back(insn(HandlerId::Cross, 0, 3 * W, 4 * W, 0, 1));  // b = registers 4-6: fits
  EXPECT_TRUE(check(m).ok);
  m.code[0].b = 5 * W;  // 5-7
  EXPECT_NE(check(m).error.find("operand b spans 3 components"), std::string::npos);
  m.code[0] = insn(HandlerId::Dot, 6 * W, 0, 3 * W, 0, 3);  // d = register 6, one component
  EXPECT_TRUE(check(m).ok);
  m.code[0] = insn(HandlerId::FAdd, 6 * W, 0, 3 * W, 0, 3);  // the same fields as an add: d spans 6-8
  EXPECT_NE(check(m).error.find("the result spans 3 components"), std::string::npos);
}

TEST(VmVerify, ScratchSpacePastABatchsIsRefused) {
  vm::Module m = withRegisters(200);
  m.code.push_back(insn(HandlerId::OuterProduct, 0, 100 * W, 150 * W, 0, 4, 4));  // 4x4: 16 components
  EXPECT_TRUE(check(m).ok);
  m.code[0].n = 9;  // 9 x 4 = 36 components of scratch, past the 32 of State::tmp
  m.code[0].aux = 4;
  Verdict v = check(m);
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.error.find("needs 36 components of scratch space, past the 32 a batch has"), std::string::npos) << v.error;
}

// A dynamic load reaches as far as the largest offset its access chain can give: a clamped index
// of 0..len-1 times the stride, plus the constant part, plus the components loaded.
TEST(VmVerify, ADynamicLoadIsBoundedByItsAccessChain) {
  vm::Module m = withRegisters(4);
  vm::Variable v;
  v.storage = vm::Storage::Private;
  v.scalars = 8;
  m.vars.push_back(v);
  m.aux = {1, 1 * W, 4, 2};  // one index (register 1) into 4 elements of stride 2
  m.code.push_back(insn(HandlerId::AccessChain, 2 * W, vm::kNone, 0, 0, 0, 0));  // offsets 0, 2, 4, 6
  m.code.push_back(insn(HandlerId::LoadDynamic, 0, 0, 2 * W, 0, 2));             // 2 components: up to 8
  EXPECT_TRUE(check(m).ok);
  m.code[0].c = 1;  // offsets 1..7: the last load reaches component 9 of 8
  Verdict r = check(m);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("its offsets reach component 9 of an object of 8"), std::string::npos) << r.error;
  // The chain placed after the load it feeds (a block laid out later) still bounds it.
  std::swap(m.code[0], m.code[1]);
  EXPECT_NE(check(m).error.find("its offsets reach component 9 of an object of 8"), std::string::npos);
}

TEST(VmVerify, AStaticStoreOutsideItsVariableIsRefused) {
  vm::Module m = withRegisters(4);
  vm::Variable v;
  v.storage = vm::Storage::Private;
  v.scalars = 4;
  m.vars.push_back(v);
  m.code.push_back(insn(HandlerId::StoreStatic, 0, 0, 1, 0, 3));  // components 1-3
  EXPECT_TRUE(check(m).ok);
  m.code[0].b = 2;  // 2-4
  EXPECT_NE(check(m).error.find("it moves components 2 to 5 of a variable of 4"), std::string::npos);
  m.code[0].a = 1;  // no variable 1
  EXPECT_NE(check(m).error.find("it names no variable of the module"), std::string::npos);
}
