// Texture sampling by GL 2.1 section 3.8.8-3.8.9 (and GLSL's shadow and
// explicit-LOD lookups): LOD from derivatives, mag/min selection, mipmap
// level choice, wrap modes, border texels, depth compare, cube faces.
// Where GL leaves freedom the choices follow Mesa's llvmpipe: float lerp
// weights (fixed-point 1/256 weights for 8-bit unorm formats with REPEAT or
// CLAMP_TO_EDGE, as llvmpipe's AoS path), one LOD per 2x2 quad, per-texel
// depth compare before filtering.
#include <algorithm>
#include <cmath>

#include <atomic>
#include <bit>

#include "gl_enums.h"
#include "sample_vector.h"
#include "texture_internal.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {

namespace {

struct Vec4 {
  float v[4];
};

int positiveMod(int a, int n) {
  int m = a % n;
  return m < 0 ? m + n : m;
}

float mirror(float s) {
  float f = std::floor(s);
  float frac = s - f;
  return std::fmod(std::fabs(f), 2.0f) == 1.0f ? 1.0f - frac : frac;
}

// Nearest texel index for one axis; -1 means the border texel.
int wrapNearest(float s, int n, GLenum wrap) {
  float u = s * float(n);
  if (!std::isfinite(u)) u = 0;
  switch (wrap) {
    case GL_REPEAT: return positiveMod(int(std::floor(std::fmod(u, float(n) * 65536.0f))), n);
    case GL_CLAMP: return std::min(int(std::floor(std::min(std::max(s, 0.0f), 1.0f) * float(n))), n - 1);
    case GL_CLAMP_TO_BORDER: {
      float i = std::floor(u);
      return (i < 0 || i >= float(n)) ? -1 : int(i);
    }
    case GL_MIRRORED_REPEAT:
      return std::min(std::max(int(std::floor(mirror(s) * float(n))), 0), n - 1);
    case GL_CLAMP_TO_EDGE:
    default:
      return int(std::min(std::max(std::floor(u), 0.0f), float(n - 1)));
  }
}

// Linear pair for one axis: indices (-1: border) and the weight of i1.
void wrapLinear(float s, int n, GLenum wrap, int* i0, int* i1, float* w) {
  float u;
  if (!std::isfinite(s)) s = 0;
  switch (wrap) {
    case GL_REPEAT: {
      u = s * float(n) - 0.5f;
      float f = std::floor(u);
      *w = u - f;
      int i = int(std::fmod(f, float(n) * 65536.0f));
      *i0 = positiveMod(i, n);
      *i1 = positiveMod(i + 1, n);
      return;
    }
    case GL_CLAMP:
      u = std::min(std::max(s, 0.0f), 1.0f) * float(n) - 0.5f;
      break;
    case GL_CLAMP_TO_BORDER:
      u = std::min(std::max(s * float(n), -0.5f), float(n) + 0.5f) - 0.5f;
      break;
    case GL_MIRRORED_REPEAT: {
      u = mirror(s) * float(n) - 0.5f;
      float f = std::floor(u);
      *w = u - f;
      *i0 = std::max(int(f), 0);
      *i1 = std::min(int(f) + 1, n - 1);
      return;
    }
    case GL_CLAMP_TO_EDGE:
    default: {
      u = std::min(std::max(s * float(n) - 0.5f, 0.0f), float(n - 1));
      float f = std::floor(u);
      *w = u - f;
      *i0 = int(f);
      *i1 = std::min(int(f) + 1, n - 1);
      return;
    }
  }
  float f = std::floor(u);
  *w = u - f;
  *i0 = int(f);
  *i1 = int(f) + 1;
  if (*i0 < 0 || *i0 >= n) *i0 = -1;
  if (*i1 < 0 || *i1 >= n) *i1 = -1;
}

bool compare(GLenum func, float r, float d) {
  switch (func) {
    case GL_LEQUAL: return r <= d;
    case GL_GEQUAL: return r >= d;
    case GL_LESS: return r < d;
    case GL_GREATER: return r > d;
    case GL_EQUAL: return r == d;
    case GL_NOTEQUAL: return r != d;
    case GL_ALWAYS: return true;
    default: return false;
  }
}

float lerp(float a, float b, float w) { return a + w * (b - a); }

// llvmpipe's 8-bit path (AoS sampling of unorm8 formats): weights in 1/256,
// a + ((b - a) * w + 128) >> 8 with a flooring shift. Measured against
// Mesa 22.3 (e.g. s = 0.97 between white and black gives 113, float gives 112).
int lerp8(int a, int b, int w) { return a + (((b - a) * w + 128) >> 8); }

int to8(float v) { return int(std::nearbyint(v * 255.0f)); }

// Linear pair for one axis of the 8-bit path: coordinates in 24.8 fixed point,
// rounded to nearest. Only REPEAT and CLAMP_TO_EDGE take this path.
void wrapLinear8(float s, int n, GLenum wrap, int* i0, int* i1, int* w) {
  if (!std::isfinite(s)) s = 0;
  if (wrap == GL_REPEAT) s -= std::floor(s);
  float scaled = std::min(std::max(s * float(n) * 256.0f, -1073741824.0f), 1073741824.0f);
  int fixed = int(std::nearbyint(scaled)) - 128;
  *w = fixed & 255;
  int i = fixed >> 8;
  if (wrap == GL_REPEAT) {
    *i0 = positiveMod(i, n);
    *i1 = positiveMod(i + 1, n);
  } else {
    *i0 = std::min(std::max(i, 0), n - 1);
    *i1 = std::min(std::max(i + 1, 0), n - 1);
  }
}

// Cube face selection (GL 2.1 table 3.21). Returns the face index and writes
// the face coordinates s, t in [0, 1].
int cubeFace(float x, float y, float z, float* s, float* t) {
  float ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
  int face;
  float sc, tc, ma;
  if (ax >= ay && ax >= az) {
    face = x >= 0 ? 0 : 1;
    sc = x >= 0 ? -z : z;
    tc = -y;
    ma = ax;
  } else if (ay >= ax && ay >= az) {
    face = y >= 0 ? 2 : 3;
    sc = x;
    tc = y >= 0 ? z : -z;
    ma = ay;
  } else {
    face = z >= 0 ? 4 : 5;
    sc = z >= 0 ? x : -x;
    tc = -y;
    ma = az;
  }
  if (ma == 0) ma = 1;
  *s = 0.5f * (sc / ma + 1.0f);
  *t = 0.5f * (tc / ma + 1.0f);
  return face;
}

// Face coordinates of a direction on a given face (for derivatives across a quad).
void onFace(int face, float x, float y, float z, float* s, float* t) {
  float sc, tc, ma;
  switch (face) {
    case 0: sc = -z; tc = -y; ma = x; break;
    case 1: sc = z; tc = -y; ma = -x; break;
    case 2: sc = x; tc = z; ma = y; break;
    case 3: sc = x; tc = -z; ma = -y; break;
    case 4: sc = x; tc = -y; ma = z; break;
    default: sc = -x; tc = -y; ma = -z; break;
  }
  if (std::fabs(ma) < 1e-20f) ma = 1e-20f;
  *s = 0.5f * (sc / ma + 1.0f);
  *t = 0.5f * (tc / ma + 1.0f);
}

}  // namespace

