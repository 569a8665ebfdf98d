// The debugged draw's GL state as text.
#include "draw_state.h"

#include <algorithm>
#include <cstdio>

#include <GL/gl.h>
#include <GL/glext.h>

#include "vgpu/shader_test.h"

namespace vgpu::debugger {

namespace {

// Names where glEnumName's alphabetical choice reads wrong for the context.
std::string factor(GLenum e) { return e == 0 ? "GL_ZERO" : e == 1 ? "GL_ONE" : shader_test::glEnumName(e); }
std::string stencilOp(GLenum e) { return e == 0 ? "GL_ZERO" : shader_test::glEnumName(e); }
std::string primitive(GLenum e) {
  static const char* const names[] = {"GL_POINTS",         "GL_LINES",        "GL_LINE_LOOP", "GL_LINE_STRIP",
                                      "GL_TRIANGLES",      "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS",
                                      "GL_QUAD_STRIP",     "GL_POLYGON"};
  return e < 10 ? names[e] : shader_test::glEnumName(e);
}
std::string name(GLenum e) { return shader_test::glEnumName(e); }

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string hex(unsigned v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%02x", v);
  return buf;
}

std::string rect(const int* r) {
  return "(" + std::to_string(r[0]) + ", " + std::to_string(r[1]) + ") " + std::to_string(r[2]) + "x" +
         std::to_string(r[3]);
}

}  // namespace

std::vector<StateField> drawStateFields(const DebugDrawState& d) {
  auto on = [&](GLenum cap) { return std::find(d.enabled.begin(), d.enabled.end(), cap) != d.enabled.end(); };
  auto onOff = [&](GLenum cap) { return std::string(on(cap) ? "on" : "off"); };
  std::vector<StateField> f;
  f.push_back({"primitive", primitive(d.mode) + ", " + std::to_string(d.count) + (d.indexed ? " indices" : " vertices")});
  f.push_back({"program", d.program ? std::to_string(d.program) : std::string("0 (fixed function)")});
  f.push_back({"framebuffer", (d.drawFramebuffer ? std::to_string(d.drawFramebuffer) : std::string("0 (window system)")) +
                                  ", " + std::to_string(d.width) + "x" + std::to_string(d.height)});
  std::string enabled;
  for (GLenum cap : d.enabled) enabled += (enabled.empty() ? "" : " ") + name(cap);
  f.push_back({"enabled", enabled.empty() ? "none" : enabled});
  if (d.textures.empty()) f.push_back({"textures", "none sampled"});
  for (const DebugDrawState::Texture& t : d.textures) {
    std::string v = name(t.target) + " " + std::to_string(t.name);
    if (!t.sampler.empty()) v += " (sampler " + t.sampler + ")";
    if (t.width) {
      v += ", " + std::to_string(t.width) + "x" + std::to_string(t.height);
      if (t.target == GL_TEXTURE_3D) v += "x" + std::to_string(t.depth);
      v += " " + name(t.internalFormat) + ", min " + name(t.minFilter) + ", mag " + name(t.magFilter) + ", wrap " +
           name(t.wrapS) + " " + name(t.wrapT);
      if (t.compareMode) v += ", compare " + name(t.compareMode);
    } else {
      v += ", no image";
    }
    if (!t.complete) v += ", incomplete: samples (0, 0, 0, 1)";
    f.push_back({"texture unit " + std::to_string(t.unit), v});
  }
  f.push_back({"viewport", rect(d.viewport) + ", depth range [" + num(d.depthRange[0]) + ", " + num(d.depthRange[1]) + "]"});
  f.push_back({"polygon mode", name(d.polygonMode[0]) + " front, " + name(d.polygonMode[1]) + " back"});
  f.push_back({"cull face", onOff(GL_CULL_FACE) + ", " + name(d.cullFace) + ", front face " + name(d.frontFace)});
  f.push_back({"shade model", name(d.shadeModel)});
  f.push_back({"line width, point size", num(d.lineWidth) + ", " + num(d.pointSize)});
  if (on(GL_POLYGON_OFFSET_FILL) || on(GL_POLYGON_OFFSET_LINE) || on(GL_POLYGON_OFFSET_POINT))
    f.push_back({"polygon offset", "factor " + num(d.polygonOffset[0]) + ", units " + num(d.polygonOffset[1])});
  f.push_back({"scissor test", onOff(GL_SCISSOR_TEST) + (on(GL_SCISSOR_TEST) ? ", " + rect(d.scissor) : "")});
  f.push_back({"alpha test", onOff(GL_ALPHA_TEST) + ", " + name(d.alphaFunc) + " " + num(d.alphaRef)});
  const char* faces[2] = {"stencil front", "stencil back"};
  for (int i = 0; i < 2; ++i) {
    const DebugDrawState::Stencil& s = d.stencil[i];
    f.push_back({faces[i], onOff(GL_STENCIL_TEST) + ", " + name(s.func) + " ref " + std::to_string(s.ref) + " mask " +
                               hex(s.valueMask) + ", ops " + stencilOp(s.fail) + " " + stencilOp(s.depthFail) + " " +
                               stencilOp(s.pass) + ", writemask " + hex(s.writeMask)});
  }
  f.push_back({"depth test", onOff(GL_DEPTH_TEST) + ", " + name(d.depthFunc) + ", " +
                                 (d.depthMask ? "writes depth" : "depth mask off")});
  f.push_back({"blend", onOff(GL_BLEND) + ", " + factor(d.blendSrcRGB) + " " + factor(d.blendDstRGB) + ", alpha " +
                            factor(d.blendSrcAlpha) + " " + factor(d.blendDstAlpha) + ", equation " +
                            name(d.blendEquationRGB) + " " + name(d.blendEquationAlpha) + ", colour (" +
                            num(d.blendColor[0]) + ", " + num(d.blendColor[1]) + ", " + num(d.blendColor[2]) + ", " +
                            num(d.blendColor[3]) + ")"});
  if (on(GL_COLOR_LOGIC_OP)) f.push_back({"logic op", name(d.logicOp)});
  std::string mask;
  for (int c = 0; c < 4; ++c) mask += d.colorMask[c] ? "RGBA"[c] : '-';
  f.push_back({"colour writes", d.colorWrites ? mask : std::string("none (draw buffer GL_NONE)")});
  return f;
}

Json drawStateJson(const DebugDrawState& d) {
  Json j = Json::object();
  for (const StateField& f : drawStateFields(d)) j.set(f.name, f.value);
  return j;
}

}  // namespace vgpu::debugger
