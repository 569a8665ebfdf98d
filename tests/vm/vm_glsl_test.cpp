// GLSL.std.450 and the arithmetic built-ins against <cmath> (in double) over
// many inputs per function, with the precision GLSL 4.60 (and the Vulkan
// environment's table for the transcendental functions) allows.
#include <cmath>
#include <functional>

#include <xmmintrin.h>

#include "vm_test_util.h"

using namespace vmtest;

namespace {

using Ref = std::function<double(double, double, double)>;
using Tol = std::function<double(double, double, double, double)>;  // allowed |error| for (a, b, c, ref)

double ulp(double ref) {
  float f = std::fabs(float(ref));
  if (f == 0.0f) return std::ldexp(1.0, -149);
  return double(std::nextafter(f, INFINITY) - f);
}
Tol ulps(double n) {
  return [n](double, double, double, double r) { return n * ulp(r); };
}
Tol absolute(double e) {
  return [e](double, double, double, double) { return e; };
}
Tol relative(double e) {
  return [e](double, double, double, double r) { return e * std::fabs(r) + 1e-30; };
}
Tol exact() { return [](double, double, double, double) { return 0.0; }; }
// round(): exact, except that GLSL lets a half round either way (so at 4a = n + 0.5, the
// quarter-scaled result may be off by 0.25).
Tol roundTol() {
  return [](double a, double, double, double) {
    double s = double(float(a * 4));
    return s - std::floor(s) == 0.5 ? 0.25 : 0.0;
  };
}

struct Case {
  const char* name;
  const char* expr;   // GLSL float expression of a, b, c
  double lo[3], hi[3];
  Ref ref;
  Tol tol;
  int version = 130;
};

constexpr double kPi = 3.14159265358979323846;

float inputOf(uint32_t& seed, double lo, double hi) {
  seed = seed * 1664525u + 1013904223u;
  return float(lo + (hi - lo) * double(seed >> 8) / double(1 << 24));
}

void runCase(const Case& c) {
  SCOPED_TRACE(c.name);
  std::string src = "#version " + std::to_string(c.version) + "\nin float a; in float b; in float c;\nout vec4 color;\n" +
                    "void main() { color = vec4(" + c.expr + "); }\n";
  std::string err;
  auto p = loadFS(src, &err, c.version);
  ASSERT_TRUE(p) << err << "\n" << src;
  Runner r(p);
  uint32_t seed = 12345;
  int bad = 0;
  for (int batch = 0; batch < 16; batch++) {
    float in[3][kLanes];
    for (int l = 0; l < kLanes; l++)
      for (int k = 0; k < 3; k++) {
        in[k][l] = inputOf(seed, c.lo[k], c.hi[k]);
        r.input(k == 0 ? "a" : k == 1 ? "b" : "c", 0, l, in[k][l]);
      }
    auto res = r.run();
    ASSERT_TRUE(res.ok) << res.error;
    for (int l = 0; l < kLanes; l++) {
      double a = in[0][l], b = in[1][l], cc = in[2][l];
      double ref = c.ref(a, b, cc), got = r.out("color", 0, l);
      double tol = c.tol(a, b, cc, ref);
      bool ok = std::isnan(ref) ? std::isnan(got) : std::fabs(got - ref) <= tol;
      if (!ok && bad++ < 5)
        ADD_FAILURE() << c.expr << " at (" << a << ", " << b << ", " << cc << "): got " << got << ", want " << ref
                      << " +- " << tol;
    }
  }
}

double fmodGlsl(double x, double y) { return x - y * std::floor(x / y); }
double smooth(double e0, double e1, double x) {
  double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}
// The ULP bound GLSL gives exp/exp2: 3 + 2|x|.
Tol expTol() {
  return [](double a, double, double, double r) { return (3 + 2 * std::fabs(a)) * ulp(r); };
}
// log/log2: 3 ULP outside [0.5, 2], absolute 2^-21 inside.
Tol logTol() {
  return [](double a, double, double, double r) { return a >= 0.5 && a <= 2.0 ? std::ldexp(1.0, -21) : 3 * ulp(r); };
}
// pow inherits exp2(y * log2(x)): the exp2 bound at y*log2(x) plus log2's error scaled by y.
Tol powTol() {
  return [](double a, double b, double, double r) {
    double t = b * std::log2(a);
    return (3 + 2 * std::fabs(t)) * ulp(r) + std::fabs(r) * std::log(2.0) * std::fabs(b) * 3 * ulp(std::log2(a)) + 1e-30;
  };
}

const Case kCases[] = {
    {"add", "a + b", {-1e3, -1e3, 0}, {1e3, 1e3, 1}, [](double a, double b, double) { return double(float(a + b)); }, exact()},
    {"mul", "a * b", {-1e3, -1e3, 0}, {1e3, 1e3, 1}, [](double a, double b, double) { return double(float(a * b)); }, exact()},
    {"div", "a / b", {-1e3, 0.01, 0}, {1e3, 1e3, 1}, [](double a, double b, double) { return a / b; }, ulps(2.5)},
    {"sin", "sin(a)", {-kPi, 0, 0}, {kPi, 1, 1}, [](double a, double, double) { return std::sin(a); }, absolute(std::ldexp(1.0, -11))},
    {"cos", "cos(a)", {-kPi, 0, 0}, {kPi, 1, 1}, [](double a, double, double) { return std::cos(a); }, absolute(std::ldexp(1.0, -11))},
    {"tan", "tan(a)", {-1.4, 0, 0}, {1.4, 1, 1}, [](double a, double, double) { return std::tan(a); }, relative(1e-5)},
    {"asin", "asin(a)", {-1, 0, 0}, {1, 1, 1}, [](double a, double, double) { return std::asin(a); }, ulps(4096)},
    {"acos", "acos(a)", {-1, 0, 0}, {1, 1, 1}, [](double a, double, double) { return std::acos(a); }, ulps(4096)},
    {"atan", "atan(a)", {-100, 0, 0}, {100, 1, 1}, [](double a, double, double) { return std::atan(a); }, ulps(4096)},
    {"atan2", "atan(a, b)", {-10, -10, 0}, {10, 10, 1}, [](double a, double b, double) { return std::atan2(a, b); }, ulps(4096)},
    {"sinh", "sinh(a)", {-5, 0, 0}, {5, 1, 1}, [](double a, double, double) { return std::sinh(a); }, relative(1e-5)},
    {"cosh", "cosh(a)", {-5, 0, 0}, {5, 1, 1}, [](double a, double, double) { return std::cosh(a); }, relative(1e-5)},
    {"tanh", "tanh(a)", {-5, 0, 0}, {5, 1, 1}, [](double a, double, double) { return std::tanh(a); }, absolute(1e-5)},
    {"asinh", "asinh(a)", {-50, 0, 0}, {50, 1, 1}, [](double a, double, double) { return std::asinh(a); }, relative(1e-5)},
    {"acosh", "acosh(a)", {1, 0, 0}, {50, 1, 1}, [](double a, double, double) { return std::acosh(a); }, absolute(1e-4)},
    {"atanh", "atanh(a)", {-0.99, 0, 0}, {0.99, 1, 1}, [](double a, double, double) { return std::atanh(a); }, absolute(1e-4)},
    {"exp", "exp(a)", {-10, 0, 0}, {10, 1, 1}, [](double a, double, double) { return std::exp(a); }, expTol()},
    {"exp2", "exp2(a)", {-20, 0, 0}, {20, 1, 1}, [](double a, double, double) { return std::exp2(a); }, expTol()},
    {"log", "log(a)", {0.001, 0, 0}, {1000, 1, 1}, [](double a, double, double) { return std::log(a); }, logTol()},
    {"log2", "log2(a)", {0.001, 0, 0}, {1000, 1, 1}, [](double a, double, double) { return std::log2(a); }, logTol()},
    {"pow", "pow(a, b)", {0.01, -4, 0}, {10, 4, 1}, [](double a, double b, double) { return std::pow(a, b); }, powTol()},
    {"sqrt", "sqrt(a)", {0, 0, 0}, {1e4, 1, 1}, [](double a, double, double) { return std::sqrt(a); }, ulps(3)},
    {"inversesqrt", "inversesqrt(a)", {1e-3, 0, 0}, {1e4, 1, 1}, [](double a, double, double) { return 1 / std::sqrt(a); }, ulps(2)},
    {"radians", "radians(a)", {-720, 0, 0}, {720, 1, 1}, [](double a, double, double) { return a * kPi / 180; }, ulps(1)},
    {"degrees", "degrees(a)", {-7, 0, 0}, {7, 1, 1}, [](double a, double, double) { return a * 180 / kPi; }, ulps(1)},
    {"abs", "abs(a)", {-9, 0, 0}, {9, 1, 1}, [](double a, double, double) { return std::fabs(a); }, exact()},
    {"sign", "sign(a)", {-2, 0, 0}, {2, 1, 1}, [](double a, double, double) { return double((a > 0) - (a < 0)); }, exact()},
    {"floor", "floor(a)", {-9, 0, 0}, {9, 1, 1}, [](double a, double, double) { return std::floor(a); }, exact()},
    {"ceil", "ceil(a)", {-9, 0, 0}, {9, 1, 1}, [](double a, double, double) { return std::ceil(a); }, exact()},
    {"trunc", "trunc(a)", {-9, 0, 0}, {9, 1, 1}, [](double a, double, double) { return std::trunc(a); }, exact()},
    {"round", "round(a * 4.0) / 4.0", {-9, 0, 0}, {9, 1, 1}, [](double a, double, double) { return std::round(double(float(a * 4))) / 4; }, roundTol()},
    {"roundEven", "roundEven(a)", {-9, 0, 0}, {9, 1, 1}, [](double a, double, double) { return std::nearbyint(a); }, exact()},
    {"fract", "fract(a)", {-9, 0, 0}, {9, 1, 1}, [](double a, double, double) { return a - std::floor(a); }, ulps(1)},
    {"mod", "mod(a, b)", {-50, 0.5, 0}, {50, 7, 1}, [](double a, double b, double) { return fmodGlsl(a, b); }, absolute(1e-5)},
    {"min", "min(a, b)", {-9, -9, 0}, {9, 9, 1}, [](double a, double b, double) { return std::min(a, b); }, exact()},
    {"max", "max(a, b)", {-9, -9, 0}, {9, 9, 1}, [](double a, double b, double) { return std::max(a, b); }, exact()},
    {"clamp", "clamp(a, b, b + c)", {-9, -3, 0}, {9, 3, 3}, [](double a, double b, double c) { return std::clamp(a, b, double(float(b + c))); }, exact()},
    {"mix", "mix(a, b, c)", {-9, -9, 0}, {9, 9, 1}, [](double a, double b, double c) { return a * (1 - c) + b * c; }, absolute(1e-5)},
    {"step", "step(a, b)", {-1, -1, 0}, {1, 1, 1}, [](double a, double b, double) { return b < a ? 0.0 : 1.0; }, exact()},
    {"smoothstep", "smoothstep(a, a + 1.0 + c, b)", {-1, -2, 0}, {1, 2, 1}, [](double a, double b, double c) { return smooth(a, a + 1 + c, b); }, absolute(1e-5)},
    {"fma", "fma(a, b, c)", {-9, -9, -9}, {9, 9, 9}, [](double a, double b, double c) { return double(std::fma(float(a), float(b), float(c))); }, exact(), 400},
    {"ldexp", "ldexp(a, int(b))", {-9, -20, 0}, {9, 20, 1}, [](double a, double b, double) { return std::ldexp(a, int(b)); }, exact(), 400},
    {"frexp", "frexp(a, i) + float(i)", {-900, 0, 0}, {900, 1, 1}, [](double a, double, double) { int e; double m = std::frexp(a, &e); return m + e; }, ulps(1), 0},
    {"modf", "modf(a, w) + w * 10.0", {-90, 0, 0}, {90, 1, 1}, [](double a, double, double) { double w; double f = std::modf(a, &w); return f + w * 10; }, absolute(1e-4), 0},
    {"length", "length(vec3(a, b, c))", {-9, -9, -9}, {9, 9, 9}, [](double a, double b, double c) { return std::sqrt(a * a + b * b + c * c); }, relative(1e-6)},
    {"distance", "distance(vec2(a, b), vec2(c, 1.0))", {-9, -9, -9}, {9, 9, 9}, [](double a, double b, double c) { return std::hypot(a - c, b - 1); }, relative(1e-6)},
    {"dot", "dot(vec3(a, b, c), vec3(c, a, b))", {-9, -9, -9}, {9, 9, 9}, [](double a, double b, double c) { return a * c + b * a + c * b; }, absolute(1e-4)},
    {"cross", "cross(vec3(a, b, c), vec3(b, c, a)).z", {-9, -9, -9}, {9, 9, 9}, [](double a, double b, double c) { return a * c - b * b; }, absolute(1e-4)},
    {"normalize", "normalize(vec3(a, b, c)).y", {-9, -9, -9}, {9, 9, 9}, [](double a, double b, double c) { return b / std::sqrt(a * a + b * b + c * c); }, absolute(1e-6)},
    {"reflect", "reflect(vec2(a, b), vec2(0.6, 0.8)).x", {-9, -9, 0}, {9, 9, 1}, [](double a, double b, double) { double d = 0.6 * a + 0.8 * b; return a - 2 * d * 0.6; }, absolute(1e-5)},
    {"refract", "refract(vec2(0.6, -0.8), vec2(0.0, 1.0), a).y", {0.1, 0, 0}, {2, 1, 1}, [](double e, double, double) { double d = -0.8, k = 1 - e * e * (1 - d * d); return k < 0 ? 0.0 : e * -0.8 - (e * d + std::sqrt(k)); }, absolute(1e-5)},
    {"faceforward", "faceforward(vec2(1.0, 2.0), vec2(a, b), vec2(c, 1.0)).y", {-9, -9, -9}, {9, 9, 9}, [](double a, double b, double c) { return c * a + b < 0 ? 2.0 : -2.0; }, exact()},
    {"determinant", "determinant(mat3(a, b, c, b, c, a, c, a + 1.0, b))", {-3, -3, -3}, {3, 3, 3}, [](double a, double b, double c) {
       double m[3][3] = {{a, b, c}, {b, c, a}, {c, a + 1, b}};  // columns
       return m[0][0] * (m[1][1] * m[2][2] - m[2][1] * m[1][2]) - m[1][0] * (m[0][1] * m[2][2] - m[2][1] * m[0][2]) + m[2][0] * (m[0][1] * m[1][2] - m[1][1] * m[0][2]);
     }, absolute(1e-3), 150},
    {"inverse", "(inverse(mat2(a, b, c, a + 5.0)))[1][0]", {1, -3, -3}, {3, 3, 3}, [](double a, double b, double c) {
       double d = a * (a + 5) - c * b;
       return -c / d;
     }, relative(1e-5), 150},
    {"packUnorm2x16", "float(packUnorm2x16(vec2(a, b)) >> 16u)", {-0.5, -0.5, 0}, {1.5, 1.5, 1}, [](double, double b, double) { return double(std::round(std::clamp(float(b), 0.0f, 1.0f) * 65535.0f)); }, exact(), 400},
    {"unpackSnorm4x8", "unpackSnorm4x8(uint(a) * 16777216u).w", {0, 0, 0}, {255, 1, 1}, [](double a, double, double) { return std::max(double(int8_t(uint8_t(unsigned(a)))) / 127.0, -1.0); }, ulps(1), 400},
    {"packHalf2x16", "unpackHalf2x16(packHalf2x16(vec2(a, b))).y", {-9, -9, 0}, {9, 9, 1}, [](double, double b, double) { return b; }, relative(1.0 / 2048), 420},
    {"findMSB", "float(findMSB(int(a)))", {-70000, 0, 0}, {70000, 1, 1}, [](double a, double, double) { int v = int(a); unsigned u = v < 0 ? ~unsigned(v) : unsigned(v); return u ? 31.0 - std::countl_zero(u) : -1.0; }, exact(), 400},
    {"findLSB", "float(findLSB(int(a)))", {-70000, 0, 0}, {70000, 1, 1}, [](double a, double, double) { int v = int(a); return v ? double(std::countr_zero(unsigned(v))) : -1.0; }, exact(), 400},
    {"bitCount", "float(bitCount(int(a)))", {-70000, 0, 0}, {70000, 1, 1}, [](double a, double, double) { return double(std::popcount(unsigned(int(a)))); }, exact(), 400},
    {"bitfieldExtract", "float(bitfieldExtract(int(a), 3, 7))", {-70000, 0, 0}, {70000, 1, 1}, [](double a, double, double) { int v = int(a); return double((v << (32 - 10)) >> (32 - 7)); }, exact(), 400},
    {"umulExtended", "float(hi) + float(lo % 1000u)", {0, 0, 0}, {4e9, 4e9, 1}, [](double a, double b, double) { uint64_t p = uint64_t(unsigned(a)) * unsigned(b); return double(float(float(unsigned(p >> 32)) + float(unsigned(p) % 1000u))); }, absolute(0.5), 1},
    // floor() of [-1, 1) is -1 or 0, so the quotients are 0/0 (NaN), +-1/0 (Inf) and finite ones.
    {"isnan", "float(isnan(floor(a) / floor(b))) + 2.0 * float(isinf(floor(a) / floor(b)))", {-1, -1, 0}, {1, 1, 1}, [](double a, double b, double) {
       double q = std::floor(a) / std::floor(b);
       return double(std::isnan(q)) + 2.0 * double(std::isinf(q));
     }, exact()},
};

}  // namespace

