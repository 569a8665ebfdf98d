// Evaluators (GL 2.1 section 5.1): the one- and two-dimensional maps of glMap1/glMap2, their
// evaluation by glEvalCoord (Bernstein polynomials by de Casteljau's construction, in double
// precision), the grids of glMapGrid with glEvalPoint and glEvalMesh, and glGetMap.
//
// An evaluated vertex goes down the immediate-mode path: its attributes are the evaluated ones
// of the enabled maps and the current values for the others, and the current values do not
// change. Texture coordinates are those of unit 0 (GL 2.1 section 2.11.1 gives evaluators one
// set). The colour index map is kept and queried, with no effect in an RGBA context.
#include <algorithm>
#include <cmath>

#include "context.h"

namespace vgpu::ctx {

namespace {

// k of each target (GL 2.1 table 5.1), in the order of the enums from GL_MAP1_COLOR_4 /
// GL_MAP2_COLOR_4: colour, index, normal, texture coordinates 1-4, vertex 3, vertex 4.
constexpr int kComponents[9] = {4, 1, 3, 1, 2, 3, 4, 3, 4};
constexpr int kColor = 0, kNormal = 2, kTexCoord1 = 3, kVertex3 = 7, kVertex4 = 8;

// The index of a map target of `dims` dimensions, -1 for another enum.
int mapIndex(int dims, GLenum target) {
  const GLenum base = dims == 1 ? GL_MAP1_COLOR_4 : GL_MAP2_COLOR_4;
  return target >= base && target <= base + 8 ? int(target - base) : -1;
}

// The target of either dimension: its dimensions and index, false for another enum.
bool anyMap(GLenum target, int* dims, int* index) {
  for (int d = 1; d <= 2; ++d)
    if ((*index = mapIndex(d, target)) >= 0) {
      *dims = d;
      return true;
    }
  return false;
}

// The point of the Bezier curve of `order` control points (k components each, `stride` values
// apart) at parameter t, and its derivative by t in `d` unless null.
template <class T>
void bezier(const T* points, int order, int k, int stride, double t, double* p, double* d) {
  double w[Context::kMaxEvalOrder][4];
  for (int i = 0; i < order; ++i)
    for (int c = 0; c < k; ++c) w[i][c] = double(points[i * stride + c]);
  if (d)
    for (int c = 0; c < k; ++c) d[c] = 0;
  for (int r = order - 1; r >= 1; --r) {
    if (r == 1 && d)
      for (int c = 0; c < k; ++c) d[c] = double(order - 1) * (w[1][c] - w[0][c]);
    for (int i = 0; i < r; ++i)
      for (int c = 0; c < k; ++c) w[i][c] = (1 - t) * w[i][c] + t * w[i + 1][c];
  }
  for (int c = 0; c < k; ++c) p[c] = w[0][c];
}

// A map of `dims` dimensions at domain point (u, v): its value, and its partial derivatives
// by the map's own parameters (u' and v' of section 5.1) when du/dv are not null.
void evalMap(const EvalMap& m, int dims, int k, float u, float v, double* p, double* du, double* dv) {
  const double s = (double(u) - double(m.u1)) / (double(m.u2) - double(m.u1));
  if (dims == 1) return bezier(m.points.data(), m.uorder, k, k, s, p, du);
  const double t = (double(v) - double(m.v1)) / (double(m.v2) - double(m.v1));
  // Each row i (fixed u index) is a curve in v: its point and v-derivative at t, then the
  // curve of those points in u.
  double rows[Context::kMaxEvalOrder][4], rowsDv[Context::kMaxEvalOrder][4];
  for (int i = 0; i < m.uorder; ++i)
    bezier(m.points.data() + size_t(i) * size_t(m.vorder) * size_t(k), m.vorder, k, k, t, rows[i],
           dv ? rowsDv[i] : nullptr);
  bezier(&rows[0][0], m.uorder, k, 4, s, p, du);
  if (dv) bezier(&rowsDv[0][0], m.uorder, k, 4, s, dv, nullptr);
}

// The error of a glMap1/glMap2's arguments (as Mesa checks them, in that order), 0 if none.
GLenum mapArgumentError(int dims, GLenum target, double u1, double u2, GLint ustride, GLint uorder, double v1,
                        double v2, GLint vstride, GLint vorder, bool hasPoints) {
  if (u1 == u2) return GL_INVALID_VALUE;
  if (dims == 2 && v1 == v2) return GL_INVALID_VALUE;
  if (uorder < 1 || uorder > Context::kMaxEvalOrder) return GL_INVALID_VALUE;
  if (dims == 2 && (vorder < 1 || vorder > Context::kMaxEvalOrder)) return GL_INVALID_VALUE;
  if (!hasPoints) return GL_INVALID_VALUE;
  const int index = mapIndex(dims, target);
  if (index < 0) return GL_INVALID_ENUM;
  const int k = kComponents[index];
  if (ustride < k || (dims == 2 && vstride < k)) return GL_INVALID_VALUE;
  return 0;
}

// The control points of a map, compact: u-major, k values each.
template <class T>
std::vector<float> compactPoints(const T* points, int k, GLint ustride, GLint uorder, GLint vstride, GLint vorder) {
  std::vector<float> out;
  out.reserve(size_t(uorder) * size_t(vorder) * size_t(k));
  for (GLint i = 0; i < uorder; ++i)
    for (GLint j = 0; j < vorder; ++j)
      for (int c = 0; c < k; ++c)
        out.push_back(float(points[size_t(i) * size_t(ustride) + size_t(j) * size_t(vstride) + size_t(c)]));
  return out;
}

// A grid coordinate: the spec's i * (u2 - u1) / n + u1, exactly u2 at i == n (section 5.1).
float gridValue(GLint i, GLint n, float a, float b) {
  if (i == n) return b;
  return float(i) * ((b - a) / float(n)) + a;
}

}  // namespace

void Context::initEvaluators() {
  // The initial maps (GL 2.1 table 6.38): order 1, domain [0, 1], the initial current value.
  const float initial[9][4] = {{1, 1, 1, 1}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}, {0, 0, 0, 1},
                               {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}};
  for (int i = 0; i < 9; ++i)
    for (auto* maps : {&map1_, &map2_}) {
      EvalMap& m = (*maps)[size_t(i)];
      m = EvalMap();
      m.points.assign(initial[i], initial[i] + kComponents[i]);
    }
}

