// vgpu's own GL 2.1 device: GL objects and state on top of the frontend, the
// VM, the rasterizer and builtins' fixed-function state. Internal to runtime/.
#pragma once

#define GL_GLEXT_PROTOTYPES 0
#include <GL/gl.h>
#include <GL/glext.h>

#include <vgpu/builtins.h>
#include <vgpu/frontend.h>
#include <vgpu/raster.h>
#include <vgpu/device.h>
#include <vgpu/memory.h>
#include <vgpu/vm.h>

#include <array>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace vgpu::ctx {

// A compiled stage bound to its uniform storage: the frontend's shader, the VM
// program, one flat word buffer per UniformConstant variable, and the table
// that keeps the gl_* leaves in step with the GL state.
struct StageInstance {
  std::shared_ptr<const frontend::Shader> shader;
  std::shared_ptr<const vm::Program> program;
  // The same module loaded without load forwarding (vm::LoadOptions::forwardLoads), for the
  // batches a debugger hooks: its writes to variables (set var) reach the loads after them.
  // Loaded by the first debugged draw (debuggable()).
  std::shared_ptr<const vm::Program> debugProgram;
  const std::shared_ptr<const vm::Program>& debuggable() {
    if (!debugProgram && shader) {
      vm::LoadOptions o;
      o.validate = false;  // as `program`, loaded from the same validated module
      o.forwardLoads = false;
      vm::LoadResult r = vm::Program::load(shader->spirv, o);
      debugProgram = r.ok() ? r.program : program;
    }
    return debugProgram ? debugProgram : program;
  }
  std::string generatedSource;  // fixed-function stages: the GLSL builtins wrote
  struct UniformVar {
    int var = -1;          // index into program->variables()
    uint32_t id = 0;       // SPIR-V id (frontend::Uniform::variableId)
    std::vector<uint32_t> words;
  };
  std::vector<UniformVar> uniforms;
  std::unordered_map<uint32_t, size_t> uniformById;  // SPIR-V id -> index into uniforms
  builtins::BuiltinUniformTable builtinTable;
  uint64_t builtinsFor = 0;  // the GLState generation the table last wrote

  uint32_t* storage(uint32_t id) {
    auto it = uniformById.find(id);
    return it == uniformById.end() ? nullptr : uniforms[it->second].words.data();
  }
};

// Builds an instance; on failure returns null with the reason.
std::unique_ptr<StageInstance> makeStageInstance(std::shared_ptr<const frontend::Shader> shader,
                                                 std::string* error);

struct ShaderObject {
  GLenum type = 0;
  std::vector<std::string> strings;
  bool compiled = false;
  bool deletePending = false;
  std::string log;
  std::shared_ptr<const frontend::Shader> shader;
};

// One GL uniform location: an element of a leaf, in each stage that has it.
struct UniformSlot {
  std::string name;  // the leaf's GL name
  frontend::Type type;
  int element = 0;
  int arraySize = 1;
  struct Target {
    int stage;        // 0 vertex, 1 fragment
    uint32_t id;      // SPIR-V variable id in that stage
    uint32_t offset;  // scalar offset of this element
  };
  std::vector<Target> targets;
};

struct ActiveVariable {
  std::string name;
  GLenum type = 0;
  GLint size = 1;
  GLint location = -1;
};

struct ProgramObject {
  std::vector<GLuint> attached;
  std::map<std::string, GLuint> boundAttribs;
  bool linked = false, validated = false, deletePending = false;
  std::string log;
  // Link results. A null stage is supplied by the fixed function at draw time.
  std::unique_ptr<StageInstance> stage[2];
  std::vector<UniformSlot> slots;  // index == location
  std::map<std::string, int> locationByName;
  std::vector<ActiveVariable> activeUniforms, activeAttribs;
  std::map<std::string, int> attribLocation;
};

struct AttribArray {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  bool normalized = false;
  GLsizei stride = 0;
  const void* pointer = nullptr;
  GLuint buffer = 0;
};

struct TextureUnitBinding {
  GLuint tex1D = 0, tex2D = 0, tex3D = 0, texCube = 0;
};

GLenum glTypeOf(const frontend::Type& t);

struct DrawInputs;

// The debugger's probe into one draw: which invocation to watch or hook, and what happened to it.
// Filled from raster's worker threads under `mutex`.
struct DebugProbe {
  DebugTarget target;
  vm::DebugHook* hook = nullptr;   // non-null: run the target's batch under it
  int hookVertexBatch = -1;        // vertex target: the batch (of vm::kLanes) that holds it
  int vertexSlot = -1;             // vertex target: its index among the shaded vertices
  DebugObserver* observer = nullptr;  // pixel target: records the primitive's vertices (beginPrimitiveVertex)
  raster::PrimitiveSource primitive;  // pixel target: the primitive of the shaded fragment
  std::mutex mutex;
  DebugOutcome outcome;
};

// One vertex of glBegin/glEnd (or of an array draw compiled into a display list): every
// attribute GL 2.1 gives a vertex, as floats.
struct ImmediateVertex {
  std::array<float, 4> position{0, 0, 0, 1};
  std::array<float, 4> color{1, 1, 1, 1};
  std::array<float, 4> secondaryColor{0, 0, 0, 1};
  std::array<float, 4> normal{0, 0, 1, 0};
  std::array<std::array<float, 4>, builtins::kMaxTextureUnits> texCoord{};
  std::array<float, 4> fogCoord{0, 0, 0, 1};
  std::array<std::array<float, 4>, 16> generic{};
  bool edgeFlag = true;
};

// Which attributes of an ImmediateVertex an array supplied (the others take the current
// values when the vertices are drawn).
enum ImmediateAttrib : uint32_t {
  kImmPosition = 1u << 0, kImmColor = 1u << 1, kImmSecondary = 1u << 2, kImmNormal = 1u << 3,
  kImmFog = 1u << 4, kImmEdge = 1u << 5, kImmTexCoord0 = 1u << 6,  // + unit
  kImmGeneric0 = 1u << 14,                                          // + index (0..15 -> bits 14..29)
};

// GL_PACK_* / GL_UNPACK_* (glPixelStore).
struct PixelStoreState {
  GLint alignment = 4, rowLength = 0, imageHeight = 0, skipPixels = 0, skipRows = 0, skipImages = 0;
  bool swapBytes = false, lsbFirst = false;
};

// Framebuffer objects (GL_ARB_framebuffer_object; framebuffer_objects.cpp). An attachment point
// names a renderbuffer or one image of a texture.
struct FramebufferAttachment {
  GLenum type = GL_NONE;  // GL_NONE, GL_RENDERBUFFER or GL_TEXTURE
  GLuint name = 0;
  GLint level = 0;
  GLenum imageTarget = 0;  // textures: GL_TEXTURE_1D, _2D, _3D or a cube map face
  GLint layer = 0;         // 3D textures: the z slice
};

struct FramebufferObject {
  std::array<FramebufferAttachment, raster::kMaxColorAttachments> color;
  FramebufferAttachment depth, stencil;
  std::array<GLenum, raster::kMaxColorAttachments> drawBuffers = [] {
    std::array<GLenum, raster::kMaxColorAttachments> b;
    b.fill(GL_NONE);
    b[0] = GL_COLOR_ATTACHMENT0;
    return b;
  }();
  GLenum readBuffer = GL_COLOR_ATTACHMENT0;
};

