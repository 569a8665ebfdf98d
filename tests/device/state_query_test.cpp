// The glGet family and the attribute stacks on vgpu's device: the state tables' values after
// the same calls on vgpu and on Mesa (GetFloatv, GetIntegerv with its colour mapping,
// GetBooleanv), glPushAttrib/glPopAttrib group by group with hand-derived expectations, the
// client stack and the errors.
#include "device_test_util.h"

namespace vgpu::testing {
namespace {

// State variables (not implementation limits) of the GL 2.1 tables, with their value counts.
struct Pname {
  GLenum name;
  int count;
};
const Pname kState[] = {
    {GL_CURRENT_COLOR, 4}, {GL_CURRENT_SECONDARY_COLOR, 4}, {GL_CURRENT_NORMAL, 3},
    {GL_CURRENT_TEXTURE_COORDS, 4}, {GL_CURRENT_FOG_COORD, 1}, {GL_EDGE_FLAG, 1},
    {GL_CLIENT_ACTIVE_TEXTURE, 1}, {GL_VERTEX_ARRAY, 1}, {GL_VERTEX_ARRAY_SIZE, 1}, {GL_VERTEX_ARRAY_TYPE, 1},
    {GL_VERTEX_ARRAY_STRIDE, 1}, {GL_COLOR_ARRAY_SIZE, 1}, {GL_NORMAL_ARRAY_TYPE, 1},
    {GL_TEXTURE_COORD_ARRAY_SIZE, 1}, {GL_MODELVIEW_MATRIX, 16}, {GL_PROJECTION_MATRIX, 16},
    {GL_TRANSPOSE_MODELVIEW_MATRIX, 16}, {GL_MODELVIEW_STACK_DEPTH, 1}, {GL_MATRIX_MODE, 1},
    {GL_VIEWPORT, 4}, {GL_DEPTH_RANGE, 2}, {GL_NORMALIZE, 1}, {GL_RESCALE_NORMAL, 1}, {GL_CLIP_PLANE0, 1},
    {GL_SHADE_MODEL, 1}, {GL_LIGHTING, 1}, {GL_COLOR_MATERIAL, 1}, {GL_COLOR_MATERIAL_FACE, 1},
    {GL_COLOR_MATERIAL_PARAMETER, 1}, {GL_LIGHT_MODEL_AMBIENT, 4}, {GL_LIGHT_MODEL_LOCAL_VIEWER, 1},
    {GL_LIGHT_MODEL_TWO_SIDE, 1}, {GL_LIGHT_MODEL_COLOR_CONTROL, 1}, {GL_LIGHT0, 1}, {GL_FOG, 1},
    {GL_FOG_COLOR, 4}, {GL_FOG_DENSITY, 1}, {GL_FOG_START, 1}, {GL_FOG_END, 1}, {GL_FOG_MODE, 1},
    {GL_FOG_COORD_SRC, 1}, {GL_POINT_SIZE, 1}, {GL_POINT_SMOOTH, 1}, {GL_POINT_SIZE_MIN, 1},
    {GL_POINT_FADE_THRESHOLD_SIZE, 1}, {GL_POINT_DISTANCE_ATTENUATION, 3}, {GL_POINT_SPRITE_COORD_ORIGIN, 1},
    {GL_LINE_WIDTH, 1}, {GL_LINE_SMOOTH, 1}, {GL_LINE_STIPPLE, 1}, {GL_CULL_FACE, 1}, {GL_CULL_FACE_MODE, 1},
    {GL_FRONT_FACE, 1}, {GL_POLYGON_SMOOTH, 1}, {GL_POLYGON_MODE, 2}, {GL_POLYGON_OFFSET_FACTOR, 1},
    {GL_POLYGON_OFFSET_UNITS, 1}, {GL_POLYGON_OFFSET_FILL, 1}, {GL_POLYGON_STIPPLE, 1},
    {GL_TEXTURE_2D, 1}, {GL_TEXTURE_BINDING_2D, 1}, {GL_ACTIVE_TEXTURE, 1}, {GL_TEXTURE_GEN_S, 1},
    {GL_SCISSOR_TEST, 1}, {GL_SCISSOR_BOX, 4}, {GL_ALPHA_TEST, 1}, {GL_ALPHA_TEST_FUNC, 1},
    {GL_ALPHA_TEST_REF, 1}, {GL_STENCIL_TEST, 1}, {GL_STENCIL_FUNC, 1}, {GL_STENCIL_VALUE_MASK, 1},
    {GL_STENCIL_REF, 1}, {GL_STENCIL_FAIL, 1}, {GL_STENCIL_PASS_DEPTH_FAIL, 1}, {GL_STENCIL_PASS_DEPTH_PASS, 1},
    {GL_STENCIL_BACK_FUNC, 1}, {GL_STENCIL_BACK_FAIL, 1}, {GL_DEPTH_TEST, 1}, {GL_DEPTH_FUNC, 1},
    {GL_BLEND, 1}, {GL_BLEND_SRC_RGB, 1}, {GL_BLEND_DST_RGB, 1}, {GL_BLEND_SRC_ALPHA, 1},
    {GL_BLEND_DST_ALPHA, 1}, {GL_BLEND_EQUATION_RGB, 1}, {GL_BLEND_EQUATION_ALPHA, 1}, {GL_BLEND_COLOR, 4},
    {GL_DITHER, 1}, {GL_COLOR_LOGIC_OP, 1}, {GL_LOGIC_OP_MODE, 1}, {GL_COLOR_WRITEMASK, 4},
    {GL_DEPTH_WRITEMASK, 1}, {GL_STENCIL_WRITEMASK, 1}, {GL_COLOR_CLEAR_VALUE, 4}, {GL_DEPTH_CLEAR_VALUE, 1},
    {GL_STENCIL_CLEAR_VALUE, 1}, {GL_UNPACK_SWAP_BYTES, 1}, {GL_UNPACK_LSB_FIRST, 1},
    {GL_UNPACK_ROW_LENGTH, 1}, {GL_UNPACK_SKIP_ROWS, 1}, {GL_UNPACK_SKIP_PIXELS, 1}, {GL_UNPACK_ALIGNMENT, 1},
    {GL_UNPACK_IMAGE_HEIGHT, 1}, {GL_PACK_ROW_LENGTH, 1}, {GL_PACK_ALIGNMENT, 1}, {GL_PACK_SKIP_IMAGES, 1},
    {GL_PERSPECTIVE_CORRECTION_HINT, 1}, {GL_FOG_HINT, 1}, {GL_LINE_SMOOTH_HINT, 1}, {GL_LIST_BASE, 1},
    {GL_LIST_INDEX, 1}, {GL_ATTRIB_STACK_DEPTH, 1}, {GL_CLIENT_ATTRIB_STACK_DEPTH, 1}, {GL_RGBA_MODE, 1},
    {GL_INDEX_MODE, 1}, {GL_CURRENT_PROGRAM, 1},
};

// Changes state of every group the same way on both devices.
template <class G>
void changeState(G& g) {
  g.Color4f(0.25f, 0.5f, -0.75f, 1);
  g.SecondaryColor3f(0.1f, 0.2f, 0.3f);
  g.Normal3f(0, 0.6f, 0.8f);
  g.FogCoordf(3);
  g.EdgeFlag(0);
  g.MatrixMode(GL_PROJECTION);
  g.Ortho(-2, 2, -1, 1, 1, 9);
  g.MatrixMode(GL_MODELVIEW);
  g.Translatef(1, 2, 3);
  g.Rotatef(30, 0, 0, 1);
  g.PushMatrix();
  g.Viewport(1, 2, 20, 10);
  g.DepthRange(0.25, 0.75);
  g.Enable(GL_NORMALIZE);
  const GLdouble plane[4] = {1, 2, 3, 4};
  g.ClipPlane(GL_CLIP_PLANE0, plane);
  g.Enable(GL_CLIP_PLANE0);
  g.ShadeModel(GL_FLAT);
  g.Enable(GL_LIGHTING);
  g.Enable(GL_LIGHT0);
  g.Enable(GL_COLOR_MATERIAL);
  g.ColorMaterial(GL_FRONT, GL_SPECULAR);
  const GLfloat amb[4] = {0.3f, 0.4f, 0.5f, 0.6f};
  g.LightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  const GLfloat one = 1;
  g.LightModelfv(GL_LIGHT_MODEL_TWO_SIDE, &one);
  const GLfloat lpos[4] = {1, 1, 1, 0};
  g.Lightfv(GL_LIGHT0, GL_POSITION, lpos);
  const GLfloat spot[3] = {0, -1, 0};
  g.Lightfv(GL_LIGHT0, GL_SPOT_DIRECTION, spot);
  const GLfloat diffuse[4] = {0.9f, 0.8f, 0.7f, 1};
  g.Materialfv(GL_BACK, GL_DIFFUSE, diffuse);
  g.Enable(GL_FOG);
  const GLfloat fogColor[4] = {0.5f, 0.25f, 0.125f, 1};
  g.Fogfv(GL_FOG_COLOR, fogColor);
  const GLfloat linear = GL_LINEAR, start = 2;
  g.Fogfv(GL_FOG_MODE, &linear);
  g.Fogfv(GL_FOG_START, &start);
  g.PointSize(4);
  const GLfloat atten[3] = {1, 0.5f, 0.25f};
  g.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, atten);
  g.LineWidth(3);
  g.Enable(GL_LINE_STIPPLE);
  g.Enable(GL_CULL_FACE);
  g.CullFace(GL_FRONT);
  g.FrontFace(GL_CW);
  g.PolygonMode(GL_BACK, GL_LINE);
  g.PolygonOffset(1.5f, 2);
  g.Enable(GL_POLYGON_OFFSET_FILL);
  g.ActiveTexture(GL_TEXTURE1);
  g.Enable(GL_TEXTURE_2D);
  g.ClientActiveTexture(GL_TEXTURE2);
  g.Enable(GL_SCISSOR_TEST);
  g.Scissor(3, 4, 5, 6);
  g.Enable(GL_ALPHA_TEST);
  g.AlphaFunc(GL_GEQUAL, 0.5f);
  g.Enable(GL_STENCIL_TEST);
  g.StencilFunc(GL_EQUAL, 3, 0x7f);
  g.StencilOp(GL_INCR, GL_DECR, GL_INVERT);
  g.StencilMask(0x0f);
  g.Enable(GL_DEPTH_TEST);
  g.DepthFunc(GL_GREATER);
  g.DepthMask(0);
  g.Enable(GL_BLEND);
  g.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
  g.BlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MAX);
  g.BlendColor(0.1f, 0.2f, 0.3f, 0.4f);
  g.Disable(GL_DITHER);
  g.LogicOp(GL_XOR);
  g.ColorMask(1, 0, 1, 0);
  g.ClearColor(0.5f, 0.5f, 0.25f, 0);
  g.ClearDepth(0.5);
  g.ClearStencil(7);
  g.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  g.PixelStorei(GL_UNPACK_ROW_LENGTH, 17);
  g.PixelStorei(GL_PACK_SKIP_IMAGES, 2);
  g.Hint(GL_FOG_HINT, GL_NICEST);
  g.ListBase(12);
  GLfloat v[2] = {0, 0};
  g.LegacyArrayPointer(GL_VERTEX_ARRAY, 3, GL_SHORT, 8, v);
  g.LegacyArrayPointer(GL_TEXTURE_COORD_ARRAY, 2, GL_FLOAT, 0, v);
  g.EnableClientState(GL_VERTEX_ARRAY);
}