void Context::Map1(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLfloat* f,
                   const GLdouble* d) {
  const GLenum e = mapArgumentError(1, target, u1, u2, stride, order, 0, 1, 0, 1, f || d);
  std::vector<float> points;
  if (!e) {
    const int k = kComponents[mapIndex(1, target)];
    points = f ? compactPoints(f, k, stride, order, 0, 1) : compactPoints(d, k, stride, order, 0, 1);
  }
  const float fu1 = float(u1), fu2 = float(u2);
  VGPU_COMPILED(setMap(1, target, fu1, fu2, order, 0, 1, 1, e, points));
  setMap(1, target, fu1, fu2, order, 0, 1, 1, e, points);
}

void Context::Map2(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1, GLdouble v2,
                   GLint vstride, GLint vorder, const GLfloat* f, const GLdouble* d) {
  const GLenum e = mapArgumentError(2, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, f || d);
  std::vector<float> points;
  if (!e) {
    const int k = kComponents[mapIndex(2, target)];
    points = f ? compactPoints(f, k, ustride, uorder, vstride, vorder)
               : compactPoints(d, k, ustride, uorder, vstride, vorder);
  }
  const float fu1 = float(u1), fu2 = float(u2), fv1 = float(v1), fv2 = float(v2);
  VGPU_COMPILED(setMap(2, target, fu1, fu2, uorder, fv1, fv2, vorder, e, points));
  setMap(2, target, fu1, fu2, uorder, fv1, fv2, vorder, e, points);
}

