// Texture::sample's vector path: sample.cpp's reference operations, in the same order
// and with the same roundings, on eight lanes at once (AVX2, no FMA). Each comment
// names the reference function an expression mirrors.
#include <immintrin.h>

#include <cstdlib>
#include <cstring>

#include "sample_vector.h"

#define VGPU_AVX2 __attribute__((target("avx2")))

namespace vgpu::builtins::detail {

namespace {

// std::max(a, b) and std::min(a, b) lane by lane, NaNs included: (a < b) ? b : a and
// (b < a) ? b : a.
VGPU_AVX2 inline __m256 maxOf(__m256 a, __m256 b) { return _mm256_blendv_ps(a, b, _mm256_cmp_ps(a, b, _CMP_LT_OQ)); }
VGPU_AVX2 inline __m256 minOf(__m256 a, __m256 b) { return _mm256_blendv_ps(a, b, _mm256_cmp_ps(b, a, _CMP_LT_OQ)); }

VGPU_AVX2 inline __m256i finiteMask(__m256 v) {
  const __m256i e = _mm256_set1_epi32(0x7f800000);
  return _mm256_xor_si256(_mm256_cmpeq_epi32(_mm256_and_si256(_mm256_castps_si256(v), e), e), _mm256_set1_epi32(-1));
}

// wrapLinear8: the first texel of the pair along one axis, as an index of the padded
// level (VectorLevel), and the 1/256 weight of the second. The reference's pair is
// (i, i + 1) wrapped; the padded index i + 1 clamped to [0, n] reads the same two texels:
// REPEAT leaves s in [0, 1], so i is in [-1, n - 1] and the border columns hold what
// positiveMod gives at -1 and n; CLAMP_TO_EDGE clamps both to [0, n - 1], which for
// i < 0 and i >= n - 1 is the edge texel twice, as the borders hold.
VGPU_AVX2 inline __m256i wrap8(__m256 s, int n, bool repeat, __m256i* w) {
  s = _mm256_and_ps(s, _mm256_castsi256_ps(finiteMask(s)));  // non-finite -> +0
  if (repeat) s = _mm256_sub_ps(s, _mm256_floor_ps(s));
  // s * n * 256 as one product: scaling by 256 is exact and commutes with rounding, and
  // where it does not (s * n denormal, or past FLT_MAX / 256) both round to 0 or clamp
  // to 2^30 alike. The product is not NaN, so min and max need no NaN order.
  __m256 scaled = _mm256_mul_ps(s, _mm256_set1_ps(float(n) * 256.0f));
  scaled = _mm256_min_ps(_mm256_max_ps(scaled, _mm256_set1_ps(-1073741824.0f)), _mm256_set1_ps(1073741824.0f));
  // nearbyint: the conversion rounds in the current mode, as nearbyint does.
  const __m256i fixed = _mm256_sub_epi32(_mm256_cvtps_epi32(scaled), _mm256_set1_epi32(128));
  *w = _mm256_and_si256(fixed, _mm256_set1_epi32(255));
  const __m256i ip = _mm256_add_epi32(_mm256_srai_epi32(fixed, 8), _mm256_set1_epi32(1));
  return _mm256_min_epi32(_mm256_max_epi32(ip, _mm256_setzero_si256()), _mm256_set1_epi32(n));
}

// lerp8 (a + (((b - a) * w + 128) >> 8)) on sixteen 16-bit channels at once, as
// (a * (256 - w) + b * w + 128) >> 8: the two are equal, since a * 256 is a multiple of
// 256, and for a, b, w in [0, 255] every term and sum fits 16 bits unsigned.
VGPU_AVX2 inline __m256i lerp16(__m256i a, __m256i b, __m256i w, __m256i wc) {
  const __m256i sum = _mm256_add_epi16(_mm256_mullo_epi16(a, wc), _mm256_mullo_epi16(b, w));
  return _mm256_srli_epi16(_mm256_add_epi16(sum, _mm256_set1_epi16(128)), 8);
}

// The lerp8 of the four channels of 8-bit texels a and b (RGBA in bytes 0..3 of each
// lane) by each lane's weight w in [0, 255], as 8-bit texels again. The channels are
// widened to 16 bits: unpacklo takes lanes 0, 1 (and 4, 5), unpackhi lanes 2, 3 (and
// 6, 7), and the weights are spread to match.
struct Weights16 {
  __m256i lo, hi, loc, hic;  // w and 256 - w for the unpacklo and unpackhi lanes
};

VGPU_AVX2 inline Weights16 spread(__m256i w) {
  const __m256i pickLo = _mm256_setr_epi8(0, -1, 0, -1, 0, -1, 0, -1, 4, -1, 4, -1, 4, -1, 4, -1,  //
                                          0, -1, 0, -1, 0, -1, 0, -1, 4, -1, 4, -1, 4, -1, 4, -1);
  const __m256i pickHi = _mm256_setr_epi8(8, -1, 8, -1, 8, -1, 8, -1, 12, -1, 12, -1, 12, -1, 12, -1,  //
                                          8, -1, 8, -1, 8, -1, 8, -1, 12, -1, 12, -1, 12, -1, 12, -1);
  const __m256i full = _mm256_set1_epi16(256);
  Weights16 r;
  r.lo = _mm256_shuffle_epi8(w, pickLo);
  r.hi = _mm256_shuffle_epi8(w, pickHi);
  r.loc = _mm256_sub_epi16(full, r.lo);
  r.hic = _mm256_sub_epi16(full, r.hi);
  return r;
}

struct Wide {
  __m256i lo, hi;  // the unpacklo and unpackhi lanes' channels, 16 bits each
};

VGPU_AVX2 inline Wide widen(__m256i t) {
  const __m256i zero = _mm256_setzero_si256();
  return {_mm256_unpacklo_epi8(t, zero), _mm256_unpackhi_epi8(t, zero)};
}

VGPU_AVX2 inline Wide lerpWide(const Wide& a, const Wide& b, const Weights16& w) {
  return {lerp16(a.lo, b.lo, w.lo, w.loc), lerp16(a.hi, b.hi, w.hi, w.hic)};
}

VGPU_AVX2 inline __m256i narrow(const Wide& v) { return _mm256_packus_epi16(v.lo, v.hi); }

// The texels at padded indices at and at + 1 of each lane (the two of a pair), in lane
// order: one 64-bit load a lane (scalar loads are cheaper than vpgatherdq here), lanes
// 0 1 4 5 in a and 2 3 6 7 in b, which shuffle_ps puts back in order.
VGPU_AVX2 inline void pairs(const uint32_t* texels, __m256i at, __m256i* first, __m256i* second) {
  alignas(32) int32_t index[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(index), at);
  auto two = [&](int l0, int l1) {
    const __m128i lo = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(texels + index[l0]));
    return _mm_castpd_si128(_mm_loadh_pd(_mm_castsi128_pd(lo), reinterpret_cast<const double*>(texels + index[l1])));
  };
  const __m256 a = _mm256_castsi256_ps(_mm256_setr_m128i(two(0, 1), two(4, 5)));
  const __m256 b = _mm256_castsi256_ps(_mm256_setr_m128i(two(2, 3), two(6, 7)));
  *first = _mm256_castps_si256(_mm256_shuffle_ps(a, b, 0x88));
  *second = _mm256_castps_si256(_mm256_shuffle_ps(a, b, 0xdd));
}

// Sampler::filterLevel's 8-bit path in 2D (the third axis is texel 0): the bilinear
// texel of each lane, RGBA in bytes 0..3.
VGPU_AVX2 __attribute__((always_inline)) inline Wide bilinear(const VectorLevel& lv, bool repeatS, bool repeatT, __m256 s, __m256 t) {
  __m256i wx, wy;
  const __m256i x = wrap8(s, lv.width, repeatS, &wx);
  const __m256i y = wrap8(t, lv.height, repeatT, &wy);
  // Row starts: y * stride by pmaddwd, as y and the stride are below 2^15 (the high halves are 0).
  const __m256i stride = _mm256_set1_epi32(lv.stride);
  const __m256i at0 = _mm256_add_epi32(_mm256_madd_epi16(y, stride), x);
  __m256i t00, t10, t01, t11;
  pairs(lv.texels, at0, &t00, &t10);
  pairs(lv.texels, _mm256_add_epi32(at0, stride), &t01, &t11);
  const Weights16 ws = spread(wx);
  const Wide top = lerpWide(widen(t00), widen(t10), ws);
  const Wide bottom = lerpWide(widen(t01), widen(t11), ws);
  return lerpWide(top, bottom, spread(wy));
}

// Sampler::lambdaFrom for 2D: rho^2 from the scaled derivatives, then llvmpipe's log2.
// Lanes whose rho^2 is denormal (frexp's slow case) are set in *odd.
VGPU_AVX2 inline __m256 lambdaFrom(const VectorSampler& vs, __m256 dx0, __m256 dx1, __m256 dy0, __m256 dy1,
                                   __m256* odd) {
  const __m256 W = _mm256_set1_ps(vs.sizeS), H = _mm256_set1_ps(vs.sizeT);
  const __m256 ax = _mm256_mul_ps(dx0, W), bx = _mm256_mul_ps(dx1, H);
  const __m256 ay = _mm256_mul_ps(dy0, W), by = _mm256_mul_ps(dy1, H);
  const __m256 zero = _mm256_setzero_ps();
  const __m256 lx = _mm256_add_ps(_mm256_add_ps(zero, _mm256_mul_ps(ax, ax)), _mm256_mul_ps(bx, bx));
  const __m256 ly = _mm256_add_ps(_mm256_add_ps(zero, _mm256_mul_ps(ay, ay)), _mm256_mul_ps(by, by));
  const __m256 rho2 = maxOf(lx, ly);
  const __m256 pos = _mm256_cmp_ps(rho2, zero, _CMP_GT_OQ);
  const __m256 fin = _mm256_castsi256_ps(finiteMask(rho2));
  const __m256i bits = _mm256_castps_si256(rho2);
  const __m256i ebits = _mm256_srli_epi32(bits, 23);  // positive lanes: no sign bit
  *odd = _mm256_and_ps(pos, _mm256_castsi256_ps(_mm256_cmpeq_epi32(ebits, _mm256_setzero_si256())));
  // frexp: rho2 = m * 2^e with m in [0.5, 1).
  const __m256 e = _mm256_cvtepi32_ps(_mm256_sub_epi32(ebits, _mm256_set1_epi32(126)));
  const __m256 m = _mm256_castsi256_ps(
      _mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi32(0x007fffff)), _mm256_set1_epi32(126 << 23)));
  const __m256 two = _mm256_set1_ps(2.0f);
  const __m256 normal =
      _mm256_mul_ps(_mm256_set1_ps(0.5f), _mm256_add_ps(_mm256_sub_ps(e, two), _mm256_mul_ps(two, m)));
  const __m256 special = _mm256_blendv_ps(_mm256_set1_ps(-1000.0f), _mm256_set1_ps(1000.0f), pos);
  return _mm256_blendv_ps(special, normal, _mm256_and_ps(pos, fin));
}

