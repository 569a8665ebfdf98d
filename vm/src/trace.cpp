// The straight-line trace of the entry function's lane-uniform start (Function::traceFirst).
//
// The scheduler (executor.cpp) runs one block at a time, each with a bit scan, a budget check,
// a mask and an edge, and a loop runs its header, condition and continue blocks every time
// round: a loop over three lights with a constant trip count is 17 blocks a batch. Where the
// control flow is the same in every lane and known at load, the order the blocks run in is
// known too. So the entry function's run is simulated at load from block 0 with what is known
// alike of every lane:
//  - the constants (registers no instruction writes);
//  - the scalar Function and Private variables whose last store on the path stored a known
//    value (a loop counter);
//  - the results of the integer, boolean and comparison instructions of one component whose
//    operands are known, folded by the reference handlers (evalScalar), and of the access
//    chains whose indices are known (clamped as the handler clamps them).
// A Cond or Switch whose selector is known follows its one edge, a Branch its edge, and the
// blocks' fastCode instructions (Module::fastCode), one after the other, are the trace, with
//  - a load or store through an access chain of known indices made a static one (LoadStatic,
//    LoadUniform, StoreStatic) at the chain's offset;
//  - a store of a known value to such a variable made from a constant register (the store
//    still runs: memory is what the blocks leave);
//  - the copies of a phi edge as Copy instructions;
//  - the folded instructions whose results nothing reads left out: no instruction kept in the
//    trace, no terminator or phi copy it ends with, and nothing the blocks that may run after it
//    mention (registerOperands, verify.cpp's view of every handler's operands).
// The trace ends with the first block whose terminator is not known (a condition on an input),
// that returns or kills, or that is followed by a block with a call, an edge of parallel phi
// copies, or more than kMaxTrace instructions (a long loop). The executor runs that last block's
// terminator as the scheduler runs it and schedules the blocks it makes pending from there on.
// A trace costs the budget what its blocks cost; the executor checks that once, before the trace,
// and runs the blocks one at a time when it does not fit, so that a run that exceeds the budget
// stops where and as it stops without the trace.
#include <algorithm>
#include <map>

#include "internal.h"

namespace vgpu::vm {

namespace {

using u32 = uint32_t;
using u64 = uint64_t;
using i32 = int32_t;

constexpr size_t kMaxTrace = 4096;  // instructions (and blocks) in a trace

// The handlers folded when every operand is known: integer, boolean, bit and comparison ones
// (no floating point: nothing depends on rounding or the denormal mode).
bool foldable(HandlerId h) {
  switch (h) {
    case HandlerId::IAdd: case HandlerId::ISub: case HandlerId::IMul: case HandlerId::UDiv: case HandlerId::UMod:
    case HandlerId::SDiv: case HandlerId::SRem: case HandlerId::SMod: case HandlerId::SNegate:
    case HandlerId::ShiftLeft: case HandlerId::ShiftRight: case HandlerId::ShiftRightArith:
    case HandlerId::BitAnd: case HandlerId::BitOr: case HandlerId::BitXor: case HandlerId::BitNot:
    case HandlerId::BitCount: case HandlerId::BitReverse:
    case HandlerId::LogicalAnd: case HandlerId::LogicalOr: case HandlerId::LogicalEqual: case HandlerId::LogicalNotEqual:
    case HandlerId::LogicalNot:
    case HandlerId::IEqual: case HandlerId::INotEqual: case HandlerId::UGreater: case HandlerId::UGreaterEqual:
    case HandlerId::ULess: case HandlerId::ULessEqual: case HandlerId::SGreater: case HandlerId::SGreaterEqual:
    case HandlerId::SLess: case HandlerId::SLessEqual:
    case HandlerId::Select: case HandlerId::Copy:
      return true;
    default: return false;
  }
}

// Whether handler h's row in handlers.def names register field `field` ("a", "b", "c") as an
// operand of its own (not a literal such as "exp:c").
bool readsField(HandlerId h, const char* field) {
  const std::string ops = std::string(" ") + handlerInfo(h).operands + " ";
  return ops.find(std::string(" ") + field + " ") != std::string::npos;
}

struct Step {
  Insn insn;
  bool folded = false;  // its one-component result (d) is known: left out unless something reads d (and a
                        // store nothing reads afterwards)
};

struct Tracer {
  Module& m;
  Function& F;
  const Handler* dispatch;
  std::unordered_map<u32, u32> regs;          // register component (word offset) -> its value in every lane
  std::map<std::pair<u32, u32>, u32> vars;    // (variable, scalar) -> its value in every lane
  std::unordered_map<u32, u32> constRegs;     // value -> a constant register of one component holding it
  std::vector<uint8_t> written;               // register component -> an instruction or a copy writes it
  std::vector<Step> steps;

