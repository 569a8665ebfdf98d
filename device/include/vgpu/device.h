// vgpu device: the GL 2.1-shaped device API (GLApi), vgpu's own implementation of it
// (Context: frontend + VM + raster + builtins), the Mesa device (EGL, surfaceless) and the
// debugger's view of a draw on vgpu's device.
//
// GLApi is the one interface both devices implement. Its methods mirror the
// GL 2.1 compatibility entry points one to one (same argument meaning, same
// enum values as <GL/gl.h>), so the shader_test interpreter is written once
// and a Mesa device is a thin forwarder.
//
// Errors follow GL: a bad call records a GL error (GetError) and does nothing; compile and link
// errors are in the info logs; what a draw could not do (the instruction budget ran out, with
// the shader's file:line) is a device message (takeDeviceMessages). Nothing is thrown.
#pragma once

#include <vgpu/frontend.h>
#include <vgpu/types.h>
#include <vgpu/vm.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vgpu {

class GLApi {
 public:
  virtual ~GLApi() = default;

  // --- device ---------------------------------------------------------------
  virtual std::string deviceName() const = 0;  // "vgpu", "mesa: llvmpipe (LLVM 15...)"
  // (Re)creates the window-sized default framebuffer: RGBA8 colour, 24-bit depth, 8-bit stencil
  // (what piglit's window has). floatColor selects an RGBA32F colour buffer instead.
  virtual void createFramebuffer(int width, int height, bool floatColor = false) = 0;
  // Messages the device has for the user beyond GL errors (a draw stopped by the instruction
  // budget, with the shader's file:line), cleared by the call. Empty when there are none.
  virtual std::vector<std::string> takeDeviceMessages() { return {}; }

  // --- queries --------------------------------------------------------------
  virtual GLenum GetError() = 0;
  virtual void GetIntegerv(GLenum pname, GLint* data) = 0;
  virtual void GetFloatv(GLenum pname, GLfloat* data) = 0;
  virtual std::string GetString(GLenum name) = 0;  // GL_VERSION, GL_SHADING_LANGUAGE_VERSION, GL_EXTENSIONS, GL_RENDERER
  virtual GLboolean IsEnabled(GLenum cap) = 0;
  virtual void Finish() = 0;

  // --- shaders and programs -------------------------------------------------
  virtual GLuint CreateShader(GLenum type) = 0;
  virtual void ShaderSource(GLuint shader, const std::vector<std::string>& strings) = 0;
  virtual void CompileShader(GLuint shader) = 0;
  virtual void GetShaderiv(GLuint shader, GLenum pname, GLint* params) = 0;
  virtual std::string GetShaderInfoLog(GLuint shader) = 0;
  virtual void DeleteShader(GLuint shader) = 0;
  virtual GLuint CreateProgram() = 0;
  virtual void AttachShader(GLuint program, GLuint shader) = 0;
  virtual void DetachShader(GLuint program, GLuint shader) = 0;
  virtual void BindAttribLocation(GLuint program, GLuint index, const std::string& name) = 0;
  virtual void LinkProgram(GLuint program) = 0;
  virtual void ValidateProgram(GLuint program) = 0;
  virtual void GetProgramiv(GLuint program, GLenum pname, GLint* params) = 0;
  virtual std::string GetProgramInfoLog(GLuint program) = 0;
  virtual void UseProgram(GLuint program) = 0;
  virtual void DeleteProgram(GLuint program) = 0;
  virtual GLint GetUniformLocation(GLuint program, const std::string& name) = 0;
  virtual GLint GetAttribLocation(GLuint program, const std::string& name) = 0;
  virtual void GetActiveUniform(GLuint program, GLuint index, GLint* size, GLenum* type, std::string* name) = 0;
  virtual void GetActiveAttrib(GLuint program, GLuint index, GLint* size, GLenum* type, std::string* name) = 0;
  // glUniform{1,2,3,4}{f,i,ui}v: `components` is the 1..4 of the entry point.
  virtual void Uniformfv(GLint location, int components, GLsizei count, const GLfloat* v) = 0;
  virtual void Uniformiv(GLint location, int components, GLsizei count, const GLint* v) = 0;
  virtual void Uniformuiv(GLint location, int components, GLsizei count, const GLuint* v) = 0;
  // glUniformMatrix{C}x{R}fv.
  virtual void UniformMatrixfv(GLint location, int columns, int rows, GLsizei count, GLboolean transpose,
                               const GLfloat* v) = 0;