// Sampler::finalLambda, and for 2D Sampler::lambdaFrom first when the lanes have
// derivatives; *odd: lanes whose rho^2 is denormal.
VGPU_AVX2 inline __m256 finalLambda(const VectorSampler& vs, const VectorLanes& in, __m256 dx0, __m256 dx1,
                                    __m256 dy0, __m256 dy1, __m256 lb, __m256 bias, __m256* odd) {
  if (in.dsdx) lb = lambdaFrom(vs, dx0, dx1, dy0, dy1, odd);
  const __m256 biasArg = _mm256_add_ps(_mm256_set1_ps(in.unitLodBias), bias);
  const __m256 b = minOf(maxOf(_mm256_add_ps(_mm256_set1_ps(vs.lodBias), biasArg), _mm256_set1_ps(-kMaxTextureLodBias)),
                         _mm256_set1_ps(kMaxTextureLodBias));
  __m256 l = _mm256_add_ps(lb, b);
  l = _mm256_andnot_ps(_mm256_cmp_ps(l, l, _CMP_UNORD_Q), l);
  return minOf(maxOf(l, _mm256_set1_ps(vs.minLod)), _mm256_set1_ps(vs.maxLod));
}

// Lane 4k of each of the eight quads of lanes [0, 32) of p, in the order of quads
// 0 4 2 6 1 5 3 7 (kQuadAt gives a quad's place).
VGPU_AVX2 inline __m256 quadFirsts(const float* p) {
  const __m256 a = _mm256_shuffle_ps(_mm256_loadu_ps(p), _mm256_loadu_ps(p + 8), 0);        // 0 0 2 2 | 1 1 3 3
  const __m256 b = _mm256_shuffle_ps(_mm256_loadu_ps(p + 16), _mm256_loadu_ps(p + 24), 0);  // 4 4 6 6 | 5 5 7 7
  return _mm256_blend_ps(a, b, 0xaa);
}
constexpr int kQuadAt[8] = {0, 4, 2, 6, 1, 5, 3, 7};
// The places of the two quads of group k, each for its four lanes: loaded as constants
// (built with setr in the loop, they went through the stack and stalled the load).
alignas(32) constexpr int32_t kSpreadQuads[4][8] = {
    {kQuadAt[0], kQuadAt[0], kQuadAt[0], kQuadAt[0], kQuadAt[1], kQuadAt[1], kQuadAt[1], kQuadAt[1]},
    {kQuadAt[2], kQuadAt[2], kQuadAt[2], kQuadAt[2], kQuadAt[3], kQuadAt[3], kQuadAt[3], kQuadAt[3]},
    {kQuadAt[4], kQuadAt[4], kQuadAt[4], kQuadAt[4], kQuadAt[5], kQuadAt[5], kQuadAt[5], kQuadAt[5]},
    {kQuadAt[6], kQuadAt[6], kQuadAt[6], kQuadAt[6], kQuadAt[7], kQuadAt[7], kQuadAt[7], kQuadAt[7]}};

