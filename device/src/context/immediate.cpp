// Immediate mode (glBegin/glEnd, GL 2.1 section 2.6), glArrayElement, glRect, the range and
// multi-draw variants of the array draws and glInterleavedArrays. Vertices of a glBegin/glEnd
// pair are collected with a copy of every current attribute and drawn at glEnd as one batch
// through the same vertex fetch, VM and rasterizer as the array draws.
#include <algorithm>
#include <cstring>

#include "context.h"
#include "draw_internal.h"

namespace vgpu::ctx {

namespace {

bool isPrimitiveMode(GLenum mode) { return mode <= GL_POLYGON; }

bool isIndexType(GLenum type) {
  return type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
}

std::array<float, 4> vec4(const glm::vec4& v) { return {v.x, v.y, v.z, v.w}; }

}  // namespace

ImmediateVertex Context::currentVertex() const {
  ImmediateVertex v;
  fillFromCurrent(&v, 0);
  return v;
}

void Context::fillFromCurrent(ImmediateVertex* v, uint32_t mask) const {
  if (!(mask & kImmColor)) v->color = vec4(ff_.currentColor());
  if (!(mask & kImmSecondary)) v->secondaryColor = vec4(ff_.currentSecondaryColor());
  if (!(mask & kImmNormal)) {
    const glm::vec3& n = ff_.currentNormal();
    v->normal = {n.x, n.y, n.z, 0};
  }
  if (!(mask & kImmFog)) v->fogCoord = {ff_.currentFogCoord(), 0, 0, 1};
  if (!(mask & kImmEdge)) v->edgeFlag = edgeFlag_;
  for (int u = 0; u < builtins::kMaxTextureUnits; ++u)
    if (!(mask & (kImmTexCoord0 << u))) v->texCoord[size_t(u)] = vec4(ff_.unit(u).currentTexCoord);
  for (size_t i = 1; i < generic_.size(); ++i)
    if (!(mask & (kImmGeneric0 << i))) v->generic[i] = genericCurrent_[i];
}

// --- glBegin / glEnd ----------------------------------------------------------

void Context::Begin(GLenum mode) {
  VGPU_COMPILED(Begin(mode));
  if (!isPrimitiveMode(mode)) return record(GL_INVALID_ENUM);
  inBegin_ = true;
  beginMode_ = mode;
  immediate_.clear();
}

void Context::End() {
  if (listSave([](Context& c) { c.End(); })) return;
  if (!inBegin_) return record(GL_INVALID_OPERATION);
  inBegin_ = false;
  std::vector<ImmediateVertex> vertices;
  vertices.swap(immediate_);
  // Quads from a display list: Mesa compiles them into triangles (v0 v1 v3, v1 v2 v3), so
  // their colours and coordinates interpolate across the v1-v3 diagonal. Done here in fill
  // mode under the last-vertex convention, where the triangles draw what the quads would.
  if (listNesting_ > 0 && beginMode_ == GL_QUADS && draw_.polygonModeFront == raster::PolygonMode::Fill &&
      draw_.polygonModeBack == raster::PolygonMode::Fill && draw_.provoking == raster::ProvokingVertex::Last) {
    std::vector<ImmediateVertex> triangles;
    triangles.reserve(vertices.size() / 4 * 6);
    for (size_t i = 0; i + 3 < vertices.size(); i += 4)
      for (size_t k : {0, 1, 3, 1, 2, 3}) triangles.push_back(vertices[i + k]);
    drawVertices(GL_TRIANGLES, triangles);
  } else {
    drawVertices(beginMode_, vertices);
  }
  immediate_.swap(vertices);  // keeps the capacity for the next batch
  immediate_.clear();
}

void Context::Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  VGPU_COMPILED_IN_BEGIN(Vertex4f(x, y, z, w));
  if (!inBegin_) return;
  ImmediateVertex v;
  fillFromCurrent(&v, 0);
  v.position = {x, y, z, w};
  immediate_.push_back(v);
}

void Context::EdgeFlag(GLboolean flag) {
  VGPU_COMPILED_IN_BEGIN(EdgeFlag(flag));
  edgeFlag_ = flag != 0;
}