template <class G>
std::vector<double> readState(G& g, int form) {
  std::vector<double> out;
  for (const Pname& p : kState) {
    GLfloat f[16] = {};
    GLint i[16] = {};
    GLboolean b[16] = {};
    GLdouble d[16] = {};
    if (form == 0) g.GetFloatv(p.name, f);
    if (form == 1) g.GetIntegerv(p.name, i);
    if (form == 2) g.GetBooleanv(p.name, b);
    if (form == 3) g.GetDoublev(p.name, d);
    for (int k = 0; k < p.count; ++k)
      out.push_back(form == 0 ? double(f[k]) : form == 1 ? double(i[k]) : form == 2 ? double(b[k]) : d[k]);
  }
  return out;
}

template <class G>
void compareState(G& mesa, ctx::Context& vgpu, const char* when) {
  for (int form = 0; form < 4; ++form) {
    auto a = readState(mesa, form), b = readState(vgpu, form);
    ASSERT_EQ(mesa.GetError(), 0u);
    ASSERT_EQ(vgpu.GetError(), 0u) << when;
    size_t k = 0;
    for (const Pname& p : kState)
      for (int c = 0; c < p.count; ++c, ++k) {
        // Mesa maps matrices to integers as if they were colours; GL 2.1 section 6.1.2 rounds
        // them to the nearest integer, which vgpu does.
        const bool matrix = p.count == 16;
        if (form == 1 && matrix) continue;
        // Matrices and transformed planes go through float arithmetic on both sides.
        double tol = form == 1 ? 2 : 1e-5;
        EXPECT_NEAR(b[k], a[k], tol) << when << ": pname 0x" << std::hex << p.name << std::dec << "[" << c
                                     << "] form " << form;
      }
  }
}