  // --- vertex specification -------------------------------------------------
  virtual GLuint GenBuffer() = 0;
  virtual void BindBuffer(GLenum target, GLuint buffer) = 0;  // GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, GL_PIXEL_[UN]PACK_BUFFER
  virtual void BufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) = 0;
  virtual void BufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) = 0;
  virtual void DeleteBuffer(GLuint buffer) = 0;
  // `pointer` is an offset into the bound GL_ARRAY_BUFFER, or a client pointer when none is bound.
  virtual void VertexAttribPointer(GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride,
                                   const void* pointer) = 0;
  virtual void EnableVertexAttribArray(GLuint index) = 0;
  virtual void DisableVertexAttribArray(GLuint index) = 0;
  virtual void VertexAttrib4fv(GLuint index, const GLfloat* v) = 0;  // current generic attribute value
  // Legacy arrays (glVertexPointer ...), `array` names which: GL_VERTEX_ARRAY, GL_NORMAL_ARRAY,
  // GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY, GL_FOG_COORD_ARRAY, GL_TEXTURE_COORD_ARRAY
  // (for the unit of ClientActiveTexture).
  virtual void LegacyArrayPointer(GLenum array, GLint size, GLenum type, GLsizei stride, const void* pointer) = 0;
  virtual void EnableClientState(GLenum array) = 0;
  virtual void DisableClientState(GLenum array) = 0;
  virtual void ClientActiveTexture(GLenum texture) = 0;
  // Current legacy attribute values.
  virtual void Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) = 0;
  virtual void SecondaryColor3f(GLfloat r, GLfloat g, GLfloat b) = 0;
  virtual void Normal3f(GLfloat x, GLfloat y, GLfloat z) = 0;
  virtual void MultiTexCoord4f(GLenum texture, GLfloat s, GLfloat t, GLfloat r, GLfloat q) = 0;
  virtual void FogCoordf(GLfloat f) = 0;
  virtual void DrawArrays(GLenum mode, GLint first, GLsizei count) = 0;
  // `indices` is an offset into the bound GL_ELEMENT_ARRAY_BUFFER, or a client pointer.
  virtual void DrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) = 0;

  // --- per-fragment and rasterization state ---------------------------------
  virtual void Enable(GLenum cap) = 0;
  virtual void Disable(GLenum cap) = 0;
  virtual void Viewport(GLint x, GLint y, GLsizei w, GLsizei h) = 0;
  virtual void Scissor(GLint x, GLint y, GLsizei w, GLsizei h) = 0;
  virtual void DepthRange(GLdouble n, GLdouble f) = 0;
  virtual void DepthFunc(GLenum func) = 0;
  virtual void DepthMask(GLboolean flag) = 0;
  virtual void ColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) = 0;
  virtual void StencilFunc(GLenum func, GLint ref, GLuint mask) = 0;
  virtual void StencilOp(GLenum sfail, GLenum dpfail, GLenum dppass) = 0;
  virtual void StencilMask(GLuint mask) = 0;
  virtual void ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) = 0;
  virtual void ClearDepth(GLdouble d) = 0;
  virtual void ClearStencil(GLint s) = 0;
  virtual void Clear(GLbitfield mask) = 0;
  virtual void BlendFuncSeparate(GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha, GLenum dstAlpha) = 0;
  virtual void BlendEquationSeparate(GLenum modeRGB, GLenum modeAlpha) = 0;
  virtual void BlendColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) = 0;
  virtual void LogicOp(GLenum op) = 0;
  virtual void AlphaFunc(GLenum func, GLfloat ref) = 0;
  virtual void CullFace(GLenum mode) = 0;
  virtual void FrontFace(GLenum mode) = 0;
  virtual void PolygonMode(GLenum face, GLenum mode) = 0;
  virtual void PolygonOffset(GLfloat factor, GLfloat units) = 0;
  virtual void PointSize(GLfloat size) = 0;
  virtual void LineWidth(GLfloat width) = 0;
  virtual void ShadeModel(GLenum mode) = 0;
  virtual void ProvokingVertex(GLenum mode) = 0;
  virtual void Hint(GLenum target, GLenum mode) = 0;
  virtual void ClipPlane(GLenum plane, const GLdouble* equation) = 0;  // transformed by the current modelview

  // --- fixed-function state (GL 2.1 compatibility) --------------------------
  virtual void MatrixMode(GLenum mode) = 0;
  virtual void LoadIdentity() = 0;
  virtual void LoadMatrixf(const GLfloat* m) = 0;  // column major
  virtual void MultMatrixf(const GLfloat* m) = 0;
  virtual void Translatef(GLfloat x, GLfloat y, GLfloat z) = 0;
  virtual void Rotatef(GLfloat angleDegrees, GLfloat x, GLfloat y, GLfloat z) = 0;
  virtual void Scalef(GLfloat x, GLfloat y, GLfloat z) = 0;
  virtual void Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) = 0;
  virtual void Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) = 0;
  virtual void PushMatrix() = 0;
  virtual void PopMatrix() = 0;
  virtual void Lightfv(GLenum light, GLenum pname, const GLfloat* params) = 0;
  virtual void LightModelfv(GLenum pname, const GLfloat* params) = 0;
  virtual void Materialfv(GLenum face, GLenum pname, const GLfloat* params) = 0;
  virtual void ColorMaterial(GLenum face, GLenum mode) = 0;
  virtual void Fogfv(GLenum pname, const GLfloat* params) = 0;
  virtual void TexEnvfv(GLenum target, GLenum pname, const GLfloat* params) = 0;
  virtual void TexGenfv(GLenum coord, GLenum pname, const GLfloat* params) = 0;
  virtual void PointParameterfv(GLenum pname, const GLfloat* params) = 0;

  // --- textures -------------------------------------------------------------
  virtual GLuint GenTexture() = 0;
  virtual void DeleteTexture(GLuint texture) = 0;
  virtual void ActiveTexture(GLenum unit) = 0;  // GL_TEXTURE0 + i
  virtual void BindTexture(GLenum target, GLuint texture) = 0;
  // glTexImage{1,2,3}D: height/depth are 1 for lower dimensions; target may be a cube face.
  virtual void TexImage(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                        GLsizei depth, GLint border, GLenum format, GLenum type, const void* pixels) = 0;
  virtual void TexParameteri(GLenum target, GLenum pname, GLint param) = 0;
  virtual void TexParameterfv(GLenum target, GLenum pname, const GLfloat* params) = 0;
  virtual void GenerateMipmap(GLenum target) = 0;
  // glPixelStorei: GL_UNPACK_* shape the client memory TexImage reads; GL_PACK_* are kept for
  // GetIntegerv (ReadPixels below writes tightly packed rows whatever they say).
  virtual void PixelStorei(GLenum pname, GLint param) = 0;

  // --- read back ------------------------------------------------------------
  // format GL_RGBA/GL_RGB with type GL_FLOAT or GL_UNSIGNED_BYTE; GL_DEPTH_COMPONENT with GL_FLOAT;
  // GL_STENCIL_INDEX with GL_UNSIGNED_BYTE. Rows bottom to top, as GL.
  virtual void ReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* data) = 0;
};