  const Block& block(u32 bi) const { return m.blocks[F.blockBegin + bi]; }

  bool known(u32 r, u32& v) const {
    auto it = regs.find(r);
    if (it == regs.end()) return false;
    v = it->second;
    return true;
  }
  void forget(u32 r, u64 n) {
    for (u64 k = 0; k < n; k++) regs.erase(u32(r + k * W));
  }
  void forgetVar(u32 var, u64 off, u64 n) {
    vars.erase(vars.lower_bound({var, u32(off)}), vars.lower_bound({var, u32(std::min<u64>(off + n, ~u32(0)))}));
  }
  void forgetVar(u32 var) { forgetVar(var, 0, ~u32(0)); }
  bool tracked(u32 var) const {
    return var < m.vars.size() && (m.vars[var].storage == Storage::Function || m.vars[var].storage == Storage::Private);
  }

  // A register holding v in every lane: a constant's, or a new one (kNone past what a batch may
  // hold: the module would be refused).
  u32 constant(u32 v) {
    auto it = constRegs.find(v);
    if (it != constRegs.end()) return it->second;
    if (batchWords(m) + W > kMaxStateWords) return kNone;
    const u32 r = u32(m.regWords);
    m.consts.push_back({r, {v}});
    m.regWords += W;
    constRegs[v] = r;
    return r;
  }

