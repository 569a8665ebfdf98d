// Debug hook support: the DebugView over a running batch, the trace recorder
// and value formatting for the debugger.
#include <algorithm>
#include <cstdio>
#include <unordered_map>

#include "debug.h"

namespace vgpu::vm {

const Program& DebugCtx::program() const { return *s.prog; }

ValueRef DebugCtx::value(uint32_t id) const {
  const Module& m = *s.m;
  ValueRef r;
  if (id >= m.bound) return r;
  if (m.varOfId[id] != kNone) {
    uint32_t v = m.varOfId[id];
    const Variable& var = m.vars[v];
    r.type = var.type;
    r.scalars = var.scalars;
    if (var.storage == Storage::Uniform) r.words = s.uniMem[v];
    else { r.words = s.varMem[v]; r.stride = W; }
    return r;
  }
  const Ptr& p = m.ptrs[id];
  if (p.var >= 0) {
    // A pointer: show what it points at when every active lane points at the same place.
    int32_t var = p.kind == Ptr::Param ? s.paramVar[p.var] : p.var;
    if (var < 0 || size_t(var) >= m.vars.size()) return r;
    uint32_t off = p.off;
    if (p.kind != Ptr::Static) {
      const int32_t* o = reinterpret_cast<const int32_t*>(s.regs + p.offReg);
      int lane = s.mask ? std::countr_zero(s.mask) : 0;
      off = uint32_t(o[lane]);
      for (uint32_t l = 0; l < W; l++)
        if ((s.mask >> l & 1) && o[l] != o[lane]) return r;
    }
    r.type = p.pointee;
    r.scalars = m.types[p.pointee].scalars;
    if (m.vars[var].storage == Storage::Uniform) r.words = s.uniMem[var] + off;
    else { r.words = s.varMem[var] + size_t(off) * W; r.stride = W; }
    return r;
  }
  if (m.regOf[id] != kNone && m.typeOfId[id] != kNone) {
    r.words = s.regs + m.regOf[id];
    r.stride = W;
    r.type = m.typeOfId[id];
    r.scalars = m.types[r.type].scalars;
  }
  return r;
}

std::vector<NamedValue> DebugCtx::visible() const {
  const Module& m = *s.m;
  std::vector<NamedValue> out;
  int fn = s.callStack.empty() ? m.entry : s.callStack.back();
  auto add = [&](uint32_t id) {
    const std::string& n = m.names[id];
    if (n.empty()) return;
    ValueRef v = value(id);
    if (v) out.push_back({n, id, v});
  };
  if (fn >= 0) {
    for (uint32_t p : m.funcs[fn].params) add(p);
    for (uint32_t v : m.funcs[fn].locals) add(m.vars[v].id);
  }
  for (const Variable& v : m.vars)
    if (v.function < 0) add(v.id);
  return out;
}

bool DebugCtx::write(uint32_t id, int lane, std::span<const uint32_t> scalars) const {
  ValueRef r = value(id);
  if (!r || r.stride != W || lane < 0 || uint32_t(lane) >= W || scalars.size() != r.scalars) return false;
  // value() hands out read-only views of the batch's own (writable) storage.
  uint32_t* words = const_cast<uint32_t*>(r.words);
  for (size_t i = 0; i < scalars.size(); ++i) words[i * W + size_t(lane)] = scalars[i];
  return true;
}

ValueRef DebugCtx::lookup(std::string_view name) const {
  for (const NamedValue& v : visible())
    if (v.name == name) return v.value;
  return {};
}

bool debugStep(State& s, uint32_t src) {
  DebugCtx& d = *s.dbg;
  d.src = src;
  uint32_t li = s.m->srcs[src].loc;
  if (li != d.locIndex) {
    d.locIndex = li;
    const Loc& l = s.m->locs[li];
    d.loc.file = s.m->files[l.file];
    d.loc.line = l.line;
    d.loc.column = l.column;
  }
  if (d.hook->onInstruction(d)) return true;
  s.abort = true;
  s.error = "stopped by the debugger";
  return false;
}

bool TraceRecorder::onInstruction(const DebugView& view) {
  const SourceLocation& loc = view.location();
  auto stack = view.callStack();
  if (loc.line == 0) return true;
  if (!steps_.empty()) {
    const TraceStep& prev = steps_.back();
    if (prev.location.line == loc.line && prev.location.file == loc.file && prev.callStack.size() == stack.size() &&
        prev.active == view.activeMask())
      return true;
  }
  if (steps_.size() >= maxSteps_) {
    truncated_ = true;
    return true;
  }
  TraceStep st;
  st.location = loc;
  st.callStack.assign(stack.begin(), stack.end());
  st.active = view.activeMask();
  for (const NamedValue& nv : view.visible()) {
    size_t n = size_t(nv.value.scalars) * (nv.value.stride ? nv.value.stride : 1);
    if (nv.id >= last_.size()) last_.resize(nv.id + 1);
    std::vector<uint32_t>& before = last_[nv.id];
    if (before.size() == n && std::equal(before.begin(), before.end(), nv.value.words)) continue;
    before.assign(nv.value.words, nv.value.words + n);
    TraceStep::Value v;
    v.name = nv.name;
    v.id = nv.id;
    v.type = nv.value.type;
    v.stride = nv.value.stride;
    v.words = before;
    st.changed.push_back(std::move(v));
  }
  steps_.push_back(std::move(st));
  return true;
}

std::vector<TraceStep::Value> TraceRecorder::stateAt(size_t step) const {
  std::vector<TraceStep::Value> out;
  std::unordered_map<uint32_t, size_t> at;
  for (size_t k = 0; k <= step && k < steps_.size(); k++)
    for (const TraceStep::Value& v : steps_[k].changed) {
      auto it = at.find(v.id);
      if (it == at.end()) {
        at[v.id] = out.size();
        out.push_back(v);
      } else {
        out[it->second] = v;
      }
    }
  return out;
}

namespace {

void formatRec(const Program& p, uint32_t type, const ValueRef& v, uint32_t& scalar, int lane, std::string& out) {
  const TypeInfo& t = p.types()[type];
  char buf[64];
  auto word = [&]() { return v.at(scalar++, lane); };
  switch (t.kind) {
    case TypeInfo::Kind::Float: {
      uint32_t w = word();
      float f;
      std::memcpy(&f, &w, 4);
      std::snprintf(buf, sizeof buf, "%.9g", double(f));
      out += buf;
      break;
    }
    case TypeInfo::Kind::Int: out += std::to_string(int32_t(word())); break;
    case TypeInfo::Kind::UInt: out += std::to_string(word()) + "u"; break;
    case TypeInfo::Kind::Bool: out += word() ? "true" : "false"; break;
    case TypeInfo::Kind::Image: case TypeInfo::Kind::Sampler: case TypeInfo::Kind::SampledImage:
      out += "unit " + std::to_string(int32_t(word()));
      break;
    case TypeInfo::Kind::Vector: case TypeInfo::Kind::Matrix: {
      const TypeInfo& e = p.types()[t.element];
      std::string prefix = e.kind == TypeInfo::Kind::Int ? "ivec" : e.kind == TypeInfo::Kind::UInt ? "uvec"
                           : e.kind == TypeInfo::Kind::Bool ? "bvec" : "vec";
      out += t.kind == TypeInfo::Kind::Matrix ? "mat" + std::to_string(t.count) + "x" + std::to_string(e.count) + "("
                                              : prefix + std::to_string(t.count) + "(";
      for (uint32_t i = 0; i < t.count; i++) {
        if (i) out += ", ";
        formatRec(p, t.element, v, scalar, lane, out);
      }
      out += ")";
      break;
    }
    case TypeInfo::Kind::Array:
      out += "{";
      for (uint32_t i = 0; i < t.count; i++) {
        if (i) out += ", ";
        formatRec(p, t.element, v, scalar, lane, out);
      }
      out += "}";
      break;
    case TypeInfo::Kind::Struct:
      out += "{";
      for (size_t i = 0; i < t.members.size(); i++) {
        if (i) out += ", ";
        if (t.memberNames[i].empty()) {
          out += '_';
          out += std::to_string(i);
        } else {
          out += t.memberNames[i];
        }
        out += " = ";
        formatRec(p, t.members[i], v, scalar, lane, out);
      }
      out += "}";
      break;
    default: out += "?"; break;
  }
}

}  // namespace

std::string formatValue(const Program& program, const ValueRef& value, int lane) {
  if (!value || value.type >= program.types().size()) return "<no value>";
  std::string out;
  uint32_t scalar = 0;
  formatRec(program, value.type, value, scalar, lane, out);
  return out;
}

}  // namespace vgpu::vm