// The bytes c of the eight lanes' texels, each at bytes 0..2 of its lane (pshufb indexes
// the bytes of each 128-bit half; 0x80 zeroes byte 3).
alignas(32) constexpr int32_t kChannelPick[4][8] = {
    {int32_t(0x80000000), int32_t(0x80040404), int32_t(0x80080808), int32_t(0x800c0c0c), int32_t(0x80000000),
     int32_t(0x80040404), int32_t(0x80080808), int32_t(0x800c0c0c)},
    {int32_t(0x80010101), int32_t(0x80050505), int32_t(0x80090909), int32_t(0x800d0d0d), int32_t(0x80010101),
     int32_t(0x80050505), int32_t(0x80090909), int32_t(0x800d0d0d)},
    {int32_t(0x80020202), int32_t(0x80060606), int32_t(0x800a0a0a), int32_t(0x800e0e0e), int32_t(0x80020202),
     int32_t(0x80060606), int32_t(0x800a0a0a), int32_t(0x800e0e0e)},
    {int32_t(0x80030303), int32_t(0x80070707), int32_t(0x800b0b0b), int32_t(0x800f0f0f), int32_t(0x80030303),
     int32_t(0x80070707), int32_t(0x800b0b0b), int32_t(0x800f0f0f)}};

// The mipmap level of a set of lanes (a group, or the eight quads of a block): false
// when an active lane needs the reference (a denormal rho^2, a LOD past 2^20, or active
// lanes of different levels). *weight: LINEAR_MIPMAP_LINEAR's weight of level + 1 in
// 1/256 of each active lane (0 elsewhere); *between: some lane has one.
VGPU_AVX2 __attribute__((always_inline)) inline bool chooseLevel(const VectorSampler& vs, __m256 lambda, __m256 odd,
                                                                 __m256i active, int activeBits, int* level,
                                                                 __m256i* weight, bool* between) {
  if (_mm256_movemask_ps(odd) & activeBits) return false;
  // sampleOne: magnification (lambda <= 0) samples the base level.
  if (_mm256_movemask_ps(_mm256_cmp_ps(lambda, _mm256_set1_ps(1048576.0f), _CMP_NLT_UQ)) & activeBits) return false;
  const __m256i magnify = _mm256_castps_si256(_mm256_cmp_ps(lambda, _mm256_setzero_ps(), _CMP_LE_OQ));
  const __m256i base = _mm256_set1_epi32(vs.base), last = _mm256_set1_epi32(vs.last);
  __m256i d;
  *weight = _mm256_setzero_si256();
  *between = false;
  if (vs.mipNearest) {
    // The level base + floor(lambda + 1/2), at most q.
    d = _mm256_add_epi32(base, _mm256_cvttps_epi32(_mm256_floor_ps(_mm256_add_ps(lambda, _mm256_set1_ps(0.5f)))));
    d = _mm256_min_epi32(d, last);
  } else {
    // Levels d1 = base + floor(lambda) and d1 + 1 weighted by the fraction truncated
    // to 1/256, or q alone when d1 >= q. A lane of one level gets the weight 0:
    // lerp8(v, any, 0) is v.
    const __m256 fl = _mm256_floor_ps(lambda);
    const __m256i d1 = _mm256_add_epi32(base, _mm256_cvttps_epi32(fl));
    const __m256i pastLast = _mm256_cmpgt_epi32(d1, _mm256_sub_epi32(last, _mm256_set1_epi32(1)));
    d = _mm256_min_epi32(d1, last);
    const __m256i w8 = _mm256_min_epi32(
        _mm256_cvttps_epi32(_mm256_mul_ps(_mm256_sub_ps(lambda, fl), _mm256_set1_ps(256.0f))), _mm256_set1_epi32(255));
    *weight = _mm256_and_si256(_mm256_andnot_si256(_mm256_or_si256(magnify, pastLast), w8), active);
    *between = !_mm256_testz_si256(*weight, *weight);
  }
  d = _mm256_blendv_epi8(d, base, magnify);
  // One level for the active lanes, or the reference path.
  *level = _mm256_cvtsi256_si32(_mm256_permutevar8x32_epi32(d, _mm256_set1_epi32(__builtin_ctz(unsigned(activeBits)))));
  const int same = _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(d, _mm256_set1_epi32(*level))));
  return (same & activeBits) == activeBits;
}