class VmGlsl : public ::testing::TestWithParam<int> {};

TEST_P(VmGlsl, MatchesCmathWithinGlslPrecision) {
  Case c = kCases[GetParam()];
  std::string expr = c.expr;
  if (c.version == 0) {  // out-parameter built-ins need a statement
    c.version = 130;
    if (std::string(c.name) == "frexp") {
      c.version = 400;
      c.expr = "fr(a)";
    }
  }
  if (std::string(c.name) == "frexp" || std::string(c.name) == "modf" || std::string(c.name) == "umulExtended") {
    // Wrap in a helper function so the expression can use out parameters.
    std::string fn, call;
    if (std::string(c.name) == "frexp") { fn = "float f(float a) { int i; float m = frexp(a, i); return m + float(i); }"; c.version = 400; }
    else if (std::string(c.name) == "modf") fn = "float f(float a) { float w; float fr = modf(a, w); return fr + w * 10.0; }";
    else { fn = "float f(float a, float b) { uint hi, lo; umulExtended(uint(a), uint(b), hi, lo); return float(hi) + float(lo % 1000u); }"; c.version = 400; }
    std::string src = "#version " + std::to_string(c.version) + "\nin float a; in float b; in float c;\nout vec4 color;\n" + fn +
                      "\nvoid main() { color = vec4(" + (std::string(c.name) == "umulExtended" ? "f(a, b)" : "f(a)") + "); }\n";
    std::string err;
    auto p = loadFS(src, &err, c.version);
    ASSERT_TRUE(p) << err << "\n" << src;
    Runner r(p);
    uint32_t seed = 777;
    for (int batch = 0; batch < 8; batch++) {
      float in[2][kLanes];
      for (int l = 0; l < kLanes; l++)
        for (int k = 0; k < 2; k++) {
          in[k][l] = inputOf(seed, c.lo[k], c.hi[k]);
          r.input(k == 0 ? "a" : "b", 0, l, in[k][l]);
        }
      auto res = r.run();
      ASSERT_TRUE(res.ok) << res.error;
      for (int l = 0; l < kLanes; l++) {
        double ref = c.ref(in[0][l], in[1][l], 0), got = r.out("color", 0, l);
        EXPECT_LE(std::fabs(got - ref), c.tol(in[0][l], in[1][l], 0, ref)) << c.name << " at " << in[0][l] << ", " << in[1][l];
      }
    }
    return;
  }
  runCase(c);
}

