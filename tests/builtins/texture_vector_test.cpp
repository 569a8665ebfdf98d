// Texture::sample's vector path against the per-lane reference: the same textures,
// sampler states and lanes (random coordinates, derivatives, LODs, biases and masks,
// NaN, infinities and denormals among them) sampled both ways must give the same bits
// in every output word, written or not, with denormals flushed and without.
#include <xmmintrin.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "test_util.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {
namespace {

constexpr int kLanes = 64;

struct VectorOff {
  bool was = vectorSampling();
  VectorOff() { setVectorSampling(false); }
  ~VectorOff() { setVectorSampling(was); }
};

class Mxcsr {
 public:
  explicit Mxcsr(bool flush) : saved_(_mm_getcsr()) { _mm_setcsr(flush ? (saved_ | 0x8040) : (saved_ & ~0x8040u)); }
  ~Mxcsr() { _mm_setcsr(saved_); }

 private:
  unsigned saved_;
};

// A mip chain of random texels of `internal`, w x h at the base.
Texture makeTexture(std::mt19937& rng, GLint internal, int w, int h) {
  Texture t(GL_TEXTURE_2D);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int level = 0;; ++level) {
    std::vector<uint8_t> px(size_t(w) * h * 4);
    for (uint8_t& b : px) b = uint8_t(byte(rng));
    EXPECT_EQ(t.image(GL_TEXTURE_2D, level, internal, w, h, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data()),
              GLenum(GL_NO_ERROR));
    if (w == 1 && h == 1) break;
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
  }
  return t;
}

// A coordinate: mostly ordinary, sometimes the values that take special paths.
float coordinate(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  switch (std::uniform_int_distribution<int>(0, 19)(rng)) {
    case 0: return std::numeric_limits<float>::quiet_NaN();
    case 1: return std::numeric_limits<float>::infinity();
    case 2: return -std::numeric_limits<float>::infinity();
    case 3: return u(rng) * 1e7f;
    case 4: return -0.0f;
    case 5: return 1e-39f;  // denormal
    case 6: return float(std::uniform_int_distribution<int>(-8, 8)(rng)) / 16.0f;  // texel edges and centres
    default: return u(rng);
  }
}

// A derivative: log-uniform magnitudes from 2^-40 to 2^4, and zero, NaN, infinity, denormals.
float derivative(std::mt19937& rng) {
  switch (std::uniform_int_distribution<int>(0, 24)(rng)) {
    case 0: return 0.0f;
    case 1: return std::numeric_limits<float>::quiet_NaN();
    case 2: return std::numeric_limits<float>::infinity();
    case 3: return 3e-39f;
    case 4: return 1e-20f;  // its square is denormal or flushed
    default: {
      float m = std::ldexp(1.0f, std::uniform_int_distribution<int>(-40, 4)(rng));
      float v = m * std::uniform_real_distribution<float>(1.0f, 2.0f)(rng);
      return std::uniform_int_distribution<int>(0, 1)(rng) ? v : -v;
    }
  }
}

struct Lanes {
  std::vector<float> s, t, dsdx, dtdx, dsdy, dtdy, lod, bias;
  std::vector<uint8_t> active;
  bool perQuad = false;  // the derivatives are the same in the four lanes of each quad
  Lanes() : s(kLanes), t(kLanes), dsdx(kLanes), dtdx(kLanes), dsdy(kLanes), dtdy(kLanes), lod(kLanes), bias(kLanes),
            active(kLanes) {}
};

