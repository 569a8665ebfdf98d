// Per-function lowering: block order for the min-pending-block scheduler,
// straight-line instructions through the families, terminators, phi edges, calls.
#define SPV_ENABLE_UTILITY_CODE
#include <spirv/unified1/spirv.hpp>
#include <spirv/unified1/NonSemanticShaderDebugInfo100.h>

#include <algorithm>
#include <functional>

#include "loader.h"

namespace vgpu::vm {

namespace {

struct PhiInfo {
  uint32_t dst, n;
  std::vector<std::pair<uint32_t, uint32_t>> in;  // (value id, predecessor label)
};

// Straight-line instructions go through their handlers.def route.
bool lowerStraight(Lowerer& L, const SpvInst& in) { return lowerRouted(L, in, spirvRoute(in.op)); }

// Module::fastCode: a store to a Function variable that no load names and no call takes the
// address of is read by nothing but a debugger (a value kept for it, say a local that load
// forwarding inside its block made the shader never read back); a run without a hook skips it.
// The blocks keep their cost (the budget is the same on both codes).
void buildFastCode(Module& m) {
  std::vector<uint8_t> read(m.vars.size(), 0);
  for (const Insn& i : m.code)
    if ((i.op == HandlerId::LoadStatic || i.op == HandlerId::LoadDynamic) && i.a < read.size()) read[i.a] = 1;
  for (const CallInfo& c : m.calls)
    for (const CallInfo::Arg& a : c.args)
      if (a.pointer && a.ptr < m.ptrs.size() && m.ptrs[a.ptr].kind != Ptr::Param && m.ptrs[a.ptr].var >= 0)
        read[size_t(m.ptrs[a.ptr].var)] = 1;
  m.fastCode.clear();
  m.fastCode.reserve(m.code.size());
  for (Block& b : m.blocks) {
    b.fastFirst = uint32_t(m.fastCode.size());
    for (uint32_t k = b.first; k < b.first + b.count; k++) {
      const Insn& i = m.code[k];
      const bool unread = (i.op == HandlerId::StoreStatic || i.op == HandlerId::StoreDynamic) && i.a < read.size() &&
                          m.vars[i.a].storage == Storage::Function && !read[i.a];
      if (!unread) m.fastCode.push_back(i);
    }
    b.fastCount = uint32_t(m.fastCode.size()) - b.fastFirst;
  }
}

}  // namespace

void Loader::lowerFunctions() {
  Module& m = *mod;
  // OpSpecConstantOp: the operation runs once per executor on constant registers.
  for (const SpvInst& in : insts) {
    if (in.op == spv::OpFunction) break;
    if (in.op != spv::OpSpecConstantOp || in.n < 4 || m.regOf[in.w[2]] != kNone) continue;  // folded at load
    std::vector<uint32_t> w = {((in.n - 1) << 16) | in.w[3], in.w[1], in.w[2]};
    w.insert(w.end(), in.w + 4, in.w + in.n);
    synthetic.push_back(std::move(w));
    const auto& sw = synthetic.back();
    uint32_t t = m.typeIndexOfId[in.w[1]];
    m.regOf[in.w[2]] = m.regWords;
    m.regWords += (t == kNone ? 1 : std::max(1u, m.types[t].scalars)) * W;
    L->out = &m.initCode;
    L->curSrc = uint32_t(m.srcs.size());
    L->curOp = in.w[3];
    L->curLoc = 0;
    m.srcs.push_back({in.w[3], in.w[2], 0});
    if (!lowerStraight(*L, {in.w[3], sw.data(), uint32_t(sw.size())}))
      L->unsupportedOp(std::string(opName(in.w[3])) + " in OpSpecConstantOp");
  }
  L->out = &m.code;
  L->curOp = 0;
  m.funcs.resize(funcs.size());
  m.funcInfo.resize(funcs.size());
  for (uint32_t fi = 0; fi < funcs.size(); fi++) {
    FunctionInfo& info = m.funcInfo[fi];
    info.id = funcs[fi].id;
    info.name = m.names[info.id].substr(0, m.names[info.id].find('('));
    info.parameters = funcs[fi].params;
  }
  for (uint32_t fi = 0; fi < funcs.size(); fi++) lowerFunction(fi);
  buildFastCode(m);
  m.entry = entryId < m.funcOfId.size() ? m.funcOfId[entryId] : -1;
  L->curOp = 0;
  L->curLoc = 0;
  if (m.entry < 0) {
    L->error("the entry point is not a function of the module");
    return;
  }
  // Shaders cannot recurse; the executor relies on it (static frames).
  std::vector<std::vector<uint32_t>> callees(funcs.size());
  for (uint32_t fi = 0; fi < funcs.size(); fi++) {
    const Function& F = m.funcs[fi];
    for (uint32_t b = F.blockBegin; b < F.blockEnd; b++)
      for (uint32_t k = m.blocks[b].first; k < m.blocks[b].first + m.blocks[b].count; k++)
        if (!m.code[k].fn) callees[fi].push_back(m.calls[m.code[k].aux].function);
  }
  std::vector<uint8_t> color(funcs.size(), 0);
  bool cycle = false;
  std::function<void(uint32_t)> visit = [&](uint32_t f) {
    color[f] = 1;
    for (uint32_t g : callees[f]) {
      if (color[g] == 1) cycle = true;
      else if (color[g] == 0) visit(g);
    }
    color[f] = 2;
  };
  for (uint32_t f = 0; f < funcs.size() && !cycle; f++)
    if (!color[f]) visit(f);
  if (cycle) L->error("recursive function calls are not allowed in shaders");
  for (Function& F : m.funcs)
    if (F.blockEnd == F.blockBegin) L->error("a function has no blocks (a definition needs at least its entry block)");
  for (Function& F : m.funcs) {
    F.pendBase = m.pendWords;
    m.pendWords += F.blockEnd - F.blockBegin;
    F.bitsBase = m.bitWords;
    F.bitWords = (F.blockEnd - F.blockBegin + 63) / 64;
    m.bitWords += F.bitWords;
  }
  for (uint32_t v = 0; v < m.vars.size(); v++)
    if (m.vars[v].function >= 0) {
      Function& F = m.funcs[m.vars[v].function];
      F.locals.push_back(v);
      if (m.varInit[v] != kNone) F.inits.push_back({v, m.varInit[v]});
    }
}

void Loader::lowerFunction(uint32_t fi) {
  Module& m = *mod;
  RawFunc& rf = funcs[fi];
  Function& F = m.funcs[fi];
  F.id = rf.id;
  F.params = rf.params;
  uint32_t rt = m.typeIndexOfId[rf.resultType];
  if (rt != kNone && m.types[rt].scalars > 0) {
    F.retN = m.types[rt].scalars;
    F.retReg = m.regWords;
    m.regWords += F.retN * W;
  }
  std::unordered_map<uint32_t, uint32_t> raw;  // label -> raw block
  for (uint32_t i = 0; i < rf.blocks.size(); i++) raw[rf.blocks[i].label] = i;
  // Reverse postorder with a construct's merge (and continue) visited first, so
  // that a construct's blocks precede its merge: lanes that leave a construct
  // early wait at the merge until the rest catch up.
  std::vector<uint8_t> seen(rf.blocks.size(), 0);
  std::vector<uint32_t> post;
  std::function<void(uint32_t)> dfs = [&](uint32_t b) {
    seen[b] = 1;
    const RawBlock& rb = rf.blocks[b];
    std::vector<uint32_t> order;
    if (rb.merge) order.push_back(rb.merge);
    if (rb.cont) order.push_back(rb.cont);
    for (auto it = rb.succ.rbegin(); it != rb.succ.rend(); ++it) order.push_back(*it);
    for (uint32_t l : order) {
      auto f = raw.find(l);
      if (f != raw.end() && !seen[f->second]) dfs(f->second);
    }
    post.push_back(b);
  };
  if (!rf.blocks.empty()) dfs(0);
  std::vector<uint32_t> order(post.rbegin(), post.rend());
  for (uint32_t b = 0; b < rf.blocks.size(); b++)
    if (!seen[b]) order.push_back(b);
  F.blockBegin = uint32_t(m.blocks.size());
  std::unordered_map<uint32_t, uint32_t> index;  // label -> function-relative block index
  for (uint32_t k = 0; k < order.size(); k++) {
    index[rf.blocks[order[k]].label] = k;
    Block b;
    b.id = rf.blocks[order[k]].label;
    m.blocks.push_back(b);
  }
  F.blockEnd = uint32_t(m.blocks.size());
  // Phis of every block, by label.
  std::unordered_map<uint32_t, std::vector<PhiInfo>> phis;
  for (const RawBlock& rb : rf.blocks)
    for (size_t i = rb.begin; i < rb.end; i++) {
      const SpvInst& in = insts[i];
      if (in.op != spv::OpPhi) continue;
      if (in.w[2] >= m.typeOfId.size() || m.typeOfId[in.w[2]] == kNone) {
        L->error("OpPhi: the result type " + std::to_string(in.w[1]) + " is not a type");
        continue;
      }
      PhiInfo p{L->reg(in.w[2]), m.types[m.typeOfId[in.w[2]]].scalars, {}};
      if (p.dst == kNone) {
        L->unsupportedOp("OpPhi of pointers");
        continue;
      }
      for (uint32_t k = 3; k + 1 < in.n; k += 2) p.in.push_back({in.w[k], in.w[k + 1]});
      phis[rb.label].push_back(std::move(p));
    }
  auto makeEdge = [&](uint32_t from, uint32_t to) -> uint32_t {
    Edge e;
    auto it = index.find(to);
    if (it == index.end()) {
      L->error("branch to a label outside the function");
      return 0;
    }
    e.target = it->second;
    e.copyBegin = uint32_t(m.phiCopies.size());
    auto& ps = phis[to];
    for (const PhiInfo& p : ps)
      for (auto [val, pred] : p.in)
        if (pred == from) {
          uint32_t src = L->reg(val);
          if (src == kNone) { L->error("an OpPhi operand has no value"); continue; }
          if (!L->hasComponents(val, p.n, "OpPhi: operand " + std::to_string(val))) continue;
          for (const PhiInfo& q : ps) if (q.dst == src) e.viaTemp = true;
          m.phiCopies.push_back({p.dst, src, p.n});
        }
    e.copyEnd = uint32_t(m.phiCopies.size());
    m.edges.push_back(e);
    return uint32_t(m.edges.size() - 1);
  };
  // Which ids are used only inside the block that defines them (operands that are
  // literals may look like ids: that only makes the answer more conservative).
  L->blockLocal.assign(m.bound, 0);
  L->useCount.assign(m.bound, 0);
  L->lastUse.assign(m.bound, 0);
  L->splatOf.clear();
  {
    std::vector<int32_t> defBlock(m.bound, -1);
    for (uint32_t b = 0; b < rf.blocks.size(); b++)
      for (size_t i = rf.blocks[b].begin; i < rf.blocks[b].end; i++) {
        bool hasRes = false, hasType = false;
        spv::HasResultAndType(spv::Op(insts[i].op), &hasRes, &hasType);
        if (hasRes && hasType) {
          defBlock[insts[i].w[2]] = int32_t(b);
          L->blockLocal[insts[i].w[2]] = 1;
        }
      }
    for (uint32_t b = 0; b < rf.blocks.size(); b++)
      for (size_t i = rf.blocks[b].begin; i <= rf.blocks[b].end && i < insts.size(); i++) {
        const SpvInst& in = insts[i];
        bool hasRes = false, hasType = false;
        spv::HasResultAndType(spv::Op(in.op), &hasRes, &hasType);
        uint32_t first = 1 + (hasType ? 1 : 0) + (hasRes ? 1 : 0);
        for (uint32_t k = first; k < in.n; k++) {
          uint32_t id = in.w[k];
          if (id < m.bound) {
            L->useCount[id]++;
            L->lastUse[id] = in.op << 16 | k;
          }
          if (id < m.bound && defBlock[id] >= 0 && (defBlock[id] != int32_t(b) || in.op == spv::OpPhi)) L->blockLocal[id] = 0;
        }
      }
  }
  // Forwarding from the entry block to the others (Lowerer::entryFwd) needs an entry block that
  // runs once per call (no branch targets it, as SPIR-V requires of a valid module) and lowered
  // first. A Function variable of this function qualifies for storedOnce when its id appears
  // (or a pointer into it, from an access chain) appears in no instruction but loads and the
  // access chains, and in one OpStore of the whole variable, in the entry block.
  L->entryFwd.clear();
  L->storedOnce.assign(m.vars.size(), 0);
  bool entryOnce = !rf.blocks.empty() && order[0] == 0;
  for (const RawBlock& rb : rf.blocks)
    if (std::find(rb.succ.begin(), rb.succ.end(), rf.blocks[0].label) != rb.succ.end() || rb.merge == rf.blocks[0].label ||
        rb.cont == rf.blocks[0].label)
      entryOnce = false;
  if (entryOnce && L->forwardLoads) {
    std::vector<int32_t> stores(m.vars.size(), 0);  // -1: another use
    std::unordered_map<uint32_t, uint32_t> into;     // access chain id -> the variable it points into
    for (uint32_t b = 0; b < rf.blocks.size(); b++)
      for (size_t i = rf.blocks[b].begin; i <= rf.blocks[b].end && i < insts.size(); i++) {
        const SpvInst& in = insts[i];
        // Instructions and operand positions that hold no pointer (labels, line numbers,
        // literals) are skipped: a literal that equals a variable's id would only count as a use.
        if (in.op == spv::OpVariable || in.op == spv::OpLine || in.op == spv::OpNoLine || in.op == spv::OpSelectionMerge ||
            in.op == spv::OpLoopMerge || in.op == spv::OpBranch || in.op == spv::OpBranchConditional || in.op == spv::OpSwitch)
          continue;
        uint32_t firstLiteral = in.n;  // operands from here on are literals
        if (in.op == spv::OpCompositeExtract) firstLiteral = 4;
        if (in.op == spv::OpCompositeInsert || in.op == spv::OpVectorShuffle) firstLiteral = 5;
        for (uint32_t k = 1; k < firstLiteral; k++) {
          if (in.op == spv::OpExtInst && (k == 3 || k == 4)) continue;  // the set and the instruction number
          const uint32_t id = in.w[k];
          const auto derived = into.find(id);
          uint32_t v = kNone;
          if (derived != into.end()) v = derived->second;
          else if (id < m.varOfId.size()) v = m.varOfId[id];
          if (v == kNone || m.vars[v].storage != Storage::Function || m.vars[v].function != int32_t(fi) || stores[v] < 0)
            continue;
          if (in.op == spv::OpLoad && k == 3) continue;
          if ((in.op == spv::OpAccessChain || in.op == spv::OpInBoundsAccessChain) && k == 3) {
            into[in.w[2]] = v;
            continue;
          }
          stores[v] = in.op == spv::OpStore && k == 1 && b == 0 && derived == into.end() ? stores[v] + 1 : -1;
        }
      }
    for (size_t v = 0; v < m.vars.size(); v++) L->storedOnce[v] = stores[v] == 1;
  }
  for (uint32_t k = 0; k < order.size(); k++) {
    const RawBlock& rb = rf.blocks[order[k]];
    uint32_t bi = F.blockBegin + k;
    L->fwd.clear();
    L->inEntry = entryOnce && L->forwardLoads && k == 0;
    m.blocks[bi].first = uint32_t(m.code.size());
    uint32_t loc = 0;
    L->curOp = spv::OpLabel;
    L->curLoc = 0;
    if (rb.end == 0) {
      L->error("a block without a terminator");
      return;
    }
    for (size_t i = rb.begin; i < rb.end; i++) {
      const SpvInst& in = insts[i];
      const uint32_t* w = in.w;
      switch (spv::Op(in.op)) {
        case spv::OpLine: {
          auto s = strings.find(w[1]);
          loc = locIndex(s == strings.end() ? 0 : s->second, w[2], in.n > 3 ? w[3] : 0);
          continue;
        }
        case spv::OpNoLine: loc = 0; continue;
        case spv::OpPhi: case spv::OpSelectionMerge: case spv::OpLoopMerge: case spv::OpNop:
        case spv::OpVariable: case spv::OpUndef:
          continue;
        case spv::OpExtInst:
          if (w[3] != L->glslSet) {
            if (w[3] == nonSemanticSet && in.n >= 7 && w[4] == NonSemanticShaderDebugInfo100DebugLine) {
              auto s = debugSources.find(w[5]);
              uint32_t line = 0, col = 0;
              if (auto it = L->constWords.find(w[6]); it != L->constWords.end() && !it->second.empty()) line = it->second[0];
              if (in.n >= 9)
                if (auto it = L->constWords.find(w[8]); it != L->constWords.end() && !it->second.empty()) col = it->second[0];
              loc = locIndex(s == debugSources.end() ? 0 : s->second, line, col);
            } else if (w[3] == nonSemanticSet && in.n >= 5 && w[4] == NonSemanticShaderDebugInfo100DebugNoLine) {
              loc = 0;
            }
            continue;  // non-semantic instructions have no effect
          }
          break;
        default: break;
      }
      bool hasRes = false, hasType = false;
      spv::HasResultAndType(spv::Op(in.op), &hasRes, &hasType);
      L->curSrc = uint32_t(m.srcs.size());
      L->curOp = in.op;
      L->curLoc = loc;
      m.srcs.push_back({in.op, hasRes ? w[hasType ? 2 : 1] : 0, loc});
      if (in.op == spv::OpFunctionCall) {
        // Every operand is an id: one past the module's bound names nothing (a module the
        // loader must not trust).
        bool idsInRange = in.n >= 4;
        for (uint32_t k = 2; k < in.n && idsInRange; k++)
          idsInRange = w[k] < m.funcOfId.size() && w[k] < m.regOf.size() && w[k] < m.ptrs.size() &&
                       w[k] < m.typeOfId.size();
        if (!idsInRange) { L->error("a call operand is not an id of the module"); continue; }
        int32_t callee = m.funcOfId[w[3]];
        if (callee < 0) { L->error("the callee is not a function"); continue; }
        CallInfo ci;
        ci.function = uint32_t(callee);
        ci.result = m.regOf[w[2]];
        ci.resultN = ci.result == kNone ? 0 : L->typeOfId(w[2]).scalars;
        const RawFunc& g = funcs[callee];
        const uint32_t calleeType = m.typeIndexOfId[g.resultType];
        const uint32_t retN = calleeType == kNone ? 0 : m.types[calleeType].scalars;
        if (ci.resultN != retN) {
          L->error("the result has " + std::to_string(ci.resultN) + " components, the callee returns " + std::to_string(retN));
          continue;
        }
        if (g.params.size() != in.n - 4) { L->error("the argument count does not match the callee"); continue; }
        for (uint32_t a = 0; a < g.params.size(); a++) {
          CallInfo::Arg arg{};
          uint32_t pid = g.params[a], aid = w[4 + a];
          const Ptr& pp = m.ptrs[pid];
          if (pp.kind == Ptr::Param && m.regOf[pid] == kNone) {
            arg.pointer = true;
            arg.ptr = aid;
            arg.paramSlot = uint32_t(pp.var);
            arg.paramReg = pp.offReg;
            if (m.ptrs[aid].var < 0) { L->error("pointer argument of unknown origin"); continue; }
            if (m.types[m.ptrs[aid].pointee].scalars != m.types[pp.pointee].scalars) {
              L->error("argument " + std::to_string(a + 1) + " points to " +
                       std::to_string(m.types[m.ptrs[aid].pointee].scalars) + " components, the parameter to " +
                       std::to_string(m.types[pp.pointee].scalars));
              continue;
            }
          } else {
            arg.src = m.regOf[aid];
            arg.paramReg = m.regOf[pid];
            arg.n = L->typeOfId(pid).scalars;
            if (arg.src == kNone || arg.paramReg == kNone) { L->error("call argument without a value"); continue; }
            if (L->typeOfId(aid).scalars != arg.n) {
              L->error("argument " + std::to_string(a + 1) + " has " + std::to_string(L->typeOfId(aid).scalars) +
                       " components, the parameter " + std::to_string(arg.n));
              continue;
            }
          }
          ci.args.push_back(arg);
        }
        Insn call;
        call.fn = nullptr;
        call.aux = uint32_t(m.calls.size());
        call.src = L->curSrc;
        m.calls.push_back(std::move(ci));
        m.code.push_back(call);
        L->fwd.clear();  // the callee may write any variable
        continue;
      }
      if (!lowerStraight(*L, in)) L->unsupportedOp(opName(in.op));
    }
    Block& B = m.blocks[bi];
    B.count = uint32_t(m.code.size()) - B.first;
    // An instruction that moves a large value (a whole array copied, a big constant) costs more
    // than one: the budget bounds the time a run takes, whatever its instructions move.
    B.cost = 1;  // the terminator
    for (uint32_t k = B.first; k < B.first + B.count; k++) B.cost += 1 + m.code[k].n / 64;
    const SpvInst& t = insts[rb.end];
    L->curOp = t.op;
    L->curLoc = loc;
    B.src = uint32_t(m.srcs.size());
    m.srcs.push_back({t.op, 0, loc});
    // The terminator's value operands (a condition, a selector, a returned value) index the
    // register table: one missing or past the bound is an error, not a read.
    const bool valued = t.op == spv::OpBranchConditional || t.op == spv::OpSwitch || t.op == spv::OpReturnValue;
    const uint32_t needWords = t.op == spv::OpBranchConditional ? 4 : t.op == spv::OpSwitch ? 3 : t.op == spv::OpBranch ? 2 : valued ? 2 : 1;
    if (t.n < needWords || (valued && t.w[1] >= m.regOf.size())) {
      L->error("the block's terminator has a missing operand or one past the module's bound");
      B.term = Term::Unreachable;
      continue;
    }
    switch (spv::Op(t.op)) {
      case spv::OpBranch: B.term = Term::Branch; B.edges[0] = makeEdge(rb.label, t.w[1]); break;
      case spv::OpBranchConditional:
        B.term = Term::Cond;
        B.cond = m.regOf[t.w[1]];
        if (B.cond == kNone) L->error("the condition has no value");
        B.edges[0] = makeEdge(rb.label, t.w[2]);
        B.edges[1] = makeEdge(rb.label, t.w[3]);
        break;
      case spv::OpSwitch: {
        B.term = Term::Switch;
        B.cond = m.regOf[t.w[1]];
        if (B.cond == kNone) L->error("the selector has no value");
        B.edges[0] = makeEdge(rb.label, t.w[2]);
        B.caseBegin = uint32_t(m.cases.size());
        for (uint32_t c = 3; c + 1 < t.n; c += 2) m.cases.push_back({t.w[c], makeEdge(rb.label, t.w[c + 1])});
        m.blocks[bi].caseEnd = uint32_t(m.cases.size());
        break;
      }
      case spv::OpReturn: B.term = Term::Return; break;
      case spv::OpReturnValue:
        B.term = Term::ReturnValue;
        B.cond = m.regOf[t.w[1]];
        if (B.cond == kNone || F.retReg == kNone) L->error("no value to return");
        else if (L->typeOfId(t.w[1]).scalars != F.retN)
          L->error("the returned value has " + std::to_string(L->typeOfId(t.w[1]).scalars) + " components, the function's type " +
                   std::to_string(F.retN));
        break;
      case spv::OpKill: case spv::OpTerminateInvocation: B.term = Term::Kill; m.usesDiscard = true; break;
      default: B.term = Term::Unreachable; break;
    }
  }
  L->inEntry = false;
  L->entryFwd.clear();
}

}  // namespace vgpu::vm