// A renderbuffer's image: texels as a texture level keeps them (RGBA floats quantised to the
// internal format, depth in the first of four) and stencil indices beside them.
struct RenderbufferObject {
  GLsizei width = 0, height = 0;
  GLenum internalFormat = GL_RGBA;
  builtins::InternalFormat format;  // base GL_STENCIL_INDEX for GL_STENCIL_INDEX*
  bool hasDepth = false, hasStencil = false;
  int samples = 0;  // 0, or raster::kMaxSamples: texels and stencil then hold one plane per sample
  std::vector<float> texels;
  std::vector<uint8_t> stencil;
};

struct DisplayList;
struct AttribSnapshot;
struct ClientAttribSnapshot;
struct StateValue;  // one glGet value (queries.cpp)

// GL_CURRENT_RASTER_* (GL 2.1 section 2.13).
struct RasterPosState {
  std::array<float, 4> window{0, 0, 0, 1};
  bool valid = true;
  float distance = 0;
  std::array<float, 4> color{1, 1, 1, 1}, secondaryColor{0, 0, 0, 1};
  std::array<std::array<float, 4>, builtins::kMaxTextureUnits> texCoord = [] {
    std::array<std::array<float, 4>, builtins::kMaxTextureUnits> t{};
    for (auto& c : t) c = {0, 0, 0, 1};
    return t;
  }();
};

// GL_RED_SCALE ... GL_DEPTH_BIAS, GL_INDEX_SHIFT/OFFSET, GL_MAP_COLOR/STENCIL, GL_ZOOM_X/Y.
struct PixelTransferState {
  std::array<float, 4> scale{1, 1, 1, 1}, bias{0, 0, 0, 0};
  float depthScale = 1, depthBias = 0;
  GLint indexShift = 0, indexOffset = 0;
  bool mapColor = false, mapStencil = false;
  float zoomX = 1, zoomY = 1;
};
// One evaluator map (glMap1/glMap2, GL 2.1 section 5.1): its order(s), domain and control
// points, k components each, u-major (point (i, j) of a 2D map at (i * vorder + j) * k).
struct EvalMap {
  int uorder = 1, vorder = 1;
  float u1 = 0, u2 = 1, v1 = 0, v2 = 1;
  std::vector<float> points;
};
// glMapGrid1/glMapGrid2: segments and domain of each grid (GL_MAP1_GRID_*, GL_MAP2_GRID_*).
struct EvalGrid {
  GLint un = 1, vn = 1;
  float u1 = 0, u2 = 1, v1 = 0, v2 = 1;
};
// The ten pixel maps of glPixelMap (GL 2.1 section 3.6.3), in the order of their enums
// (GL_PIXEL_MAP_I_TO_I ... GL_PIXEL_MAP_A_TO_A); each starts as one entry of 0.
struct PixelMaps {
  static constexpr int kMaxSize = 256;  // GL_MAX_PIXEL_MAP_TABLE
  std::array<std::vector<float>, 10> maps = [] {
    std::array<std::vector<float>, 10> m;
    for (auto& v : m) v.assign(1, 0.0f);
    return m;
  }();
  const std::vector<float>& of(GLenum map) const { return maps[size_t(map - GL_PIXEL_MAP_I_TO_I)]; }
};

using ListCommand = std::function<void(class Context&)>;

// The prologue of a GL command that display lists compile (GL 2.1 section 5.4): while a list
// is compiled it is recorded (and executed from the record in GL_COMPILE_AND_EXECUTE); executed between
// glBegin and glEnd it is GL_INVALID_OPERATION. Arguments are captured by value.
#define VGPU_COMPILED(call)                                            \
  do {                                                                 \
    if (listSave([=](Context& c_) { c_.call; })) return;               \
    if (inBegin_) return record(GL_INVALID_OPERATION);                 \
  } while (0)
// The same for the commands GL allows between glBegin and glEnd (vertex attributes).
#define VGPU_COMPILED_IN_BEGIN(call)                                   \
  do {                                                                 \
    if (listSave([=](Context& c_) { c_.call; })) return;               \
  } while (0)
// A command that is executed immediately even while a list is compiled; an error between
// glBegin and glEnd.
#define VGPU_NOT_IN_BEGIN(...)                                         \
  do {                                                                 \
    if (inBegin_) {                                                    \
      record(GL_INVALID_OPERATION);                                    \
      return __VA_ARGS__;                                              \
    }                                                                  \
  } while (0)

// What the contexts of a share group have in common (OSMesaCreateContext's sharelist; GL 2.1
// appendix D): the texture, buffer, display list, shader and program, and renderbuffer objects
// and their names (framebuffer objects, query objects and the default textures stay per
// context), the memory they hold, and the mutex every GL call of the library into a context of
// the group holds (contexts of one group in several threads run their calls one at a time;
// unshared contexts do not wait for each other).
struct SharedObjects {
  std::recursive_mutex mutex;
  std::vector<class Context*> members;
  MemoryReservation memory;  // held by the buffers, textures and renderbuffers
  GLuint nextName = 1;       // textures, buffers, shaders and programs
  std::map<GLuint, ShaderObject> shaders;
  std::map<GLuint, ProgramObject> programs;
  std::map<GLuint, std::vector<uint8_t>> buffers;
  struct BufferState {
    GLenum usage = GL_STATIC_DRAW;
    GLenum mapAccess = 0;  // 0: not mapped
  };
  std::map<GLuint, BufferState> bufferState;
  std::map<GLuint, std::unique_ptr<builtins::Texture>> textures;
  // A texture deleted while another context binds or attaches it lives on under a name of its
  // own, from kHiddenNames up (no glGen* gives those), until no context uses it; its old name
  // is free. The map gives the name the program knew it by (what the binding queries report).
  static constexpr GLuint kHiddenNames = 0x80000000u;
  GLuint nextHiddenName = kHiddenNames;
  std::map<GLuint, GLuint> hiddenTextures;
  // The same for a buffer another context binds or names in a vertex array (its own or a
  // pushed one), and a renderbuffer another context binds or attaches (share_group.cpp).
  std::map<GLuint, GLuint> hiddenBuffers;
  GLuint nextHiddenRenderbufferName = kHiddenNames;
  std::map<GLuint, GLuint> hiddenRenderbuffers;
  std::map<GLuint, std::shared_ptr<DisplayList>> lists;
  std::map<GLuint, RenderbufferObject> renderbuffers;
  std::set<GLuint> renderbufferNames;  // generated, not yet deleted
  GLuint nextRenderbufferName = 1;
  uint64_t renderbufferBytes = 0;
};

class Context final : public GLApi {
 public:
  explicit Context(const ContextOptions& options);
  ~Context() override;

  std::string deviceName() const override { return "vgpu"; }
  // The mutex of the context's share group, which the GL library holds during each call.
  std::recursive_mutex& objectsMutex() { return shared_->mutex; }
  // Whether `other`'s objects are this context's (one share group).
  bool sharesObjectsWith(const Context& other) const { return shared_ == other.shared_; }
  const std::shared_ptr<SharedObjects>& shareGroup() const { return shared_; }
  void createFramebuffer(int width, int height, bool floatColor) override;
  std::vector<std::string> takeDeviceMessages() override;

  GLenum GetError() override;
  void GetIntegerv(GLenum pname, GLint* data) override;
  void GetFloatv(GLenum pname, GLfloat* data) override;
  std::string GetString(GLenum name) override;
  GLboolean IsEnabled(GLenum cap) override;
  void Finish() override {}