void Context::Rectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
  VGPU_COMPILED(Rectf(x1, y1, x2, y2));
  // GL 2.1 section 2.10: exactly Begin(POLYGON), four vertices, End.
  Begin(GL_POLYGON);
  Vertex4f(x1, y1, 0, 1);
  Vertex4f(x2, y1, 0, 1);
  Vertex4f(x2, y2, 0, 1);
  Vertex4f(x1, y2, 0, 1);
  End();
}

void Context::drawVertices(GLenum mode, const std::vector<ImmediateVertex>& vertices) {
  if (vertices.empty()) return;
  // The vertices become client arrays for the duration of the draw; the application's arrays
  // (and their buffers) are put back afterwards.
  const AttribArray savedVertex = vertexArray_, savedNormal = normalArray_, savedColor = colorArray_;
  const AttribArray savedSecondary = secondaryColorArray_, savedFog = fogCoordArray_, savedEdge = edgeFlagArray_;
  const auto savedTex = texCoordArrays_;
  const auto savedGeneric = generic_;
  const GLsizei stride = GLsizei(sizeof(ImmediateVertex));
  auto use = [stride](AttribArray& a, const float* p, int size) {
    a.enabled = true;
    a.size = size;
    a.type = GL_FLOAT;
    a.normalized = false;
    a.stride = stride;
    a.pointer = p;
    a.buffer = 0;
  };
  const ImmediateVertex& v0 = vertices[0];
  use(vertexArray_, v0.position.data(), 4);
  use(normalArray_, v0.normal.data(), 3);
  use(colorArray_, v0.color.data(), 4);
  use(secondaryColorArray_, v0.secondaryColor.data(), 4);
  use(fogCoordArray_, v0.fogCoord.data(), 1);
  use(edgeFlagArray_, nullptr, 1);
  static_assert(sizeof(bool) == 1, "edge flags are read as bytes");
  edgeFlagArray_.type = GL_UNSIGNED_BYTE;
  edgeFlagArray_.pointer = &v0.edgeFlag;
  for (size_t u = 0; u < texCoordArrays_.size(); ++u) use(texCoordArrays_[u], v0.texCoord[u].data(), 4);
  use(generic_[0], v0.position.data(), 4);
  for (size_t i = 1; i < generic_.size(); ++i) use(generic_[i], v0.generic[i].data(), 4);
  draw(mode, GLsizei(vertices.size()), nullptr, uint32_t(vertices.size() - 1), 0);
  vertexArray_ = savedVertex, normalArray_ = savedNormal, colorArray_ = savedColor;
  secondaryColorArray_ = savedSecondary, fogCoordArray_ = savedFog, edgeFlagArray_ = savedEdge;
  texCoordArrays_ = savedTex;
  generic_ = savedGeneric;
}

// --- array elements -------------------------------------------------------------

uint32_t Context::fetchVertex(uint32_t index, ImmediateVertex* out) {
  uint32_t mask = 0;
  auto read = [&](const AttribArray& a, float* dst) {
    if (!a.enabled) return false;
    const uint8_t* base = static_cast<const uint8_t*>(a.pointer);
    size_t available = SIZE_MAX;
    if (a.buffer) {
      auto it = buffers_.find(a.buffer);
      size_t offset = reinterpret_cast<uintptr_t>(a.pointer);
      if (it == buffers_.end() || offset > it->second.size()) return false;
      base = it->second.data() + offset;
      available = it->second.size() - offset;
    }
    if (!base) return false;
    const size_t elem = typeSize(a.type);
    const size_t stride = a.stride ? size_t(a.stride) : elem * size_t(a.size);
    const size_t offset = size_t(index) * stride;
    if (available != SIZE_MAX && offset + elem * size_t(a.size) > available) return false;
    dst[0] = 0, dst[1] = 0, dst[2] = 0, dst[3] = 1;
    for (int c = 0; c < a.size; ++c) dst[c] = readComponent(base + offset + size_t(c) * elem, a.type, a.normalized);
    return true;
  };
  if (read(colorArray_, out->color.data())) mask |= kImmColor;
  if (read(secondaryColorArray_, out->secondaryColor.data())) {
    out->secondaryColor[3] = 1;
    mask |= kImmSecondary;
  }
  if (read(normalArray_, out->normal.data())) mask |= kImmNormal;
  if (read(fogCoordArray_, out->fogCoord.data())) mask |= kImmFog;
  float edge[4];
  if (read(edgeFlagArray_, edge)) {
    out->edgeFlag = edge[0] != 0;
    mask |= kImmEdge;
  }
  for (size_t u = 0; u < texCoordArrays_.size(); ++u)
    if (read(texCoordArrays_[u], out->texCoord[u].data())) mask |= kImmTexCoord0 << u;
  for (size_t i = 1; i < generic_.size(); ++i)
    if (read(generic_[i], out->generic[i].data())) mask |= kImmGeneric0 << i;
  // Generic attribute 0 is the vertex when its array is enabled (GL 2.1 section 2.8).
  if (read(generic_[0], out->position.data()) || read(vertexArray_, out->position.data())) mask |= kImmPosition;
  return mask;
}