// vgpu's own device: frontend + VM + rasterizer + GL 2.1 state.
struct ContextOptions {
  int threads = 0;                       // 0: one per core
  uint64_t instructionBudget = 1ull << 32;  // per draw, all lanes together; exceeded -> the draw stops with an error
  // GL's initial GL_PACK_ALIGNMENT / GL_UNPACK_ALIGNMENT of 4, for a GL library over the context.
  // False: 1, the tightly packed client memory GLApi's callers pass (as the Mesa device sets).
  bool glPixelStoreDefaults = false;
  // Another vgpu context whose texture, buffer, display list, shader and program, and renderbuffer
  // objects the new one shares (OSMesaCreateContext's sharelist); null: its own. The caller
  // holds that context's share-group mutex while creating (ctx::Context::objectsMutex).
  GLApi* shareObjectsWith = nullptr;
};
std::unique_ptr<GLApi> createContext(const ContextOptions& options = {});

// ----- Debugging a draw on vgpu's device (the debugger's view of the pipeline) -----

// One stage of a draw as the debugger shows it: the GLSL the user wrote (or, for a stage the fixed
// function supplies, the GLSL builtins generated) and the VM program that runs it.
struct DebugStage {
  std::shared_ptr<const frontend::Shader> shader;   // sources, interface
  std::shared_ptr<const vm::Program> program;       // names, types, variables
  bool fixedFunction = false;
  std::string generatedSource;                      // fixedFunction: the generated GLSL
};