Lanes randomLanes(std::mt19937& rng) {
  Lanes l;
  const bool perQuad = std::uniform_int_distribution<int>(0, 3)(rng) != 0;
  l.perQuad = perQuad;
  for (int i = 0; i < kLanes; ++i) {
    l.s[i] = coordinate(rng);
    l.t[i] = coordinate(rng);
    if (!perQuad || i % 4 == 0) {
      l.dsdx[i] = derivative(rng);
      l.dtdx[i] = derivative(rng);
      l.dsdy[i] = derivative(rng);
      l.dtdy[i] = derivative(rng);
    } else {
      l.dsdx[i] = l.dsdx[i & ~3];
      l.dtdx[i] = l.dtdx[i & ~3];
      l.dsdy[i] = l.dsdy[i & ~3];
      l.dtdy[i] = l.dtdy[i & ~3];
    }
    l.lod[i] = std::uniform_int_distribution<int>(0, 30)(rng) == 0 ? std::numeric_limits<float>::quiet_NaN()
                                                                     : std::uniform_real_distribution<float>(-3, 12)(rng);
    l.bias[i] = std::uniform_real_distribution<float>(-2, 2)(rng);
    l.active[i] = std::uniform_int_distribution<int>(0, 7)(rng) != 0;
  }
  // Explicit LODs between the same two levels, with different fractions (the weights of
  // LINEAR_MIPMAP_LINEAR), sometimes on the level itself.
  if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) {
    const float level = float(std::uniform_int_distribution<int>(0, 4)(rng));
    for (int i = 0; i < kLanes; ++i)
      l.lod[i] = level + (std::uniform_int_distribution<int>(0, 7)(rng) == 0 ? 0.0f
                                                                            : std::uniform_real_distribution<float>(0, 1)(rng));
  }
  // Neighbouring quads of one level (the vector path's common case): small derivatives.
  if (std::uniform_int_distribution<int>(0, 1)(rng)) {
    const float d = std::ldexp(std::uniform_int_distribution<int>(0, 1)(rng) ? 1.0f
                                                                             : std::uniform_real_distribution<float>(1, 2)(rng),
                               std::uniform_int_distribution<int>(-10, -2)(rng));
    l.perQuad = true;
    // Sometimes each quad's own scale within one octave: one level, different fractions
    // (LINEAR_MIPMAP_LINEAR's weights differ from quad to quad).
    const bool octave = std::uniform_int_distribution<int>(0, 1)(rng);
    float scale = 1;
    for (int i = 0; i < kLanes; ++i) {
      if (octave && i % 4 == 0) scale = std::uniform_real_distribution<float>(1, 2)(rng);
      l.dsdx[i] = octave ? std::ldexp(scale, std::ilogb(d)) : d;
      l.dtdy[i] = l.dsdx[i];
      l.dtdx[i] = l.dsdy[i] = 0;
      l.s[i] = std::uniform_real_distribution<float>(-1, 2)(rng);
      l.t[i] = std::uniform_real_distribution<float>(-1, 2)(rng);
    }
  }
  return l;
}

// Samples `count` lanes into out (pre-filled with a marker), the inputs chosen by `mode`.
void sampleInto(const Texture& tex, const Lanes& l, int count, int mode, std::vector<uint32_t>& out) {
  out.assign(4 * kLanes, 0x7fc0dead);
  SampleInput in;
  in.count = count;
  in.coord[0] = l.s.data();
  in.coord[1] = l.t.data();
  if (mode & 1) {
    in.lod = l.lod.data();
  } else if (mode & 2) {
    in.dPdx[0] = l.dsdx.data();
    in.dPdx[1] = l.dtdx.data();
    in.dPdy[0] = l.dsdy.data();
    in.dPdy[1] = l.dtdy.data();
    in.quadDerivatives = l.perQuad && (mode & 64);
  }
  if (mode & 4) in.bias = l.bias.data();
  if (mode & 8) in.active = l.active.data();
  if (mode & 16) in.unitLodBias = 0.75f;
  SampleOutput o;
  for (int c = 0; c < 4; ++c)
    if (!(mode & 32) || c != 1) o.rgba[c] = reinterpret_cast<float*>(out.data() + c * kLanes);
  tex.sample(in, o);
}

TEST(VectorSampling, OnWhereTheCpuHasAvx2) {
  const char* isa = std::getenv("VGPU_ISA");
  if (isa && std::string(isa) == "baseline") {
    EXPECT_FALSE(vectorSampling());
    return;
  }
  EXPECT_EQ(vectorSampling(), bool(__builtin_cpu_supports("avx2")));
}