// Friend of Texture: the per-lane filtering.
struct Sampler {
  const Texture& tex;
  const SamplerState& s;
  int base, q, dims;
  bool depth, shadow;
  bool path8;  // llvmpipe's AoS 8-bit filtering applies
  Vec4 border;

  explicit Sampler(const Texture& t) : tex(t), s(t.sampler_) {
    base = s.baseLevel;
    q = t.lastLevel();
    dims = t.target_ == GL_TEXTURE_1D ? 1 : t.target_ == GL_TEXTURE_3D ? 3 : 2;
    const TextureLevel& b = t.faces_[0][base];
    depth = b.format.base == GL_DEPTH_COMPONENT;
    shadow = depth && s.compareMode == GL_COMPARE_R_TO_TEXTURE;
    // llvmpipe filters formats that fit 8-bit unorm in fixed point when every
    // wrap mode in use is REPEAT or CLAMP_TO_EDGE.
    auto simple = [](GLenum w) { return w == GL_REPEAT || w == GL_CLAMP_TO_EDGE; };
    int axes = t.target_ == GL_TEXTURE_1D ? 1 : t.target_ == GL_TEXTURE_3D ? 3 : 2;
    path8 = b.format.kind == InternalFormat::Kind::UNorm && b.format.bits == 8 && !depth && simple(s.wrapS) &&
            (axes < 2 || simple(s.wrapT)) && (axes < 3 || simple(s.wrapR));
    // The border colour is a texel of the texture's base format (table 3.15).
    float bc[4] = {s.borderColor.r, s.borderColor.g, s.borderColor.b, s.borderColor.a};
    detail::expand(b.format.base, bc, border.v);
  }