void Context::setMap(int dims, GLenum target, float u1, float u2, GLint uorder, float v1, float v2, GLint vorder,
                     GLenum argError, const std::vector<float>& points) {
  if (argError) return record(argError);
  // GL_ARB_multitexture (GL 1.2.1 appendix F.2.13): maps are defined with texture unit 0 active.
  if (activeUnit_ != 0) return record(GL_INVALID_OPERATION);
  const int index = mapIndex(dims, target);
  if (index < 0) return record(GL_INVALID_ENUM);  // (argError said so already)
  EvalMap& m = (dims == 1 ? map1_ : map2_)[size_t(index)];
  m.uorder = uorder;
  m.vorder = dims == 1 ? 1 : vorder;
  m.u1 = u1, m.u2 = u2;
  m.v1 = dims == 1 ? 0 : v1, m.v2 = dims == 1 ? 1 : v2;
  m.points = points;
}

bool Context::evaluate(int dims, float u, float v, ImmediateVertex* out) const {
  const GLenum base = dims == 1 ? GL_MAP1_COLOR_4 : GL_MAP2_COLOR_4;
  const std::array<EvalMap, 9>& maps = dims == 1 ? map1_ : map2_;
  auto on = [&](int index) { return enabledCap(base + GLenum(index)); };
  // GL_MAP*_VERTEX_4 overrides GL_MAP*_VERTEX_3; with neither, EvalCoord makes no vertex.
  const int vertex = on(kVertex4) ? kVertex4 : on(kVertex3) ? kVertex3 : -1;
  if (vertex < 0) return false;
  fillFromCurrent(out, 0);
  double p[4];
  if (on(kColor)) {
    evalMap(maps[size_t(kColor)], dims, 4, u, v, p, nullptr, nullptr);
    for (int c = 0; c < 4; ++c) out->color[size_t(c)] = float(p[c]);
  }
  if (on(kNormal)) {
    evalMap(maps[size_t(kNormal)], dims, 3, u, v, p, nullptr, nullptr);
    out->normal = {float(p[0]), float(p[1]), float(p[2]), 0};
  }
  // Of several texture coordinate maps, the one of the most coordinates is evaluated.
  for (int index = kTexCoord1 + 3; index >= kTexCoord1; --index) {
    if (!on(index)) continue;
    const int k = kComponents[index];
    double t[4] = {0, 0, 0, 1};
    evalMap(maps[size_t(index)], dims, k, u, v, t, nullptr, nullptr);
    for (int c = 0; c < 4; ++c) out->texCoord[0][size_t(c)] = float(t[c]);
    break;
  }
  const int k = kComponents[vertex];
  const bool autoNormal = dims == 2 && enabledCap(GL_AUTO_NORMAL);
  double pos[4] = {0, 0, 0, 1}, du[4] = {}, dv[4] = {};
  evalMap(maps[size_t(vertex)], dims, k, u, v, pos, autoNormal ? du : nullptr, autoNormal ? dv : nullptr);
  out->position = {float(pos[0]), float(pos[1]), float(pos[2]), float(pos[3])};
  if (autoNormal) {
    // The normal is (dp/du x dp/dv) normalized (section 5.1); for a rational map the derivatives
    // of the projected point x/w, scaled by w^2 (the same direction).
    if (k == 4)
      for (int c = 0; c < 3; ++c) {
        du[c] = du[c] * pos[3] - du[3] * pos[c];
        dv[c] = dv[c] * pos[3] - dv[3] * pos[c];
      }
    double n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0)
      for (double& c : n) c /= len;
    out->normal = {float(n[0]), float(n[1]), float(n[2]), 0};
  }
  return true;
}

void Context::EvalCoord1f(GLfloat u) {
  VGPU_COMPILED_IN_BEGIN(EvalCoord1f(u));
  ImmediateVertex v;
  if (inBegin_ && evaluate(1, u, 0, &v)) immediate_.push_back(v);
}

void Context::EvalCoord2f(GLfloat u, GLfloat v) {
  VGPU_COMPILED_IN_BEGIN(EvalCoord2f(u, v));
  ImmediateVertex vertex;
  if (inBegin_ && evaluate(2, u, v, &vertex)) immediate_.push_back(vertex);
}

void Context::MapGrid1f(GLint un, GLfloat u1, GLfloat u2) {
  VGPU_COMPILED(MapGrid1f(un, u1, u2));
  if (un < 1) return record(GL_INVALID_VALUE);
  grid1_.un = un, grid1_.u1 = u1, grid1_.u2 = u2;
}

