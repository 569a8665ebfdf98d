// The fixed-function vertex stage as GLSL 1.10 (OpenGL 2.1 sections 2.11-2.14):
// transform, normal, lighting, texture coordinate generation and matrices,
// fog coordinate, point size and clip vertex. Numeric state comes from the
// gl_* built-in uniforms, so one shader serves every value of its key.
#include <string>

#include "ff_writer.h"
#include "gl_enums.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {

namespace {

using detail::GlslWriter;

std::string idx(int i) { return std::to_string(i); }

bool tracks(const VertexKey& k, int face, GLenum param) {
  if (!k.colorMaterial || !(k.colorMaterialFaces & (1 << face))) return false;
  if (k.colorMaterialMode == GL_AMBIENT_AND_DIFFUSE) return param == GL_AMBIENT || param == GL_DIFFUSE;
  return k.colorMaterialMode == param;
}

// The material parameter of a face: the uniform, or gl_Color while colour material tracks it.
std::string material(const VertexKey& k, int face, GLenum param, const char* member) {
  if (tracks(k, face, param)) return "gl_Color";
  return std::string(face ? "gl_BackMaterial." : "gl_FrontMaterial.") + member;
}

// Per-light geometry shared by both faces: direction to the light, attenuation
// (with the spot factor) and the half vector.
void emitLightGeometry(GlslWriter& w, const VertexKey& k) {
  for (int i = 0; i < kMaxLights; ++i) {
    if (!(k.lightMask & (1u << i))) continue;
    bool positional = (k.positionalMask >> i) & 1, spot = (k.spotMask >> i) & 1;
    const std::string L = "gl_LightSource[" + idx(i) + "]", n = idx(i);
    w.line();
    w.line(std::string("// Light ") + n + ": " + (spot ? "spot" : positional ? "point" : "directional") + " light");
    if (positional) {
      // A homogeneous position: the light is at xyz / w (w = 1 for most programs).
      w.line("vec3 VP" + n + " = " + L + ".position.xyz / " + L + ".position.w - ecPosition.xyz;  // vertex to light");
      w.line("float d" + n + " = length(VP" + n + ");");
      w.line("VP" + n + " /= d" + n + ";");
      w.line("// attenuation = 1 / (k0 + k1 d + k2 d^2)");
      w.line("float attenuation" + n + " = 1.0 / (" + L + ".constantAttenuation + " + L + ".linearAttenuation * d" +
             n + " + " + L + ".quadraticAttenuation * d" + n + " * d" + n + ");");
      if (spot) {
        w.line("// spot = (-VP . s_dli)^s_rli inside the cone (cos of the angle >= cos c_rli), 0 outside");
        w.line("float spotDot" + n + " = dot(-VP" + n + ", normalize(" + L + ".spotDirection));");
        w.line("attenuation" + n + " *= spotDot" + n + " >= " + L + ".spotCosCutoff ? ffPower(spotDot" + n + ", " +
               L + ".spotExponent) : 0.0;");
      }
    } else {
      w.line("vec3 VP" + n + " = normalize(" + L + ".position.xyz);  // directional: towards the light");
      w.line("float attenuation" + n + " = 1.0;");
    }
    w.line("vec3 h" + n + " = normalize(VP" + n + (k.localViewer ? " + eyeVector" : " + vec3(0.0, 0.0, 1.0)") +
           ");  // half vector");
  }
}

void emitLightingFace(GlslWriter& w, const VertexKey& k, int face) {
  const std::string F = face ? "back" : "front";
  const std::string nrm = face ? "-normal" : "normal";
  const std::string ambient = material(k, face, GL_AMBIENT, "ambient");
  const std::string diffuse = material(k, face, GL_DIFFUSE, "diffuse");
  const std::string specular = material(k, face, GL_SPECULAR, "specular");
  const std::string emission = material(k, face, GL_EMISSION, "emission");
  const std::string shininess = std::string(face ? "gl_BackMaterial" : "gl_FrontMaterial") + ".shininess";

  w.line();
  w.line(std::string("// ") + (face ? "Back face, lit with the reversed normal" : "Front face") +
         " (section 2.14.1, equation 2.5):");
  w.line("//   c = e_cm + a_cm * a_cs + sum_i att_i * spot_i * (a_cm * a_cli + (n . VP_pli) d_cm * d_cli");
  w.line("//                                                  + f_i (n . h_i)^s_rm s_cm * s_cli)");
  w.line("vec3 " + F + "Primary = " + emission + ".rgb + " + ambient + ".rgb * gl_LightModel.ambient.rgb;");
  w.line("vec3 " + F + "Specular = vec3(0.0);");
  for (int i = 0; i < kMaxLights; ++i) {
    if (!(k.lightMask & (1u << i))) continue;
    const std::string L = "gl_LightSource[" + idx(i) + "]", n = idx(i);
    const std::string nDotVP = F + "NdotVP" + n, nDotH = F + "NdotH" + n;
    w.line("float " + nDotVP + " = max(dot(" + nrm + ", VP" + n + "), 0.0);");
    w.line("float " + nDotH + " = max(dot(" + nrm + ", h" + n + "), 0.0);");
    w.line(F + "Primary += attenuation" + n + " * (" + ambient + ".rgb * " + L + ".ambient.rgb + " + nDotVP + " * " +
           diffuse + ".rgb * " + L + ".diffuse.rgb);");
    w.line("// f_i = 0 when the surface faces away from the light: no highlight");
    w.line("if (" + nDotVP + " > 0.0)");
    w.line("    " + F + "Specular += attenuation" + n + " * ffPower(" + nDotH + ", " + shininess + ") * " + specular +
           ".rgb * " + L + ".specular.rgb;");
  }
  const std::string alpha = diffuse + ".a";
  const std::string out = face ? "gl_BackColor" : "gl_FrontColor";
  const std::string outSecondary = face ? "gl_BackSecondaryColor" : "gl_FrontSecondaryColor";
  if (k.separateSpecular) {
    w.line("// GL_SEPARATE_SPECULAR_COLOR: the specular term goes to the secondary colour.");
    w.line(out + " = clamp(vec4(" + F + "Primary, " + alpha + "), 0.0, 1.0);");
    w.line(outSecondary + " = clamp(vec4(" + F + "Specular, 0.0), 0.0, 1.0);");
  } else {
    w.line(out + " = clamp(vec4(" + F + "Primary + " + F + "Specular, " + alpha + "), 0.0, 1.0);");
    w.line(outSecondary + " = vec4(0.0);");
  }
}

const char* planeName(int c) {
  static const char* const names[4] = {"S", "T", "R", "Q"};
  return names[c];
}

}  // namespace