  const TextureLevel& level(int face, int l) const { return tex.faces_[face][l]; }

  // One texel, or the border; depth textures return the compare result when shadowing.
  float texel(const TextureLevel& lv, int i, int j, int k, int c, float dref) const {
    const float* t = (i < 0 || j < 0 || k < 0) ? border.v : lv.texel(i, j, k);
    if (shadow) return compare(s.compareFunc, dref, t[0]) ? 1.0f : 0.0f;
    return t[c];
  }

  void filterLevel(int face, int l, bool linear, const float* st, float dref, float out[4]) const {
    const TextureLevel& lv = level(face, l);
    GLenum wraps[3] = {s.wrapS, s.wrapT, s.wrapR};
    int n[3] = {lv.width, lv.height, lv.depth};
    int channels = shadow ? 1 : 4;
    if (!linear) {
      int idx[3] = {0, 0, 0};
      for (int a = 0; a < dims; ++a) idx[a] = wrapNearest(st[a], n[a], wraps[a]);
      bool isBorder = idx[0] < 0 || idx[1] < 0 || idx[2] < 0;
      for (int c = 0; c < channels; ++c)
        out[c] = texel(lv, isBorder ? -1 : idx[0], idx[1], idx[2], c, dref);
      return;
    }
    if (path8) {
      int j0[3] = {0, 0, 0}, j1[3] = {0, 0, 0}, w8[3] = {0, 0, 0};
      for (int a = 0; a < dims; ++a) wrapLinear8(st[a], n[a], wraps[a], &j0[a], &j1[a], &w8[a]);
      for (int c = 0; c < 4; ++c) {
        auto at8 = [&](int x, int y, int z) { return to8(lv.texel(x, y, z)[c]); };
        auto plane = [&](int z) {
          int top = lerp8(at8(j0[0], j0[1], z), at8(j1[0], j0[1], z), w8[0]);
          if (dims < 2) return top;
          return lerp8(top, lerp8(at8(j0[0], j1[1], z), at8(j1[0], j1[1], z), w8[0]), w8[1]);
        };
        int v = plane(j0[2]);
        if (dims == 3) v = lerp8(v, plane(j1[2]), w8[2]);
        out[c] = float(v) / 255.0f;
      }
      return;
    }
    int i0[3] = {0, 0, 0}, i1[3] = {0, 0, 0};
    float w[3] = {0, 0, 0};
    for (int a = 0; a < dims; ++a) wrapLinear(st[a], n[a], wraps[a], &i0[a], &i1[a], &w[a]);
    auto at = [&](int x, int y, int z, int c) {
      bool b = x < 0 || y < 0 || z < 0;
      return texel(lv, b ? -1 : x, y, z, c, dref);
    };
    for (int c = 0; c < channels; ++c) {
      auto plane = [&](int z) {
        float top = lerp(at(i0[0], i0[1], z, c), at(i1[0], i0[1], z, c), w[0]);
        if (dims < 2) return top;
        float bottom = lerp(at(i0[0], i1[1], z, c), at(i1[0], i1[1], z, c), w[0]);
        return lerp(top, bottom, w[1]);
      };
      float v = plane(i0[2]);
      if (dims == 3) v = lerp(v, plane(i1[2]), w[2]);
      out[c] = v;
    }
  }

