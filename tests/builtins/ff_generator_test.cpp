// The fixed-function generator: keys from state, and generated GLSL that
// compiles through the frontend for a wide range of keys, reading only
// built-in uniforms the uniform table resolves.
#include <set>

#include "test_util.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {
namespace {

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

void setLightType(GLState* s, int i, int type) {  // 0 directional, 1 point, 2 spot
  const float dir[4] = {0.3f, 0.4f, 1, 0}, pos[4] = {1, 2, 3, 1};
  s->Lightfv(GL_LIGHT0 + i, GL_POSITION, type == 0 ? dir : pos);
  const float cutoff = type == 2 ? 30.0f : 180.0f;
  s->Lightfv(GL_LIGHT0 + i, GL_SPOT_CUTOFF, &cutoff);
  s->Enable(GL_LIGHT0 + i);
}

TEST(FixedFunctionKey, VertexKeyFollowsState) {
  GLState s;
  VertexKey k0 = makeVertexKey(s, 0);
  EXPECT_FALSE(k0.lighting);
  EXPECT_EQ(k0.texCoordMask, 0);
  s.Enable(GL_LIGHTING);
  setLightType(&s, 0, 0);
  setLightType(&s, 3, 1);
  setLightType(&s, 5, 2);
  VertexKey k = makeVertexKey(s, 0);
  EXPECT_TRUE(k.lighting);
  EXPECT_EQ(k.lightMask, 0b101001);
  EXPECT_EQ(k.positionalMask, 0b101000);
  EXPECT_EQ(k.spotMask, 0b100000);
  // Numeric changes keep the key; mode changes do not.
  const float red[4] = {1, 0, 0, 1};
  s.Lightfv(GL_LIGHT0, GL_DIFFUSE, red);
  EXPECT_EQ(makeVertexKey(s, 0), k);
  EXPECT_EQ(hashKey(makeVertexKey(s, 0)), hashKey(k));
  const float one = 1;
  s.LightModelfv(GL_LIGHT_MODEL_TWO_SIDE, &one);
  EXPECT_NE(makeVertexKey(s, 0), k);
  EXPECT_TRUE(makeVertexKey(s, 0b100).texCoordMask & 0b100);
  s.ActiveTexture(GL_TEXTURE1);
  s.Enable(GL_TEXTURE_2D);
  s.Enable(GL_TEXTURE_GEN_S);
  VertexKey kt = makeVertexKey(s, 0);
  EXPECT_EQ(kt.texCoordMask, 0b10);
  EXPECT_EQ(kt.texGen[1][0], GLenum(GL_EYE_LINEAR));
  EXPECT_EQ(kt.texGen[1][1], 0u);
}

TEST(FixedFunctionKey, FragmentKeySkipsIncompleteTextures) {
  GLState s;
  s.Enable(GL_TEXTURE_2D);
  Texture tex(GL_TEXTURE_2D);
  auto lookup = [&](int unit, GLenum target) -> const Texture* {
    return unit == 0 && target == GL_TEXTURE_2D ? &tex : nullptr;
  };
  EXPECT_EQ(makeFragmentKey(s, lookup, false).units[0].target, 0u);  // no image yet
  const uint8_t px[16] = {1, 2, 3, 4};
  tex.image(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(makeFragmentKey(s, lookup, false).units[0].target, 0u);  // mipmaps missing
  tex.parameteri(GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  FragmentKey k = makeFragmentKey(s, lookup, false);
  EXPECT_EQ(k.units[0].target, GLenum(GL_TEXTURE_2D));
  EXPECT_EQ(k.units[0].baseFormat, GLenum(GL_LUMINANCE));
  EXPECT_EQ(k.units[0].mode, GLenum(GL_MODULATE));
  // Cube beats 3D beats 2D beats 1D; an unbound cube map disables the unit.
  s.Enable(GL_TEXTURE_CUBE_MAP);
  EXPECT_EQ(makeFragmentKey(s, lookup, false).units[0].target, 0u);
}

TEST(FixedFunctionKey, ColorSumRules) {
  GLState s;
  EXPECT_FALSE(makeFragmentKey(s, nullptr, false).colorSum);
  s.Enable(GL_LIGHTING);
  const float sep = float(GL_SEPARATE_SPECULAR_COLOR);
  s.LightModelfv(GL_LIGHT_MODEL_COLOR_CONTROL, &sep);
  EXPECT_TRUE(makeFragmentKey(s, nullptr, false).colorSum);
  EXPECT_FALSE(makeFragmentKey(s, nullptr, true).colorSum);  // a vertex shader is active
  s.Enable(GL_COLOR_SUM);
  EXPECT_TRUE(makeFragmentKey(s, nullptr, true).colorSum);
}

TEST(FixedFunctionSource, VertexShaderShape) {
  GLState s;
  std::string plain = generateVertexShader(makeVertexKey(s, 0));
  EXPECT_EQ(plain.rfind("#version 110\n", 0), 0u);
  EXPECT_TRUE(contains(plain, "gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;"));
  EXPECT_TRUE(contains(plain, "gl_FrontColor = gl_Color;"));
  EXPECT_FALSE(contains(plain, "gl_LightSource"));
  s.Enable(GL_LIGHTING);
  setLightType(&s, 2, 2);
  const float one = 1;
  s.LightModelfv(GL_LIGHT_MODEL_TWO_SIDE, &one);
  s.LightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, &one);
  s.Enable(GL_COLOR_MATERIAL);
  std::string lit = generateVertexShader(makeVertexKey(s, 0));
  EXPECT_TRUE(contains(lit, "// Light 2: spot light"));
  EXPECT_TRUE(contains(lit, "backNdotVP2"));
  EXPECT_TRUE(contains(lit, "gl_LightSource[2].spotCosCutoff"));
  EXPECT_TRUE(contains(lit, "gl_BackColor = clamp("));
  EXPECT_TRUE(contains(lit, "eyeVector"));
  EXPECT_TRUE(contains(lit, "gl_Color.rgb * gl_LightSource[2].ambient.rgb"));  // colour material
  EXPECT_FALSE(contains(lit, "gl_LightSource[0]"));
}

TEST(FixedFunctionSource, FragmentShaderShape) {
  FragmentKey k;
  k.units[0].target = GL_TEXTURE_2D;
  k.units[0].baseFormat = GL_RGBA;
  k.units[0].mode = GL_DECAL;
  k.fogMode = GL_EXP2;
  std::string fs = generateFragmentShader(k);
  EXPECT_TRUE(contains(fs, "uniform sampler2D ff_texture0;"));
  EXPECT_TRUE(contains(fs, "texture2DProj(ff_texture0, gl_TexCoord[0])"));
  EXPECT_TRUE(contains(fs, "mix(color.rgb, tex0.rgb, tex0.a)"));
  EXPECT_TRUE(contains(fs, "exp(-fogDc * fogDc)"));
  EXPECT_TRUE(contains(fs, "gl_FragColor = color;"));
}

// Compiles a generated stage; every gl_* uniform it reads must resolve. True when both hold.
bool compilesAndResolves(frontend::Stage stage, const std::string& source, const std::string& what) {
  frontend::CompileResult r = frontend::compile(stage, {frontend::Source{"ff", source, 1}});
  if (!r.ok()) {
    ADD_FAILURE() << what << "\n" << r.log() << "\n" << source;
    return false;
  }
  BuiltinUniformTable table;
  std::string error;
  if (!table.build(r.shader->iface.uniforms, &error)) {
    ADD_FAILURE() << what << ": " << error;
    return false;
  }
  return true;
}

TEST(FixedFunctionCompile, VertexKeysCompile) {
  const GLenum texgenModes[] = {0, GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_NORMAL_MAP, GL_REFLECTION_MAP};
  const GLenum cmModes[] = {GL_AMBIENT_AND_DIFFUSE, GL_EMISSION, GL_SPECULAR, GL_DIFFUSE};
  int compiled = 0;
  std::set<size_t> hashes;
  for (int variant = 0; variant < 48; ++variant) {
    VertexKey k;
    k.lighting = variant % 3 != 0;
    if (k.lighting) {
      k.lightMask = uint8_t(0xff >> (variant % 8));
      k.positionalMask = uint8_t(k.lightMask & 0x5a);
      k.spotMask = uint8_t(k.positionalMask & 0x18);
      k.twoSide = variant & 1;
      k.localViewer = variant & 2;
      k.separateSpecular = variant & 4;
      k.colorMaterial = variant & 8;
      k.colorMaterialFaces = uint8_t(1 + variant % 3);
      k.colorMaterialMode = cmModes[variant % 4];
    }
    k.normalize = variant & 16;
    k.rescaleNormal = variant & 32;
    k.texCoordMask = uint8_t(variant * 37);
    for (int u = 0; u < kMaxTextureUnits; ++u)
      for (int c = 0; c < 4; ++c) {
        GLenum m = texgenModes[(variant + u * 3 + c) % 6];
        if ((m == GL_SPHERE_MAP && c >= 2) || ((m == GL_NORMAL_MAP || m == GL_REFLECTION_MAP) && c == 3)) m = 0;
        k.texGen[u][c] = m;
      }
    k.fogCoordSource = variant & 1;
    k.pointAttenuation = variant & 2;
    k.clipVertex = variant & 4;
    compiled += compilesAndResolves(frontend::Stage::Vertex, generateVertexShader(k), describe(k));
    hashes.insert(hashKey(k));
  }
  EXPECT_EQ(compiled, 48);
  EXPECT_GT(hashes.size(), 40u);
}

TEST(FixedFunctionCompile, FragmentKeysCompile) {
  const GLenum targets[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
  const GLenum modes[] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE};
  const GLenum bases[] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
  const GLenum combines[] = {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT,
                             GL_DOT3_RGB, GL_DOT3_RGBA};
  const GLenum sources[] = {GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_TEXTURE0};
  const GLenum opsRgb[] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA};
  const GLenum fogs[] = {0, GL_LINEAR, GL_EXP, GL_EXP2};
  int compiled = 0;
  for (int variant = 0; variant < 72; ++variant) {
    FragmentKey k;
    int units = 1 + variant % 3;
    for (int u = 0; u < units; ++u) {
      FragmentUnitKey& uk = k.units[u * 2];  // units 0, 2, 4: sparse on purpose
      uk.target = targets[(variant + u) % 4];
      uk.baseFormat = bases[(variant / 4 + u) % 6];
      uk.shadow = (uk.target == GL_TEXTURE_2D || uk.target == GL_TEXTURE_1D) && variant % 5 == 0;
      uk.mode = modes[(variant + 2 * u) % 6];
      if (uk.mode == GL_COMBINE) {
        uk.combineRgb = combines[(variant + u) % 8];
        uk.combineAlpha = combines[(variant / 2 + u) % 6];
        for (int a = 0; a < 3; ++a) {
          uk.srcRgb[a] = sources[(variant + a) % 5];
          uk.srcAlpha[a] = sources[(variant + a + 1) % 5];
          uk.operandRgb[a] = opsRgb[(variant + a) % 4];
          uk.operandAlpha[a] = opsRgb[2 + (variant + a) % 2];
        }
        uk.rgbScaleValue = float(1 << (variant % 3));
        uk.alphaScaleValue = float(1 << ((variant + 1) % 3));
        uk.rgbScale = uk.rgbScaleValue != 1;
        uk.alphaScale = uk.alphaScaleValue != 1;
      }
    }
    k.colorSum = variant & 1;
    k.fogMode = fogs[variant % 4];
    compiled += compilesAndResolves(frontend::Stage::Fragment, generateFragmentShader(k), describe(k));
  }
  EXPECT_EQ(compiled, 72);
}

TEST(FixedFunctionCompile, CacheCompilesOncePerKey) {
  FixedFunctionCache cache;
  GLState s;
  const auto& a = cache.vertex(makeVertexKey(s, 0));
  ASSERT_TRUE(a.shader) << a.log;
  const auto& b = cache.vertex(makeVertexKey(s, 0));
  EXPECT_EQ(a.shader.get(), b.shader.get());
  EXPECT_EQ(cache.size(), 1u);
  s.Enable(GL_LIGHTING);
  s.Enable(GL_LIGHT0);
  ASSERT_TRUE(cache.vertex(makeVertexKey(s, 0)).shader);
  ASSERT_TRUE(cache.fragment(makeFragmentKey(s, nullptr, false)).shader);
  EXPECT_EQ(cache.size(), 3u);
}


}  // namespace
}  // namespace vgpu::builtins
