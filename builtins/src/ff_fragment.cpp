// The fixed-function fragment stage as GLSL 1.10 (OpenGL 2.1 sections
// 3.8.13-3.10): texture environments per unit (table 3.22 and 3.23, GL_COMBINE
// of table 3.24/3.25), colour sum and fog. Alpha test stays in the rasterizer.
#include <string>

#include "ff_writer.h"
#include "gl_enums.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {

namespace {

using detail::GlslWriter;

std::string idx(int i) { return std::to_string(i); }

std::string num(float v) {
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0' && s[s.size() - 2] != '.') s.pop_back();
  return s;
}

const char* samplerType(const FragmentUnitKey& u) {
  switch (u.target) {
    case GL_TEXTURE_1D: return u.shadow ? "sampler1DShadow" : "sampler1D";
    case GL_TEXTURE_3D: return "sampler3D";
    case GL_TEXTURE_CUBE_MAP: return "samplerCube";
    default: return u.shadow ? "sampler2DShadow" : "sampler2D";
  }
}

// The projective lookup fixed-function texturing performs: (s, t, r) / q.
std::string lookup(const FragmentUnitKey& u, int unit) {
  const std::string s = fixedFunctionSamplerName(unit), tc = "gl_TexCoord[" + idx(unit) + "]";
  switch (u.target) {
    case GL_TEXTURE_1D: return std::string(u.shadow ? "shadow1DProj(" : "texture1DProj(") + s + ", " + tc + ")";
    case GL_TEXTURE_3D: return "texture3DProj(" + s + ", " + tc + ")";
    case GL_TEXTURE_CUBE_MAP: return "textureCube(" + s + ", " + tc + ".stp)";
    default: return std::string(u.shadow ? "shadow2DProj(" : "texture2DProj(") + s + ", " + tc + ")";
  }
}

const char* baseName(GLenum b) {
  switch (b) {
    case GL_ALPHA: return "GL_ALPHA";
    case GL_LUMINANCE: return "GL_LUMINANCE";
    case GL_LUMINANCE_ALPHA: return "GL_LUMINANCE_ALPHA";
    case GL_INTENSITY: return "GL_INTENSITY";
    case GL_RGB: return "GL_RGB";
    default: return "GL_RGBA";
  }
}

const char* modeName(GLenum m) {
  switch (m) {
    case GL_REPLACE: return "GL_REPLACE";
    case GL_MODULATE: return "GL_MODULATE";
    case GL_DECAL: return "GL_DECAL";
    case GL_BLEND: return "GL_BLEND";
    case GL_ADD: return "GL_ADD";
    case GL_COMBINE: return "GL_COMBINE";
    case GL_ADD_SIGNED: return "GL_ADD_SIGNED";
    case GL_INTERPOLATE: return "GL_INTERPOLATE";
    case GL_SUBTRACT: return "GL_SUBTRACT";
    case GL_DOT3_RGB: return "GL_DOT3_RGB";
    case GL_DOT3_RGBA: return "GL_DOT3_RGBA";
    default: return "?";
  }
}

const char* targetName(GLenum t) {
  switch (t) {
    case GL_TEXTURE_1D: return "GL_TEXTURE_1D";
    case GL_TEXTURE_3D: return "GL_TEXTURE_3D";
    case GL_TEXTURE_CUBE_MAP: return "GL_TEXTURE_CUBE_MAP";
    default: return "GL_TEXTURE_2D";
  }
}

// Table 3.22/3.23 for the classic modes. Cf/Af: `color`, Ct/At: `tex`
// (already expanded by base format: L -> (L,L,L,1), A -> (0,0,0,A), I -> (I,I,I,I)).
void emitClassic(GlslWriter& w, const FragmentUnitKey& u, int unit) {
  const std::string t = "tex" + idx(unit), cc = "gl_TextureEnvColor[" + idx(unit) + "]";
  GLenum b = u.baseFormat;
  bool hasColor = b != GL_ALPHA, hasAlpha = b == GL_ALPHA || b == GL_LUMINANCE_ALPHA || b == GL_RGBA;
  bool intensity = b == GL_INTENSITY;
  switch (u.mode) {
    case GL_REPLACE:
      if (intensity) w.line("color = " + t + ";  // C = It, A = It");
      else {
        if (hasColor) w.line("color.rgb = " + t + ".rgb;  // C = Ct");
        if (hasAlpha) w.line("color.a = " + t + ".a;  // A = At");
      }
      break;
    case GL_MODULATE:
      if (intensity) w.line("color *= " + t + ";  // C = Cf It, A = Af It");
      else {
        if (hasColor) w.line("color.rgb *= " + t + ".rgb;  // C = Cf Ct");
        if (hasAlpha) w.line("color.a *= " + t + ".a;  // A = Af At");
      }
      break;
    case GL_DECAL:
      if (b == GL_RGB) w.line("color.rgb = " + t + ".rgb;  // C = Ct, A = Af");
      else if (b == GL_RGBA) w.line("color.rgb = mix(color.rgb, " + t + ".rgb, " + t + ".a);  // C = Cf (1 - At) + Ct At");
      else w.line("// GL_DECAL is undefined for this base format: the fragment passes unchanged.");
      break;
    case GL_BLEND:
      if (intensity) w.line("color = mix(color, " + cc + ", " + t + ");  // C = Cf (1 - It) + Cc It, A likewise");
      else {
        if (hasColor) w.line("color.rgb = mix(color.rgb, " + cc + ".rgb, " + t + ".rgb);  // C = Cf (1 - Ct) + Cc Ct");
        if (hasAlpha) w.line("color.a *= " + t + ".a;  // A = Af At");
      }
      break;
    case GL_ADD:
      if (intensity) w.line("color += " + t + ";  // C = Cf + It, A = Af + It");
      else {
        if (hasColor) w.line("color.rgb += " + t + ".rgb;  // C = Cf + Ct");
        if (hasAlpha) w.line("color.a *= " + t + ".a;  // A = Af At");
      }
      break;
  }
}

std::string source(GLenum src, int unit) {
  switch (src) {
    case GL_TEXTURE: return "tex" + idx(unit);
    case GL_CONSTANT: return "gl_TextureEnvColor[" + idx(unit) + "]";
    case GL_PRIMARY_COLOR: return "gl_Color";
    case GL_PREVIOUS: return "color";
    default: return "tex" + idx(int(src - GL_TEXTURE0));  // GL_TEXTUREn (crossbar)
  }
}

std::string operandRgb(GLenum op, const std::string& s) {
  switch (op) {
    case GL_ONE_MINUS_SRC_COLOR: return "(vec3(1.0) - " + s + ".rgb)";
    case GL_SRC_ALPHA: return "vec3(" + s + ".a)";
    case GL_ONE_MINUS_SRC_ALPHA: return "vec3(1.0 - " + s + ".a)";
    default: return s + ".rgb";
  }
}

std::string operandAlpha(GLenum op, const std::string& s) {
  return op == GL_ONE_MINUS_SRC_ALPHA ? "(1.0 - " + s + ".a)" : s + ".a";
}

int argCount(GLenum f) {
  if (f == GL_REPLACE) return 1;
  if (f == GL_INTERPOLATE) return 3;
  return 2;
}

std::string combine(GLenum f, const char* a0, const char* a1, const char* a2, bool rgb) {
  std::string A0 = a0, A1 = a1, A2 = a2;
  switch (f) {
    case GL_REPLACE: return A0;
    case GL_MODULATE: return A0 + " * " + A1;
    case GL_ADD: return A0 + " + " + A1;
    case GL_ADD_SIGNED: return A0 + " + " + A1 + (rgb ? " - vec3(0.5)" : " - 0.5");
    case GL_INTERPOLATE: return A0 + " * " + A2 + " + " + A1 + (rgb ? " * (vec3(1.0) - " : " * (1.0 - ") + A2 + ")";
    case GL_SUBTRACT: return A0 + " - " + A1;
    case GL_DOT3_RGB:
    case GL_DOT3_RGBA: return "vec3(4.0 * dot(" + A0 + " - vec3(0.5), " + A1 + " - vec3(0.5)))";
  }
  return A0;
}

void emitCombine(GlslWriter& w, const FragmentUnitKey& u, int unit) {
  const std::string n = idx(unit);
  w.line("// GL_COMBINE: RGB " + std::string(modeName(u.combineRgb)) + ", alpha " + modeName(u.combineAlpha) +
         " (tables 3.24, 3.25).");
  for (int a = 0; a < argCount(u.combineRgb); ++a)
    w.line("vec3 arg" + idx(a) + "Rgb" + n + " = " + operandRgb(u.operandRgb[a], source(u.srcRgb[a], unit)) + ";");
  bool dot3rgba = u.combineRgb == GL_DOT3_RGBA;
  if (!dot3rgba)
    for (int a = 0; a < argCount(u.combineAlpha); ++a)
      w.line("float arg" + idx(a) + "Alpha" + n + " = " + operandAlpha(u.operandAlpha[a], source(u.srcAlpha[a], unit)) +
             ";");
  std::string r0 = "arg0Rgb" + n, r1 = "arg1Rgb" + n, r2 = "arg2Rgb" + n;
  std::string a0 = "arg0Alpha" + n, a1 = "arg1Alpha" + n, a2 = "arg2Alpha" + n;
  std::string rgb = combine(u.combineRgb, r0.c_str(), r1.c_str(), r2.c_str(), true);
  std::string scaleRgb = u.rgbScaleValue != 1 ? " * " + num(u.rgbScaleValue) : "";
  std::string scaleAlpha = u.alphaScaleValue != 1 ? " * " + num(u.alphaScaleValue) : "";
  if (dot3rgba) {
    w.line("// GL_DOT3_RGBA writes the dot product to alpha too; the alpha function is ignored.");
    w.line("color = vec4(clamp((" + rgb + ")" + scaleRgb + ", 0.0, 1.0), 0.0);");
    w.line("color.a = color.r;");
  } else {
    std::string alpha = combine(u.combineAlpha, a0.c_str(), a1.c_str(), a2.c_str(), false);
    w.line("color = vec4(clamp((" + rgb + ")" + scaleRgb + ", 0.0, 1.0), clamp((" + alpha + ")" + scaleAlpha +
           ", 0.0, 1.0));");
  }
}

}  // namespace

