// The interpreter loop: min-pending-block scheduling over structured control
// flow with lane masks, calls with static frames, the instruction budget. Without a
// debug hook the entry function starts with its trace (trace.cpp): the blocks of its
// lane-uniform start as one straight-line run, then the scheduler from where it ends.
// runFunction<Debug> and doCall<Debug> exist twice: without a hook the loop has no
// per-instruction debugger check at all.
#include <emmintrin.h>

#include <algorithm>

#include "debug.h"
#include "internal.h"

namespace vgpu::vm {

struct Executor::State {
  vm::State s;
  std::shared_ptr<const Program> program;
  bool dirty = false;  // an aborted run left pending masks behind
  std::vector<uint32_t> resetVars;  // Private variables, and Outputs with initializers
};

namespace {

std::string where(const Module& m, uint32_t src) {
  const Loc& l = m.locs[m.srcs[src].loc];
  std::string f = m.files[l.file].empty() ? "<shader>" : m.files[l.file];
  return f + ":" + std::to_string(l.line);
}

void takeEdge(State& s, const Module& m, uint64_t* pend, uint64_t* bits, uint32_t edge, LaneMask lanes) {
  const Edge& e = m.edges[edge];
  if (e.copyBegin != e.copyEnd) {
    setMask(s, lanes);
    if (!e.viaTemp) {
      for (uint32_t c = e.copyBegin; c < e.copyEnd; c++) {
        const PhiCopy& p = m.phiCopies[c];
        copyMasked(s, s.regs + p.dst, s.regs + p.src, p.n);
      }
    } else {
      // Parallel copy: read every source before writing any phi.
      std::vector<uint32_t> tmp;
      for (uint32_t c = e.copyBegin; c < e.copyEnd; c++) {
        const PhiCopy& p = m.phiCopies[c];
        tmp.insert(tmp.end(), s.regs + p.src, s.regs + p.src + p.n * W);
      }
      size_t at = 0;
      for (uint32_t c = e.copyBegin; c < e.copyEnd; c++) {
        const PhiCopy& p = m.phiCopies[c];
        copyMasked(s, s.regs + p.dst, tmp.data() + at, p.n);
        at += p.n * W;
      }
    }
  }
  pend[e.target] |= lanes;
  bits[e.target >> 6] |= uint64_t(1) << (e.target & 63);
}

// The lanes whose word in w[0..W) equals v (four lanes a step: a compare and a movemask).
LaneMask lanesEqual(const uint32_t* w, uint32_t v) {
  const __m128i vv = _mm_set1_epi32(int(v));
  LaneMask t = 0;
  for (uint32_t l = 0; l < W; l += 4) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(w + l));
    t |= LaneMask(unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(x, vv))))) << l;
  }
  return t;
}

// A block costs its instructions (Block::cost: an instruction moving a large value counts once per
// 64 scalars) times the batch's width: the handlers work on every lane however few are active, so
// the budget bounds the time a run takes (a loop on one lane costs as much as on 64).
bool overBudget(State& s, const Module& m, const Block& b) {
  const uint64_t lanes = W;
  uint64_t cost = b.cost * lanes;
  if (s.used + cost <= s.budget) {
    s.used += cost;
    return false;
  }
  uint64_t k = (s.budget - std::min(s.budget, s.used)) / lanes;
  uint32_t src = k < b.count ? m.code[b.first + k].src : b.src;
  s.used = s.budget;
  s.error = where(m, src) + ": error: instruction budget exceeded (" + std::to_string(s.budget) +
            " lane-instructions); the shader may loop forever";
  s.abort = true;
  return true;
}

// A block's terminator: where the block's lanes go.
inline __attribute__((always_inline)) void endBlock(State& s, const Module& m, const Function& F, const Block& b,
                                                    LaneMask mask, uint64_t* pend, uint64_t* bits) {
  switch (b.term) {
    case Term::Branch: takeEdge(s, m, pend, bits, b.edges[0], mask); break;
    case Term::Cond: {
      const uint32_t* c = s.regs + b.cond;
      const LaneMask t = ~lanesEqual(c, 0) & mask;
      if (t) takeEdge(s, m, pend, bits, b.edges[0], t);
      if (mask & ~t) takeEdge(s, m, pend, bits, b.edges[1], mask & ~t);
      break;
    }
    case Term::Switch: {
      const uint32_t* sel = s.regs + b.cond;
      LaneMask rest = mask;
      for (uint32_t k = b.caseBegin; k < b.caseEnd && rest; k++) {
        const LaneMask hit = lanesEqual(sel, m.cases[k].value) & rest;
        if (hit) takeEdge(s, m, pend, bits, m.cases[k].edge, hit);
        rest &= ~hit;
      }
      if (rest) takeEdge(s, m, pend, bits, b.edges[0], rest);
      break;
    }
    case Term::ReturnValue: copyMasked(s, s.regs + F.retReg, s.regs + b.cond, F.retN); break;
    case Term::Kill:
      s.alive &= ~mask;
      s.killed |= mask;
      break;
    case Term::Return: case Term::Unreachable: break;
  }
}

template <bool Debug>
void runFunction(State& s, uint32_t fi, LaneMask entryMask);

