// Display lists on vgpu's device (GL 2.1 section 5.4): what is compiled and what runs at once,
// COMPILE vs COMPILE_AND_EXECUTE, names, nesting (GL_MAX_LIST_NESTING = 64), glCallLists with
// glListBase, array draws read at compile time, and the errors; a list-drawn scene against Mesa.
#include "device_test_util.h"

namespace vgpu::testing {
namespace {

constexpr int W = 16, H = 16;

float modelViewX(ctx::Context& c) {
  GLfloat m[16];
  c.GetFloatv(GL_MODELVIEW_MATRIX, m);
  return m[12];
}

TEST(DisplayList, CompileRecordsWithoutExecuting) {
  auto c = makeContext(W, H);
  GLuint l = c->GenLists(1);
  ASSERT_NE(l, 0u);
  c->NewList(l, GL_COMPILE);
  c->Translatef(3, 0, 0);
  c->EndList();
  EXPECT_EQ(modelViewX(*c), 0.0f);
  c->CallList(l);
  EXPECT_EQ(modelViewX(*c), 3.0f);
  c->CallList(l);
  EXPECT_EQ(modelViewX(*c), 6.0f);
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(DisplayList, CompileAndExecuteRunsOnce) {
  auto c = makeContext(W, H);
  c->NewList(5, GL_COMPILE_AND_EXECUTE);
  c->Translatef(2, 0, 0);
  c->Rectf(0, 0, 1, 1);  // executed once, not once per nesting of Rect's own Begin/End
  c->EndList();
  EXPECT_EQ(modelViewX(*c), 2.0f);
  c->CallList(5);
  EXPECT_EQ(modelViewX(*c), 4.0f);
}

TEST(DisplayList, QueriesAndClientStateRunImmediately) {
  auto c = makeContext(W, H);
  c->NewList(1, GL_COMPILE);
  GLuint more = c->GenLists(2);  // executed now
  c->EnableClientState(GL_VERTEX_ARRAY);
  GLint mode = 0;
  c->GetIntegerv(GL_MATRIX_MODE, &mode);
  c->MatrixMode(GL_PROJECTION);  // compiled
  c->GetIntegerv(GL_MATRIX_MODE, &mode);
  c->EndList();
  EXPECT_NE(more, 0u);
  EXPECT_NE(more, 1u);
  EXPECT_TRUE(c->IsList(more));
  EXPECT_TRUE(c->IsList(more + 1));
  EXPECT_EQ(mode, GL_MODELVIEW);  // the compiled MatrixMode has not run
  c->CallList(1);
  c->GetIntegerv(GL_MATRIX_MODE, &mode);
  EXPECT_EQ(mode, GL_PROJECTION);
}

TEST(DisplayList, DrawsTheListsPrimitives) {
  auto c = makeContext(W, H);
  pixelSpace(*c, W, H);
  c->NewList(7, GL_COMPILE);
  c->Color4f(1, 0, 0, 1);
  c->Begin(GL_TRIANGLE_STRIP);
  c->Vertex4f(0, 0, 0, 1);
  c->Vertex4f(4, 0, 0, 1);
  c->Vertex4f(0, 4, 0, 1);
  c->Vertex4f(4, 4, 0, 1);
  c->End();
  c->EndList();
  auto before = pixels(*c, W, H);
  EXPECT_EQ(pixelAt(before, W, 1, 1), (std::array<int, 4>{0, 0, 0, 0}));
  c->Translatef(8, 8, 0);
  c->CallList(7);
  auto p = pixels(*c, W, H);
  EXPECT_EQ(pixelAt(p, W, 1, 1), (std::array<int, 4>{0, 0, 0, 0}));
  EXPECT_EQ(pixelAt(p, W, 9, 9), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(pixelAt(p, W, 11, 11), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(pixelAt(p, W, 12, 12), (std::array<int, 4>{0, 0, 0, 0}));
}

TEST(DisplayList, ArrayDrawsAreReadAtCompileTime) {
  auto c = makeContext(W, H);
  pixelSpace(*c, W, H);
  GLfloat pos[] = {0, 0, 4, 0, 4, 4, 0, 4};
  c->LegacyArrayPointer(GL_VERTEX_ARRAY, 2, GL_FLOAT, 0, pos);
  c->EnableClientState(GL_VERTEX_ARRAY);
  c->NewList(1, GL_COMPILE);
  c->DrawArrays(GL_QUADS, 0, 4);
  const GLubyte idx[] = {0, 1, 2, 3};
  c->Translatef(8, 0, 0);
  c->DrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, idx);
  c->EndList();
  for (float& f : pos) f += 8;  // the list keeps the old vertices
  c->DisableClientState(GL_VERTEX_ARRAY);
  c->Color4f(0, 1, 0, 1);  // the colour array is not enabled: the current colour at CallList
  c->CallList(1);
  auto p = pixels(*c, W, H);
  EXPECT_EQ(pixelAt(p, W, 1, 1), (std::array<int, 4>{0, 255, 0, 255}));
  EXPECT_EQ(pixelAt(p, W, 9, 1), (std::array<int, 4>{0, 255, 0, 255}));
  EXPECT_EQ(pixelAt(p, W, 9, 9), (std::array<int, 4>{0, 0, 0, 0}));
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(DisplayList, PointerArgumentsAreCopied) {
  auto c = makeContext(W, H);
  GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1};
  c->NewList(1, GL_COMPILE);
  c->LoadMatrixf(m);
  GLfloat amb[4] = {0.25f, 0.5f, 0.75f, 1};
  c->LightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  c->EndList();
  m[12] = 9;
  amb[0] = 1;
  c->CallList(1);
  EXPECT_EQ(modelViewX(*c), 5.0f);
  EXPECT_EQ(c->fixedFunctionState().lightModel().ambient.x, 0.25f);
}

TEST(DisplayList, NestedAndSelfCallingListsStopAt64) {
  auto c = makeContext(W, H);
  c->NewList(1, GL_COMPILE);
  c->Translatef(1, 0, 0);
  c->CallList(1);  // itself: runs at nesting levels 0..63
  c->EndList();
  c->CallList(1);
  EXPECT_EQ(modelViewX(*c), 64.0f);
  EXPECT_EQ(c->GetError(), 0u);
  // A list calling another, redefined later: the call is by name, resolved when it runs.
  c->LoadIdentity();
  c->NewList(2, GL_COMPILE);
  c->CallList(3);
  c->CallList(3);
  c->EndList();
  c->NewList(3, GL_COMPILE);
  c->Translatef(0.5f, 0, 0);
  c->EndList();
  c->CallList(2);
  EXPECT_EQ(modelViewX(*c), 1.0f);
  c->CallList(99);  // undefined lists do nothing
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(DisplayList, ListsThatCallThemselvesTwiceStopAfterTheCommandLimit) {
  auto c = makeContext(W, H);
  // List 1 translates, then calls itself twice: 2^64 translations at nesting 64.
  c->NewList(1, GL_COMPILE);
  c->Translatef(1, 0, 0);
  c->CallList(1);
  c->CallList(1);
  c->EndList();
  c->CallList(1);
  EXPECT_EQ(c->GetError(), GLenum(GL_OUT_OF_MEMORY));
  bool said = false;
  for (const std::string& m : c->takeDeviceMessages()) said |= m.find("display list 1 ran 16777216 commands") != std::string::npos;
  EXPECT_TRUE(said);
  // Every list run is three commands (a translation by 1 and two calls), so about a third of the
  // 2^24 commands are translations; the lists still open on the path (at most 64) are partial.
  EXPECT_NEAR(modelViewX(*c), 16777216.0f / 3, 130.0f);
  // The next outermost call counts anew.
  c->LoadIdentity();
  c->NewList(2, GL_COMPILE);
  c->Translatef(2, 0, 0);
  c->EndList();
  c->CallList(2);
  EXPECT_EQ(c->GetError(), 0u);
  EXPECT_EQ(modelViewX(*c), 2.0f);
}

TEST(DisplayList, CallListsAddsTheListBase) {
  // The font idiom: one list per character, glListBase(first - ' '), glCallLists(string).
  auto c = makeContext(W, H);
  GLuint base = c->GenLists(128);
  for (int ch = 0; ch < 128; ++ch) {
    c->NewList(base + GLuint(ch), GL_COMPILE);
    c->Translatef(float(ch), 0, 0);
    c->EndList();
  }
  c->ListBase(base);
  const char text[] = "AB";  // 65 + 66
  c->CallLists(2, GL_UNSIGNED_BYTE, text);
  EXPECT_EQ(modelViewX(*c), 131.0f);
  c->LoadIdentity();
  const GLubyte two[] = {0, 3, 0, 4};  // GL_2_BYTES: big-endian pairs
  c->CallLists(2, GL_2_BYTES, two);
  EXPECT_EQ(modelViewX(*c), 7.0f);
  GLint listBase = -1;
  c->GetIntegerv(GL_LIST_BASE, &listBase);
  EXPECT_EQ(GLuint(listBase), base);
  c->CallLists(-1, GL_UNSIGNED_BYTE, text);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->CallLists(1, GL_DOUBLE, text);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
}

TEST(DisplayList, NamesAndErrors) {
  auto c = makeContext(W, H);
  GLuint a = c->GenLists(3);
  EXPECT_EQ(a, 1u);
  EXPECT_TRUE(c->IsList(a + 2));
  EXPECT_FALSE(c->IsList(a + 3));
  c->DeleteLists(a + 1, 1);
  EXPECT_FALSE(c->IsList(a + 1));
  EXPECT_EQ(c->GenLists(1), a + 1);  // the freed name is reused first
  EXPECT_EQ(c->GenLists(2), a + 3);  // two contiguous names past the used ones
  EXPECT_EQ(c->GenLists(0), 0u);
  EXPECT_EQ(c->GetError(), 0u);
  c->GenLists(-1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->DeleteLists(1, -1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->NewList(0, GL_COMPILE);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->NewList(1, GL_RENDER);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->EndList();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->NewList(1, GL_COMPILE);
  c->NewList(2, GL_COMPILE);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->EndList();
  EXPECT_EQ(c->GetError(), 0u);
  // A list with errors in it records them when it runs, not when it is compiled.
  c->NewList(4, GL_COMPILE);
  c->MatrixMode(GL_TEXTURE_2D);
  c->EndList();
  EXPECT_EQ(c->GetError(), 0u);
  c->CallList(4);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  // NewList between Begin and End is an error; CallList is allowed there.
  c->Begin(GL_POINTS);
  c->NewList(9, GL_COMPILE);
  c->CallList(1);
  c->End();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_FALSE(c->IsList(9));
}

TEST(DisplayList, DeletedListsAreGone) {
  auto c = makeContext(W, H);
  c->NewList(1, GL_COMPILE);
  c->Translatef(1, 0, 0);
  c->EndList();
  c->NewList(2, GL_COMPILE);
  c->CallList(1);
  c->EndList();
  c->CallList(2);
  c->DeleteLists(1, 2);
  c->CallList(2);
  EXPECT_EQ(modelViewX(*c), 1.0f);
  EXPECT_FALSE(c->IsList(2));
}

// Gears-like: a flat-shaded lit ring compiled once and called at three transforms.
template <class G>
void listScene(G& g) {
  g.Viewport(0, 0, 64, 64);
  g.ClearColor(0, 0, 0, 1);
  g.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  g.MatrixMode(GL_PROJECTION);
  g.LoadIdentity();
  g.Frustum(-1, 1, -1, 1, 5, 60);
  g.MatrixMode(GL_MODELVIEW);
  g.LoadIdentity();
  g.Translatef(0, 0, -40);
  g.Enable(GL_DEPTH_TEST);
  g.Enable(GL_LIGHTING);
  g.Enable(GL_LIGHT0);
  const GLfloat pos[4] = {5, 5, 10, 0};
  g.Lightfv(GL_LIGHT0, GL_POSITION, pos);
  g.ShadeModel(GL_FLAT);
  GLuint ring = g.GenLists(1);
  g.NewList(ring, GL_COMPILE);
  g.Normal3f(0, 0, 1);
  g.Begin(GL_QUAD_STRIP);
  for (int i = 0; i <= 20; ++i) {
    float a = float(i) * 2 * 3.14159265f / 20;
    g.Vertex4f(1.2f * std::cos(a), 1.2f * std::sin(a), 0.5f, 1);
    g.Vertex4f(2.4f * std::cos(a), 2.4f * std::sin(a), 0.5f, 1);
  }
  g.End();
  g.Begin(GL_QUAD_STRIP);
  for (int i = 0; i <= 20; ++i) {
    float a = float(i) * 2 * 3.14159265f / 20;
    g.Normal3f(std::cos(a), std::sin(a), 0);
    g.Vertex4f(2.4f * std::cos(a), 2.4f * std::sin(a), 0.5f, 1);
    g.Vertex4f(2.4f * std::cos(a), 2.4f * std::sin(a), -0.5f, 1);
  }
  g.End();
  g.EndList();
  const float colors[3][4] = {{0.8f, 0.1f, 0, 1}, {0, 0.8f, 0.2f, 1}, {0.2f, 0.2f, 1, 1}};
  const float where[3][2] = {{-3, -2}, {3.1f, -2}, {-3.1f, 4.2f}};
  g.Rotatef(20, 1, 0, 0);
  g.Rotatef(30, 0, 1, 0);
  for (int k = 0; k < 3; ++k) {
    g.PushMatrix();
    g.Translatef(where[k][0], where[k][1], 0);
    g.Rotatef(15.0f * float(k), 0, 0, 1);
    g.Materialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colors[k]);
    g.CallList(ring);
    g.PopMatrix();
  }
  g.Finish();
}

TEST(DisplayList, GearsLikeSceneMatchesMesa) {
  expectSameAsMesa([](auto& g) { listScene(g); }, 64, 64, {0, 0, 0, 255}, 300);
}

}  // namespace
}  // namespace vgpu::testing
