// The straight-line trace of the entry function's lane-uniform start (LoadOptions::
// traceUniformFlow, vm/src/trace.cpp): how far it reaches, and that a run with it computes
// what the scheduler computes block by block (without the trace, and with a debug hook).
#include <algorithm>

#include "internal.h"
#include "vm_test_util.h"

using namespace vmtest;
using vgpu::vm::LaneMask;

namespace {

std::shared_ptr<const vgpu::vm::Program> loadWith(const std::string& src, bool trace) {
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment, {{"trace.frag", src}});
  EXPECT_TRUE(c.ok()) << c.log();
  if (!c.ok()) return nullptr;
  vgpu::vm::LoadOptions opt;
  opt.traceUniformFlow = trace;
  auto r = vgpu::vm::Program::load(c.shader->spirv, opt);
  EXPECT_TRUE(r.ok()) << r.error;
  return r.program;
}

const vgpu::vm::Function& entry(const vgpu::vm::Program& p) { return p.impl().funcs[size_t(p.impl().entry)]; }

struct EveryStep : vgpu::vm::DebugHook {
  bool onInstruction(const vgpu::vm::DebugView&) override { return true; }
};

// One run's outputs (gl_FragColor of the active lanes), error, killed lanes and budget used.
struct Outcome {
  std::vector<float> color;
  std::string error;
  LaneMask killed = 0;
  uint64_t used = 0;
  bool operator==(const Outcome&) const = default;
};

Outcome runOnce(std::shared_ptr<const vgpu::vm::Program> p, bool hook, LaneMask active, uint64_t budget,
                const std::vector<float>& uniform = {}) {
  Runner r(p);
  for (int l = 0; l < kLanes; l++) r.input("k", 0, l, float(l % 7) - 1.0f);
  if (!uniform.empty()) r.uniform("u", uniform);
  r.exec().setBudget(budget);
  EveryStep every;
  const vgpu::vm::RunResult res = r.run(active, 0, hook ? &every : nullptr);
  Outcome o;
  for (int l = 0; l < kLanes; l++)
    for (uint32_t c = 0; c < 4; c++) o.color.push_back(active >> l & 1 ? r.out("gl_FragColor", c, l) : 0.0f);
  o.error = res.ok ? "" : res.error;
  o.killed = res.killed;
  o.used = r.exec().budgetUsed();
  return o;
}

// The run with the trace, the run without it and the run with a debug hook agree, on every lane
// and on a part of them; returns the first.
Outcome sameEveryWay(const std::string& src, uint64_t budget = ~uint64_t(0), const std::vector<float>& uniform = {}) {
  auto traced = loadWith(src, true), plain = loadWith(src, false);
  if (!traced || !plain) return {};
  Outcome first;
  for (LaneMask active : {vgpu::vm::kAllLanes, LaneMask(0x00ff0f0f0ff0f00full)}) {
    const Outcome t = runOnce(traced, false, active, budget, uniform);
    EXPECT_EQ(t, runOnce(plain, false, active, budget, uniform)) << "without the trace: " << t.error;
    EXPECT_EQ(t, runOnce(traced, true, active, budget, uniform)) << "with a debug hook: " << t.error;
    if (active == vgpu::vm::kAllLanes) first = t;
  }
  return first;
}

}  // namespace