// Filters the group of eight lanes at `first` in `level` (and level + 1 by `weight` when
// `between`: a lane with a weight is not past q, so the level exists) and writes the
// active lanes' channels.
VGPU_AVX2 __attribute__((always_inline)) inline void filterAndWrite(const VectorSampler& vs, const VectorLanes& in,
                                                                    int first, int level, __m256i weight, bool between,
                                                                    __m256i active) {
  const __m256 s = _mm256_loadu_ps(in.s + first), t = _mm256_loadu_ps(in.t + first);
  __m256i texel = narrow(bilinear(vs.levels[level], vs.repeatS, vs.repeatT, s, t));
  if (between) {
    const Wide next = bilinear(vs.levels[level + 1], vs.repeatS, vs.repeatT, s, t);
    texel = narrow(lerpWide(widen(texel), next, spread(weight)));
  }
  for (int c = 0; c < 4; ++c) {
    if (!in.out[c]) continue;
    // float(v) / 255 of byte c of each lane, v in [0, 255], without a division: v / 255
    // is 0.vvvv... in binary (v's eight bits repeated), so f = v * 0x010101 (byte c put
    // in bytes 0..2 by pshufb) is exact, and f * 2^-24 + f * 2^-48 rounds once to the
    // nearest float of the true quotient: the products are exact, the sum lies within
    // v * 2^-56 of v / 255, and no quotient of a byte by 255 lies nearer than 2^-8 of
    // its unit in the last place to a rounding tie (the repeated bits are never
    // 1000...). Checked for all 256 bytes by texture_vector_test.
    const __m256i pick = _mm256_load_si256(reinterpret_cast<const __m256i*>(kChannelPick[c]));
    const __m256 f = _mm256_cvtepi32_ps(_mm256_shuffle_epi8(texel, pick));
    const __m256 v = _mm256_add_ps(_mm256_mul_ps(f, _mm256_set1_ps(0x1p-24f)), _mm256_mul_ps(f, _mm256_set1_ps(0x1p-48f)));
    if (in.active) _mm256_maskstore_ps(in.out[c] + first, active, v);
    else _mm256_storeu_ps(in.out[c] + first, v);
  }
}

