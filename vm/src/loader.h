// The SPIR-V loader's working state, shared by the module-level pass
// (loader.cpp) and the per-function lowering (lower_cfg.cpp).
#pragma once

#include <memory>

#include "internal.h"

namespace vgpu::vm {

struct RawBlock {
  uint32_t label = 0;
  size_t begin = 0, end = 0;  // instruction indices: OpLabel+1 .. terminator (inclusive)
  uint32_t merge = 0, cont = 0;
  std::vector<uint32_t> succ;  // successor labels
};

struct RawFunc {
  uint32_t id = 0;
  uint32_t resultType = 0;
  std::vector<uint32_t> params;
  std::vector<RawBlock> blocks;
};

struct Loader {
  std::unique_ptr<Program::Impl> mod;
  std::vector<SpvInst> insts;
  std::vector<std::vector<uint32_t>> synthetic;  // rewritten instructions (OpSpecConstantOp)
  std::vector<RawFunc> funcs;
  std::unordered_map<uint32_t, uint32_t> strings;  // OpString id -> Module::files index
  std::unordered_map<uint32_t, uint32_t> debugSources;  // DebugSource id -> files index
  std::vector<int32_t> builtInOf, locationOf;
  std::vector<uint8_t> flatOf, noPerspOf, centroidOf;
  uint32_t nonSemanticSet = kNone;
  uint32_t entryId = 0;
  std::unique_ptr<Lowerer> L;

  bool parse(std::span<const uint32_t> words);
  void moduleLevel();
  void assignRegisters();
  void lowerFunctions();          // lower_cfg.cpp
  void lowerFunction(uint32_t fi);  // lower_cfg.cpp
  uint32_t locIndex(uint32_t file, uint32_t line, uint32_t col);
  void flatten(uint32_t type, std::vector<ScalarKind>& out) const;
  uint32_t newVariable(uint32_t id, uint32_t ptrType, Storage st, int function);
};

}  // namespace vgpu::vm