std::string generateVertexShader(const VertexKey& k) {
  bool sphere = false, reflection = false, normalTexGen = false, eyeTexGen = false;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!(k.texCoordMask & (1u << u))) continue;
    for (GLenum m : k.texGen[u]) {
      sphere |= m == GL_SPHERE_MAP;
      reflection |= m == GL_REFLECTION_MAP || m == GL_SPHERE_MAP;
      normalTexGen |= m == GL_NORMAL_MAP;
      eyeTexGen |= m == GL_EYE_LINEAR;
    }
  }
  bool needNormal = k.lighting || reflection || normalTexGen;
  bool needEye = k.lighting || reflection || eyeTexGen || !k.fogCoordSource || k.pointAttenuation || k.clipVertex;

  GlslWriter w;
  w.line("#version 110");
  w.line("// vgpu fixed-function vertex shader (OpenGL 2.1 sections 2.11-2.14)");
  w.line("// state: " + describe(k));
  w.line();
  if (k.lighting) {
    w.line("// x^e with GL's 0^0 = 1 (GLSL leaves pow(0.0, 0.0) undefined).");
    w.open("float ffPower(float x, float e)");
    w.line("return x > 0.0 ? pow(x, e) : (e == 0.0 ? 1.0 : 0.0);");
    w.close();
    w.line();
  }
  w.open("void main()");
  w.line("// Position: exactly ftransform() (section 2.11).");
  w.line("gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;");
  if (needEye) w.line("vec4 ecPosition = gl_ModelViewMatrix * gl_Vertex;  // eye coordinates");
  if (needNormal) {
    w.line();
    w.line("// Normal in eye coordinates (section 2.11.3).");
    w.line("vec3 normal = gl_NormalMatrix * gl_Normal;");
    if (k.rescaleNormal) w.line("normal *= gl_NormalScale;  // GL_RESCALE_NORMAL");
    if (k.normalize) w.line("normal = normalize(normal);  // GL_NORMALIZE");
  }

  w.line();
  if (k.lighting) {
    w.line("// Lighting (section 2.14.1).");
    if (k.localViewer) w.line("vec3 eyeVector = -normalize(ecPosition.xyz);  // GL_LIGHT_MODEL_LOCAL_VIEWER");
    emitLightGeometry(w, k);
    emitLightingFace(w, k, 0);
    if (k.twoSide) {
      w.line();
      w.line("// GL_LIGHT_MODEL_TWO_SIDE: back faces use the back material and the reversed normal.");
      emitLightingFace(w, k, 1);
    } else {
      w.line("gl_BackColor = gl_FrontColor;");
      w.line("gl_BackSecondaryColor = gl_FrontSecondaryColor;");
    }
  } else {
    w.line("// Lighting disabled: the current colours pass through (section 2.14).");
    w.line("gl_FrontColor = gl_Color;");
    w.line("gl_BackColor = gl_Color;");
    w.line("gl_FrontSecondaryColor = gl_SecondaryColor;");
    w.line("gl_BackSecondaryColor = gl_SecondaryColor;");
  }

  if (k.texCoordMask) {
    w.line();
    w.line("// Texture coordinates: generation (section 2.11.4), then the texture matrix.");
    if (reflection) {
      w.line("vec3 reflected = reflect(normalize(ecPosition.xyz), normal);  // r = u - 2 n (n . u)");
    }
    if (sphere) {
      w.line("float sphereM = 2.0 * sqrt(reflected.x * reflected.x + reflected.y * reflected.y +");
      w.line("                           (reflected.z + 1.0) * (reflected.z + 1.0));");
    }
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      if (!(k.texCoordMask & (1u << u))) continue;
      const std::string tc = "texCoord" + idx(u);
      w.line("vec4 " + tc + " = gl_MultiTexCoord" + idx(u) + ";");
      for (int c = 0; c < 4; ++c) {
        GLenum m = k.texGen[u][c];
        if (!m) continue;
        const std::string comp = tc + "." + "stpq"[c];
        const char* xyz = c == 0 ? "x" : c == 1 ? "y" : "z";
        const std::string plane = std::string(planeName(c)) + "[" + idx(u) + "]";
        switch (m) {
          case GL_OBJECT_LINEAR: w.line(comp + " = dot(gl_ObjectPlane" + plane + ", gl_Vertex);  // object linear"); break;
          case GL_EYE_LINEAR: w.line(comp + " = dot(gl_EyePlane" + plane + ", ecPosition);  // eye linear"); break;
          case GL_SPHERE_MAP: w.line(comp + " = reflected." + xyz + " / sphereM + 0.5;  // sphere map"); break;
          case GL_REFLECTION_MAP: w.line(comp + " = reflected." + xyz + ";  // reflection map"); break;
          case GL_NORMAL_MAP: w.line(comp + " = normal." + xyz + ";  // normal map"); break;
        }
      }
      w.line("gl_TexCoord[" + idx(u) + "] = gl_TextureMatrix[" + idx(u) + "] * " + tc + ";");
    }
  }

  w.line();
  if (k.fogCoordSource) {
    w.line("gl_FogFragCoord = gl_FogCoord;  // GL_FOG_COORD_SRC = GL_FOG_COORD");
  } else {
    w.line("gl_FogFragCoord = abs(ecPosition.z);  // fog from the eye-plane distance (section 3.10)");
  }
  if (k.pointAttenuation) {
    w.line();
    w.line("// Point size with distance attenuation (section 3.4, equation 3.1), d = |z_eye| as Mesa uses.");
    w.line("float pointDistance = abs(ecPosition.z);");
    w.line("float pointSize = gl_Point.size * inversesqrt(gl_Point.distanceConstantAttenuation +");
    w.line("    gl_Point.distanceLinearAttenuation * pointDistance +");
    w.line("    gl_Point.distanceQuadraticAttenuation * pointDistance * pointDistance);");
    w.line("gl_PointSize = clamp(pointSize, gl_Point.sizeMin, gl_Point.sizeMax);");
  }
  if (k.clipVertex) {
    w.line("gl_ClipVertex = ecPosition;  // user clip planes test eye coordinates (section 2.12)");
  }
  w.close();
  return w.str();
}

}  // namespace vgpu::builtins
