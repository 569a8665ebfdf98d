// [vertex data]: columns of attribute values put in one vertex buffer, as piglit-vbo.cpp reads
// them ("name[index]/gltype/glsltype[/column]"). Columns named gl_Vertex, gl_Normal, gl_Color,
// gl_SecondaryColor, gl_FogCoord and gl_MultiTexCoordN feed the legacy arrays.
#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "gl_constants.h"
#include "interpreter_impl.h"

namespace vgpu::shader_test {
namespace {

struct Column {
  std::string name;
  GLenum type = 0;      // GL data type of the values
  size_t typeSize = 0;
  bool floatGlsl = true;  // the GLSL type is float-based (glVertexAttribPointer)
  int rows = 1;           // components per vertex
  int cols = 1;           // matrix columns
  int arrayIndex = 0;
  int matrixColumn = 0;
  GLenum legacyArray = 0;  // GL_VERTEX_ARRAY ... when a gl_* column
  int texUnit = 0;
  int location = -1;  // a column named by number: that attribute location
};

bool decodeType(const std::string& t, GLenum* type, size_t* size) {
  static const struct { const char* n; GLenum t; size_t s; } kTypes[] = {
      {"byte", glc::BYTE, 1},  {"ubyte", glc::UNSIGNED_BYTE, 1}, {"short", glc::SHORT, 2},
      {"ushort", glc::UNSIGNED_SHORT, 2}, {"int", glc::INT, 4}, {"uint", glc::UNSIGNED_INT, 4},
      {"half", glc::HALF_FLOAT, 2}, {"float", glc::FLOAT, 4}, {"double", glc::DOUBLE, 8},
  };
  for (auto& e : kTypes)
    if (t == e.n) {
      *type = e.t;
      *size = e.s;
      return true;
    }
  return false;
}

// "vec3" -> rows 3; "mat2x3" -> cols 2 rows 3; "3" (old spelling) -> rows 3.
bool decodeGlslType(const std::string& t, Column* col) {
  if (!t.empty() && t[0] >= '0' && t[0] <= '9') {
    col->rows = std::atoi(t.c_str());
    col->floatGlsl = true;
    return true;
  }
  static const struct { const char* n; bool isFloat; int kind; } kTypes[] = {
      {"int", false, 0}, {"uint", false, 0}, {"float", true, 0}, {"double", true, 0},
      {"ivec", false, 1}, {"uvec", false, 1}, {"dvec", true, 1}, {"vec", true, 1},
      {"dmat", true, 2}, {"mat", true, 2},
  };
  for (auto& e : kTypes) {
    size_t len = std::strlen(e.n);
    if (t.compare(0, len, e.n) != 0) continue;
    std::string rest = t.substr(len);
    if (e.kind == 0) {
      if (!rest.empty()) continue;
      col->rows = 1;
    } else if (e.kind == 1) {
      if (rest.size() != 1 || rest[0] < '2' || rest[0] > '4') return false;
      col->rows = rest[0] - '0';
    } else {
      if (rest.empty() || rest[0] < '2' || rest[0] > '4') return false;
      col->cols = col->rows = rest[0] - '0';
      if (rest.size() == 3 && rest[1] == 'x' && rest[2] >= '2' && rest[2] <= '4') col->rows = rest[2] - '0';
      else if (rest.size() != 1) return false;
    }
    col->floatGlsl = e.isFloat;
    return true;
  }
  return false;
}

bool legacyColumn(const std::string& name, Column* col) {
  static const struct { const char* n; GLenum a; } kLegacy[] = {
      {"gl_Vertex", glc::VERTEX_ARRAY}, {"gl_Normal", glc::NORMAL_ARRAY}, {"gl_Color", glc::COLOR_ARRAY},
      {"gl_SecondaryColor", glc::SECONDARY_COLOR_ARRAY}, {"gl_FogCoord", glc::FOG_COORD_ARRAY},
  };
  for (auto& e : kLegacy)
    if (name == e.n) {
      col->legacyArray = e.a;
      return true;
    }
  const std::string tc = "gl_MultiTexCoord";
  if (name.compare(0, tc.size(), tc) == 0 && name.size() > tc.size()) {
    char* end = nullptr;
    long unit = std::strtol(name.c_str() + tc.size(), &end, 10);
    if (*end != '\0' || unit < 0 || unit > 7) return false;
    col->legacyArray = glc::TEXTURE_COORD_ARRAY;
    col->texUnit = static_cast<int>(unit);
    return true;
  }
  return false;
}

}  // namespace

void Interpreter::setupVertexData() {
  if (Result r = programMustBeInUse(); r != Result::Pass) throw Stop{r};
  std::vector<Column> columns;
  size_t stride = 0;
  std::vector<unsigned char> data;
  MemoryReservation dataMemory;  // what data's capacity holds of vgpu's memory limit
  bool header = false;
  for (const Line& l : s_.vertexData) {
    line_ = &l;
    std::string text = l.text.substr(0, l.text.find('#'));
    Cursor c(text);
    if (c.atEnd()) continue;
    if (!header) {
      header = true;
      std::string h;
      while (c.word(&h)) {
        Column col;
        size_t s1 = h.find('/');
        size_t s2 = s1 == std::string::npos ? s1 : h.find('/', s1 + 1);
        if (s2 == std::string::npos)
          error("column headers must be name[array_index]/type/glsl_type[/matrix_column], got '" + h + "'");
        col.name = h.substr(0, s1);
        if (!col.name.empty() && col.name.back() == ']') {
          size_t open = col.name.find('[');
          if (open == std::string::npos) error("bad array column header '" + h + "'");
          col.arrayIndex = std::atoi(col.name.c_str() + open + 1);
          col.name.resize(open);
        }
        std::string type = h.substr(s1 + 1, s2 - s1 - 1);
        std::string rest = h.substr(s2 + 1);
        size_t s3 = rest.find('/');
        std::string glsl = rest.substr(0, s3);
        if (s3 != std::string::npos) {
          char* end = nullptr;
          col.matrixColumn = static_cast<int>(std::strtol(rest.c_str() + s3 + 1, &end, 10));
          if (*end != '\0' || col.matrixColumn < 0 || col.matrixColumn > 3)
            error("bad matrix column in '" + h + "' (0 to 3)");
        }
        if (!decodeType(type, &col.type, &col.typeSize)) error("unrecognized GL type '" + type + "' in '" + h + "'");
        if (!decodeGlslType(glsl, &col)) error("unrecognized GLSL type '" + glsl + "' in '" + h + "'");
        if (col.rows < 1 || col.rows > 4) error("rows must be between 1 and 4 in '" + h + "'");
        if (!col.floatGlsl) error("unsupported: integer vertex attributes (glVertexAttribIPointer) in '" + h + "'");
        if (col.type == glc::DOUBLE || col.type == glc::HALF_FLOAT)
          error("unsupported: " + type + " vertex data in '" + h + "'");
        if (!legacyColumn(col.name, &col)) {
          char* end = nullptr;
          long loc = std::strtol(col.name.c_str(), &end, 10);
          if (!col.name.empty() && *end == '\0') {
            col.location = static_cast<int>(loc);
          } else if (gl_.GetAttribLocation(program_, col.name) < 0) {
            error("unexpected vertex data column name '" + col.name + "' (no such active attribute)");
          }
        }
        stride += col.rows * col.typeSize;
        columns.push_back(col);
      }
      continue;
    }
    size_t old = data.size();
    if (old + stride > dataMemory.bytes() &&
        !dataMemory.resize(std::max<uint64_t>(2 * dataMemory.bytes(), old + stride)))
      error(memoryLimitMessage("[vertex data] of " + std::to_string(vboRows_ + 1) + " rows", old + stride));
    data.resize(old + stride);
    unsigned char* p = data.data() + old;
    for (const Column& col : columns) {
      for (int r = 0; r < col.rows; ++r) {
        if (col.type == glc::FLOAT) {
          float v;
          if (!c.parseFloat(&v)) error("expected a float in the vertex data row, at '" + std::string(c.rest()) + "'");
          std::memcpy(p, &v, 4);
        } else {
          int v;
          if (!c.parseInt(&v)) error("expected an integer in the vertex data row, at '" + std::string(c.rest()) + "'");
          long lo = 0, hi = 0;
          switch (col.type) {
            case glc::BYTE: lo = -128; hi = 127; break;
            case glc::UNSIGNED_BYTE: lo = 0; hi = 255; break;
            case glc::SHORT: lo = -32768; hi = 32767; break;
            case glc::UNSIGNED_SHORT: lo = 0; hi = 65535; break;
            default: lo = INT32_MIN; hi = INT32_MAX; break;
          }
          if (v < lo || v > hi) error("vertex data value " + std::to_string(v) + " does not fit its type");
          if (col.typeSize == 1) { int8_t b = static_cast<int8_t>(v); std::memcpy(p, &b, 1); }
          else if (col.typeSize == 2) { int16_t s = static_cast<int16_t>(v); std::memcpy(p, &s, 2); }
          else std::memcpy(p, &v, 4);
        }
        p += col.typeSize;
      }
    }
    ++vboRows_;
  }
  line_ = nullptr;

  GLuint buffer = gl_.GenBuffer();
  gl_.BindBuffer(glc::ARRAY_BUFFER, buffer);
  gl_.BufferData(glc::ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size()), data.data(), glc::STATIC_DRAW);
  if (!s_.vertexData.empty()) line_ = &s_.vertexData.front();
  checkGLError("glBufferData");
  line_ = nullptr;
  arrayBuffer_ = buffer;  // left bound for the draws, as shader_runner does
  size_t offset = 0;
  for (const Column& col : columns) {
    const void* ptr = reinterpret_cast<const void*>(offset);
    GLsizei s = static_cast<GLsizei>(stride);
    if (col.legacyArray) {
      if (col.legacyArray == glc::TEXTURE_COORD_ARRAY) gl_.ClientActiveTexture(glc::TEXTURE0 + col.texUnit);
      gl_.LegacyArrayPointer(col.legacyArray, col.rows, col.type, s, ptr);
      gl_.EnableClientState(col.legacyArray);
      if (col.legacyArray == glc::TEXTURE_COORD_ARRAY) gl_.ClientActiveTexture(glc::TEXTURE0);
    } else {
      GLint base = col.location >= 0 ? col.location : gl_.GetAttribLocation(program_, col.name);
      GLuint index = static_cast<GLuint>(base + col.matrixColumn + col.arrayIndex * col.cols);
      gl_.VertexAttribPointer(index, col.rows, col.type, 0, s, ptr);
      gl_.EnableVertexAttribArray(index);
    }
    offset += col.rows * col.typeSize;
  }
  vboPresent_ = true;
}

}  // namespace vgpu::shader_test