std::string fixedFunctionSamplerName(int unit) { return "ff_texture" + std::to_string(unit); }

std::string generateFragmentShader(const FragmentKey& k) {
  GlslWriter w;
  w.line("#version 110");
  w.line("// vgpu fixed-function fragment shader (OpenGL 2.1 sections 3.8.13-3.10)");
  w.line("// state: " + describe(k));
  bool any = false;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!k.units[u].target) continue;
    if (!any) w.line();
    any = true;
    w.line("uniform " + std::string(samplerType(k.units[u])) + " " + fixedFunctionSamplerName(u) + ";  // texture unit " +
           idx(u));
  }
  w.line();
  w.open("void main()");
  w.line("vec4 color = gl_Color;  // primary colour (front or back, as rasterization selected)");
  // Every enabled unit is sampled first: GL_COMBINE may read any unit's texture (crossbar).
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const FragmentUnitKey& uk = k.units[u];
    if (!uk.target) continue;
    std::string look = lookup(uk, u);
    w.line("vec4 tex" + idx(u) + " = " + look + ";" +
           (uk.shadow ? "  // depth compare, expanded by GL_DEPTH_TEXTURE_MODE" : ""));
  }
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const FragmentUnitKey& uk = k.units[u];
    if (!uk.target) continue;
    w.line();
    w.line("// Texture unit " + idx(u) + ": " + targetName(uk.target) + ", " + modeName(uk.mode) + " on a " +
           baseName(uk.baseFormat) + " texture (section 3.8.13).");
    if (uk.mode == GL_COMBINE) emitCombine(w, uk, u);
    else {
      emitClassic(w, uk, u);
      if (uk.mode == GL_ADD || uk.mode == GL_BLEND) w.line("color = clamp(color, 0.0, 1.0);");
    }
  }
  if (k.colorSum) {
    w.line();
    w.line("// Colour sum (section 3.9): add the secondary colour.");
    w.line("color.rgb = clamp(color.rgb + gl_SecondaryColor.rgb, 0.0, 1.0);");
  }
  if (k.fogMode) {
    w.line();
    w.line("// Fog (section 3.10): C = f Cf + (1 - f) Cfog, with c = gl_FogFragCoord.");
    switch (k.fogMode) {
      case GL_LINEAR:
        w.line("float fog = (gl_Fog.end - gl_FogFragCoord) * gl_Fog.scale;  // GL_LINEAR: (e - c) / (e - s)");
        break;
      case GL_EXP:
        w.line("float fog = exp(-gl_Fog.density * gl_FogFragCoord);  // GL_EXP: e^(-d c)");
        break;
      default:
        w.line("float fogDc = gl_Fog.density * gl_FogFragCoord;");
        w.line("float fog = exp(-fogDc * fogDc);  // GL_EXP2: e^(-(d c)^2)");
        break;
    }
    w.line("color.rgb = mix(gl_Fog.color.rgb, color.rgb, clamp(fog, 0.0, 1.0));");
  }
  w.line("gl_FragColor = color;");
  w.close();
  return w.str();
}

}  // namespace vgpu::builtins
