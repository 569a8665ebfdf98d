// A SPIR-V module as an editable list of instructions, with the type and name
// tables reflection and lowering passes need. Internal to the frontend.
#pragma once

#ifndef SPV_ENABLE_UTILITY_CODE
#define SPV_ENABLE_UTILITY_CODE
#endif
#include <spirv/unified1/spirv.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vgpu::frontend::spirv {

struct Inst {
  spv::Op op = spv::OpNop;
  std::vector<uint32_t> words;  // every word, the first (length|opcode) included
  uint32_t operand(size_t i) const { return words[1 + i]; }
  size_t operandCount() const { return words.size() - 1; }
  // For instructions with a result type and result id: operand(0) type, operand(1) id.
};

// Decodes a literal string starting at words[first]; sets *next past it.
std::string literalString(const std::vector<uint32_t>& words, size_t first, size_t* next = nullptr);

struct Module {
  uint32_t header[5] = {};
  std::vector<Inst> insts;

  // Returns false (with a reason) when the words are not a SPIR-V module.
  bool parse(const std::vector<uint32_t>& words, std::string* error);
  std::vector<uint32_t> words() const;
  uint32_t& bound() { return header[3]; }
  uint32_t newId() { return header[3]++; }

  // Tables, rebuilt by index().
  std::map<uint32_t, size_t> defs;              // result id -> instruction index
  std::map<uint32_t, std::string> names;        // OpName
  std::map<std::pair<uint32_t, uint32_t>, std::string> memberNames;
  std::map<uint32_t, std::vector<std::pair<spv::Decoration, std::vector<uint32_t>>>> decorations;
  std::map<std::pair<uint32_t, uint32_t>, std::vector<std::pair<spv::Decoration, std::vector<uint32_t>>>>
      memberDecorations;
  void index();

  const Inst* def(uint32_t id) const;
  bool hasDecoration(uint32_t id, spv::Decoration d, uint32_t* value = nullptr) const;
  bool hasMemberDecoration(uint32_t id, uint32_t member, spv::Decoration d, uint32_t* value = nullptr) const;
  // Value of an integer OpConstant (array lengths), or 0.
  uint32_t constantValue(uint32_t id) const;
  std::string name(uint32_t id) const;
};

// True for instructions that have a result id; *resultIndex is its operand index.
bool resultIdIndex(spv::Op op, size_t* resultIndex);
Inst makeInst(spv::Op op, std::vector<uint32_t> operands);

}  // namespace vgpu::frontend::spirv