template <bool Debug>
void doCall(State& s, const Insn& ins) {
  const Module& m = *s.m;
  const CallInfo& ci = m.calls[ins.aux];
  const Function& G = m.funcs[ci.function];
  LaneMask mask = s.mask;
  for (const CallInfo::Arg& a : ci.args) {
    if (!a.pointer) {
      std::memcpy(s.regs + a.paramReg, s.regs + a.src, size_t(a.n) * W * 4);
      continue;
    }
    const Ptr& p = m.ptrs[a.ptr];
    int32_t* off = R<int32_t>(s, a.paramReg);
    if (p.kind == Ptr::Static) {
      s.paramVar[a.paramSlot] = p.var;
      for (uint32_t l = 0; l < W; l++) off[l] = int32_t(p.off);
    } else {
      s.paramVar[a.paramSlot] = p.kind == Ptr::Param ? s.paramVar[p.var] : p.var;
      std::memcpy(off, s.regs + p.offReg, W * 4);
    }
  }
  s.callStack.push_back(int(ci.function));
  runFunction<Debug>(s, ci.function, mask);
  s.callStack.pop_back();
  if (s.abort) return;
  setMask(s, mask & s.alive);
  if (ci.result != kNone) copyMasked(s, s.regs + ci.result, s.regs + G.retReg, ci.resultN);
}

template <bool Debug>
void runFunction(State& s, uint32_t fi, LaneMask entryMask) {
  const Module& m = *s.m;
  const Function& F = m.funcs[fi];
  uint64_t* pend = s.pending.data() + F.pendBase;
  uint64_t* bits = s.pendBits.data() + F.bitsBase;
  if (!F.inits.empty()) {
    setMask(s, entryMask);
    for (const LocalInit& li : F.inits) copyMasked(s, s.varMem[li.var], s.regs + li.init, m.vars[li.var].scalars);
  }
  const Block* blocks = m.blocks.data() + F.blockBegin;
  // Without a hook the function's lane-uniform start runs as one straight-line trace (trace.cpp)
  // when the budget has room for all of its blocks; its last block's terminator makes the rest
  // of the function pending as that block would. Otherwise the scheduler runs from block 0.
  bool traced = false;
  if constexpr (!Debug) {
    if (F.traceBlocks && s.used <= s.budget && F.traceCost * W <= s.budget - s.used) {
      const LaneMask mask = entryMask & s.alive;
      if (!mask) return;
      s.used += F.traceCost * W;
      setMask(s, mask);
      for (const Insn *ip = m.traceCode.data() + F.traceFirst, *end = ip + F.traceCount; ip != end; ++ip) ip->fn(s, *ip);
      endBlock(s, m, F, blocks[F.traceExit], mask, pend, bits);
      traced = true;
    }
  }
  if (!traced) {
    pend[0] = entryMask;
    bits[0] |= 1;
  }
  for (;;) {
    uint32_t w = 0;
    while (w < F.bitWords && !bits[w]) w++;
    if (w == F.bitWords) return;
    uint32_t bi = w * 64 + uint32_t(std::countr_zero(bits[w]));
    bits[w] &= bits[w] - 1;
    LaneMask mask = pend[bi] & s.alive;
    pend[bi] = 0;
    if (!mask) continue;
    const Block& b = blocks[bi];
    if (overBudget(s, m, b)) return;
    setMask(s, mask);
    // Without a hook the block's stores that nothing reads back are left out (Module::fastCode).
    const Insn* ip = Debug ? m.code.data() + b.first : m.fastCode.data() + b.fastFirst;
    const Insn* end = ip + (Debug ? b.count : b.fastCount);
    for (; ip != end; ++ip) {
      if constexpr (Debug) {
        if (!debugStep(s, ip->src)) return;
      }
      if (ip->fn) {
        ip->fn(s, *ip);
      } else {
        doCall<Debug>(s, *ip);
        if (s.abort) return;
      }
    }
    mask = s.mask;  // calls may have killed lanes
    if constexpr (Debug) {
      if (!debugStep(s, b.src)) return;
    }
    endBlock(s, m, F, b, mask, pend, bits);
  }
}

}  // namespace