INSTANTIATE_TEST_SUITE_P(Functions, VmGlsl, ::testing::Range(0, int(sizeof kCases / sizeof kCases[0])),
                         [](const ::testing::TestParamInfo<int>& i) { return std::string(kCases[i.param].name); });

namespace {

// pow(a, b) of the batch with a[l], b[l] in lane l, as bits.
std::vector<uint32_t> powBatch(Runner& r, const float* a, const float* b) {
  for (int l = 0; l < kLanes; l++) {
    r.input("a", 0, l, a[l]);
    r.input("b", 0, l, b[l]);
  }
  auto res = r.run();
  EXPECT_TRUE(res.ok) << res.error;
  std::vector<uint32_t> out(kLanes);
  for (int l = 0; l < kLanes; l++) out[size_t(l)] = bits(r.out("color", 0, l));
  return out;
}

// std::pow as the VM runs it: denormals flushed to zero.
uint32_t powFlushed(float a, float b) {
  const unsigned saved = _mm_getcsr();
  _mm_setcsr(saved | 0x8040);
  const float r = std::pow(a, b);
  _mm_setcsr(saved);
  return bits(r);
}

}  // namespace

// An integer exponent below 256 in magnitude runs by squaring in double: x^y correctly rounded
// (but within 2^-44 of a halfway point, where it may be one ULP off); special values as
// std::pow gives them. Every lane's result is its own: the exponents of the other lanes
// never change it.
TEST(VmGlslPow, IntegerExponentsAreCorrectlyRounded) {
  std::string err;
  auto p = loadFS("#version 130\nin float a; in float b;\nout vec4 color;\nvoid main() { color = vec4(pow(a, b)); }\n",
                  &err, 130);
  ASSERT_TRUE(p) << err;
  Runner r(p);
  uint32_t seed = 99;
  int notRounded = 0, checked = 0;
  for (int batch = 0; batch < 64; batch++) {
    float a[kLanes], b[kLanes];
    for (int l = 0; l < kLanes; l++) {
      a[l] = inputOf(seed, batch % 2 ? -3 : 0, batch % 4 < 2 ? 1.2 : 8);
      b[l] = std::round(inputOf(seed, -40, 300));  // past 255: the general path
    }
    std::vector<uint32_t> got = powBatch(r, a, b);
    for (int l = 0; l < kLanes; l++) {
      const double exact = std::pow(double(a[l]), double(b[l]));
      const float want = float(exact);
      if (!std::isfinite(want) || std::fabs(want) < 0x1p-126f) {
        EXPECT_EQ(got[size_t(l)], powFlushed(a[l], b[l])) << a[l] << "^" << b[l];
        continue;
      }
      checked++;
      const float g = flt(got[size_t(l)]);
      if (g != want) {
        notRounded++;
        EXPECT_LE(std::fabs(double(g) - exact), 1.0 * ulp(exact)) << a[l] << "^" << b[l];
      }
    }
  }
  EXPECT_GT(checked, 2000);
  EXPECT_LE(notRounded, 2) << "of " << checked;
  // Exact and special cases.
  const float x[] = {2, 2, -2, -2, 0, -0.0f, 0, -0.0f, 0.5f, 3, 1, 7, NAN, INFINITY, -INFINITY, 1e-30f, 1e30f, 0.7f, -1, 2};
  const float y[] = {10, -3, 3, 2, 32, 3, -2, -3, 1, 0, 200, 1, 2, 2, 3, 32, 8, 2.5f, 0.5f, 0x1p30f};
  const size_t cases = sizeof x / sizeof x[0];
  float a[kLanes], b[kLanes];
  for (int l = 0; l < kLanes; l++) a[l] = x[size_t(l) % cases], b[l] = y[size_t(l) % cases];
  std::vector<uint32_t> got = powBatch(r, a, b);
  for (int l = 0; l < kLanes; l++)
    if (!std::isnan(a[l])) EXPECT_EQ(got[size_t(l)], powFlushed(a[l], b[l])) << a[l] << "^" << b[l];
    else EXPECT_TRUE(std::isnan(flt(got[size_t(l)])));
  EXPECT_EQ(flt(got[0]), 1024.0f);
  EXPECT_EQ(flt(got[2]), -8.0f);
  // The same (a, b) in lane 5 beside other exponents: the same bits.
  for (int k = 0; k < 3; k++) {
    for (int l = 0; l < kLanes; l++) {
      a[l] = 0.25f + 0.01f * float(l);
      b[l] = k == 0 ? 32.0f : k == 1 ? float(l) : 0.3f * float(l);
    }
    a[5] = 0.8125f;
    b[5] = 32.0f;
    EXPECT_EQ(powBatch(r, a, b)[5], bits(float(std::pow(0.8125, 32.0)))) << k;
  }
}