  // lambda: the clamped level of detail, NaN-free.
  void sampleOne(int face, const float* st, float lambda, float dref, float out[4]) const {
    float r[4] = {0, 0, 0, 1};
    // GL's c = 0.5 switch-over for LINEAR magnification with NEAREST_MIPMAP_* is
    // not what llvmpipe does; it (and we) switch at lambda = 0.
    bool magnify = lambda <= 0.0f;
    GLenum filter = magnify ? s.magFilter : s.minFilter;
    if (magnify || filter == GL_NEAREST || filter == GL_LINEAR) {
      filterLevel(face, base, filter == GL_LINEAR, st, dref, r);
    } else {
      bool linearInLevel = filter == GL_LINEAR_MIPMAP_NEAREST || filter == GL_LINEAR_MIPMAP_LINEAR;
      bool betweenLevels = filter == GL_NEAREST_MIPMAP_LINEAR || filter == GL_LINEAR_MIPMAP_LINEAR;
      if (!betweenLevels) {
        // GL 2.1 eq. 3.22 rounds lambda to the nearest level with halves going down;
        // llvmpipe rounds halves up (floor(lambda + 1/2)), and so do we.
        int d = base + int(std::floor(lambda + 0.5f));
        filterLevel(face, std::min(d, q), linearInLevel, st, dref, r);
      } else {
        int d1 = base + int(std::floor(lambda));
        if (d1 >= q) {
          filterLevel(face, q, linearInLevel, st, dref, r);
        } else {
          float a = lambda - std::floor(lambda);
          float r2[4] = {0, 0, 0, 1};
          filterLevel(face, d1, linearInLevel, st, dref, r);
          filterLevel(face, d1 + 1, linearInLevel, st, dref, r2);
          if (path8) {
            // The 8-bit path truncates the level weight to 1/256 (measured on llvmpipe).
            int w8 = std::min(int(a * 256.0f), 255);
            for (int c = 0; c < 4; ++c) r[c] = float(lerp8(to8(r[c]), to8(r2[c]), w8)) / 255.0f;
          } else {
            for (int c = 0; c < 4; ++c) r[c] = lerp(r[c], r2[c], a);
          }
        }
      }
    }
    finish(r, out);
  }

  // Depth textures: the compare result or depth value expanded by GL_DEPTH_TEXTURE_MODE.
  void finish(const float r[4], float out[4]) const {
    if (!depth) {
      std::copy(r, r + 4, out);
      return;
    }
    float d = r[0];
    switch (s.depthMode) {
      case GL_INTENSITY: out[0] = out[1] = out[2] = out[3] = d; break;
      case GL_ALPHA: out[0] = out[1] = out[2] = 0; out[3] = d; break;
      case GL_RED: out[0] = d; out[1] = out[2] = 0; out[3] = 1; break;
      default: out[0] = out[1] = out[2] = d; out[3] = 1; break;
    }
  }

  // lambda_base from scaled derivatives (GL 2.1 eq. 3.18-3.20): exact rho, and
  // log2 by llvmpipe's piecewise-linear approximation (exact at powers of two),
  // so trilinear weights and level choices agree with Mesa.
  float lambdaFrom(const float dx[3], const float dy[3]) const {
    const TextureLevel& b = level(0, base);
    float size[3] = {float(b.width), float(b.height), float(b.depth)};
    float lx = 0, ly = 0;
    for (int a = 0; a < dims; ++a) {
      lx += (dx[a] * size[a]) * (dx[a] * size[a]);
      ly += (dy[a] * size[a]) * (dy[a] * size[a]);
    }
    float rho2 = std::max(lx, ly);
    if (!(rho2 > 0) || !std::isfinite(rho2)) return rho2 > 0 ? 1000.0f : -1000.0f;
    int e;
    float m = std::frexp(rho2, &e);  // rho2 = m * 2^e, m in [0.5, 1)
    return 0.5f * (float(e) - 2.0f + 2.0f * m);
  }

  float finalLambda(float lambdaBase, float bias) const {
    float b = std::min(std::max(s.lodBias + bias, -kMaxTextureLodBias), kMaxTextureLodBias);
    float l = lambdaBase + b;
    if (std::isnan(l)) l = 0;
    return std::min(std::max(l, s.minLod), s.maxLod);
  }
};

Texture::SampleCache::SampleCache() : unorm8(std::make_shared<detail::Unorm8Levels>()) {}