TEST(StateQuery, TablesMatchMesaByDefaultAndAfterChanges) {
  OSMesaReference ref(32, 32);
  if (!ref.available()) VGPU_MISSING_DEPENDENCY("Mesa's libOSMesa (Debian libosmesa6)");
  MesaGL mesa(ref);
  auto c = makeContext(32, 32);
  compareState(mesa, *c, "defaults");
  changeState(mesa);
  changeState(*c);
  compareState(mesa, *c, "after changes");
  // The per-object queries.
  GLfloat a[4], b[4];
  mesa.GetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, a);
  c->GetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, b);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-6);
  mesa.GetMaterialfv(GL_BACK, GL_DIFFUSE, a);
  c->GetMaterialfv(GL_BACK, GL_DIFFUSE, b);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(a[k], b[k]);
  GLdouble pa[4], pb[4];
  mesa.GetClipPlane(GL_CLIP_PLANE0, pa);
  c->GetClipPlane(GL_CLIP_PLANE0, pb);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(pa[k], pb[k], 1e-5);
}

TEST(StateQuery, IntegerFormMapsColoursToTheIntegerRange) {
  auto c = makeContext();
  c->Color4f(1, 0.5f, 0, -1);
  GLint v[4];
  c->GetIntegerv(GL_CURRENT_COLOR, v);
  EXPECT_EQ(v[0], 2147483647);
  EXPECT_EQ(v[1], 1073741823);  // 0.5 * (2^31 - 1), truncated
  EXPECT_EQ(v[2], 0);
  EXPECT_EQ(v[3], -2147483647);
  c->PointSize(2.5f);
  c->GetIntegerv(GL_POINT_SIZE, v);
  EXPECT_EQ(v[0], 3);  // other floats round to nearest
  c->Scalef(2.6f, -1.4f, 1);
  GLint m[16];
  c->GetIntegerv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[0], 3);
  EXPECT_EQ(m[5], -1);
  GLboolean b[4];
  c->GetBooleanv(GL_CURRENT_COLOR, b);
  EXPECT_EQ(b[0], 1);
  EXPECT_EQ(b[2], 0);
  c->GetIntegerv(0x1234, v);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->GetLightfv(GL_LIGHT0 + 8, GL_AMBIENT, nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->GetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  // A query writes only as many values as the state has.
  GLfloat guard[4] = {9, 9, 9, 9};
  c->GetFloatv(GL_MATRIX_MODE, guard);
  EXPECT_EQ(guard[0], float(GL_MODELVIEW));
  EXPECT_EQ(guard[1], 9.0f);
}