// One group of eight lanes; false: the reference samples them. quadLambda, when set,
// holds the final lambda of the group's lanes and quadOdd their denormal rho^2 (both
// computed once per quad).
VGPU_AVX2 __attribute__((always_inline)) inline bool sample8(const VectorSampler& vs, const VectorLanes& in, int first,
                                                             const __m256* quadLambda, __m256 quadOdd) {
  __m256i active = _mm256_set1_epi32(-1);
  if (in.active) {
    uint64_t bytes;
    std::memcpy(&bytes, in.active + first, 8);
    active = _mm256_cmpgt_epi32(_mm256_cvtepu8_epi32(_mm_cvtsi64_si128(int64_t(bytes))), _mm256_setzero_si256());
  }
  const int activeBits = _mm256_movemask_ps(_mm256_castsi256_ps(active));
  if (!activeBits) return true;
  int level = vs.base;
  __m256i weight = _mm256_setzero_si256();
  bool between = false;
  if (vs.mipNearest || vs.mipLinear) {
    __m256 lambda, odd = quadOdd;
    if (quadLambda) {
      lambda = *quadLambda;
    } else {
      const __m256 zero = _mm256_setzero_ps();
      odd = zero;
      lambda = in.dsdx ? finalLambda(vs, in, _mm256_loadu_ps(in.dsdx + first), _mm256_loadu_ps(in.dtdx + first),
                                     _mm256_loadu_ps(in.dsdy + first), _mm256_loadu_ps(in.dtdy + first), zero,
                                     in.bias ? _mm256_loadu_ps(in.bias + first) : zero, &odd)
                       : finalLambda(vs, in, zero, zero, zero, zero, in.lod ? _mm256_loadu_ps(in.lod + first) : zero,
                                     in.bias ? _mm256_loadu_ps(in.bias + first) : zero, &odd);
    }
    if (!chooseLevel(vs, lambda, odd, active, activeBits, &level, &weight, &between)) return false;
  }
  filterAndWrite(vs, in, first, level, weight, between, active);
  return true;
}

}  // namespace