  void markWritten(u32 r, u64 n) {
    for (u64 k = 0; k < n; k++)
      if (r / W + k < written.size()) written[r / W + k] = 1;
  }
  void knownConstants();
  void step(Insn i);
  bool traceable(u32 bi) const;
  void edgeCopies(const Edge& e, u32 src);
  void enter(u32 bi);
};

// The constants' registers that nothing writes hold their values in every lane.
void Tracer::knownConstants() {
  written.assign(m.regWords / W, 0);
  auto visit = [&](u32 r, u64 n, bool w) {
    if (w) markWritten(r, n);
  };
  for (const std::vector<Insn>* code : {&m.initCode, &m.code})
    for (const Insn& i : *code) {
      if (i.fn) {
        registerOperands(m, i, visit);
        continue;
      }
      if (i.aux >= m.calls.size()) continue;
      const CallInfo& c = m.calls[i.aux];
      if (c.result != kNone) markWritten(c.result, c.resultN);
      for (const CallInfo::Arg& a : c.args) markWritten(a.paramReg, a.pointer ? 1 : a.n);
    }
  for (const PhiCopy& p : m.phiCopies) markWritten(p.dst, p.n);
  for (const Function& f : m.funcs)
    if (f.retReg != kNone) markWritten(f.retReg, f.retN);
  for (const Module::ConstInit& c : m.consts) {
    bool all = true;
    for (u32 k = 0; k < c.words.size(); k++) {
      if (c.reg / W + k < written.size() && written[c.reg / W + k]) {
        all = false;
        continue;
      }
      regs[c.reg + k * W] = c.words[k];
    }
    if (all && c.words.size() == 1) constRegs.emplace(c.words[0], c.reg);
  }
}

// Appends instruction i (of the block being entered) and updates what is known after it.
void Tracer::step(Insn i) {
  u32 v = 0;
  // Through an access chain of known offset, a load or store is a static one.
  if ((i.op == HandlerId::LoadDynamic || i.op == HandlerId::StoreDynamic) && i.a < m.vars.size() && known(i.b, v) &&
      u64(v) + i.n <= m.vars[i.a].scalars) {
    const bool uniform = m.vars[i.a].storage == Storage::Uniform;
    if (i.op == HandlerId::LoadDynamic) i.op = uniform ? HandlerId::LoadUniform : HandlerId::LoadStatic;
    else if (!uniform) i.op = HandlerId::StoreStatic;  // (a store to a uniform writes nothing: kept as it is)
    i.fn = dispatch[u32(i.op)];
    if (i.op != HandlerId::StoreDynamic) i.b = v;
  }
  Step st{i, false};
  switch (i.op) {
    case HandlerId::LoadStatic:
      if (i.n == 1 && tracked(i.a)) {
        auto it = vars.find({i.a, i.b});
        if (it != vars.end()) {
          v = it->second;
          st.folded = true;
        }
      }
      break;
    case HandlerId::StoreStatic:
      if (tracked(i.a)) {
        forgetVar(i.a, i.b, i.n);
        if (i.n == 1 && known(i.c, v)) {
          vars[{i.a, i.b}] = v;
          if (const u32 r = constant(v); r != kNone) st.insn.c = r;
        }
      }
      break;
    case HandlerId::StoreDynamic:
      if (tracked(i.a)) forgetVar(i.a);
      break;
    case HandlerId::StoreParam: vars.clear(); break;  // the variable is only known at run time
    case HandlerId::AccessChain: {
      // hChain's sum, in the same 32-bit arithmetic (wrapping where it would).
      const u32* aux = &m.aux[i.aux];
      u32 sum = i.c, x = 0;
      bool all = i.a == kNone || known(i.a, x);
      if (i.a != kNone) sum += x;
      for (u32 k = 0; all && k < aux[0]; k++) {
        all = known(aux[1 + 3 * k], x);
        const i32 len = i32(aux[2 + 3 * k]), xi = i32(x);
        sum += u32(xi < 0 ? 0 : (xi >= len ? len - 1 : xi)) * aux[3 + 3 * k];
      }
      if (all) {
        v = sum;
        st.folded = true;
      }
      break;
    }
    default:
      if (i.n == 1 && foldable(i.op)) {
        // The handler's operands, in its row's order (a, b, c).
        u32 args[3] = {0, 0, 0}, count = 0;
        bool all = true;
        const std::pair<const char*, u32> operands[] = {{"a", i.a}, {"b", i.b}, {"c", i.c}};
        for (auto [name, r] : operands) {
          if (!readsField(i.op, name)) continue;
          all = all && known(r, args[count]);
          count++;
        }
        if (all) {
          v = evalScalar(i.op, args, count);
          st.folded = true;
        }
      }
      // An arithmetic instruction of one component that stays reads its known operands from
      // constant registers (a loop counter converted to float, say), so that what computed
      // them can go.
      if (!st.folded && i.n == 1 && handlerInfo(i.op).family == Family::Arith && i.op != HandlerId::BitFieldInsert &&
          i.op != HandlerId::IAddCarry && i.op != HandlerId::ISubBorrow && i.op != HandlerId::UMulExtended &&
          i.op != HandlerId::SMulExtended) {
        const std::pair<const char*, u32*> operands[] = {{"a", &st.insn.a}, {"b", &st.insn.b}, {"c", &st.insn.c}};
        for (auto [name, r] : operands)
          if (readsField(i.op, name) && known(*r, v))
            if (const u32 c = constant(v); c != kNone) *r = c;
      }
      break;
  }
  registerOperands(m, st.insn, [&](u32 r, u64 n, bool w) {
    if (w) forget(r, n);
  });
  if (st.folded) regs[i.d] = v;
  steps.push_back(st);
}

bool Tracer::traceable(u32 bi) const {
  const Block& b = block(bi);
  for (u32 k = b.fastFirst; k < b.fastFirst + b.fastCount; k++)
    if (!m.fastCode[k].fn) return false;  // a call: the callee's blocks go through the scheduler
  return true;
}

void Tracer::edgeCopies(const Edge& e, u32 src) {
  for (u32 c = e.copyBegin; c < e.copyEnd; c++) {
    const PhiCopy& p = m.phiCopies[c];
    Insn i;
    i.op = HandlerId::Copy;
    i.fn = dispatch[u32(i.op)];
    i.d = p.dst;
    i.a = p.src;
    i.n = p.n;
    i.src = src;
    step(i);
  }
}

void Tracer::enter(u32 bi) {
  const Block& b = block(bi);
  for (u32 k = b.fastFirst; k < b.fastFirst + b.fastCount; k++) step(m.fastCode[k]);
  F.traceBlocks++;
  F.traceCost += b.cost;
  F.traceExit = bi;
}

}  // namespace

void buildTrace(Module& m) {
  if (m.entry < 0 || size_t(m.entry) >= m.funcs.size()) return;
  Function& F = m.funcs[size_t(m.entry)];
  F.traceBlocks = 0;
  F.traceCost = 0;
  if (F.blockEnd == F.blockBegin) return;
  Tracer t{m, F, dispatchFor(m.isa), {}, {}, {}, {}, {}};
  if (!t.traceable(0)) return;
  t.knownConstants();
  t.enter(0);
  for (;;) {
    const Block& b = t.block(F.traceExit);
    u32 edge = kNone, v = 0;
    if (b.term == Term::Branch) {
      edge = b.edges[0];
    } else if (b.term == Term::Cond && t.known(b.cond, v)) {
      edge = b.edges[v != 0 ? 0 : 1];
    } else if (b.term == Term::Switch && t.known(b.cond, v)) {
      edge = b.edges[0];
      for (u32 k = b.caseBegin; k < b.caseEnd; k++)
        if (m.cases[k].value == v) {
          edge = m.cases[k].edge;
          break;
        }
    }
    if (edge == kNone) break;
    const Edge& e = m.edges[edge];
    const Block& next = t.block(e.target);
    if (e.viaTemp || !t.traceable(e.target) || F.traceBlocks >= kMaxTrace ||
        t.steps.size() + (e.copyEnd - e.copyBegin) + next.fastCount > kMaxTrace)
      break;
    t.edgeCopies(e, b.src);
    t.enter(e.target);
  }

  // What may be read after the trace: the last block's terminator and the blocks it may lead to.
  std::vector<uint8_t> needed(m.regWords / W, 0);
  auto mark = [&](u32 r, u64 n) {
    for (u64 k = 0; k < n; k++)
      if (r / W + k < needed.size()) needed[r / W + k] = 1;
  };
  auto markAll = [&](u32 r, u64 n, bool) { mark(r, n); };
  auto markReads = [&](u32 r, u64 n, bool w) {
    if (!w) mark(r, n);
  };
  const u32 blocks = F.blockEnd - F.blockBegin;
  std::vector<uint8_t> after(blocks, 0);
  std::vector<u32> work;
  auto successors = [&](const Block& b, auto&& f) {
    if (b.term == Term::Branch) f(b.edges[0]);
    if (b.term == Term::Cond) f(b.edges[0]), f(b.edges[1]);
    if (b.term == Term::Switch) {
      f(b.edges[0]);
      for (u32 k = b.caseBegin; k < b.caseEnd; k++) f(m.cases[k].edge);
    }
  };
  auto terminator = [&](const Block& b) {
    if (b.term == Term::Cond || b.term == Term::Switch) mark(b.cond, 1);
    if (b.term == Term::ReturnValue) mark(b.cond, F.retN);
    successors(b, [&](u32 edge) {
      const Edge& e = m.edges[edge];
      for (u32 c = e.copyBegin; c < e.copyEnd; c++) mark(m.phiCopies[c].src, m.phiCopies[c].n), mark(m.phiCopies[c].dst, m.phiCopies[c].n);
      if (e.target < blocks && !after[e.target]) {
        after[e.target] = 1;
        work.push_back(e.target);
      }
    });
  };
  terminator(t.block(F.traceExit));
  while (!work.empty()) {
    const Block& b = t.block(work.back());
    work.pop_back();
    terminator(b);
    for (u32 k = b.fastFirst; k < b.fastFirst + b.fastCount; k++) {
      const Insn& i = m.fastCode[k];
      if (i.fn) {
        registerOperands(m, i, markAll);
        continue;
      }
      const CallInfo& c = m.calls[i.aux];
      if (c.result != kNone) mark(c.result, c.resultN);
      for (const CallInfo::Arg& a : c.args) {
        mark(a.paramReg, a.pointer ? 1 : a.n);
        if (!a.pointer) mark(a.src, a.n);
        else if (m.ptrs[a.ptr].kind != Ptr::Static) mark(m.ptrs[a.ptr].offReg, 1);
      }
    }
  }
  // (Other functions name registers of their own; a callee's are counted all the same.)
  for (u32 f = 0; f < m.funcs.size(); f++)
    if (f != u32(m.entry))
      for (u32 bi = m.funcs[f].blockBegin; bi < m.funcs[f].blockEnd; bi++)
        for (u32 k = m.blocks[bi].first; k < m.blocks[bi].first + m.blocks[bi].count; k++)
          if (m.code[k].fn) registerOperands(m, m.code[k], markAll);

  // A folded instruction stays when its result is read: by an instruction that stays (the reads
  // before its write in the trace come from an earlier time round) or by what follows.
  for (const Step& s : t.steps)
    if (!s.folded) registerOperands(m, s.insn, markReads);
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t k = t.steps.size(); k-- > 0;) {
      Step& s = t.steps[k];
      if (!s.folded || !needed[s.insn.d / W]) continue;
      s.folded = false;
      registerOperands(m, s.insn, markReads);
      changed = true;
    }
  }
  // A store to a local variable of the function that nothing reads afterwards (no load kept in
  // the trace after it, no load or call of the blocks that may run after the trace) is left out,
  // as fastCode leaves out the stores that nothing reads at all: a loop counter's, once its
  // loads are folded.
  std::vector<uint8_t> live(m.vars.size(), 0);
  for (u32 bi = 0; bi < blocks; bi++) {
    if (!after[bi]) continue;
    const Block& b = t.block(bi);
    for (u32 k = b.fastFirst; k < b.fastFirst + b.fastCount; k++) {
      const Insn& i = m.fastCode[k];
      if ((i.op == HandlerId::LoadStatic || i.op == HandlerId::LoadDynamic) && i.a < live.size()) live[i.a] = 1;
      if (!i.fn)
        for (const CallInfo::Arg& a : m.calls[i.aux].args)
          if (a.pointer && m.ptrs[a.ptr].kind != Ptr::Param && size_t(m.ptrs[a.ptr].var) < live.size())
            live[size_t(m.ptrs[a.ptr].var)] = 1;
    }
  }
  for (size_t k = t.steps.size(); k-- > 0;) {
    Step& s = t.steps[k];
    const Insn& i = s.insn;
    if (s.folded) continue;
    if ((i.op == HandlerId::LoadStatic || i.op == HandlerId::LoadDynamic) && i.a < live.size()) live[i.a] = 1;
    if ((i.op == HandlerId::StoreStatic || i.op == HandlerId::StoreDynamic) && i.a < live.size() && !live[i.a] &&
        m.vars[i.a].storage == Storage::Function && m.vars[i.a].function == m.entry)
      s.folded = true;  // (left out like a folded instruction)
  }
  F.traceFirst = uint32_t(m.traceCode.size());
  for (const Step& s : t.steps)
    if (!s.folded) m.traceCode.push_back(s.insn);
  F.traceCount = uint32_t(m.traceCode.size()) - F.traceFirst;
}

}  // namespace vgpu::vm