  GLuint CreateShader(GLenum type) override;
  void ShaderSource(GLuint shader, const std::vector<std::string>& strings) override;
  void CompileShader(GLuint shader) override;
  void GetShaderiv(GLuint shader, GLenum pname, GLint* params) override;
  std::string GetShaderInfoLog(GLuint shader) override;
  void DeleteShader(GLuint shader) override;
  GLuint CreateProgram() override;
  void AttachShader(GLuint program, GLuint shader) override;
  void DetachShader(GLuint program, GLuint shader) override;
  void BindAttribLocation(GLuint program, GLuint index, const std::string& name) override;
  void LinkProgram(GLuint program) override;
  void ValidateProgram(GLuint program) override;
  void GetProgramiv(GLuint program, GLenum pname, GLint* params) override;
  std::string GetProgramInfoLog(GLuint program) override;
  void UseProgram(GLuint program) override;
  void DeleteProgram(GLuint program) override;
  GLint GetUniformLocation(GLuint program, const std::string& name) override;
  GLint GetAttribLocation(GLuint program, const std::string& name) override;
  void GetActiveUniform(GLuint program, GLuint index, GLint* size, GLenum* type, std::string* name) override;
  void GetActiveAttrib(GLuint program, GLuint index, GLint* size, GLenum* type, std::string* name) override;
  void Uniformfv(GLint location, int components, GLsizei count, const GLfloat* v) override;
  void Uniformiv(GLint location, int components, GLsizei count, const GLint* v) override;
  void Uniformuiv(GLint location, int components, GLsizei count, const GLuint* v) override;
  void UniformMatrixfv(GLint location, int columns, int rows, GLsizei count, GLboolean transpose,
                       const GLfloat* v) override;