TEST(AttribStack, PopRestoresOnlyTheGroupsPushed) {
  auto c = makeContext();
  const GLfloat red[4] = {1, 0, 0, 1}, green[4] = {0, 1, 0, 1};
  c->Lightfv(GL_LIGHT1, GL_DIFFUSE, red);
  c->DepthFunc(GL_LEQUAL);
  c->PushAttrib(GL_LIGHTING_BIT);
  c->Lightfv(GL_LIGHT1, GL_DIFFUSE, green);
  c->Enable(GL_LIGHTING);
  c->ShadeModel(GL_FLAT);
  c->DepthFunc(GL_ALWAYS);
  c->PopAttrib();
  GLfloat d[4];
  c->GetLightfv(GL_LIGHT1, GL_DIFFUSE, d);
  EXPECT_EQ(d[0], 1.0f);
  EXPECT_EQ(d[1], 0.0f);
  EXPECT_FALSE(c->IsEnabled(GL_LIGHTING));  // the lighting enable is part of GL_LIGHTING_BIT
  GLint v = 0;
  c->GetIntegerv(GL_SHADE_MODEL, &v);
  EXPECT_EQ(v, GL_SMOOTH);
  c->GetIntegerv(GL_DEPTH_FUNC, &v);
  EXPECT_EQ(v, GL_ALWAYS);  // not pushed
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(AttribStack, EnableBitAndNestedPushes) {
  auto c = makeContext();
  c->Enable(GL_BLEND);
  c->PushAttrib(GL_ENABLE_BIT);
  c->Disable(GL_BLEND);
  c->Enable(GL_DEPTH_TEST);
  c->Enable(GL_TEXTURE_2D);
  c->Enable(GL_LINE_STIPPLE);
  c->BlendColor(1, 1, 1, 1);  // colour-buffer state, not an enable
  c->PushAttrib(GL_COLOR_BUFFER_BIT | GL_VIEWPORT_BIT);
  c->BlendColor(0, 0, 0, 0);
  c->Viewport(0, 0, 5, 5);
  GLint depth = 0;
  c->GetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 2);
  c->PopAttrib();
  GLfloat color[4];
  c->GetFloatv(GL_BLEND_COLOR, color);
  EXPECT_EQ(color[0], 1.0f);
  GLint vp[4];
  c->GetIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(vp[2], 32);
  c->PopAttrib();
  EXPECT_TRUE(c->IsEnabled(GL_BLEND));
  EXPECT_FALSE(c->IsEnabled(GL_DEPTH_TEST));
  EXPECT_FALSE(c->IsEnabled(GL_TEXTURE_2D));
  EXPECT_FALSE(c->IsEnabled(GL_LINE_STIPPLE));
  c->GetFloatv(GL_BLEND_COLOR, color);
  EXPECT_EQ(color[0], 1.0f);
}