namespace {

std::atomic<int> vectorSamplingState{-1};  // -1: not decided yet

}  // namespace

bool vectorSampling() {
  int v = vectorSamplingState.load(std::memory_order_relaxed);
  if (v < 0) {
    v = detail::avx2Available() ? 1 : 0;
    vectorSamplingState.store(v, std::memory_order_relaxed);
  }
  return v == 1;
}

void setVectorSampling(bool enabled) {
  vectorSamplingState.store(enabled && detail::avx2Available() ? 1 : 0, std::memory_order_relaxed);
}

const detail::VectorSampler* Texture::vectorSampler() const {
  detail::Unorm8Levels& c = *cache_.unorm8;
  if (c.generation.load(std::memory_order_acquire) == generation_) return c.vector ? &c.sampler : nullptr;
  std::lock_guard<std::mutex> lock(c.mutex);
  if (c.generation.load(std::memory_order_relaxed) == generation_) return c.vector ? &c.sampler : nullptr;
  c.vector = false;
  const Sampler sm(*this);
  const SamplerState& s = sampler_;
  const bool mipNearest = s.minFilter == GL_LINEAR_MIPMAP_NEAREST;
  const bool mipLinear = s.minFilter == GL_LINEAR_MIPMAP_LINEAR;
  detail::VectorSampler& vs = c.sampler;
  vs = {};
  vs.base = sm.base;
  vs.last = sm.q;
  if (target_ == GL_TEXTURE_2D && sm.path8 && !sm.depth && s.magFilter == GL_LINEAR &&
      (s.minFilter == GL_LINEAR || mipNearest || mipLinear) && vs.base >= 0 && vs.last < kMaxTextureLevels &&
      vs.base <= vs.last) {
    c.vector = true;
    vs.repeatS = s.wrapS == GL_REPEAT;
    vs.repeatT = s.wrapT == GL_REPEAT;
    // The padded index k of an axis of n texels (sample_vector.h): the texel it holds.
    auto unpadded = [](int k, int n, bool repeat) {
      if (k == 0) return repeat ? n - 1 : 0;
      if (k == n + 1) return repeat ? 0 : n - 1;
      return k - 1;
    };
    for (int l = vs.base; l <= vs.last; ++l) {
      const TextureLevel& lv = faces_[0][l];
      const int w = lv.width, h = lv.height;
      const size_t n = lv.depth == 1 ? size_t(w) * size_t(h) : 0;
      bool exact = n > 0 && n <= (size_t(1) << 28) && lv.texels.size() >= 4 * n;  // every to8 fits a byte
      if (!exact) {
        c.vector = false;
        continue;
      }
      std::vector<uint32_t> words(n);
      for (size_t i = 0; exact && i < n; ++i) {
        uint32_t word = 0;
        for (int k = 0; k < 4; ++k) {
          const int v = to8(lv.texels[4 * i + size_t(k)]);
          if (v < 0 || v > 255) exact = false;
          word |= uint32_t(v & 255) << (8 * k);
        }
        words[i] = word;
      }
      if (!exact) {
        c.vector = false;
        continue;
      }
      const size_t stride = size_t(w) + 2;
      c.levels[l].resize(stride * (size_t(h) + 2));
      for (int y = 0; y < h + 2; ++y) {
        const uint32_t* row = &words[size_t(unpadded(y, h, vs.repeatT)) * size_t(w)];
        uint32_t* padded = &c.levels[l][size_t(y) * stride];
        padded[0] = row[unpadded(0, w, vs.repeatS)];
        std::copy(row, row + w, padded + 1);
        padded[w + 1] = row[unpadded(w + 1, w, vs.repeatS)];
      }
      vs.levels[l] = {c.levels[l].data(), w, h, int(stride)};
    }
    vs.mipNearest = mipNearest;
    vs.mipLinear = mipLinear;
    vs.sizeS = float(faces_[0][vs.base].width);
    vs.sizeT = float(faces_[0][vs.base].height);
    vs.lodBias = s.lodBias;
    vs.minLod = s.minLod;
    vs.maxLod = s.maxLod;
  }
  c.generation.store(generation_, std::memory_order_release);
  return c.vector ? &c.sampler : nullptr;
}

