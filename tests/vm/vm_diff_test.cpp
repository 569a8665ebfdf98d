// Differential test: random divergent control flow (nested ifs, loops with
// break/continue, early returns, discards, inout calls) gives the same result
// per lane whether the lane runs alone or with the 63 others.
#include <cmath>

#include "vm_test_util.h"

using namespace vmtest;

namespace {

struct Gen {
  uint32_t seed;
  int loops = 0;
  uint32_t next(uint32_t n) {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) % n;
  }
  std::string var() { return std::string(1, "abc"[next(3)]); }
  std::string expr() {
    switch (next(5)) {
      case 0: return "fract(" + var() + " * 1.37 + " + var() + ")";
      case 1: return "sin(" + var() + " * 3.1)";
      case 2: return var() + " - " + var();
      case 3: return "abs(" + var() + ")";
      default: return "fract(" + var() + " + 0.25)";
    }
  }
  std::string cst() { return std::to_string(int(next(100)) - 30) + ".0 / 100.0"; }
  std::string block(int depth) {
    std::string s;
    int n = 1 + int(next(3));
    for (int i = 0; i < n; i++) s += stmt(depth);
    return s;
  }
  std::string stmt(int depth) {
    uint32_t k = depth > 3 ? 0 : next(9);
    switch (k) {
      case 1: case 2:
        return "if (" + expr() + " > " + cst() + ") {\n" + block(depth + 1) + "} else {\n" + block(depth + 1) + "}\n";
      case 3: {
        std::string i = "i" + std::to_string(loops++);
        return "for (int " + i + " = 0; " + i + " < " + std::to_string(1 + next(5)) + "; " + i + "++) {\n" +
               "if (" + expr() + " > " + cst() + ") break;\n" + block(depth + 1) +
               "if (" + expr() + " < " + cst() + ") continue;\n" + var() + " += 0.125;\n}\n";
      }
      case 4:
        return "if (" + expr() + " > 0.93) discard;\n";
      case 5:
        return var() + " = g(" + var() + ", " + expr() + ");\n";
      case 6: {
        std::string i = "w" + std::to_string(loops++);
        return "int " + i + " = 0;\nwhile (" + expr() + " < 0.8 && " + i + " < 6) { " + i + "++; " + var() + " = " +
               expr() + " + 0.1; }\n";
      }
      default:
        return var() + " = " + expr() + " * 0.75 + " + cst() + ";\n";
    }
  }
};

}  // namespace

TEST(VmDiff, WidthOneEqualsFullWidth) {
  for (uint32_t prog = 0; prog < 40; prog++) {
    Gen g{prog * 7919u + 1};
    std::string src =
        "varying vec2 xy;\n"
        "float g(inout float p, float q) {\n"
        "  if (q > 0.5) { p += 1.0; return p * 0.5; }\n"
        "  p = fract(p * 1.7);\n"
        "  return q;\n"
        "}\n"
        "void main() {\n"
        "float a = xy.x, b = xy.y, c = xy.x * xy.y;\n" +
        g.block(0) + "gl_FragColor = vec4(a, b, c, 1.0);\n}\n";
    SCOPED_TRACE(src);
    std::string err;
    auto p = loadFS(src, &err);
    ASSERT_TRUE(p) << err;
    Runner full(p), one(p);
    for (int l = 0; l < kLanes; l++)
      for (Runner* r : {&full, &one}) {
        r->input("xy", 0, l, float(l) / 64.0f);
        r->input("xy", 1, l, std::fmod(float(l) * 0.377f, 1.0f));
      }
    auto rf = full.run();
    ASSERT_TRUE(rf.ok) << rf.error;
    for (int l = 0; l < kLanes; l++) {
      auto r1 = one.run(vgpu::vm::LaneMask(1) << l);
      ASSERT_TRUE(r1.ok) << r1.error;
      ASSERT_EQ(bool(r1.killed >> l & 1), bool(rf.killed >> l & 1)) << "lane " << l;
      if (rf.killed >> l & 1) continue;
      for (int c = 0; c < 3; c++)
        ASSERT_EQ(bits(one.out("gl_FragColor", c, l)), bits(full.out("gl_FragColor", c, l)))
            << "lane " << l << " component " << c;
    }
  }
}