// The GL state a draw ran with, as the debugger's `info draw` shows it. Enums are GL values
// (GL_LESS, GL_SRC_ALPHA, ...); taken when the draw starts, from the state it runs with.
struct DebugDrawState {
  GLenum mode = 0;            // GL_TRIANGLES, ...
  int count = 0;              // vertices (or indices) drawn
  bool indexed = false;       // glDrawElements and its kin
  GLuint program = 0;         // 0: no program (both stages fixed function)
  GLuint drawFramebuffer = 0; // 0: the window-system framebuffer
  int width = 0, height = 0;  // of the framebuffer drawn into
  std::vector<GLenum> enabled;  // the capabilities glIsEnabled reports true (GL 2.1's list)
  struct Texture {
    int unit = 0;
    GLenum target = 0;       // GL_TEXTURE_2D, ...
    GLuint name = 0;         // 0: the default texture of the target
    std::string sampler;     // the GLSL sampler uniform that reads the unit ("" for fixed function)
    bool complete = false;   // false: the unit samples as (0, 0, 0, 1)
    int width = 0, height = 0, depth = 0;  // of the base level
    GLenum internalFormat = 0;
    GLenum minFilter = 0, magFilter = 0, wrapS = 0, wrapT = 0, compareMode = 0;
  };
  std::vector<Texture> textures;  // the units the draw samples: its samplers', or the enabled targets
  int viewport[4] = {0, 0, 0, 0};
  int scissor[4] = {0, 0, 0, 0};
  double depthRange[2] = {0, 1};
  GLenum depthFunc = 0;
  bool depthMask = true;
  GLenum blendSrcRGB = 0, blendDstRGB = 0, blendSrcAlpha = 0, blendDstAlpha = 0;
  GLenum blendEquationRGB = 0, blendEquationAlpha = 0;
  float blendColor[4] = {0, 0, 0, 0};
  GLenum alphaFunc = 0;
  float alphaRef = 0;
  struct Stencil {
    GLenum func = 0;
    int ref = 0;
    unsigned valueMask = 0, writeMask = 0;
    GLenum fail = 0, depthFail = 0, pass = 0;
  } stencil[2];  // front, back
  bool colorMask[4] = {true, true, true, true};
  bool colorWrites = true;  // false: glDrawBuffer(GL_NONE)
  GLenum logicOp = 0;
  GLenum cullFace = 0, frontFace = 0;
  GLenum polygonMode[2] = {0, 0};  // front, back
  GLenum shadeModel = 0;
  float lineWidth = 1, pointSize = 1;
  float polygonOffset[2] = {0, 0};  // factor, units
};