namespace {

// Whether a call's inputs are the vector path's case (sample_vector.h), and its lanes.
bool vectorLanes(const detail::VectorSampler& vs, const SampleInput& in, const SampleOutput& out,
                 detail::VectorLanes* vl) {
  const bool mip = vs.mipNearest || vs.mipLinear;
  if (in.proj || !in.coord[0] || !in.coord[1]) return false;
  if (mip && !in.lod && in.dPdx[0] && (!in.dPdx[1] || !in.dPdy[0] || !in.dPdy[1])) return false;
  if (mip && !in.lod && !in.dPdx[0] && in.quads) return false;
  vl->s = in.coord[0];
  vl->t = in.coord[1];
  vl->lod = in.lod;
  vl->bias = in.bias;
  if (in.dPdx[0]) {
    vl->dsdx = in.dPdx[0];
    vl->dtdx = in.dPdx[1];
    vl->dsdy = in.dPdy[0];
    vl->dtdy = in.dPdy[1];
    vl->quadDerivatives = in.quadDerivatives;
  }
  vl->unitLodBias = in.unitLodBias;
  vl->active = in.active;
  for (int c = 0; c < 4; ++c) vl->out[c] = out.rgba[c];
  return true;
}

}  // namespace

void Texture::sample(const SampleInput& in, const SampleOutput& out) const {
  auto write = [&](int i, const float v[4]) {
    for (int c = 0; c < 4; ++c)
      if (out.rgba[c]) out.rgba[c][i] = v[c];
  };
  if (!complete()) {
    const float black[4] = {0, 0, 0, 1};
    for (int i = 0; i < in.count; ++i)
      if (!in.active || in.active[i]) write(i, black);
    return;
  }
  // The vector path first; the reference's sampler is set up only for the lanes it
  // leaves (groups it declines, and the last count % 8).
  int i = 0;
  const detail::VectorSampler* vs = vectorSampling() ? vectorSampler() : nullptr;
  detail::VectorLanes vl;
  uint64_t declined[8] = {};  // per 512 lanes; more lanes than that are sampled by the reference
  int vectorEnd = 0;
  if (vs && vectorLanes(*vs, in, out, &vl)) {
    bool any = false;
    for (int chunk = 0; i + 8 <= in.count && chunk < 8; ++chunk) {
      const int groups = std::min((in.count - i) / 8, 64);
      declined[chunk] = detail::sampleAvx2(*vs, vl, i, groups);
      any |= declined[chunk] != 0;
      i += 8 * groups;
    }
    vectorEnd = i;
    if (!any && i == in.count) return;
  }
  Sampler sm(*this);
  bool cube = target_ == GL_TEXTURE_CUBE_MAP;
  int coordCount = cube ? 3 : sm.dims;
  auto coordOf = [&](int i, int a) {
    float v = in.coord[a] ? in.coord[a][i] : 0.0f;
    if (in.proj && !cube) v /= in.proj[i];
    return v;
  };
  // Face coordinates (s, t) and face of lane i; non-cube: the projected coordinates.
  auto faceCoords = [&](int i, float st[3]) {
    if (!cube) {
      for (int a = 0; a < 3; ++a) st[a] = a < coordCount ? coordOf(i, a) : 0.0f;
      return 0;
    }
    st[2] = 0;
    return cubeFace(coordOf(i, 0), coordOf(i, 1), coordOf(i, 2), &st[0], &st[1]);
  };

  auto lane = [&](int i) {
    if (in.active && !in.active[i]) return;
    float st[3];
    int face = faceCoords(i, st);
    float lambdaBase = 0;
    if (in.lod) {
      lambdaBase = in.lod[i];
    } else if (in.dPdx[0]) {
      float dx[3] = {0, 0, 0}, dy[3] = {0, 0, 0};
      if (!cube) {
        for (int a = 0; a < coordCount; ++a) {
          dx[a] = in.dPdx[a] ? in.dPdx[a][i] : 0.0f;
          dy[a] = in.dPdy[a] ? in.dPdy[a][i] : 0.0f;
        }
      } else {
        // Chain rule through the face projection, by finite differences at the lane.
        float p[3] = {coordOf(i, 0), coordOf(i, 1), coordOf(i, 2)};
        for (int k = 0; k < 2; ++k) {
          const float* const* d = k == 0 ? in.dPdx : in.dPdy;
          float* outD = k == 0 ? dx : dy;
          float s1, t1;
          onFace(face, p[0] + (d[0] ? d[0][i] : 0), p[1] + (d[1] ? d[1][i] : 0), p[2] + (d[2] ? d[2][i] : 0),
                 &s1, &t1);
          outD[0] = s1 - st[0];
          outD[1] = t1 - st[1];
        }
      }
      lambdaBase = sm.lambdaFrom(dx, dy);
    } else if (in.quads && in.count % 4 == 0) {
      // One LOD per quad from coarse differences: lanes 1-0 across x, 2-0 across y.
      int q0 = i & ~3;
      float c0[3], c1[3], c2[3];
      int f0 = faceCoords(q0, c0);
      if (cube) {
        onFace(f0, coordOf(q0 + 1, 0), coordOf(q0 + 1, 1), coordOf(q0 + 1, 2), &c1[0], &c1[1]);
        onFace(f0, coordOf(q0 + 2, 0), coordOf(q0 + 2, 1), coordOf(q0 + 2, 2), &c2[0], &c2[1]);
        c1[2] = c2[2] = 0;
      } else {
        faceCoords(q0 + 1, c1);
        faceCoords(q0 + 2, c2);
      }
      float dx[3], dy[3];
      for (int a = 0; a < 3; ++a) {
        dx[a] = c1[a] - c0[a];
        dy[a] = c2[a] - c0[a];
      }
      lambdaBase = sm.lambdaFrom(dx, dy);
    }
    float lambda = sm.finalLambda(lambdaBase, in.unitLodBias + (in.bias ? in.bias[i] : 0.0f));
    float dref = 0;
    if (sm.shadow) {
      dref = in.dref ? in.dref[i] : (cube ? 0.0f : coordOf(i, 2));
      if (in.dref && in.proj && !cube) dref /= in.proj[i];
      // Fixed-point depth formats compare against the reference clamped to [0, 1].
      if (!isFloatDepth(level(0, sm.base).format.sized)) dref = std::min(1.0f, std::max(0.0f, dref));
    }
    float rgba[4];
    sm.sampleOne(face, st, lambda, dref, rgba);
    write(i, rgba);
  };

  for (int chunk = 0; chunk < 8 && 512 * chunk < vectorEnd; ++chunk)
    for (uint64_t left = declined[chunk]; left; left &= left - 1) {
      const int first = 512 * chunk + 8 * std::countr_zero(left);
      for (int k = first; k < first + 8; ++k) lane(k);
    }
  for (; i < in.count; ++i) lane(i);
}