// pow with a constant exponent of one small integer runs PowInt, which skips Pow's look at the
// exponents: for every such exponent (and its neighbours past the range, and -0.0), the same bits
// as Pow given that exponent in an input, for every lane of bases spread over the special values,
// the denormal and overflow ranges, both signs.
TEST(VmGlslPow, ConstantIntegerExponentsAreWhatPowGives) {
  const float exps[] = {0.0f, -0.0f, 1.0f, -1.0f, 2.0f, 3.0f, 5.0f, -3.0f, 8.0f, 16.0f, 32.0f, 64.0f, 100.0f, -128.0f, 255.0f, -255.0f, 256.0f, 2.5f};
  std::string err;
  auto generic = loadFS("#version 130\nin float a; in float b;\nout vec4 color;\nvoid main() { color = vec4(pow(a, b)); }\n",
                        &err, 130);
  ASSERT_TRUE(generic) << err;
  Runner g(generic);
  uint32_t seed = 7;
  for (float e : exps) {
    char lit[64];
    std::snprintf(lit, sizeof lit, "%.1f", double(e));
    if (std::signbit(e) && e == 0.0f) std::snprintf(lit, sizeof lit, "-0.0");
    const std::string src = std::string("#version 130\nin float a;\nout vec4 color;\nvoid main() { vec3 p = pow(vec3(a, -a, a), vec3(") +
                            lit + ")); color = vec4(p, pow(a, " + lit + ")); }\n";
    auto p = loadFS(src, &err, 130);
    ASSERT_TRUE(p) << err;
    const bool small = std::fabs(e) < 256.0f && e == std::trunc(e);
    EXPECT_EQ(vgpu::vm::formatBytecode(*p).find("PowInt") != std::string::npos, small) << src;
    Runner r(p);
    for (int batch = 0; batch < 8; batch++) {
      float a[kLanes], b[kLanes];
      const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, NAN, INFINITY, -INFINITY, 1e-30f, 1e30f, 0x1p-126f, 0x1p-149f, 3.4e38f};
      for (int l = 0; l < kLanes; l++) {
        a[l] = l < 12 && batch == 0 ? special[l] : inputOf(seed, batch % 2 ? -4 : 0, batch % 4 < 2 ? 1.5 : 40);
        b[l] = e;
        r.input("a", 0, l, a[l]);
      }
      auto res = r.run(batch == 3 ? vgpu::vm::LaneMask(0xf0f0f0f00ff00ff0ull) : vgpu::vm::kAllLanes);
      ASSERT_TRUE(res.ok) << res.error;
      for (int c = 0; c < 4; c++) {
        float x[kLanes];
        for (int l = 0; l < kLanes; l++) x[l] = c == 1 ? -a[l] : a[l];  // (a NaN's sign too)
        std::vector<uint32_t> want = powBatch(g, x, b);
        for (int l = 0; l < kLanes; l++) {
          if (batch == 3 && !(0xf0f0f0f00ff00ff0ull >> l & 1)) continue;
          EXPECT_EQ(bits(r.out("color", uint32_t(c), l)), want[size_t(l)]) << x[l] << "^" << e << " component " << c;
        }
      }
    }
  }
}