void Context::ArrayElement(GLint i) {
  if (i < 0) return record(GL_INVALID_VALUE);
  ImmediateVertex v;
  const uint32_t mask = fetchVertex(uint32_t(i), &v);
  // GL 2.1 section 2.8: the same as the attribute commands for each enabled array, in order,
  // then glVertex. Compiled into a list, the array contents are read now.
  auto apply = [v, mask](Context& c) {
    if (mask & kImmEdge) c.EdgeFlag(v.edgeFlag);
    for (int u = 0; u < builtins::kMaxTextureUnits; ++u)
      if (mask & (kImmTexCoord0 << u)) {
        const auto& t = v.texCoord[size_t(u)];
        c.MultiTexCoord4f(GLenum(GL_TEXTURE0 + u), t[0], t[1], t[2], t[3]);
      }
    if (mask & kImmColor) c.Color4f(v.color[0], v.color[1], v.color[2], v.color[3]);
    if (mask & kImmSecondary) c.SecondaryColor3f(v.secondaryColor[0], v.secondaryColor[1], v.secondaryColor[2]);
    if (mask & kImmFog) c.FogCoordf(v.fogCoord[0]);
    if (mask & kImmNormal) c.Normal3f(v.normal[0], v.normal[1], v.normal[2]);
    for (GLuint g = 1; g < 16; ++g)
      if (mask & (kImmGeneric0 << g)) c.VertexAttrib4fv(g, v.generic[g].data());
    if (mask & kImmPosition) c.Vertex4f(v.position[0], v.position[1], v.position[2], v.position[3]);
  };
  if (listSave(apply)) return;
  apply(*this);
}

void Context::compileArrayDraw(GLenum mode, GLsizei count, const uint32_t* indices, uint32_t first) {
  // Array draws are compiled as their vertices (GL 2.1 section 5.4): the arrays are read now;
  // attributes no enabled array supplies take the current values when the list runs.
  std::vector<ImmediateVertex> vertices(static_cast<size_t>(count));
  std::vector<uint32_t> masks(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) {
    uint32_t index = indices ? indices[i] : first + uint32_t(i);
    masks[i] = fetchVertex(index, &vertices[i]);
  }
  listSave([mode, vertices = std::move(vertices), masks = std::move(masks)](Context& c) {
    if (c.inBegin_) return c.record(GL_INVALID_OPERATION);
    std::vector<ImmediateVertex> v = vertices;
    for (size_t i = 0; i < v.size(); ++i) c.fillFromCurrent(&v[i], masks[i]);
    c.drawVertices(mode, v);
  });
}

// --- draw variants ------------------------------------------------------------------

void Context::DrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                const void* indices) {
  VGPU_NOT_IN_BEGIN();
  if (end < start) return record(GL_INVALID_VALUE);
  // The range is a promise about the indices; GL leaves indices outside it undefined, and
  // drawing them as glDrawElements does is the safe reading.
  DrawElements(mode, count, type, indices);
}

void Context::MultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei drawcount) {
  VGPU_NOT_IN_BEGIN();
  if (drawcount < 0) return record(GL_INVALID_VALUE);
  if (!isPrimitiveMode(mode)) return record(GL_INVALID_ENUM);
  if (drawcount > 0 && (!first || !count)) return record(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < drawcount; ++i)
    if (count[i] < 0) return record(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < drawcount; ++i) DrawArrays(mode, first[i], count[i]);
}