  GLuint GenBuffer() override;
  void BindBuffer(GLenum target, GLuint buffer) override;
  void BufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) override;
  void BufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) override;
  void DeleteBuffer(GLuint buffer) override;
  void VertexAttribPointer(GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride,
                           const void* pointer) override;
  void EnableVertexAttribArray(GLuint index) override;
  void DisableVertexAttribArray(GLuint index) override;
  void VertexAttrib4fv(GLuint index, const GLfloat* v) override;
  void LegacyArrayPointer(GLenum array, GLint size, GLenum type, GLsizei stride, const void* pointer) override;
  void EnableClientState(GLenum array) override;
  void DisableClientState(GLenum array) override;
  void ClientActiveTexture(GLenum texture) override;
  void Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override {
    VGPU_COMPILED_IN_BEGIN(Color4f(r, g, b, a));
    ff_.Color4f(r, g, b, a);
  }
  void SecondaryColor3f(GLfloat r, GLfloat g, GLfloat b) override {
    VGPU_COMPILED_IN_BEGIN(SecondaryColor3f(r, g, b));
    ff_.SecondaryColor3f(r, g, b);
  }
  void Normal3f(GLfloat x, GLfloat y, GLfloat z) override {
    VGPU_COMPILED_IN_BEGIN(Normal3f(x, y, z));
    ff_.Normal3f(x, y, z);
  }
  void MultiTexCoord4f(GLenum texture, GLfloat s, GLfloat t, GLfloat r, GLfloat q) override {
    VGPU_COMPILED_IN_BEGIN(MultiTexCoord4f(texture, s, t, r, q));
    record(ff_.MultiTexCoord4f(texture, s, t, r, q));
  }
  void FogCoordf(GLfloat f) override {
    VGPU_COMPILED_IN_BEGIN(FogCoordf(f));
    ff_.FogCoordf(f);
  }
  void DrawArrays(GLenum mode, GLint first, GLsizei count) override;
  void DrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) override;

  void Enable(GLenum cap) override {
    VGPU_COMPILED(Enable(cap));
    setEnabled(cap, true);
  }
  void Disable(GLenum cap) override {
    VGPU_COMPILED(Disable(cap));
    setEnabled(cap, false);
  }
  void Viewport(GLint x, GLint y, GLsizei w, GLsizei h) override;
  void Scissor(GLint x, GLint y, GLsizei w, GLsizei h) override;
  void DepthRange(GLdouble n, GLdouble f) override;
  void DepthFunc(GLenum func) override;
  void DepthMask(GLboolean flag) override {
    VGPU_COMPILED(DepthMask(flag));
    draw_.depthWrite = flag != 0;
  }
  void ColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) override;
  void StencilFunc(GLenum func, GLint ref, GLuint mask) override;
  void StencilOp(GLenum sfail, GLenum dpfail, GLenum dppass) override;
  void StencilMask(GLuint mask) override;
  void ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override {
    VGPU_COMPILED(ClearColor(r, g, b, a));
    clearColor_ = {r, g, b, a};
  }
  void ClearDepth(GLdouble d) override {
    VGPU_COMPILED(ClearDepth(d));
    clearDepth_ = d < 0 ? 0 : d > 1 ? 1 : d;
  }
  void ClearStencil(GLint s) override {
    VGPU_COMPILED(ClearStencil(s));
    clearStencil_ = s;
  }
  void Clear(GLbitfield mask) override;
  void BlendFuncSeparate(GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha, GLenum dstAlpha) override;
  void BlendEquationSeparate(GLenum modeRGB, GLenum modeAlpha) override;
  void BlendColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override;
  void LogicOp(GLenum op) override;
  void AlphaFunc(GLenum func, GLfloat ref) override {
    VGPU_COMPILED(AlphaFunc(func, ref));
    record(ff_.AlphaFunc(func, ref));
  }
  void CullFace(GLenum mode) override;
  void FrontFace(GLenum mode) override;
  void PolygonMode(GLenum face, GLenum mode) override;
  // The one colour buffer is the front and the back buffer (as for Mesa's OSMesa contexts):
  // GL_NONE writes no colour; right and auxiliary buffers do not exist.
  void DrawBuffer(GLenum buffer);
  void ReadBuffer(GLenum buffer);
  void PolygonOffset(GLfloat factor, GLfloat units) override;
  void SampleCoverage(GLfloat value, GLboolean invert);
  void PointSize(GLfloat size) override;
  void LineWidth(GLfloat width) override;
  void ShadeModel(GLenum mode) override {
    VGPU_COMPILED(ShadeModel(mode));
    record(ff_.ShadeModel(mode));
  }
  void ProvokingVertex(GLenum mode) override;
  void Hint(GLenum target, GLenum mode) override;
  void ClipPlane(GLenum plane, const GLdouble* equation) override;

  void MatrixMode(GLenum mode) override {
    VGPU_COMPILED(MatrixMode(mode));
    record(ff_.MatrixMode(mode));
  }
  void LoadIdentity() override {
    VGPU_COMPILED(LoadIdentity());
    record(ff_.LoadIdentity());
  }
  void LoadMatrixf(const GLfloat* m) override;
  void MultMatrixf(const GLfloat* m) override;
  void Translatef(GLfloat x, GLfloat y, GLfloat z) override {
    VGPU_COMPILED(Translatef(x, y, z));
    record(ff_.Translatef(x, y, z));
  }
  void Rotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) override {
    VGPU_COMPILED(Rotatef(a, x, y, z));
    record(ff_.Rotatef(a, x, y, z));
  }
  void Scalef(GLfloat x, GLfloat y, GLfloat z) override {
    VGPU_COMPILED(Scalef(x, y, z));
    record(ff_.Scalef(x, y, z));
  }
  void Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) override {
    VGPU_COMPILED(Ortho(l, r, b, t, n, f));
    record(ff_.Ortho(l, r, b, t, n, f));
  }
  void Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) override {
    VGPU_COMPILED(Frustum(l, r, b, t, n, f));
    record(ff_.Frustum(l, r, b, t, n, f));
  }
  void PushMatrix() override {
    VGPU_COMPILED(PushMatrix());
    record(ff_.PushMatrix());
  }
  void PopMatrix() override {
    VGPU_COMPILED(PopMatrix());
    record(ff_.PopMatrix());
  }
  void Lightfv(GLenum light, GLenum pname, const GLfloat* p) override;
  void LightModelfv(GLenum pname, const GLfloat* p) override;
  void Materialfv(GLenum face, GLenum pname, const GLfloat* p) override;
  void ColorMaterial(GLenum face, GLenum mode) override {
    VGPU_COMPILED(ColorMaterial(face, mode));
    record(ff_.ColorMaterial(face, mode));
  }
  void Fogfv(GLenum pname, const GLfloat* p) override;
  void TexEnvfv(GLenum target, GLenum pname, const GLfloat* p) override;
  void TexGenfv(GLenum coord, GLenum pname, const GLfloat* p) override;
  void PointParameterfv(GLenum pname, const GLfloat* p) override;

  GLuint GenTexture() override;
  void DeleteTexture(GLuint texture) override;
  void ActiveTexture(GLenum unit) override;
  void BindTexture(GLenum target, GLuint texture) override;
  void TexImage(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth,
                GLint border, GLenum format, GLenum type, const void* pixels) override;
  void TexParameteri(GLenum target, GLenum pname, GLint param) override;
  void TexParameterfv(GLenum target, GLenum pname, const GLfloat* params) override;
  void GenerateMipmap(GLenum target) override;

  void ReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* data) override;

  // Pixel rectangles (pixels.cpp): the raster position, glBitmap, glDrawPixels, glCopyPixels
  // and glReadPixels with the pixel-store and pixel-transfer state.
  void RasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
  void WindowPos3f(GLfloat x, GLfloat y, GLfloat z);
  void Bitmap(GLsizei w, GLsizei h, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove, const GLubyte* bitmap);
  void DrawPixels(GLsizei w, GLsizei h, GLenum format, GLenum type, const void* pixels);
  void CopyPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum type);
  void PixelTransferf(GLenum pname, GLfloat value);
  void PixelZoom(GLfloat xfactor, GLfloat yfactor);
  // glPixelMap / glGetPixelMap (pixels.cpp): `values` as floats (the colour maps' entries in
  // [0,1], the index maps' as given); the GL layer converts the integer variants.
  void PixelMapfv(GLenum map, GLsizei size, const GLfloat* values);
  // The same with `values` in client memory whatever buffer is bound (the GL layer's converted
  // glPixelMapuiv/usv entries).
  void PixelMapValues(GLenum map, GLsizei size, const GLfloat* values);
  // The map's entries (null: the map is not one of the ten, GL_INVALID_ENUM recorded).
  const std::vector<float>* pixelMap(GLenum map);

  // Evaluators (evaluators.cpp, GL 2.1 section 5.1). glMap1/glMap2 take float or double
  // control points (exactly one of `f` and `d` is used; both null: GL_INVALID_VALUE).
  void Map1(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLfloat* f, const GLdouble* d);
  void Map2(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1, GLdouble v2,
            GLint vstride, GLint vorder, const GLfloat* f, const GLdouble* d);
  void EvalCoord1f(GLfloat u);
  void EvalCoord2f(GLfloat u, GLfloat v);
  void MapGrid1f(GLint un, GLfloat u1, GLfloat u2);
  void MapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2);
  void EvalMesh1(GLenum mode, GLint i1, GLint i2);
  void EvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2);
  void EvalPoint1(GLint i);
  void EvalPoint2(GLint i, GLint j);
  // glGetMap{f,d,i}v: GL_COEFF, GL_ORDER or GL_DOMAIN of a map, as doubles (`count` of them).
  bool getMap(GLenum target, GLenum query, std::vector<double>* values);
  static constexpr int kMaxEvalOrder = 30;  // GL_MAX_EVAL_ORDER, as Mesa's
  const RasterPosState& rasterPos() const { return rasterPos_; }

  // The accumulation buffer (accum.cpp); glClear's GL_ACCUM_BUFFER_BIT clears it.
  void Accum(GLenum op, GLfloat value);
  void ClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat a);

  // The glGet family over the GL 2.1 state tables (queries.cpp), with GL's conversions between
  // booleans, integers (colours mapped to the full integer range) and floats.
  void GetBooleanv(GLenum pname, GLboolean* data);
  void GetDoublev(GLenum pname, GLdouble* data);
  void GetPointerv(GLenum pname, void** data);
  void GetLightfv(GLenum light, GLenum pname, GLfloat* data);
  void GetLightiv(GLenum light, GLenum pname, GLint* data);
  void GetMaterialfv(GLenum face, GLenum pname, GLfloat* data);
  void GetMaterialiv(GLenum face, GLenum pname, GLint* data);
  void GetTexEnvfv(GLenum target, GLenum pname, GLfloat* data);
  void GetTexEnviv(GLenum target, GLenum pname, GLint* data);
  void GetTexGendv(GLenum coord, GLenum pname, GLdouble* data);
  void GetTexGenfv(GLenum coord, GLenum pname, GLfloat* data);
  void GetTexGeniv(GLenum coord, GLenum pname, GLint* data);
  void GetTexParameterfv(GLenum target, GLenum pname, GLfloat* data);
  void GetTexParameteriv(GLenum target, GLenum pname, GLint* data);
  void GetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* data);
  void GetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* data);
  void GetClipPlane(GLenum plane, GLdouble* equation);
  void GetVertexAttribdv(GLuint index, GLenum pname, GLdouble* data);
  void GetVertexAttribfv(GLuint index, GLenum pname, GLfloat* data);
  void GetVertexAttribiv(GLuint index, GLenum pname, GLint* data);
  void GetVertexAttribPointerv(GLuint index, GLenum pname, void** pointer);

  // --- GL 2.1 compatibility beyond GLApi (what the GL library's entry points reach) ---
  // Immediate mode and array draws (immediate.cpp). Vertex4f emits a vertex with the current
  // attributes between Begin and End (and is ignored outside, as GL leaves it undefined).
  void Begin(GLenum mode);
  void End();
  void Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
  void EdgeFlag(GLboolean flag);
  void ArrayElement(GLint i);
  void Rectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2);
  void DrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type, const void* indices);
  void MultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei drawcount);
  void MultiDrawElements(GLenum mode, const GLsizei* count, GLenum type, const void* const* indices,
                         GLsizei drawcount);
  void InterleavedArrays(GLenum format, GLsizei stride, const void* pointer);
  bool insideBeginEnd() const { return inBegin_; }
  bool currentEdgeFlag() const { return edgeFlag_; }

  // Display lists (display_list.cpp).
  void NewList(GLuint list, GLenum mode);
  void EndList();
  void CallList(GLuint list);
  void CallLists(GLsizei n, GLenum type, const void* lists);
  void ListBase(GLuint base);
  GLuint GenLists(GLsizei range);
  void DeleteLists(GLuint list, GLsizei range);
  GLboolean IsList(GLuint list);
  static constexpr int kMaxListNesting = 64;  // GL_MAX_LIST_NESTING
  // Commands one outermost glCallList may run: a list that calls itself twice would run 2^64.
  static constexpr uint64_t kMaxListCommands = uint64_t(1) << 24;

  // Objects: what they are and hold (objects.cpp). A mapped buffer cannot be respecified or
  // drawn from until unmapped (GL_INVALID_OPERATION).
  GLboolean IsBuffer(GLuint buffer);
  GLboolean IsTexture(GLuint texture);
  GLboolean IsProgram(GLuint program);
  GLboolean IsShader(GLuint shader);
  void GetShaderSource(GLuint shader, GLsizei bufSize, GLsizei* length, GLchar* source);
  void GetAttachedShaders(GLuint program, GLsizei maxCount, GLsizei* count, GLuint* shaders);
  void GetUniformfv(GLuint program, GLint location, GLfloat* params);
  void GetUniformiv(GLuint program, GLint location, GLint* params);
  void GetBufferParameteriv(GLenum target, GLenum pname, GLint* params);
  void GetBufferPointerv(GLenum target, GLenum pname, void** params);
  void GetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data);
  void* MapBuffer(GLenum target, GLenum access);
  GLboolean UnmapBuffer(GLenum target);
  bool bufferMapped(GLenum target);  // records GL_INVALID_OPERATION when it is
  // Pixel buffer objects (GL 2.1 sections 3.6 and 4.3.5, ARB_pixel_buffer_object): the memory a
  // pixel command reads `bytes` from (target GL_PIXEL_UNPACK_BUFFER) or writes them to
  // (GL_PIXEL_PACK_BUFFER), given its pointer argument. With no buffer bound to `target` (or
  // while a display list runs: its commands read what was copied at compile time) that is the
  // pointer itself; with one, the buffer's bytes from the offset the pointer holds. When the
  // range passes the buffer's end or the buffer is mapped: GL_INVALID_OPERATION recorded,
  // *failed set and null returned.
  uint8_t* pixelBufferRange(GLenum target, const void* pointer, size_t bytes, bool* failed);
  bool pixelBufferBound(GLenum target) const { return replaying_ == 0 && boundBufferName(target) != 0; }
  // The bound buffer of `target` when [offset, offset + size) lies in it and it is not mapped;
  // else null with the error recorded.
  std::vector<uint8_t>* bufferRange(GLenum target, GLintptr offset, GLsizeiptr size);

  // Texture images from client memory and from the framebuffer, and back (texture_images.cpp).
  void TexSubImage(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width,
                   GLsizei height, GLsizei depth, GLenum format, GLenum type, const void* pixels);
  void CopyTexImage(GLenum target, GLint level, GLenum internalFormat, GLint x, GLint y, GLsizei width,
                    GLsizei height, GLint border);
  void CopyTexSubImage(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLint x, GLint y,
                       GLsizei width, GLsizei height);
  void GetTexImage(GLenum target, GLint level, GLenum format, GLenum type, void* pixels);
  // Compressed texture images (GL 2.1 section 3.8.3). vgpu offers no specific compressed format
  // (GL_NUM_COMPRESSED_TEXTURE_FORMATS 0), so no format is one glCompressedTex(Sub)Image takes:
  // GL_INVALID_ENUM (GL_INVALID_OPERATION between glBegin and glEnd), compiled into display
  // lists as GL says. No image is compressed: glGetCompressedTexImage of a defined image is
  // GL_INVALID_OPERATION. The generic compressed internal formats (GL_COMPRESSED_RGB, ...) of
  // glTexImage are stored uncompressed (builtins' format table).
  void CompressedTexImage();
  void CompressedTexSubImage();
  void GetCompressedTexImage(GLenum target, GLint level, void* img);
  // The framebuffer rectangle a glCopyTex* copies: RGBA floats, or one depth value a pixel.
  std::vector<float> copySource(GLint x, GLint y, GLsizei w, GLsizei h, bool depth);

  // Two-sided stencil (GL 2.0): the separate state of front- and back-facing polygons.
  void StencilFuncSeparate(GLenum face, GLenum func, GLint ref, GLuint mask);
  void StencilOpSeparate(GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass);
  void StencilMaskSeparate(GLenum face, GLuint mask);

  // Attribute stacks (attrib_stack.cpp), 16 deep each (GL_MAX_[CLIENT_]ATTRIB_STACK_DEPTH).
  void PushAttrib(GLbitfield mask);
  void PopAttrib();
  void PushClientAttrib(GLbitfield mask);
  void PopClientAttrib();
  static constexpr int kMaxAttribStackDepth = 16;
  // glPixelStore{i,f}.
  void PixelStorei(GLenum pname, GLint param) override;
  const PixelStoreState& packState() const { return pack_; }
  const PixelStoreState& unpackState() const { return unpack_; }

  // Framebuffer objects (framebuffer_objects.cpp). Names come from glGen*; glBind* of an unused
  // name creates the object (GL_ARB_framebuffer_object allows it, as Mesa does).
  void GenFramebuffers(GLsizei n, GLuint* names);
  void DeleteFramebuffers(GLsizei n, const GLuint* names);
  void BindFramebuffer(GLenum target, GLuint name);
  GLboolean IsFramebuffer(GLuint name);
  void GenRenderbuffers(GLsizei n, GLuint* names);
  void DeleteRenderbuffers(GLsizei n, const GLuint* names);
  void BindRenderbuffer(GLenum target, GLuint name);
  GLboolean IsRenderbuffer(GLuint name);
  void RenderbufferStorageMultisample(GLenum target, GLsizei samples, GLenum internalFormat, GLsizei width,
                                      GLsizei height);
  void GetRenderbufferParameteriv(GLenum target, GLenum pname, GLint* params);
  void FramebufferRenderbuffer(GLenum target, GLenum attachment, GLenum rbTarget, GLuint renderbuffer);
  // glFramebufferTexture1D/2D/3D (dims 1, 2, 3; 0: glFramebufferTextureLayer, imageTarget unused).
  void FramebufferTexture(int dims, GLenum target, GLenum attachment, GLenum imageTarget, GLuint texture,
                          GLint level, GLint layer);
  GLenum CheckFramebufferStatus(GLenum target);
  void GetFramebufferAttachmentParameteriv(GLenum target, GLenum attachment, GLenum pname, GLint* params);
  void BlitFramebuffer(GLint sx0, GLint sy0, GLint sx1, GLint sy1, GLint dx0, GLint dy0, GLint dx1, GLint dy1,
                       GLbitfield mask, GLenum filter);
  void DrawBuffers(GLsizei n, const GLenum* buffers);
  static constexpr int kMaxRenderbufferSize = 16384;
  GLuint drawFramebufferBinding() const { return drawFbo_; }

  // Occlusion queries (occlusion.cpp): GL_SAMPLES_PASSED, counted by every draw while one is active.
  void GenQueries(GLsizei n, GLuint* ids);
  void DeleteQueries(GLsizei n, const GLuint* ids);
  GLboolean IsQuery(GLuint id);
  void BeginQuery(GLenum target, GLuint id);
  void EndQuery(GLenum target);
  void GetQueryiv(GLenum target, GLenum pname, GLint* params);
  void GetQueryObjectiv(GLuint id, GLenum pname, GLint* params);
  void GetQueryObjectuiv(GLuint id, GLenum pname, GLuint* params);
  // Adds a draw's fragments that passed the depth test to the active query.
  void countSamples(const raster::DrawStats& stats) {
    if (activeQuery_) samplesPassed_ += stats.samplesPassed;
  }

  // Colour-index state of an RGBA context (GL 2.1 tables 6.5, 6.21): kept and queried, with no
  // effect on RGBA rendering (as Mesa keeps it).
  void Indexf(GLfloat c) {
    VGPU_COMPILED_IN_BEGIN(Indexf(c));
    currentIndex_ = c;
  }
  void ClearIndex(GLfloat c) {
    VGPU_COMPILED(ClearIndex(c));
    clearIndex_ = c;
  }
  void IndexMask(GLuint mask) {
    VGPU_COMPILED(IndexMask(mask));
    indexMask_ = mask;
  }

  // Line and polygon stipple (stipple.cpp).
  void LineStipple(GLint factor, GLushort pattern);
  void PolygonStipple(const GLubyte* mask);
  void GetPolygonStipple(GLubyte* mask);

  // Selection and feedback (select_feedback.cpp): in GL_SELECT and GL_FEEDBACK draws, bitmaps
  // and pixel rectangles rasterize nothing and fill the application's buffers instead.
  GLint RenderMode(GLenum mode);
  void SelectBuffer(GLsizei size, GLuint* buffer);
  void InitNames();
  void LoadName(GLuint name);
  void PushName(GLuint name);
  void PopName();
  void FeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer);
  void PassThrough(GLfloat token);
  GLenum renderMode() const { return renderMode_; }
  static constexpr int kMaxNameStackDepth = 64;  // GL_MAX_NAME_STACK_DEPTH
  // A feedback draw's varyings: colour (4), back colour (4), texture coordinate 0 (4).
  static constexpr int kFeedbackTexCoord = 8, kFeedbackVaryings = 12;

  // --- for the debugger and tools ---
  ProgramObject* currentProgram() { return program(current_); }
  const builtins::GLState& fixedFunctionState() const { return ff_; }
  raster::Framebuffer* framebuffer() { return fb_.get(); }
  // The texture bound to `target` on `unit` (null when none or incomplete target).
  const builtins::Texture* boundTexture(int unit, GLenum target) const;
  // The name bound to `target` on `unit` (0: the default texture or no such unit).
  GLuint textureName(int unit, GLenum target) const;
  // The state draw `mode`/`count` runs with (`s`: its raster state; `p`: the current program).
  DebugDrawState debugDrawState(GLenum mode, int count, bool indexed, const raster::DrawState& s,
                                const raster::Framebuffer& target, const ProgramObject* p);

 private:
  friend bool runDraw(Context&, const DrawInputs&, StageInstance&, StageInstance&,
                      const raster::DrawState&, std::string*, DebugProbe*);
  friend bool vgpu::setDebugObserver(GLApi&, DebugObserver*, const DebugTarget&);
  void record(GLenum error) {
    if (error && !error_) error_ = error;
  }
  void setEnabled(GLenum cap, bool on);
  // The memory limit (vgpu/memory.h): the context's reservation becomes `held` bytes (what its
  // framebuffer, buffers and textures hold); past the limit records GL_OUT_OF_MEMORY with a
  // message on what needed `growth` bytes, and the caller allocates nothing.
  bool holdMemory(uint64_t held, uint64_t growth, const std::string& what);
  // The same for the share group's objects (buffers, textures, renderbuffers).
  bool holdObjectMemory(uint64_t held, uint64_t growth, const std::string& what);
  MemoryReservation& objectMemory() { return shared_->memory; }
  // A draw's working memory beyond what the context holds: a refused one is recorded likewise.
  bool reserveTransient(MemoryReservation* r, uint64_t bytes, const std::string& what);
  // The value of an enable; false when `cap` is not one.
  bool capability(GLenum cap, bool* on);
  static bool isStoredCapability(GLenum cap);
  // One GL state variable for the glGet* family (queries.cpp); false for unknown names.
  bool stateValue(GLenum pname, StateValue* out);
  template <class T>
  void getState(GLenum pname, T* data);
  template <class T>
  void getTexParameter(GLenum target, GLenum pname, T* data);
  ProgramObject* program(GLuint id);
  // Textures of the share group: whether a context other than this one binds or attaches
  // `name` (in a unit, a framebuffer object or a pushed GL_TEXTURE_BIT); renaming those uses;
  // dropping the hidden textures no context uses any more; the name a binding reports.
  bool textureUsedBy(GLuint name) const;
  void renameTexture(GLuint from, GLuint to);
  void releaseHiddenTextures();
  bool attribStackNames(GLuint texture) const;  // a pushed GL_TEXTURE_BIT binds it
  void renameInAttribStack(GLuint from, GLuint to);
  GLuint publicTextureName(GLuint name) const;
  // Buffers and renderbuffers of the share group, likewise (share_group.cpp): a deleted one
  // another context uses lives on for it under a hidden name until no context uses it.
  bool bufferUsedBy(GLuint name) const;
  bool clientStackNamesBuffer(GLuint name) const;  // a pushed client attribute names it
  void renameBufferInClientStack(GLuint from, GLuint to);
  void renameBuffer(GLuint from, GLuint to);
  // True when `buffer` was kept for another context (then it is no longer under its name).
  bool hideBufferIfUsedElsewhere(GLuint buffer);
  void releaseHiddenBuffers();
  GLuint publicBufferName(GLuint name) const;
  bool renderbufferUsedBy(GLuint name) const;
  void renameRenderbuffer(GLuint from, GLuint to);
  bool hideRenderbufferIfUsedElsewhere(GLuint renderbuffer);
  void releaseHiddenRenderbuffers();
  GLuint publicRenderbufferName(GLuint name) const;
  // Drops what no context uses any more (after a binding, array or attachment changed).
  void releaseHiddenObjects() {
    if (!shared_->hiddenBuffers.empty()) releaseHiddenBuffers();
    if (!shared_->hiddenRenderbuffers.empty()) releaseHiddenRenderbuffers();
  }
  // Whether another context of the share group has program `id` current (it is deleted only
  // when no context uses it, GL 2.1 section 2.15.2 and appendix D).
  bool programCurrentElsewhere(GLuint id) const;
  ShaderObject* shader(GLuint id);
  builtins::Texture* textureFor(GLenum target, bool* isCubeFace = nullptr);
  GLuint* bindingFor(GLenum target);
  std::vector<uint8_t>* boundBuffer(GLenum target);
  UniformSlot* slotFor(GLint location, GLsizei count);
  void writeSlot(const UniformSlot& slot, GLsizei count, int components, const uint32_t* words);
  StageInstance* fixedFunctionStage(int stage, bool userVertexShader, uint32_t texCoordsRead);
  void draw(GLenum mode, GLsizei count, const uint32_t* indices, uint32_t maxIndex, uint32_t first);
  // Display lists: records `command` into the list being compiled; true when it must not
  // also be executed now (GL_COMPILE). False when no list is being compiled.
  bool listSave(ListCommand command);
  bool recordingList() const { return compiling_ && replaying_ == 0; }
  // Draws client vertices as one primitive batch through draw().
  void drawVertices(GLenum mode, const std::vector<ImmediateVertex>& vertices);
  // The attributes the enabled arrays give vertex `index` (the mask says which).
  uint32_t fetchVertex(uint32_t index, ImmediateVertex* out);
  // The current attribute values as a vertex (position 0,0,0,1).
  ImmediateVertex currentVertex() const;
  // Completes a vertex whose `mask` attributes came from arrays with the current values.
  void fillFromCurrent(ImmediateVertex* v, uint32_t mask) const;
  // Pixel rectangles: fragments on the window rectangle [x0,x1) x [y0,y1) go through raster's
  // per-fragment operations; `fragment` gives each one's colour and depth (false: none there).
  using PixelFragment = std::function<bool(int x, int y, float rgba[4], float* depth)>;
  void drawWindowRect(float x0, float y0, float x1, float y1, const PixelFragment& fragment);
  void bitmapWith(const PixelStoreState& store, GLsizei w, GLsizei h, GLfloat xorig, GLfloat yorig, GLfloat xmove,
                  GLfloat ymove, const GLubyte* bitmap);
  void drawPixelsWith(const PixelStoreState& store, GLsizei w, GLsizei h, GLenum format, GLenum type,
                      const void* pixels);
  // Proxy textures (GL_PROXY_TEXTURE_*): only the level state of the image that would be made.
  struct ProxyLevel {
    GLint width = 0, height = 0, depth = 0;
    GLenum internalFormat = 0;
    builtins::InternalFormat format;
  };
  static bool isProxyTarget(GLenum target);
  void proxyImage(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth,
                  GLint border);
  // The pixel transfer of a client image for a texture (colour scale, bias and maps, or depth
  // scale and bias): false when it changes nothing; else `out` holds the image as tight floats
  // (RGBA, or one depth a texel) and *format / *type say so.
  bool transferTexImage(const PixelStoreState& store, GLenum* format, GLenum* type, GLsizei w, GLsizei h, GLsizei d,
                        const void* pixels, std::vector<float>* out);
  void texImageWith(const PixelStoreState& store, GLenum target, GLint level, GLint internalFormat, GLsizei width,
                    GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type, const void* pixels);
  // Draws unpacked values (RGBA, or depth / stencil in the first of each four) at the raster position.
  void drawPixelValues(GLsizei w, GLsizei h, GLenum format, std::vector<float> values);
  // Draws depth / stencil pairs (the first two of each four values) as glDrawPixels draws
  // GL_DEPTH_STENCIL: the depths with their transfer as fragments, then the stencil indices.
  void drawDepthStencil(GLsizei w, GLsizei h, std::vector<float> values);
  // Reads the framebuffer rectangle as values (RGBA, or depth / stencil first of four), clipped
  // pixels left as 0.
  std::vector<float> readValues(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format);
  // The framebuffer draws, clears and pixel rectangles write: the window's, or the surface of the
  // bound framebuffer object (built from its attachments, written back to them when it is
  // released). Null when the framebuffer object is incomplete (the caller records
  // GL_INVALID_FRAMEBUFFER_OPERATION).
  raster::Framebuffer* drawTarget();
  // The framebuffer reads come from and the colour index of the read buffer in it; null when
  // the read framebuffer object is incomplete or its read buffer is GL_NONE (format colour).
  raster::Framebuffer* readTarget(int* colorIndex, bool color);
  // Writes the surface back into the bound draw framebuffer's images (when it was drawn to) and
  // drops it: before the attachments or their images change or are read elsewhere.
  void releaseSurface();
  void flushSurface();
  FramebufferObject* framebufferObject(GLuint name);
  // A deleted renderbuffer or texture (type GL_RENDERBUFFER / GL_TEXTURE) is detached from the
  // bound framebuffers; others keep naming it and are incomplete (GL_ARB_framebuffer_object 4.4.2.3).
  void detachFromBoundFramebuffers(GLenum type, GLuint name);
  FramebufferAttachment* attachmentPoint(FramebufferObject& f, GLenum attachment);
  GLenum framebufferStatus(GLuint name);
  // The colour writes of the current draw buffers (window: glDrawBuffer, object: glDrawBuffers).
  void updateColorWrites();
  std::unique_ptr<raster::Framebuffer> buildSurface(const FramebufferObject& f, const std::array<int, raster::kMaxColorAttachments>& slots,
                                                    int count);
  void writeBackSurface(const FramebufferObject& f, const raster::Framebuffer& s,
                        const std::array<int, raster::kMaxColorAttachments>& slots, int count);
  // Alpha of the read buffer when its format has none (reads give 1): true for such buffers.
  bool readBufferLacksAlpha();
  // The error of a read from the read framebuffer: GL_INVALID_FRAMEBUFFER_OPERATION when it is
  // incomplete, GL_INVALID_OPERATION for colour with read buffer GL_NONE, else 0.
  GLenum checkReadFramebuffer(bool color);
  // GL_RED_BITS ... GL_STENCIL_BITS of the bound draw framebuffer object (draw buffer 0's colour).
  GLint framebufferBits(GLenum pname);
  // GL_SAMPLES of a framebuffer (0 for the window and for one of single-sampled images).
  int framebufferSamples(GLuint name);
  // A framebuffer object without a depth (stencil) attachment has no depth (stencil) buffer:
  // the test passes as GL says (section 4.1.5-6) and nothing is written.
  void adjustForTarget(raster::DrawState* state) const;
  // Compiles an array draw into the open display list (the arrays are read now, as GL says).
  void compileArrayDraw(GLenum mode, GLsizei count, const uint32_t* indices, uint32_t first);

  // The share group (first: the references to its objects below are bound to it).
  std::shared_ptr<SharedObjects> shared_;
  ContextOptions options_;
  DebugObserver* debugObserver_ = nullptr;
  DebugTarget debugTarget_;
  int drawCount_ = 0;
  GLenum error_ = 0;
  GLenum drawBuffer_ = GL_FRONT, readBuffer_ = GL_FRONT;
  std::vector<std::string> messages_;
  MemoryReservation memory_;  // held by fb_ (the objects' memory is the share group's)
  uint64_t framebufferBytes_ = 0;
  std::unique_ptr<raster::Framebuffer> fb_;
  std::unique_ptr<raster::Pipeline> pipeline_;
  // runDraw's per-vertex arrays, kept across draws so that their memory is reused (a draw of
  // 60,000 vertices otherwise faults in megabytes of fresh pages every time).
  struct DrawScratch {
    std::vector<uint32_t> shade, drawIndices;
    std::vector<float> vout, position, varying;
  };
  DrawScratch drawScratch_;
  raster::DrawState draw_;
  builtins::GLState ff_;
  builtins::FixedFunctionCache ffCache_;
  std::unordered_map<const frontend::Shader*, std::unique_ptr<StageInstance>> ffInstances_;
  bool vertexProgramTwoSide_ = false;
  bool cullStateFace_ = false;
  bool lineSmooth_ = false, polygonSmooth_ = false, dither_ = true;
  std::array<float, 4> clearColor_{0, 0, 0, 0};
  double clearDepth_ = 1.0;
  GLint clearStencil_ = 0;
  // glHint: perspective, point, line, polygon, fog, mipmap, derivative, compression.
  std::array<GLenum, 8> hints_ = [] {
    std::array<GLenum, 8> h;
    h.fill(GL_DONT_CARE);
    return h;
  }();
  // Capabilities kept as state whose effect vgpu does not implement (see isStoredCapability).
  std::map<GLenum, bool> storedCaps_;

  GLuint& nextName_ = shared_->nextName;
  std::map<GLuint, ShaderObject>& shaders_ = shared_->shaders;
  std::map<GLuint, ProgramObject>& programs_ = shared_->programs;
  GLuint current_ = 0;

  std::map<GLuint, std::vector<uint8_t>>& buffers_ = shared_->buffers;
  using BufferState = SharedObjects::BufferState;
  std::map<GLuint, BufferState>& bufferState_ = shared_->bufferState;
  GLuint boundBufferName(GLenum target) const;
  // The binding of a glBindBuffer target (null: not a buffer target).
  GLuint* bufferBinding(GLenum target);
  GLuint arrayBuffer_ = 0, elementBuffer_ = 0;
  // GL_PIXEL_PACK_BUFFER / GL_PIXEL_UNPACK_BUFFER (GL 2.1 sections 4.3.5, 3.6): pixel commands
  // then write to / read from the buffer at the offset their pointer holds (pixelPointer).
  GLuint pixelPackBuffer_ = 0, pixelUnpackBuffer_ = 0;
  std::array<AttribArray, 16> generic_;
  std::array<std::array<float, 4>, 16> genericCurrent_{};
  AttribArray vertexArray_, normalArray_, colorArray_, secondaryColorArray_, fogCoordArray_;
  AttribArray edgeFlagArray_, indexArray_;
  std::array<AttribArray, builtins::kMaxTextureUnits> texCoordArrays_;
  int clientActiveTexture_ = 0;
  int activeUnit_ = 0;
  PixelStoreState pack_, unpack_;

  std::map<GLuint, std::unique_ptr<builtins::Texture>>& textures_ = shared_->textures;
  std::array<TextureUnitBinding, 32> units_;
  std::map<GLenum, std::unique_ptr<builtins::Texture>> defaultTextures_;  // texture object 0 per target

  // Immediate mode.
  bool inBegin_ = false;
  GLenum beginMode_ = 0;
  std::vector<ImmediateVertex> immediate_;
  bool edgeFlag_ = true;

  // Display lists.
  std::map<GLuint, std::shared_ptr<DisplayList>>& lists_ = shared_->lists;
  std::shared_ptr<DisplayList> compiling_;  // the list between NewList and EndList
  GLuint compilingName_ = 0;
  GLenum compileMode_ = 0;
  int listNesting_ = 0;  // lists being executed (CallList inside CallList ...)
  uint64_t listCommands_ = 0;  // commands run since the outermost CallList began
  int replaying_ = 0;    // > 0: commands run from a list (or for COMPILE_AND_EXECUTE) are not recorded
  GLuint listBase_ = 0;

  std::map<GLenum, std::array<ProxyLevel, builtins::kMaxTextureLevels>> proxies_;

  // Framebuffer objects.
  std::map<GLuint, FramebufferObject> framebuffers_;
  std::map<GLuint, RenderbufferObject>& renderbuffers_ = shared_->renderbuffers;
  std::set<GLuint> framebufferNames_;  // generated, not yet deleted
  std::set<GLuint>& renderbufferNames_ = shared_->renderbufferNames;
  GLuint drawFbo_ = 0, readFbo_ = 0, renderbuffer_ = 0;
  GLuint nextFramebufferName_ = 1;
  GLuint& nextRenderbufferName_ = shared_->nextRenderbufferName;
  std::unique_ptr<raster::Framebuffer> surface_;  // of drawFbo_, when built
  std::unique_ptr<raster::Framebuffer> readSurface_;  // of readFbo_ when it is not the draw one
  std::array<int, raster::kMaxColorAttachments> surfaceSlots_{};  // colour attachment of each surface colour
  int surfaceCount_ = 0;
  bool surfaceDirty_ = false;
  uint64_t& renderbufferBytes_ = shared_->renderbufferBytes;

  // The accumulation buffer (empty until used).
  std::vector<float> accum_;
  std::array<float, 4> accumClear_{0, 0, 0, 0};
  void clearAccumBuffer();

  // Pixel rectangles.
  RasterPosState rasterPos_;
  PixelTransferState transfer_;
  PixelMaps pixelMaps_;

  // Evaluators: the maps of each target (index target - GL_MAP1_COLOR_4 / GL_MAP2_COLOR_4) and
  // the grids. The enables are stored capabilities (storedCaps_).
  std::array<EvalMap, 9> map1_, map2_;
  EvalGrid grid1_, grid2_;
  void initEvaluators();
  // Executes a glMap1/glMap2 whose arguments were checked when it was called (`argError`: the
  // error they give, 0 if none; `points`: the control points, compact).
  void setMap(int dims, GLenum target, float u1, float u2, GLint uorder, float v1, float v2, GLint vorder,
              GLenum argError, const std::vector<float>& points);
  bool enabledCap(GLenum cap) const {
    auto it = storedCaps_.find(cap);
    return it != storedCaps_.end() && it->second;
  }
  // The vertex EvalCoord1/EvalCoord2 makes at domain point (u, v) of the enabled maps of `dims`,
  // false when no vertex map is enabled (then no vertex is made).
  bool evaluate(int dims, float u, float v, ImmediateVertex* out) const;

  float currentIndex_ = 1, clearIndex_ = 0;
  GLuint indexMask_ = ~0u;

  // A 32 x 32 stipple bitmap from client memory into rows (bit x of row y).
  static bool unpackStipple(const PixelStoreState& store, const GLubyte* mask, std::array<uint32_t, 32>* rows);

  // Selection and feedback.
  friend class RenderModeSink;
  GLenum renderMode_ = GL_RENDER;
  struct SelectState {
    GLuint* buffer = nullptr;
    GLsizei size = 0;
    bool bufferSet = false;  // glSelectBuffer was called
    uint64_t count = 0;      // words of hit records, written or not
    GLint hits = 0;
    bool hitFlag = false;
    double minZ = 1.0, maxZ = 0.0;
    std::vector<GLuint> names;
  } select_;
  struct FeedbackState {
    GLfloat* buffer = nullptr;
    GLsizei size = 0;
    GLenum type = GL_2D;
    bool bufferSet = false;
    uint64_t count = 0;  // values, written or not
  } feedback_;
  void selectHit(double z);
  void selectWord(GLuint v);
  void writeHitRecord();
  void feedbackToken(float v);
  void feedbackVertex(const float window[4], const float color[4], const float texCoord[4]);
  // The primitives of a draw in selection or feedback mode.
  void feedbackDraw(const raster::DrawState& state, GLenum mode, const raster::Vertices& vertices,
                    const uint32_t* indices, GLsizei count);
  // A bitmap or pixel rectangle outside GL_RENDER: a hit-free no-op in selection, its token and
  // the raster position in feedback (when valid). False in GL_RENDER (draw it).
  bool rasterPositionOnly(GLenum feedbackToken);

  // Occlusion queries: the result of each query object (a name glBeginQuery has used).
  struct QueryObject {
    uint64_t result = 0;
  };
  std::map<GLuint, QueryObject> queries_;
  std::set<GLuint> queryNames_;  // generated or used, not yet deleted
  GLuint nextQueryName_ = 1, activeQuery_ = 0;
  uint64_t samplesPassed_ = 0;  // of the active query
  // GL_QUERY_RESULT / GL_QUERY_RESULT_AVAILABLE of query `id`; false with the error recorded.
  bool queryResult(GLuint id, GLenum pname, uint64_t* value);

  // Attribute stacks.
  std::vector<std::shared_ptr<AttribSnapshot>> attribStack_;
  std::vector<std::shared_ptr<ClientAttribSnapshot>> clientAttribStack_;
};

}  // namespace vgpu::ctx