// v / s builds no vec3(s) (glslang's OpCompositeConstruct of s repeated): VectorDivScalar divides
// each component by s, the same bits as the division by the vector. A vector of s that has other
// uses is built, and the division is the plain one.
TEST(VmGlslDivide, ByOneScalarRepeated) {
  std::string err;
  auto p = loadFS("#version 130\nin vec3 v; in float s;\nout vec4 color; out vec4 other;\n"
                  "void main() { color = vec4(v / s, 1.0); vec3 t = vec3(s); other = vec4(v / t + t, 0.0); }\n",
                  &err, 130);
  ASSERT_TRUE(p) << err;
  const std::string code = vgpu::vm::formatBytecode(*p);
  size_t divs = 0;
  for (size_t at = code.find("VectorDivScalar"); at != std::string::npos; at = code.find("VectorDivScalar", at + 1)) divs++;
  EXPECT_EQ(divs, 1u) << code;
  EXPECT_NE(code.find(" FDiv "), std::string::npos) << code;
  Runner r(p);
  uint32_t seed = 3;
  const float special[] = {0.0f, -0.0f, INFINITY, -INFINITY, NAN, 2e-38f, 3e38f, 1.0f};
  float v[3][kLanes], s[kLanes];
  for (int l = 0; l < kLanes; l++) {
    for (int c = 0; c < 3; c++) v[c][l] = l < 8 ? special[(l + c) % 8] : inputOf(seed, -10, 10);
    s[l] = l < 16 ? special[l % 8] : inputOf(seed, -3, 3);
    for (int c = 0; c < 3; c++) r.input("v", uint32_t(c), l, v[c][l]);
    r.input("s", 0, l, s[l]);
  }
  for (vgpu::vm::LaneMask mask : {vgpu::vm::kAllLanes, vgpu::vm::LaneMask(0x00ff00ff0f0f0f0full)}) {
    auto res = r.run(mask);
    ASSERT_TRUE(res.ok) << res.error;
    for (int l = 0; l < kLanes; l++) {
      if (!(mask >> l & 1)) continue;
      for (int c = 0; c < 3; c++) {
        // The VM flushes denormals: the quotient of two normal floats may be one.
        float q = v[c][l] / s[l];
        if (std::fpclassify(q) == FP_SUBNORMAL) q = std::copysign(0.0f, q);
        if (std::isnan(q)) {
          EXPECT_TRUE(std::isnan(r.out("color", uint32_t(c), l))) << l;
          EXPECT_TRUE(std::isnan(r.out("other", uint32_t(c), l))) << l;
        } else {
          EXPECT_EQ(bits(r.out("color", uint32_t(c), l)), bits(q)) << v[c][l] << " / " << s[l];
          EXPECT_EQ(r.out("other", uint32_t(c), l), q + s[l]) << v[c][l] << " / " << s[l];
        }
      }
    }
  }
}