TEST(AttribStack, TextureBitRestoresBindingsAndParameters) {
  auto c = makeContext();
  GLuint t = c->GenTexture();
  c->BindTexture(GL_TEXTURE_2D, t);
  c->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  c->PushAttrib(GL_TEXTURE_BIT);
  c->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  c->ActiveTexture(GL_TEXTURE3);
  c->BindTexture(GL_TEXTURE_2D, c->GenTexture());
  const GLfloat mode = GL_REPLACE;
  c->TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
  c->PopAttrib();
  GLint v = 0;
  c->GetIntegerv(GL_ACTIVE_TEXTURE, &v);
  EXPECT_EQ(v, GL_TEXTURE0);
  c->GetIntegerv(GL_TEXTURE_BINDING_2D, &v);
  EXPECT_EQ(GLuint(v), t);
  c->GetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
  EXPECT_EQ(v, GL_NEAREST);
  c->ActiveTexture(GL_TEXTURE3);
  c->GetIntegerv(GL_TEXTURE_BINDING_2D, &v);
  EXPECT_EQ(v, 0);
  c->GetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v);
  EXPECT_EQ(v, GL_MODULATE);
}

TEST(AttribStack, DepthLimitsAndErrors) {
  auto c = makeContext();
  c->PopAttrib();
  EXPECT_EQ(c->GetError(), GLenum(GL_STACK_UNDERFLOW));
  for (int i = 0; i < 16; ++i) c->PushAttrib(GL_ALL_ATTRIB_BITS);
  EXPECT_EQ(c->GetError(), 0u);
  c->PushAttrib(GL_CURRENT_BIT);
  EXPECT_EQ(c->GetError(), GLenum(GL_STACK_OVERFLOW));
  GLint depth = 0;
  c->GetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 16);
  c->PopClientAttrib();
  EXPECT_EQ(c->GetError(), GLenum(GL_STACK_UNDERFLOW));
  c->Begin(GL_POINTS);
  c->PushAttrib(GL_CURRENT_BIT);
  c->End();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
}