void Context::MapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  VGPU_COMPILED(MapGrid2f(un, u1, u2, vn, v1, v2));
  if (un < 1 || vn < 1) return record(GL_INVALID_VALUE);
  grid2_ = {un, vn, u1, u2, v1, v2};
}

void Context::EvalPoint1(GLint i) {
  VGPU_COMPILED_IN_BEGIN(EvalPoint1(i));
  EvalCoord1f(gridValue(i, grid1_.un, grid1_.u1, grid1_.u2));
}

void Context::EvalPoint2(GLint i, GLint j) {
  VGPU_COMPILED_IN_BEGIN(EvalPoint2(i, j));
  EvalCoord2f(gridValue(i, grid2_.un, grid2_.u1, grid2_.u2), gridValue(j, grid2_.vn, grid2_.v1, grid2_.v2));
}

void Context::EvalMesh1(GLenum mode, GLint i1, GLint i2) {
  VGPU_COMPILED(EvalMesh1(mode, i1, i2));
  if (mode != GL_POINT && mode != GL_LINE) return record(GL_INVALID_ENUM);
  if (!enabledCap(GL_MAP1_VERTEX_3) && !enabledCap(GL_MAP1_VERTEX_4)) return;
  Begin(mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
  for (GLint i = i1; i <= i2; ++i) EvalPoint1(i);
  End();
}

void Context::EvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  VGPU_COMPILED(EvalMesh2(mode, i1, i2, j1, j2));
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return record(GL_INVALID_ENUM);
  if (!enabledCap(GL_MAP2_VERTEX_3) && !enabledCap(GL_MAP2_VERTEX_4)) return;
  switch (mode) {
    case GL_POINT:
      Begin(GL_POINTS);
      for (GLint j = j1; j <= j2; ++j)
        for (GLint i = i1; i <= i2; ++i) EvalPoint2(i, j);
      End();
      return;
    case GL_LINE:
      for (GLint j = j1; j <= j2; ++j) {
        Begin(GL_LINE_STRIP);
        for (GLint i = i1; i <= i2; ++i) EvalPoint2(i, j);
        End();
      }
      for (GLint i = i1; i <= i2; ++i) {
        Begin(GL_LINE_STRIP);
        for (GLint j = j1; j <= j2; ++j) EvalPoint2(i, j);
        End();
      }
      return;
    default: {
      // A quad strip a row (section 5.1). Smooth-shaded and filled, its quads are drawn as the
      // triangle strip of the same vertices: each quad split along its v1-v2 diagonal, as Mesa
      // draws meshes. Otherwise (flat shading, polygon mode line or point) the quad strip itself:
      // one colour a quad, no diagonals.
      const bool strip = ff_.shadeModel() == GL_SMOOTH && draw_.polygonModeFront == raster::PolygonMode::Fill &&
                         draw_.polygonModeBack == raster::PolygonMode::Fill;
      for (GLint j = j1; j < j2; ++j) {
        Begin(strip ? GL_TRIANGLE_STRIP : GL_QUAD_STRIP);
        for (GLint i = i1; i <= i2; ++i) {
          EvalPoint2(i, j);
          EvalPoint2(i, j + 1);
        }
        End();
      }
      return;
    }
  }
}

bool Context::getMap(GLenum target, GLenum query, std::vector<double>* values) {
  VGPU_NOT_IN_BEGIN(false);
  int dims = 0, index = 0;
  if (!anyMap(target, &dims, &index)) {
    record(GL_INVALID_ENUM);
    return false;
  }
  const EvalMap& m = (dims == 1 ? map1_ : map2_)[size_t(index)];
  values->clear();
  switch (query) {
    case GL_COEFF: values->assign(m.points.begin(), m.points.end()); return true;
    case GL_ORDER:
      values->push_back(m.uorder);
      if (dims == 2) values->push_back(m.vorder);
      return true;
    case GL_DOMAIN:
      values->push_back(m.u1), values->push_back(m.u2);
      if (dims == 2) values->push_back(m.v1), values->push_back(m.v2);
      return true;
    default: record(GL_INVALID_ENUM); return false;
  }
}

}  // namespace vgpu::ctx