Executor::Executor(std::shared_ptr<const Program> program) : state_(std::make_unique<State>()) {
  state_->program = std::move(program);
  vm::State& s = state_->s;
  const Module& m = state_->program->impl();
  s.m = &m;
  s.prog = state_->program.get();
  s.regStore.assign(m.regWords + 16, 0);
  s.regs = s.regStore.data();
  while (reinterpret_cast<uintptr_t>(s.regs) % 64) s.regs++;
  for (const Module::ConstInit& c : m.consts)
    for (uint32_t k = 0; k < c.words.size(); k++)
      for (uint32_t l = 0; l < W; l++) s.regs[c.reg + k * W + l] = c.words[k];
  size_t words = 0;
  std::vector<size_t> at(m.vars.size());
  for (size_t v = 0; v < m.vars.size(); v++) {
    at[v] = words;
    words += size_t(varWords(m.vars[v]));
  }
  s.memStore.assign(words, 0);
  s.varMem.assign(m.vars.size(), nullptr);
  s.uniMem.assign(m.vars.size(), nullptr);
  s.ownMem.assign(m.vars.size(), nullptr);
  s.uniPad.resize(m.vars.size());
  for (size_t v = 0; v < m.vars.size(); v++) {
    s.ownMem[v] = s.memStore.data() + at[v];
    if (m.vars[v].storage == Storage::Uniform) s.uniMem[v] = s.ownMem[v];
    else s.varMem[v] = s.ownMem[v];
  }
  for (uint32_t v = 0; v < m.vars.size(); v++)
    if (m.vars[v].storage == Storage::Private || (m.vars[v].storage == Storage::Output && m.varInit[v] != kNone))
      state_->resetVars.push_back(v);
  s.paramVar.assign(m.paramSlots, 0);
  s.pending.assign(m.pendWords, 0);
  s.pendBits.assign(m.bitWords, 0);
  s.callStack.reserve(m.funcs.size() + 1);
  if (!m.initCode.empty()) {
    FlushDenormals ftz;
    setMask(s, kAllLanes);
    for (const Insn& i : m.initCode) i.fn(s, i);
  }
}

Executor::~Executor() = default;

const Program& Executor::program() const { return *state_->program; }

void Executor::bindInput(int var, const void* data) {
  vm::State& s = state_->s;
  if (var < 0 || size_t(var) >= s.varMem.size() || s.m->vars[var].storage != Storage::Input) return;
  // Inputs are never written by a shader (the validator forbids it), so the caller's
  // buffer is used in place.
  s.varMem[var] = data ? const_cast<uint32_t*>(static_cast<const uint32_t*>(data)) : s.ownMem[var];
}

void Executor::bindOutput(int var, void* data) {
  vm::State& s = state_->s;
  if (var < 0 || size_t(var) >= s.varMem.size() || s.m->vars[var].storage != Storage::Output) return;
  s.varMem[var] = data ? static_cast<uint32_t*>(data) : s.ownMem[var];
}

void Executor::bindUniform(int var, const void* words, uint32_t count) {
  vm::State& s = state_->s;
  if (var < 0 || size_t(var) >= s.uniMem.size() || s.m->vars[var].storage != Storage::Uniform) return;
  uint32_t need = s.m->vars[var].scalars;
  if (words && count >= need) {
    s.uniMem[var] = static_cast<const uint32_t*>(words);
    return;
  }
  auto& pad = s.uniPad[var];
  pad.assign(std::max(1u, need), 0);
  if (words) std::memcpy(pad.data(), words, size_t(std::min(count, need)) * 4);
  s.uniMem[var] = pad.data();
}

ValueRef Executor::variableValue(int var) const {
  const vm::State& s = state_->s;
  ValueRef r;
  if (var < 0 || size_t(var) >= s.varMem.size()) return r;
  const Variable& v = s.m->vars[var];
  r.type = v.type;
  r.scalars = v.scalars;
  if (v.storage == Storage::Uniform) {
    r.words = s.uniMem[var];
  } else {
    r.words = s.varMem[var];
    r.stride = W;
  }
  return r;
}

void Executor::setEnvironment(Environment* env) { state_->s.env = env; }
void Executor::setBudget(uint64_t limit) { state_->s.budget = limit; }
void Executor::resetBudget() { state_->s.used = 0; }
uint64_t Executor::budgetUsed() const { return state_->s.used; }
bool Executor::charge(uint64_t cost) {
  vm::State& s = state_->s;
  if (cost > s.budget || s.used > s.budget - cost) return false;
  s.used += cost;
  return true;
}

RunResult Executor::run(LaneMask active, LaneMask helper, DebugHook* hook) {
  FlushDenormals ftz;
  vm::State& s = state_->s;
  const Module& m = *s.m;
  RunResult r;
  if (state_->dirty) {
    std::fill(s.pending.begin(), s.pending.end(), 0);
    std::fill(s.pendBits.begin(), s.pendBits.end(), 0);
    state_->dirty = false;
  }
  // Private globals start each invocation from their initializer (or zero); outputs
  // with an initializer start from it.
  for (uint32_t v : state_->resetVars) {
    const Variable& var = m.vars[v];
    if (m.varInit[v] != kNone) std::memcpy(s.varMem[v], s.regs + m.varInit[v], size_t(var.scalars) * W * 4);
    else std::memset(s.varMem[v], 0, size_t(var.scalars) * W * 4);
  }
  s.alive = active;
  s.killed = 0;
  s.helper = helper;
  s.abort = false;
  s.error.clear();
  s.callStack.clear();
  s.callStack.push_back(m.entry);
  if (active) {
    if (hook) {
      DebugCtx ctx(s, hook);
      s.dbg = &ctx;
      runFunction<true>(s, uint32_t(m.entry), active);
      s.dbg = nullptr;
    } else {
      runFunction<false>(s, uint32_t(m.entry), active);
    }
  }
  if (s.abort) {
    state_->dirty = true;
    r.ok = false;
    r.error = s.error;
  }
  r.killed = s.killed & ~helper;
  return r;
}

}  // namespace vgpu::vm
