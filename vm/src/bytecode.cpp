// The lowered bytecode as text: every function's blocks in scheduling order, one
// handler per line with its operands (as its handlers.def row names them) and the
// source line it came from, then the block's terminator and phi copies.
#include <cstdio>
#include <map>

#include "internal.h"

namespace vgpu::vm {

namespace {

class Printer {
 public:
  explicit Printer(const Module& m) : m_(m) {
    for (uint32_t id = 0; id < m.regOf.size(); id++) {
      uint32_t r = m.regOf[id];
      if (r == kNone || m.typeOfId[id] == kNone) continue;
      regs_.emplace(r, Reg{id, std::max(1u, m.types[m.typeOfId[id]].scalars)});
    }
    for (const Module::ConstInit& c : m.consts) constants_[c.reg] = &c;
  }

  // A register operand: %name or %id (with .k for a component inside it), a
  // scalar constant's value, or tN for a temporary of the lowering.
  std::string reg(uint32_t off) const {
    if (off == kNone) return "-";
    auto it = regs_.upper_bound(off);
    if (it != regs_.begin()) {
      --it;
      uint32_t k = (off - it->first) / W;
      if (k < it->second.scalars && (off - it->first) % W == 0) {
        uint32_t id = it->second.id;
        auto c = constants_.find(it->first);
        if (c != constants_.end() && k < c->second->words.size()) return constant(id, c->second->words[k]);
        std::string s = "%";
        s += m_.names[id].empty() ? std::to_string(id) : m_.names[id];
        if (it->second.scalars > 1 && k) {
          s += '.';
          s += std::to_string(k);
        }
        return s;
      }
    }
    // (A constant register of the trace's owns no id.)
    if (auto c = constants_.find(off); c != constants_.end() && c->second->words.size() == 1)
      return std::to_string(int32_t(c->second->words[0]));
    std::string t = "t";
    t += std::to_string(off / W);
    return t;
  }

  std::string where(uint32_t src) const {
    const Loc& l = m_.locs[m_.srcs[src].loc];
    if (!l.line) return "-";
    std::string f = m_.files[l.file].empty() ? "<shader>" : m_.files[l.file];
    size_t slash = f.find_last_of('/');
    if (slash != std::string::npos) f = f.substr(slash + 1);
    return f + ":" + std::to_string(l.line);
  }

  std::string operands(const Insn& i) const {
    const HandlerInfo& h = handlerInfo(i.op);
    std::string out, rest;
    const char* p = h.operands;
    while (*p) {
      while (*p == ' ') p++;
      const char* e = p;
      while (*e && *e != ' ') e++;
      std::string tok(p, e);
      p = e;
      if (tok.empty()) continue;
      std::string label, field = tok;
      if (size_t colon = tok.find(':'); colon != std::string::npos) {
        label = tok.substr(0, colon);
        field = tok.substr(colon + 1);
      }
      uint32_t v = field == "d" ? i.d : field == "a" ? i.a : field == "b" ? i.b : field == "c" ? i.c
                 : field == "n" ? i.n : i.aux;
      std::string text;
      if (label == "var") text = v < m_.vars.size() && !m_.vars[v].name.empty() ? m_.vars[v].name : "var" + std::to_string(v);
      else if (label == "unit") text = reg(v);
      else if (!label.empty()) text = label + "=" + std::to_string(v);
      else if (field == "n") text = "n=" + std::to_string(v);
      else if (field == "aux" && i.op == HandlerId::Construct) text = pieces(i.aux);
      else if (field == "aux") text = "aux@" + std::to_string(v);
      else text = reg(v);
      if (field == "d" && label.empty()) out = text + " =";
      else rest += (rest.empty() ? "" : ", ") + text;
    }
    return out.empty() ? rest : out + " " + rest;
  }

  void line(std::string& out, const std::string& where, const std::string& name, const std::string& ops,
            uint32_t src) const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "    %-22s %-18s ", where.c_str(), name.c_str());
    out += buf;
    out += ops;
    const SrcInfo& si = m_.srcs[src];
    out += "    ; ";
    out += opName(si.opcode);
    if (si.result) out += " %" + std::to_string(si.result);
    out += "\n";
  }

  std::string edge(uint32_t e) const {
    const Edge& ed = m_.edges[e];
    std::string s = "block " + std::to_string(ed.target);
    for (uint32_t c = ed.copyBegin; c < ed.copyEnd; c++) {
      const PhiCopy& pc = m_.phiCopies[c];
      s += (c == ed.copyBegin ? " with " : ", ") + reg(pc.dst) + " = " + reg(pc.src);
    }
    return s;
  }