// What one draw did at the debugged pixel (or to the debugged vertex).
struct DebugOutcome {
  int draw = 0;              // 1-based index of the draw in the context's life
  DebugDrawState state;      // the GL state it ran with
  bool scissored = false;    // pixel: covered, but outside the scissor rectangle (nothing written)
  bool covered = false;      // pixel: a primitive of this draw covers it (rasterized, before any test)
  bool discarded = false;    // pixel: the fragment shader discarded it
  bool alphaFailed = false;    // pixel: the alpha test rejected it (alpha test enabled)
  bool stencilFailed = false;  // pixel: the stencil test rejected it (stencil test enabled)
  bool depthFailed = false;    // pixel: the depth test rejected it (depth test enabled)
  float fragmentColor[4] = {0, 0, 0, 0};  // the fragment shader's output 0 (before blending)
  float fragmentDepth = 0;                // the fragment's window depth
  float fragCoord[4] = {0, 0, 0, 0};      // pixel: gl_FragCoord of the fragment (x, y, z, 1/w)
  bool frontFacing = true;                // pixel: gl_FrontFacing
  float pointCoord[2] = {0, 0};           // pixel: gl_PointCoord (0, 0 unless a point sprite)
  unsigned quadCovered = 0;               // pixel: bit i: lane i of the pixel's quad is covered (else a helper)
  float before[4] = {0, 0, 0, 0};         // the framebuffer pixel before the draw
  float after[4] = {0, 0, 0, 0};          // ... and after it (what was written)
  int vertexCount = 0;                    // vertices the draw shaded
  std::vector<float> vertexPosition;      // vertex: gl_Position of the debugged vertex (4 floats)
  // Pixel: the vertices of the primitive that made the fragment (raster::PrimitiveSource: a
  // point's one, a line's two, a triangle's three, then a quad's provoking vertex if apart).
  struct PrimitiveVertex {
    int vertex = 0;     // position in the draw's vertex sequence (as DebugTarget::vertex)
    uint32_t index = 0; // the vertex it fetches (the element of an indexed draw, else first + vertex)
    int lane = 0;       // its lane in the batch of vm::kLanes vertices it is shaded in
    float position[4] = {0, 0, 0, 0};  // its gl_Position
  };
  std::vector<PrimitiveVertex> primitive;
  // Vertex: the batch of vm::kLanes vertices the debugged one is shaded in, lane by lane. A draw
  // shades each vertex it fetches once (an indexed draw each index it names, in the order of their
  // first use), so a lane's `vertex` is the first position in the sequence that fetches it.
  int vertexLane = -1;                 // the debugged vertex's lane
  std::vector<PrimitiveVertex> batch;  // the lanes that hold a vertex (fewer at the draw's end)
  // The textures the draw samples (DebugDrawState::textures), copied after it ran, for sampling
  // in the debugger (texture units as the sampler uniforms give them); null for draws the
  // observer did not hook or that missed the target.
  std::shared_ptr<vm::Environment> textures;
};

// Receives every draw of a vgpu context (see setDebugObserver).
class DebugObserver {
 public:
  virtual ~DebugObserver() = default;
  // Before draw `draw` (1-based). Return a hook to run the target invocation of this draw under
  // (the fragment quad that contains the pixel, or the batch that holds the vertex, with the
  // target lane given by DebugTarget), or null to run the draw normally.
  virtual vm::DebugHook* beginDraw(int draw, const DebugStage& vertex, const DebugStage& fragment) = 0;
  // Pixel targets, when beginDraw returned a hook and the pixel's fragment was shaded: after the
  // draw, the vertex shader runs again for each vertex of the fragment's primitive (corner c of
  // DebugOutcome::primitive, in order), its batch under the hook returned here (null: not run).
  // The draw's results do not change (the run writes nothing).
  virtual vm::DebugHook* beginPrimitiveVertex(int corner, const DebugOutcome::PrimitiveVertex& vertex) {
    (void)corner, (void)vertex;
    return nullptr;
  }
  virtual void endDraw(const DebugOutcome& outcome) = 0;
};

struct DebugTarget {
  enum class Kind { Pixel, Vertex } kind = Kind::Pixel;
  int x = 0, y = 0;   // pixel, GL window coordinates (origin bottom-left)
  int vertex = 0;     // vertex: index into the draw's vertex sequence (0 = the first vertex drawn)
  // A hooked fragment draw shades only the 2x2 quad around the pixel (what the pixel needs);
  // other draws run in full. The hooked lanes are: the pixel's lane in the quad (lane
  // (y&1)*2 + (x&1)) / the vertex's lane in its batch (vertex % vm::kLanes).
};

// Attaches an observer to a device made by createContext(); false (and nothing attached) for
// other devices. Pass null to detach.
bool setDebugObserver(GLApi& device, DebugObserver* observer, const DebugTarget& target);

// Mesa through EGL (surfaceless platform) with a GL compatibility context. Returns null, with the
// reason in *error, when EGL/GL are not available or were not found at build time.
std::unique_ptr<GLApi> createMesaContext(std::string* error);

// The device a backend name selects: "vgpu" (createContext) or "mesa" (createMesaContext).
// Null, with the reason in *error, for an unknown name or a device this build lacks.
std::unique_ptr<GLApi> createDevice(const std::string& backend, std::string* error);

// The device's colour buffer (from the origin, width x height) as 8-bit RGBA, top row first
// (GL reads bottom up).
std::vector<uint8_t> readFramebuffer(GLApi& gl, int width, int height);

}  // namespace vgpu