void Context::MultiDrawElements(GLenum mode, const GLsizei* count, GLenum type, const void* const* indices,
                                GLsizei drawcount) {
  VGPU_NOT_IN_BEGIN();
  if (drawcount < 0) return record(GL_INVALID_VALUE);
  if (!isPrimitiveMode(mode) || !isIndexType(type)) return record(GL_INVALID_ENUM);
  if (drawcount > 0 && (!count || !indices)) return record(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < drawcount; ++i)
    if (count[i] < 0) return record(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < drawcount; ++i) DrawElements(mode, count[i], type, indices[i]);
}

void Context::InterleavedArrays(GLenum format, GLsizei stride, const void* pointer) {
  VGPU_NOT_IN_BEGIN();
  if (stride < 0) return record(GL_INVALID_VALUE);
  // GL 2.1 table 2.5: which arrays are enabled, their sizes and their offsets.
  struct Layout {
    GLenum format;
    bool tex, color, normal;
    int st, sc, sv;
    GLenum tc;
  };
  static const Layout kLayouts[] = {
      {GL_V2F, false, false, false, 0, 0, 2, 0},
      {GL_V3F, false, false, false, 0, 0, 3, 0},
      {GL_C4UB_V2F, false, true, false, 0, 4, 2, GL_UNSIGNED_BYTE},
      {GL_C4UB_V3F, false, true, false, 0, 4, 3, GL_UNSIGNED_BYTE},
      {GL_C3F_V3F, false, true, false, 0, 3, 3, GL_FLOAT},
      {GL_N3F_V3F, false, false, true, 0, 0, 3, 0},
      {GL_C4F_N3F_V3F, false, true, true, 0, 4, 3, GL_FLOAT},
      {GL_T2F_V3F, true, false, false, 2, 0, 3, 0},
      {GL_T4F_V4F, true, false, false, 4, 0, 4, 0},
      {GL_T2F_C4UB_V3F, true, true, false, 2, 4, 3, GL_UNSIGNED_BYTE},
      {GL_T2F_C3F_V3F, true, true, false, 2, 3, 3, GL_FLOAT},
      {GL_T2F_N3F_V3F, true, false, true, 2, 0, 3, 0},
      {GL_T2F_C4F_N3F_V3F, true, true, true, 2, 4, 3, GL_FLOAT},
      {GL_T4F_C4F_N3F_V4F, true, true, true, 4, 4, 4, GL_FLOAT},
  };
  const Layout* l = nullptr;
  for (const Layout& row : kLayouts)
    if (row.format == format) l = &row;
  if (!l) return record(GL_INVALID_ENUM);
  const int f = 4;
  const int pc = l->tex ? l->st * f : 0;
  const int colorSize = !l->color ? 0 : l->tc == GL_UNSIGNED_BYTE ? 4 : l->sc * f;
  const int pn = pc + colorSize;
  const int pv = pn + (l->normal ? 3 * f : 0);
  const int s = stride ? stride : pv + l->sv * f;
  const uint8_t* base = static_cast<const uint8_t*>(pointer);
  auto at = [&](int offset) -> const void* { return base + offset; };
  DisableClientState(GL_EDGE_FLAG_ARRAY);
  DisableClientState(GL_INDEX_ARRAY);
  DisableClientState(GL_SECONDARY_COLOR_ARRAY);
  DisableClientState(GL_FOG_COORD_ARRAY);
  if (l->tex) {
    EnableClientState(GL_TEXTURE_COORD_ARRAY);
    LegacyArrayPointer(GL_TEXTURE_COORD_ARRAY, l->st, GL_FLOAT, s, at(0));
  } else {
    DisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  if (l->color) {
    EnableClientState(GL_COLOR_ARRAY);
    LegacyArrayPointer(GL_COLOR_ARRAY, l->sc, l->tc, s, at(pc));
  } else {
    DisableClientState(GL_COLOR_ARRAY);
  }
  if (l->normal) {
    EnableClientState(GL_NORMAL_ARRAY);
    LegacyArrayPointer(GL_NORMAL_ARRAY, 3, GL_FLOAT, s, at(pn));
  } else {
    DisableClientState(GL_NORMAL_ARRAY);
  }
  EnableClientState(GL_VERTEX_ARRAY);
  LegacyArrayPointer(GL_VERTEX_ARRAY, l->sv, GL_FLOAT, s, at(pv));
}

}  // namespace vgpu::ctx