TEST(VmTrace, ConstantTripLoopRunsAsOneTrace) {
  const std::string src = R"(
varying float k;
uniform float u[3];
void main() {
  float acc = 0.0;
  for (int i = 0; i < 3; i++) acc += u[i] * k + float(i);
  gl_FragColor = vec4(acc, 0.0, 0.0, 1.0);
})";
  auto p = loadWith(src, true);
  ASSERT_TRUE(p);
  // The whole function, loop and all: block 0, three times round the loop's blocks, the exit.
  const vgpu::vm::Function& F = entry(*p);
  EXPECT_GE(F.traceBlocks, 12u) << vgpu::vm::formatTrace(*p);
  EXPECT_EQ(p->impl().blocks[F.blockBegin + F.traceExit].term, vgpu::vm::Term::Return) << vgpu::vm::formatTrace(*p);
  // The counter is folded: the loads of u are static ones at offsets 0, 1, 2.
  const std::string trace = vgpu::vm::formatTrace(*p);
  for (const char* off : {"u, off=0", "u, off=1", "u, off=2"}) EXPECT_NE(trace.find(off), std::string::npos) << trace;
  EXPECT_EQ(trace.find("AccessChain"), std::string::npos) << trace;
  EXPECT_EQ(trace.find("SLess"), std::string::npos) << trace;
  EXPECT_EQ(entry(*loadWith(src, false)).traceBlocks, 0u);
  const Outcome o = sameEveryWay(src, ~uint64_t(0), {0.5f, -2.0f, 4.0f});
  EXPECT_EQ(o.error, "");
  for (int l = 0; l < kLanes; l++) {
    const float k = float(l % 7) - 1.0f;
    float acc = 0.0f;
    const float u[3] = {0.5f, -2.0f, 4.0f};
    for (int i = 0; i < 3; i++) acc += u[i] * k + float(i);
    EXPECT_EQ(o.color[size_t(l) * 4], acc) << l;
  }
}

TEST(VmTrace, StopsAtAConditionOnAnInput) {
  const std::string src = R"(
varying float k;
void main() {
  float acc = 1.0;
  for (int i = 0; i < int(k); i++) acc *= 1.5;
  for (int j = 0; j < 4; j++) acc += 1.0;
  gl_FragColor = vec4(acc, 0.0, 0.0, 1.0);
})";
  auto p = loadWith(src, true);
  ASSERT_TRUE(p);
  // Block 0, the loop's header, its condition: the terminator of the condition goes by lane.
  const vgpu::vm::Function& F = entry(*p);
  EXPECT_GE(F.traceBlocks, 1u);
  EXPECT_LE(F.traceBlocks, 3u) << vgpu::vm::formatTrace(*p);
  EXPECT_EQ(p->impl().blocks[F.blockBegin + F.traceExit].term, vgpu::vm::Term::Cond);
  const Outcome o = sameEveryWay(src);
  for (int l = 0; l < kLanes; l++) {
    float acc = 1.0f;
    for (int i = 0; i < l % 7 - 1; i++) acc *= 1.5f;
    EXPECT_EQ(o.color[size_t(l) * 4], acc + 4.0f) << l;
  }
}

TEST(VmTrace, ABudgetThatRunsOutInsideTheTraceStopsAsWithoutIt) {
  const std::string src = R"(
varying float k;
void main() {
  float acc = 0.0;
  for (int i = 0; i < 200; i++) acc += k;
  gl_FragColor = vec4(acc, 0.0, 0.0, 1.0);
})";
  auto p = loadWith(src, true);
  ASSERT_TRUE(p);
  const vgpu::vm::Function& F = entry(*p);
  ASSERT_GE(F.traceBlocks, 100u) << vgpu::vm::formatTrace(*p);
  const uint64_t cost = F.traceCost * kLanes;
  // Past the trace's cost, within it, at its first block: the same error and budget used.
  for (uint64_t budget : {cost * 2, cost, cost - 1, cost / 2, uint64_t(kLanes)}) {
    const Outcome o = sameEveryWay(src, budget);
    if (budget >= cost) {
      EXPECT_EQ(o.error, "") << budget;
    } else {
      EXPECT_NE(o.error.find("instruction budget exceeded (" + std::to_string(budget) + " lane-instructions)"),
                std::string::npos)
          << o.error;
      EXPECT_EQ(o.used, budget);
    }
  }
}