// Every byte of every channel, sampled at texel centres (weight 0, so the texel itself):
// the vector path's conversion to float without a division gives float(v) / 255 for all
// 256 values, as the reference does.
TEST(VectorSampling, EveryByteConvertsAsTheReference) {
  if (!vectorSampling()) GTEST_SKIP() << "the CPU has no AVX2 (or VGPU_ISA=baseline): there is one path only";
  const int n = 16;
  std::vector<uint8_t> px(size_t(n) * n * 4);
  for (int i = 0; i < n * n; ++i) {
    px[4 * i + 0] = uint8_t(i);
    px[4 * i + 1] = uint8_t(255 - i);
    px[4 * i + 2] = uint8_t(i * 7);
    px[4 * i + 3] = uint8_t(i * 11 + 3);
  }
  Texture tex(GL_TEXTURE_2D);
  ASSERT_EQ(tex.image(GL_TEXTURE_2D, 0, GL_RGBA8, n, n, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data()),
            GLenum(GL_NO_ERROR));
  tex.parameteri(GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  tex.parameteri(GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  ASSERT_TRUE(tex.complete());
  for (bool flush : {true, false}) {
    Mxcsr mx(flush);
    for (int call = 0; call < n * n / kLanes; ++call) {
      std::vector<float> s(kLanes), t(kLanes);
      for (int l = 0; l < kLanes; ++l) {
        const int i = call * kLanes + l;
        s[l] = (float(i % n) + 0.5f) / float(n);
        t[l] = (float(i / n) + 0.5f) / float(n);
      }
      SampleInput in;
      in.count = kLanes;
      in.coord[0] = s.data();
      in.coord[1] = t.data();
      std::vector<float> fast(4 * kLanes, -1.0f), reference(4 * kLanes, -1.0f);
      auto run = [&](std::vector<float>& out) {
        SampleOutput o;
        for (int c = 0; c < 4; ++c) o.rgba[c] = out.data() + c * kLanes;
        tex.sample(in, o);
      };
      run(fast);
      {
        VectorOff off;
        run(reference);
      }
      for (int c = 0; c < 4; ++c)
        for (int l = 0; l < kLanes; ++l) {
          const int v = px[4 * (call * kLanes + l) + c];
          const float expected = float(v) / 255.0f;
          uint32_t a, b, e;
          std::memcpy(&a, &fast[c * kLanes + l], 4);
          std::memcpy(&b, &reference[c * kLanes + l], 4);
          std::memcpy(&e, &expected, 4);
          ASSERT_EQ(a, e) << "byte " << v << " channel " << c << " flush " << flush;
          ASSERT_EQ(b, e) << "byte " << v << " channel " << c << " flush " << flush;
        }
    }
  }
}

// Coordinates around the first and the last texel of each axis, where wrapping picks the
// pairs (the vector path reads them from the level's padded border), for both wraps on
// each axis and small sizes.
TEST(VectorSampling, EdgesAsTheReference) {
  if (!vectorSampling()) GTEST_SKIP() << "the CPU has no AVX2 (or VGPU_ISA=baseline): there is one path only";
  std::mt19937 rng(99);
  const int sizes[][2] = {{1, 1}, {2, 3}, {3, 2}, {37, 5}, {1, 16}};
  const GLenum wraps[] = {GL_REPEAT, GL_CLAMP_TO_EDGE};
  const float offsets[] = {-0.75f, -0.5f, -0.25f, -0.01f, 0.0f, 0.01f, 0.25f, 0.49f, 0.5f, 0.51f, 0.75f, 1.0f};
  long compared = 0;
  for (const auto& size : sizes) {
    Texture tex = makeTexture(rng, GL_RGBA8, size[0], size[1]);
    tex.parameteri(GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    tex.parameteri(GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (int wrap = 0; wrap < 4; ++wrap) {
      tex.parameteri(GL_TEXTURE_WRAP_S, GLint(wraps[wrap & 1]));
      tex.parameteri(GL_TEXTURE_WRAP_T, GLint(wraps[wrap >> 1]));
      ASSERT_TRUE(tex.complete());
      // Texel k + offset of each axis, for k in -1, 0, n - 1, n (and two periods on).
      auto near = [&](int n, int i) {
        const int ks[] = {-1, 0, n - 1, n, 2 * n - 1, 2 * n};
        const int k = ks[i / 12 % 6];
        return (float(k) + offsets[i % 12]) / float(n);
      };
      std::vector<float> s(kLanes), t(kLanes);
      for (int first = 0; first < 72 * 72; first += kLanes) {
        for (int l = 0; l < kLanes; ++l) {
          const int i = (first + l) % (72 * 72);
          s[l] = near(size[0], i % 72);
          t[l] = near(size[1], i / 72);
        }
        SampleInput in;
        in.count = kLanes;
        in.coord[0] = s.data();
        in.coord[1] = t.data();
        std::vector<uint32_t> fast(4 * kLanes), reference(4 * kLanes);
        auto run = [&](std::vector<uint32_t>& out) {
          SampleOutput o;
          for (int c = 0; c < 4; ++c) o.rgba[c] = reinterpret_cast<float*>(out.data() + c * kLanes);
          tex.sample(in, o);
        };
        run(fast);
        {
          VectorOff off;
          run(reference);
        }
        for (int w = 0; w < 4 * kLanes; ++w) {
          ASSERT_EQ(fast[w], reference[w]) << "size " << size[0] << "x" << size[1] << " wrap " << wrap << " s "
                                           << s[w % kLanes] << " t " << t[w % kLanes] << " channel " << w / kLanes;
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 100000);
}

TEST(VectorSampling, SameBitsAsTheReference) {
  if (!vectorSampling()) GTEST_SKIP() << "the CPU has no AVX2 (or VGPU_ISA=baseline): there is one path only";
  std::mt19937 rng(1234);
  // (The sRGB formats, which the vector path leaves to the reference, must come out the same too.)
  const GLint formats[] = {GL_RGBA8,   GL_RGB8,        GL_LUMINANCE8,  GL_ALPHA8,          GL_LUMINANCE8_ALPHA8,
                           GL_INTENSITY8, GL_SRGB8_ALPHA8, GL_SRGB8, GL_SLUMINANCE8, GL_SLUMINANCE8_ALPHA8};
  const int sizes[][2] = {{256, 256}, {100, 37}, {1, 1}, {2, 64}, {33, 1}};
  const GLenum wraps[] = {GL_REPEAT, GL_CLAMP_TO_EDGE};
  const GLenum minFilters[] = {GL_LINEAR, GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR};
  long compared = 0;
  for (GLint format : formats)
    for (const auto& size : sizes) {
      Texture tex = makeTexture(rng, format, size[0], size[1]);
      for (int config = 0; config < 24; ++config) {
        tex.parameteri(GL_TEXTURE_MIN_FILTER, GLint(minFilters[config % 3]));
        tex.parameteri(GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        tex.parameteri(GL_TEXTURE_WRAP_S, GLint(wraps[config / 3 & 1]));
        tex.parameteri(GL_TEXTURE_WRAP_T, GLint(wraps[config / 3 >> 1 & 1]));
        const bool states = config / 3 >> 2 & 1;
        const float bias = states ? 1.5f : 0.0f, minLod = states ? 0.5f : -1000.0f, maxLod = states ? 3.25f : 1000.0f;
        tex.parameterfv(GL_TEXTURE_LOD_BIAS, &bias);
        tex.parameterfv(GL_TEXTURE_MIN_LOD, &minLod);
        tex.parameterfv(GL_TEXTURE_MAX_LOD, &maxLod);
        tex.parameteri(GL_TEXTURE_BASE_LEVEL, states && size[0] > 2 ? 1 : 0);
        tex.parameteri(GL_TEXTURE_MAX_LEVEL, states ? 3 : 1000);
        ASSERT_TRUE(tex.complete());
        if (config % 4 == 2) {
          // New texels in part of a level: the vector path must not sample the old ones.
          const int level = size[0] * size[1] > 1 ? config % 2 : 0, w = std::max(1, size[0] >> level), h = std::max(1, size[1] >> level);
          std::vector<uint8_t> px(size_t(w) * h * 4);
          for (uint8_t& b : px) b = uint8_t(rng());
          ASSERT_EQ(tex.subImage(GL_TEXTURE_2D, level, 0, 0, 0, w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.data(), {}),
                    GLenum(GL_NO_ERROR));
        }
        for (int round = 0; round < 24; ++round) {
          const Lanes lanes = randomLanes(rng);
          const int mode = std::uniform_int_distribution<int>(0, 127)(rng);
          const int count = round % 6 == 5 ? 61 : kLanes;
          for (bool flush : {true, false}) {
            Mxcsr mx(flush);
            std::vector<uint32_t> fast, reference;
            sampleInto(tex, lanes, count, mode, fast);
            {
              VectorOff off;
              sampleInto(tex, lanes, count, mode, reference);
            }
            for (int w = 0; w < 4 * kLanes; ++w) {
              const int lane = w % kLanes;
              ASSERT_EQ(fast[w], reference[w])
                  << "format " << format << " size " << size[0] << "x" << size[1] << " config " << config << " mode "
                  << mode << " flush " << flush << " channel " << w / kLanes << " lane " << lane << ": s "
                  << lanes.s[lane] << " t " << lanes.t[lane] << " ds/dx " << lanes.dsdx[lane] << " lod "
                  << lanes.lod[lane];
              ++compared;
            }
          }
        }
      }
    }
  EXPECT_GT(compared, 1000000);
}

}  // namespace
}  // namespace vgpu::builtins
