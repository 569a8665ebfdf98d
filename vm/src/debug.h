// The debug hook's view of a running batch (only built when a hook is attached).
#pragma once

#include "internal.h"

namespace vgpu::vm {

struct DebugCtx final : DebugView {
  DebugCtx(State& s, DebugHook* hook) : s(s), hook(hook) {}
  State& s;
  DebugHook* hook;
  uint32_t src = 0;
  uint32_t locIndex = kNone;
  SourceLocation loc;

  const Program& program() const override;
  const SourceLocation& location() const override { return loc; }
  std::span<const int> callStack() const override { return s.callStack; }
  LaneMask activeMask() const override { return s.mask; }
  uint32_t opcode() const override { return s.m->srcs[src].opcode; }
  uint32_t resultId() const override { return s.m->srcs[src].result; }
  ValueRef value(uint32_t id) const override;
  ValueRef lookup(std::string_view name) const override;
  std::vector<NamedValue> visible() const override;
  bool write(uint32_t id, int lane, std::span<const uint32_t> scalars) const override;
};

// Called before each instruction when a hook is attached; false aborts the batch.
bool debugStep(State& s, uint32_t src);

}  // namespace vgpu::vm