  std::string trace() const {
    std::string out;
    if (m_.entry < 0) return out;
    const Function& F = m_.funcs[size_t(m_.entry)];
    if (!F.traceBlocks) return "; no trace\n";
    out += "; trace: " + std::to_string(F.traceBlocks) + " blocks, " + std::to_string(F.traceCount) +
           " instructions, then the terminator of block " + std::to_string(F.traceExit) + "\n";
    for (uint32_t k = F.traceFirst; k < F.traceFirst + F.traceCount; k++) {
      const Insn& i = m_.traceCode[k];
      line(out, where(i.src), handlerInfo(i.op).name, operands(i), i.src);
    }
    return out;
  }

  std::string print() const {
    std::string out;
    out += std::string("; ") + (m_.stage == Stage::Vertex ? "vertex" : "fragment") + " stage: " +
           std::to_string(m_.code.size()) + " instructions, " + std::to_string(m_.regWords / W) +
           " register components of " + std::to_string(W) + " lanes\n";
    if (!m_.initCode.empty()) {
      out += "once per executor (specialization constants)\n";
      for (const Insn& i : m_.initCode) line(out, where(i.src), handlerInfo(i.op).name, operands(i), i.src);
    }
    for (size_t fi = 0; fi < m_.funcs.size(); fi++) {
      const Function& F = m_.funcs[fi];
      const std::string& name = m_.funcInfo[fi].name;
      out += "function " + (name.empty() ? "%" + std::to_string(F.id) : name) +
             (int(fi) == m_.entry ? " (entry point)" : "") + "\n";
      for (uint32_t b = F.blockBegin; b < F.blockEnd; b++) {
        const Block& B = m_.blocks[b];
        out += "  block " + std::to_string(b - F.blockBegin) + " (%" + std::to_string(B.id) + ")\n";
        for (uint32_t k = B.first; k < B.first + B.count; k++) {
          const Insn& i = m_.code[k];
          if (!i.fn) {
            const CallInfo& c = m_.calls[i.aux];
            std::string args;
            for (const CallInfo::Arg& a : c.args)
              args += (args.empty() ? "" : ", ") + (a.pointer ? "&%" + std::to_string(a.ptr) : reg(a.src));
            const std::string& callee = m_.funcInfo[c.function].name;
            std::string ops = (c.result != kNone ? reg(c.result) + " = " : "") + callee + "(" + args + ")";
            line(out, where(i.src), "Call", ops, i.src);
            continue;
          }
          line(out, where(i.src), handlerInfo(i.op).name, operands(i), i.src);
        }
        std::string t;
        switch (B.term) {
          case Term::Branch: t = edge(B.edges[0]); break;
          case Term::Cond: t = reg(B.cond) + " ? " + edge(B.edges[0]) + " : " + edge(B.edges[1]); break;
          case Term::Switch:
            t = reg(B.cond);
            for (uint32_t c = B.caseBegin; c < B.caseEnd; c++)
              t += ", case " + std::to_string(int32_t(m_.cases[c].value)) + ": " + edge(m_.cases[c].edge);
            t += ", default: " + edge(B.edges[0]);
            break;
          case Term::ReturnValue: t = reg(B.cond); break;
          default: break;
        }
        const char* names[] = {"branch", "branch if", "switch", "return", "return", "kill", "unreachable"};
        line(out, where(B.src), names[int(B.term)], t, B.src);
      }
    }
    return out;
  }

 private:
  struct Reg {
    uint32_t id, scalars;
  };

  // Construct's pieces, one register per component.
  std::string pieces(uint32_t at) const {
    std::string s = "(";
    for (uint32_t p = 0; p < m_.aux[at]; p++)
      for (uint32_t k = 0; k < m_.aux[at + 2 + 2 * p]; k++) {
        if (s.size() > 1) s += ", ";
        s += reg(m_.aux[at + 1 + 2 * p] + k * W);
      }
    return s + ")";
  }

  std::string constant(uint32_t id, uint32_t word) const {
    const TypeInfo* t = &m_.types[m_.typeOfId[id]];
    while ((t->kind == TypeInfo::Kind::Vector || t->kind == TypeInfo::Kind::Matrix || t->kind == TypeInfo::Kind::Array) &&
           t->element < m_.types.size())
      t = &m_.types[t->element];
    char buf[32];
    switch (t->kind) {
      case TypeInfo::Kind::Float: {
        float f;
        std::memcpy(&f, &word, 4);
        std::snprintf(buf, sizeof buf, "%.9g", double(f));
        std::string s = buf;
        if (s.find_first_of(".eni") == std::string::npos) s += ".0";
        return s;
      }
      case TypeInfo::Kind::Int: return std::to_string(int32_t(word));
      case TypeInfo::Kind::Bool: return word ? "true" : "false";
      default: return std::to_string(word) + "u";
    }
  }

  const Module& m_;
  std::map<uint32_t, Reg> regs_;  // register word offset -> the id that owns it
  std::map<uint32_t, const Module::ConstInit*> constants_;
};

}  // namespace

std::string formatBytecode(const Program& program) { return Printer(program.impl()).print(); }
std::string formatTrace(const Program& program) { return Printer(program.impl()).trace(); }

}  // namespace vgpu::vm