TEST(AttribStack, ClientAttribRestoresArraysAndPixelStore) {
  auto c = makeContext();
  GLfloat a[4] = {}, b[4] = {};
  c->LegacyArrayPointer(GL_VERTEX_ARRAY, 2, GL_FLOAT, 0, a);
  c->PixelStorei(GL_UNPACK_ALIGNMENT, 2);
  c->PushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  c->LegacyArrayPointer(GL_VERTEX_ARRAY, 4, GL_SHORT, 16, b);
  c->EnableClientState(GL_VERTEX_ARRAY);
  c->PixelStorei(GL_UNPACK_ALIGNMENT, 8);
  c->PopClientAttrib();
  void* p = nullptr;
  c->GetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
  EXPECT_EQ(p, static_cast<void*>(a));
  GLint v = 0;
  c->GetIntegerv(GL_VERTEX_ARRAY_SIZE, &v);
  EXPECT_EQ(v, 2);
  EXPECT_FALSE(c->IsEnabled(GL_VERTEX_ARRAY));
  c->GetIntegerv(GL_UNPACK_ALIGNMENT, &v);
  EXPECT_EQ(v, 2);
  c->PixelStorei(GL_UNPACK_ALIGNMENT, 3);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->PixelStorei(GL_UNPACK_ROW_LENGTH, -1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->PixelStorei(GL_TEXTURE_2D, 1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
}

template <class G>
void pushPopScene(G& g) {
  changeState(g);
  g.PushAttrib(GL_ALL_ATTRIB_BITS);
  g.PushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  g.Color4f(0, 0, 0, 0);
  g.Disable(GL_LIGHTING);
  g.Disable(GL_CLIP_PLANE0);
  g.DepthFunc(GL_NEVER);
  g.Viewport(0, 0, 1, 1);
  g.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  g.ListBase(0);
  g.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  g.DisableClientState(GL_VERTEX_ARRAY);
  g.PopClientAttrib();
  g.PopAttrib();
}

TEST(AttribStack, AllAttribBitsRoundTripLikeMesa) {
  OSMesaReference ref(32, 32);
  if (!ref.available()) VGPU_MISSING_DEPENDENCY("Mesa's libOSMesa (Debian libosmesa6)");
  MesaGL mesa(ref);
  auto c = makeContext(32, 32);
  pushPopScene(mesa);
  pushPopScene(*c);
  compareState(mesa, *c, "after push, changes, pop");
}

}  // namespace
}  // namespace vgpu::testing
