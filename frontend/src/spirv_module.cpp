#include "spirv_module.h"

namespace vgpu::frontend::spirv {

std::string literalString(const std::vector<uint32_t>& words, size_t first, size_t* next) {
  std::string s;
  size_t i = first;
  for (; i < words.size(); ++i) {
    uint32_t w = words[i];
    bool end = false;
    for (int b = 0; b < 4; ++b) {
      char c = char((w >> (8 * b)) & 0xff);
      if (c == 0) { end = true; break; }
      s.push_back(c);
    }
    if (end) { ++i; break; }
  }
  if (next) *next = i;
  return s;
}

bool Module::parse(const std::vector<uint32_t>& words, std::string* error) {
  if (words.size() < 5 || words[0] != spv::MagicNumber) {
    if (error) *error = "not a SPIR-V module (bad magic number or too short)";
    return false;
  }
  for (int i = 0; i < 5; ++i) header[i] = words[i];
  insts.clear();
  size_t i = 5;
  while (i < words.size()) {
    uint32_t count = words[i] >> 16;
    if (count == 0 || i + count > words.size()) {
      if (error) *error = "truncated SPIR-V instruction at word " + std::to_string(i);
      return false;
    }
    Inst inst;
    inst.op = spv::Op(words[i] & 0xffff);
    inst.words.assign(words.begin() + long(i), words.begin() + long(i + count));
    insts.push_back(std::move(inst));
    i += count;
  }
  index();
  return true;
}

std::vector<uint32_t> Module::words() const {
  std::vector<uint32_t> out(header, header + 5);
  for (const Inst& inst : insts) {
    std::vector<uint32_t> w = inst.words;
    w[0] = (uint32_t(w.size()) << 16) | uint32_t(inst.op);
    out.insert(out.end(), w.begin(), w.end());
  }
  return out;
}

bool resultIdIndex(spv::Op op, size_t* resultIndex) {
  bool hasResult = false, hasType = false;
  spv::HasResultAndType(op, &hasResult, &hasType);
  if (!hasResult) return false;
  *resultIndex = hasType ? 1 : 0;
  return true;
}

Inst makeInst(spv::Op op, std::vector<uint32_t> operands) {
  Inst inst;
  inst.op = op;
  inst.words.reserve(operands.size() + 1);
  inst.words.push_back(0);
  inst.words.insert(inst.words.end(), operands.begin(), operands.end());
  return inst;
}

void Module::index() {
  defs.clear();
  names.clear();
  memberNames.clear();
  decorations.clear();
  memberDecorations.clear();
  for (size_t k = 0; k < insts.size(); ++k) {
    const Inst& in = insts[k];
    size_t ri = 0;
    if (resultIdIndex(in.op, &ri) && in.operandCount() > ri) defs[in.operand(ri)] = k;
    switch (in.op) {
      case spv::OpName: names[in.operand(0)] = literalString(in.words, 2); break;
      case spv::OpMemberName: memberNames[{in.operand(0), in.operand(1)}] = literalString(in.words, 3); break;
      case spv::OpDecorate:
        decorations[in.operand(0)].push_back(
            {spv::Decoration(in.operand(1)), std::vector<uint32_t>(in.words.begin() + 3, in.words.end())});
        break;
      case spv::OpMemberDecorate:
        memberDecorations[{in.operand(0), in.operand(1)}].push_back(
            {spv::Decoration(in.operand(2)), std::vector<uint32_t>(in.words.begin() + 4, in.words.end())});
        break;
      default: break;
    }
  }
}

const Inst* Module::def(uint32_t id) const {
  auto it = defs.find(id);
  return it == defs.end() ? nullptr : &insts[it->second];
}

static bool findDecoration(const std::vector<std::pair<spv::Decoration, std::vector<uint32_t>>>& list,
                           spv::Decoration d, uint32_t* value) {
  for (const auto& [dec, args] : list) {
    if (dec == d) {
      if (value) *value = args.empty() ? 0 : args[0];
      return true;
    }
  }
  return false;
}

bool Module::hasDecoration(uint32_t id, spv::Decoration d, uint32_t* value) const {
  auto it = decorations.find(id);
  return it != decorations.end() && findDecoration(it->second, d, value);
}

bool Module::hasMemberDecoration(uint32_t id, uint32_t member, spv::Decoration d, uint32_t* value) const {
  auto it = memberDecorations.find({id, member});
  return it != memberDecorations.end() && findDecoration(it->second, d, value);
}

uint32_t Module::constantValue(uint32_t id) const {
  const Inst* c = def(id);
  if (c && (c->op == spv::OpConstant || c->op == spv::OpSpecConstant) && c->operandCount() >= 3) return c->operand(2);
  return 0;
}

std::string Module::name(uint32_t id) const {
  auto it = names.find(id);
  return it == names.end() ? std::string() : it->second;
}

}  // namespace vgpu::frontend::spirv
