// Names of SPIR-V opcodes, capabilities and GLSL.std.450 instructions for messages.
#include <spirv/unified1/GLSL.std.450.h>

#include "internal.h"

namespace vgpu::vm {
namespace {
struct NameRow {
  uint32_t value;
  const char* name;
};
#include "spv_names.inc"

const char* lookup(const NameRow* rows, size_t n, uint32_t v) {
  for (size_t i = 0; i < n; i++)
    if (rows[i].value == v) return rows[i].name;
  return nullptr;
}
}  // namespace

const char* opName(uint32_t op) {
  const char* n = lookup(kOpNames, sizeof kOpNames / sizeof kOpNames[0], op);
  return n ? n : "Op<unknown>";
}

const char* capabilityName(uint32_t cap) {
  const char* n = lookup(kCapNames, sizeof kCapNames / sizeof kCapNames[0], cap);
  return n ? n : "<unknown>";
}

std::string glslName(uint32_t inst) {
  static const char* const names[] = {
      "Bad", "Round", "RoundEven", "Trunc", "FAbs", "SAbs", "FSign", "SSign", "Floor", "Ceil", "Fract",
      "Radians", "Degrees", "Sin", "Cos", "Tan", "Asin", "Acos", "Atan", "Sinh", "Cosh", "Tanh", "Asinh",
      "Acosh", "Atanh", "Atan2", "Pow", "Exp", "Log", "Exp2", "Log2", "Sqrt", "InverseSqrt", "Determinant",
      "MatrixInverse", "Modf", "ModfStruct", "FMin", "UMin", "SMin", "FMax", "UMax", "SMax", "FClamp",
      "UClamp", "SClamp", "FMix", "IMix", "Step", "SmoothStep", "Fma", "Frexp", "FrexpStruct", "Ldexp",
      "PackSnorm4x8", "PackUnorm4x8", "PackSnorm2x16", "PackUnorm2x16", "PackHalf2x16", "PackDouble2x32",
      "UnpackSnorm2x16", "UnpackUnorm2x16", "UnpackHalf2x16", "UnpackSnorm4x8", "UnpackUnorm4x8",
      "UnpackDouble2x32", "Length", "Distance", "Cross", "Normalize", "FaceForward", "Reflect", "Refract",
      "FindILsb", "FindSMsb", "FindUMsb", "InterpolateAtCentroid", "InterpolateAtSample",
      "InterpolateAtOffset", "NMin", "NMax", "NClamp"};
  if (inst < sizeof names / sizeof names[0]) return std::string("GLSL.std.450 ") + names[inst];
  return "GLSL.std.450 " + std::to_string(inst);
}

}  // namespace vgpu::vm
