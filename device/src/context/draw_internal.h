// Internals of drawing shared by draw.cpp (GL-facing set-up) and
// draw_pipeline.cpp (the vertex and fragment stages on the VM).
#pragma once

#include <cstring>

#include "context.h"

namespace vgpu::ctx {

inline float readComponent(const uint8_t* p, GLenum type, bool normalized) {
  switch (type) {
    case GL_FLOAT: { float f; std::memcpy(&f, p, 4); return f; }
    case GL_DOUBLE: { double d; std::memcpy(&d, p, 8); return float(d); }
    case GL_UNSIGNED_BYTE: return normalized ? float(p[0]) / 255.0f : float(p[0]);
    case GL_BYTE: { int8_t v = int8_t(p[0]); return normalized ? std::max(-1.0f, float(v) / 127.0f) : float(v); }
    case GL_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return normalized ? float(v) / 65535.0f : float(v); }
    case GL_SHORT: { int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(-1.0f, float(v) / 32767.0f) : float(v); }
    case GL_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return normalized ? float(double(v) / 4294967295.0) : float(v); }
    case GL_INT: { int32_t v; std::memcpy(&v, p, 4); return normalized ? std::max(-1.0f, float(double(v) / 2147483647.0)) : float(v); }
    default: return 0.0f;
  }
}

inline size_t typeSize(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_DOUBLE: return 8;
    default: return 4;
  }
}

// Where one attribute of the vertex stage comes from.
struct AttributeSource {
  const AttribArray* array = nullptr;  // null: the constant below
  const uint8_t* base = nullptr;       // resolved pointer (buffer data or client memory)
  size_t bufferSize = SIZE_MAX;        // bytes readable from base (buffers); SIZE_MAX for client memory
  std::array<float, 4> constant{0, 0, 0, 1};

  void fetch(uint32_t vertex, float out[4]) const {
    if (!array) {
      std::copy(constant.begin(), constant.end(), out);
      return;
    }
    out[0] = 0, out[1] = 0, out[2] = 0, out[3] = 1;
    const size_t elem = typeSize(array->type);
    const size_t stride = array->stride ? size_t(array->stride) : elem * size_t(array->size);
    const size_t offset = size_t(vertex) * stride;
    if (bufferSize != SIZE_MAX && offset + elem * size_t(array->size) > bufferSize) return;  // outside the buffer
    for (int c = 0; c < array->size; ++c)
      out[c] = readComponent(base + offset + size_t(c) * elem, array->type, array->normalized);
  }
};


// One Input variable of the vertex stage and where its columns come from.
struct VertexInput {
  int var = -1;
  bool vertexId = false;                 // gl_VertexID: the vertex's index
  std::vector<AttributeSource> columns;  // one per vec4 column (matrices take several locations)
};

struct DrawInputs {
  GLenum mode = GL_TRIANGLES;
  GLsizei count = 0;
  const uint32_t* indices = nullptr;  // null: first, first+1, ...
  uint32_t maxIndex = 0;              // largest index (relative to `first` for arrays)
  uint32_t first = 0;
  bool userVertexShader = false;
  bool twoSide = false;           // back-facing primitives see the back colours
  bool flatColors = false;        // glShadeModel(GL_FLAT): colours from the provoking vertex
  bool programPointSize = false;  // gl_PointSize written by the vertex stage is used
  AttributeSource edgeFlag;       // the edge flag array, or the current edge flag as constant
  std::vector<VertexInput> vertexInputs;
};

// Runs one draw through the VM and the rasterizer. False with a message when the
// draw was stopped (instruction budget, shader fault).
bool runDraw(Context& context, const DrawInputs& in, StageInstance& vs, StageInstance& fs,
             const raster::DrawState& state, std::string* error, DebugProbe* probe = nullptr);

}  // namespace vgpu::ctx