VGPU_AVX2 uint64_t sampleAvx2(const VectorSampler& vs, const VectorLanes& in, int first, int groups) {
  uint64_t reference = 0;
  int g = 0;
  // Derivatives the same within each quad (implicit LOD) and no per-lane bias: lambda
  // once per quad, eight quads a step, spread to the lanes of each group.
  if ((vs.mipNearest || vs.mipLinear) && in.dsdx && in.quadDerivatives && !in.bias) {
    const __m256 zero = _mm256_setzero_ps();
    const __m256i all = _mm256_set1_epi32(-1);
    for (; g + 4 <= groups; g += 4) {
      const int at = first + 8 * g;
      __m256 odd = zero;
      const __m256 lambda = finalLambda(vs, in, quadFirsts(in.dsdx + at), quadFirsts(in.dtdx + at),
                                        quadFirsts(in.dsdy + at), quadFirsts(in.dtdy + at), zero, zero, &odd);
      // Every lane active and the eight quads of one level (the common case): the level
      // is chosen once for the four groups. A group whose lanes all have the weight 0
      // while another's have one is filtered between the levels too, which gives the
      // same bits (lerp8(v, any, 0) is v).
      int level;
      __m256i weight;
      bool between;
      if (!in.active && chooseLevel(vs, lambda, odd, all, 0xff, &level, &weight, &between)) {
        for (int k = 0; k < 4; ++k) {
          const __m256i spreadQuads = _mm256_load_si256(reinterpret_cast<const __m256i*>(kSpreadQuads[k]));
          filterAndWrite(vs, in, at + 8 * k, level, _mm256_permutevar8x32_epi32(weight, spreadQuads), between, all);
        }
        continue;
      }
      for (int k = 0; k < 4; ++k) {
        const __m256i spreadQuads = _mm256_load_si256(reinterpret_cast<const __m256i*>(kSpreadQuads[k]));
        const __m256 lanes = _mm256_permutevar8x32_ps(lambda, spreadQuads);
        if (!sample8(vs, in, at + 8 * k, &lanes, _mm256_permutevar8x32_ps(odd, spreadQuads)))
          reference |= uint64_t(1) << (g + k);
      }
    }
  }
  for (; g < groups; ++g)
    if (!sample8(vs, in, first + 8 * g, nullptr, _mm256_setzero_ps())) reference |= uint64_t(1) << g;
  return reference;
}

bool avx2Available() {
  static const bool yes = [] {
    const char* e = std::getenv("VGPU_ISA");
    if (e && std::strcmp(e, "baseline") == 0) return false;
    return bool(__builtin_cpu_supports("avx2"));
  }();
  return yes;
}

}  // namespace vgpu::builtins::detail