void Texture::fetch(const FetchInput& in, const SampleOutput& out) const {
  bool ok = complete();
  if (!ok) {
    for (int i = 0; i < in.count; ++i)
      if (!in.active || in.active[i])
        for (int c = 0; c < 4; ++c)
          if (out.rgba[c]) out.rgba[c][i] = c == 3 ? 1.0f : 0.0f;
    return;
  }
  Sampler sm(*this);
  for (int i = 0; i < in.count; ++i) {
    if (in.active && !in.active[i]) continue;
    float r[4] = {0, 0, 0, 0};
    {
      int l = sm.base + (in.lod ? in.lod[i] : 0);
      if (l >= sm.base && l <= sm.q) {
        const TextureLevel& lv = level(0, l);
        int x = in.coord[0] ? in.coord[0][i] : 0;
        int y = in.coord[1] && sm.dims >= 2 ? in.coord[1][i] : 0;
        int z = in.coord[2] && sm.dims >= 3 ? in.coord[2][i] : 0;
        if (x >= 0 && y >= 0 && z >= 0 && x < lv.width && y < lv.height && z < lv.depth) {
          const float* t = lv.texel(x, y, z);
          sm.finish(t, r);
        }
      }
    }
    for (int c = 0; c < 4; ++c)
      if (out.rgba[c]) out.rgba[c][i] = r[c];
  }
}

}  // namespace vgpu::builtins