TEST(VmTrace, OutOfRangeConstantIndicesAreClampedAsAtRunTime) {
  const std::string src = R"(
varying float k;
uniform float u[3];
void main() {
  float acc = 0.0, local[4];
  for (int i = 0; i < 4; i++) local[i] = k * float(i + 1);
  for (int i = -2; i < 6; i++) acc = acc * 2.0 + u[i] + local[i];
  gl_FragColor = vec4(acc, 0.0, 0.0, 1.0);
})";
  auto p = loadWith(src, true);
  ASSERT_TRUE(p);
  const std::string trace = vgpu::vm::formatTrace(*p);
  EXPECT_EQ(trace.find("AccessChain"), std::string::npos) << trace;
  EXPECT_EQ(trace.find("LoadDynamic"), std::string::npos) << trace;
  EXPECT_EQ(trace.find("StoreDynamic"), std::string::npos) << trace;
  const std::vector<float> u = {1.0f, 10.0f, 100.0f};
  const Outcome o = sameEveryWay(src, ~uint64_t(0), u);
  for (int l = 0; l < kLanes; l++) {
    const float k = float(l % 7) - 1.0f;
    float acc = 0.0f, local[4];
    for (int i = 0; i < 4; i++) local[i] = k * float(i + 1);
    for (int i = -2; i < 6; i++) acc = acc * 2.0f + u[size_t(std::clamp(i, 0, 2))] + local[std::clamp(i, 0, 3)];
    EXPECT_EQ(o.color[size_t(l) * 4], acc) << l;
  }
}

TEST(VmTrace, DiscardInsideTheLoop) {
  // A discard on the counter ends the trace with the kill; one on an input ends it at its condition.
  const std::string onCounter = R"(
varying float k;
void main() {
  float acc = 0.0;
  for (int i = 0; i < 4; i++) {
    if (i == 2) discard;
    acc += k;
  }
  gl_FragColor = vec4(acc, 0.0, 0.0, 1.0);
})";
  auto p = loadWith(onCounter, true);
  ASSERT_TRUE(p);
  const vgpu::vm::Function& F = entry(*p);
  EXPECT_EQ(p->impl().blocks[F.blockBegin + F.traceExit].term, vgpu::vm::Term::Kill) << vgpu::vm::formatTrace(*p);
  Outcome o = sameEveryWay(onCounter);
  EXPECT_EQ(o.killed, vgpu::vm::kAllLanes);

  const std::string onInput = R"(
varying float k;
void main() {
  float acc = 0.0;
  for (int i = 0; i < 4; i++) {
    if (k < float(i) - 1.5) discard;
    acc += k;
  }
  gl_FragColor = vec4(acc, 0.0, 0.0, 1.0);
})";
  o = sameEveryWay(onInput);
  LaneMask killed = 0;
  for (int l = 0; l < kLanes; l++)
    if (float(l % 7) - 1.0f < 1.5f) killed |= LaneMask(1) << l;
  EXPECT_EQ(o.killed, killed);
}

TEST(VmTrace, ASwitchAndAShortCircuitOnTheCounterAreFollowed) {
  const std::string src = R"(#version 130
varying float k;
void main() {
  float acc = 0.0;
  for (int i = 0; i < 5; i++) {
    switch (i) {
      case 1: acc += k; break;
      case 3: acc *= 2.0; break;
      default: acc -= 1.0;
    }
    if (i > 1 && i < 3) acc += 0.5;
  }
  gl_FragColor = vec4(acc, 0.0, 0.0, 1.0);
})";
  auto p = loadWith(src, true);
  ASSERT_TRUE(p);
  const vgpu::vm::Function& F = entry(*p);
  EXPECT_EQ(p->impl().blocks[F.blockBegin + F.traceExit].term, vgpu::vm::Term::Return) << vgpu::vm::formatTrace(*p);
  const Outcome o = sameEveryWay(src);
  for (int l = 0; l < kLanes; l++) {
    const float k = float(l % 7) - 1.0f;
    EXPECT_EQ(o.color[size_t(l) * 4], ((-1.0f + k - 1.0f + 0.5f) * 2.0f) - 1.0f) << l;
  }
}
